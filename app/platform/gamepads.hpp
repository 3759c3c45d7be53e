// Game controllers through SDL_GameController: any pad SDL has a mapping for, opened when it is
// plugged in and closed when it is pulled out. Needs SDL's game controller subsystem initialised
// (SdlWindow does it); works with no device at all.
#pragma once

#include <string>
#include <vector>

#include "app/session/teleop.hpp"

union SDL_Event;
struct _SDL_GameController;

namespace omnicaster {

class Gamepads {
 public:
  // `deadman` and `turbo` are SDL button names ("leftshoulder", "a", ...); opens the pads
  // already plugged in.
  // @throws std::invalid_argument naming a button SDL does not know.
  Gamepads(const std::string& deadman, const std::string& turbo);
  ~Gamepads();
  Gamepads(const Gamepads&) = delete;
  Gamepads& operator=(const Gamepads&) = delete;

  // Opens or closes a pad on SDL_CONTROLLERDEVICEADDED / REMOVED; ignores other events.
  void handle(const SDL_Event& event);
  // The first open pad's sticks and buttons; not connected when there is none.
  GamepadInput read() const;
  int count() const { return static_cast<int>(pads_.size()); }

 private:
  void open(int device_index);
  std::vector<_SDL_GameController*> pads_;
  int deadman_;
  int turbo_;
};

}  // namespace omnicaster
