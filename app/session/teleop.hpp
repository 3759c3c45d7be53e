// Teleoperation: what held keys or a gamepad ask of the base, as a twist request. Pure functions
// of the input state, so the window, the tests and a replay agree; the reference shaper
// (core/planning/reference_pipeline) then ramps the request through the acceleration limits.
#pragma once

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// The driving keys held this frame (W/S ±vx, A/D ±vy, Q/E ±w, Shift fast).
struct KeyboardDrive {
  bool forward = false, back = false;  // W, S
  bool left = false, right = false;    // A, D
  bool ccw = false, cw = false;        // Q, E
  bool fast = false;                   // Shift
  bool operator==(const KeyboardDrive&) const = default;
};

// The fraction of each speed limit a key or a full stick asks for without and with fast/turbo.
inline constexpr double kNormalSpeedFraction = 0.4;
inline constexpr double kFastSpeedFraction = 1.0;

// (vx, vy, w): each held key asks for ±fraction of limits.linear_speed or angular_speed (opposite
// keys cancel); nothing held is zero.
Twist keyboard_twist(const KeyboardDrive& keys, const Limits& limits);

// A game controller's sticks and buttons this frame. Axes in [-1, 1] as SDL reports them
// (x right, y down).
struct GamepadInput {
  bool connected = false;
  double left_x = 0, left_y = 0;  // translation
  double right_x = 0;             // rotation
  bool deadman = false;           // held: the sticks drive; released: zero
  bool turbo = false;
};

struct GamepadConfig {
  double dead_zone = 0.15;  // radial, of the stick's travel; the rest is rescaled to [0, 1]
};

// A stick deflection through a radial dead zone: zero inside, then (|s| − dz)/(1 − dz) along s,
// at most 1. @pre 0 <= dead_zone < 1.
Eigen::Vector2d radial_dead_zone(const Eigen::Vector2d& stick, double dead_zone);

// Left stick up → +vx, left → +vy; right stick left → +w (counter-clockwise), each up to the
// fraction of its limit (turbo: kFastSpeedFraction). Zero unless connected and the deadman held.
Twist gamepad_twist(const GamepadInput& pad, const GamepadConfig& config, const Limits& limits);

}  // namespace omnicaster
