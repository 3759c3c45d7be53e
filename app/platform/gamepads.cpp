#include "app/platform/gamepads.hpp"

#include <SDL.h>

#include <algorithm>
#include <stdexcept>

namespace omnicaster {

namespace {

int button_named(const std::string& name, const char* role) {
  const SDL_GameControllerButton b = SDL_GameControllerGetButtonFromString(name.c_str());
  if (b == SDL_CONTROLLER_BUTTON_INVALID) {
    throw std::invalid_argument(std::string(role) + ": unknown game controller button '" + name +
                                "' (SDL names: a, b, x, y, back, start, leftshoulder, "
                                "rightshoulder, leftstick, rightstick, dpup, ...)");
  }
  return static_cast<int>(b);
}

double axis(SDL_GameController* pad, SDL_GameControllerAxis a) {
  return std::clamp(SDL_GameControllerGetAxis(pad, a) / 32767.0, -1.0, 1.0);
}

}  // namespace

Gamepads::Gamepads(const std::string& deadman, const std::string& turbo)
    : deadman_(button_named(deadman, "--deadman")), turbo_(button_named(turbo, "--turbo")) {
  for (int i = 0; i < SDL_NumJoysticks(); ++i) open(i);
}

Gamepads::~Gamepads() {
  for (SDL_GameController* pad : pads_) SDL_GameControllerClose(pad);
}

void Gamepads::open(int device_index) {
  if (!SDL_IsGameController(device_index)) return;
  SDL_GameController* pad = SDL_GameControllerOpen(device_index);
  if (pad == nullptr) return;
  if (std::ranges::find(pads_, pad) == pads_.end()) pads_.push_back(pad);
}

void Gamepads::handle(const SDL_Event& event) {
  if (event.type == SDL_CONTROLLERDEVICEADDED) open(event.cdevice.which);
  if (event.type == SDL_CONTROLLERDEVICEREMOVED) {
    // `which` is the joystick instance id here
    std::erase_if(pads_, [&](SDL_GameController* pad) {
      const bool gone =
          SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(pad)) == event.cdevice.which;
      if (gone) SDL_GameControllerClose(pad);
      return gone;
    });
  }
}

GamepadInput Gamepads::read() const {
  GamepadInput in;
  if (pads_.empty()) return in;
  SDL_GameController* pad = pads_.front();
  if (!SDL_GameControllerGetAttached(pad)) return in;  // pulled out, removal not handled yet
  in.connected = true;
  in.left_x = axis(pad, SDL_CONTROLLER_AXIS_LEFTX);
  in.left_y = axis(pad, SDL_CONTROLLER_AXIS_LEFTY);
  in.right_x = axis(pad, SDL_CONTROLLER_AXIS_RIGHTX);
  in.deadman =
      SDL_GameControllerGetButton(pad, static_cast<SDL_GameControllerButton>(deadman_)) != 0;
  in.turbo = SDL_GameControllerGetButton(pad, static_cast<SDL_GameControllerButton>(turbo_)) != 0;
  return in;
}

}  // namespace omnicaster
