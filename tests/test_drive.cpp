// Interactive driving without a window: teleoperation mappings, a virtual SDL gamepad driving a
// session, live design edits (refused ones change nothing), and recordings that replay exactly.
#include <SDL.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "app/files/robot_file.hpp"
#include "app/platform/gamepads.hpp"
#include "app/session/drive_session.hpp"
#include "app/session/teleop.hpp"
#include "tests/support/swerve_base.hpp"
#include "ui/panels/robot_editor.hpp"

namespace omnicaster {
namespace {

void step_for(DriveSession& session, double seconds) {
  const long n = std::lround(seconds / session.simulation().dt());
  for (long k = 0; k < n; ++k) ASSERT_TRUE(session.step());
}

// A fresh Simulation on the recording, run to its end: the final pose.
Pose2 replayed_pose(const DriveSession& session) {
  const DemoScript script = parse_demo_script(session.recording_text(), "recording", ".");
  Simulation sim(script, {});
  while (!sim.done()) sim.step();
  EXPECT_FALSE(sim.divergence().has_value());
  return sim.last().state.pose;
}

// ---- teleoperation mappings

TEST(Teleop, KeysAskForAFractionOfEachLimitAndOppositeKeysCancel) {
  const Limits limits;
  KeyboardDrive keys;
  EXPECT_TRUE(keyboard_twist(keys, limits).isZero());
  keys.forward = true;
  keys.ccw = true;
  EXPECT_TRUE(keyboard_twist(keys, limits)
                  .isApprox(Twist(kNormalSpeedFraction * limits.linear_speed, 0,
                                  kNormalSpeedFraction * limits.angular_speed)));
  keys.fast = true;
  keys.back = true;  // cancels forward
  keys.left = true;
  EXPECT_TRUE(
      keyboard_twist(keys, limits).isApprox(Twist(0, limits.linear_speed, limits.angular_speed)));
}

TEST(Teleop, RadialDeadZoneIsZeroInsideAndContinuousOutside) {
  EXPECT_TRUE(radial_dead_zone({0.1, 0.1}, 0.15).isZero());  // |s| = 0.141
  const Eigen::Vector2d just_out = radial_dead_zone({0.0, 0.151}, 0.15);
  EXPECT_NEAR(just_out.norm(), 0.001 / 0.85, 1e-12);
  // the direction is kept (radial, not per axis) and full travel is 1
  const Eigen::Vector2d diagonal = radial_dead_zone({0.5, 0.5}, 0.15);
  EXPECT_NEAR(diagonal.x(), diagonal.y(), 1e-15);
  EXPECT_NEAR(radial_dead_zone({1.0, 0.0}, 0.15).norm(), 1.0, 1e-15);
  EXPECT_NEAR(radial_dead_zone({1.0, 1.0}, 0.15).norm(), 1.0, 1e-15);
}

TEST(Teleop, PadNeedsTheDeadmanAndMapsSticksToTheBaseFrame) {
  const Limits limits;
  GamepadInput pad;
  pad.connected = true;
  pad.left_y = -1.0;                                     // pushed up
  pad.right_x = -1.0;                                    // pushed left
  EXPECT_TRUE(gamepad_twist(pad, {}, limits).isZero());  // no deadman
  pad.deadman = true;
  const Twist t = gamepad_twist(pad, {}, limits);
  EXPECT_NEAR(t.x(), kNormalSpeedFraction * limits.linear_speed, 1e-12);  // up → forward
  EXPECT_NEAR(t.y(), 0.0, 1e-12);
  EXPECT_NEAR(t.z(), kNormalSpeedFraction * limits.angular_speed, 1e-12);  // left → CCW
  pad.left_x = -1.0;  // also left: +y, and the pair stays within one stick's travel
  pad.turbo = true;
  const Twist diagonal = gamepad_twist(pad, {}, limits);
  EXPECT_GT(diagonal.y(), 0.0);
  EXPECT_NEAR(diagonal.head<2>().norm(), limits.linear_speed, 1e-12);
  pad.connected = false;
  EXPECT_TRUE(gamepad_twist(pad, {}, limits).isZero());
}

// ---- a virtual gamepad through SDL_GameController

class VirtualPad : public ::testing::Test {
 protected:
  void SetUp() override {
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    ASSERT_EQ(SDL_Init(SDL_INIT_GAMECONTROLLER), 0) << SDL_GetError();
  }
  void TearDown() override { SDL_Quit(); }

  static void pump(Gamepads& pads) {
    SDL_GameControllerUpdate();
    for (SDL_Event e; SDL_PollEvent(&e);) pads.handle(e);
  }
};

TEST_F(VirtualPad, StickMovesTheBaseAndReleasingTheDeadmanStopsIt) {
  Gamepads pads("leftshoulder", "rightshoulder");
  EXPECT_EQ(pads.count(), 0);
  EXPECT_FALSE(pads.read().connected);  // no device: nothing, and no failure

  // plug a pad in (SDL's virtual joystick, with the standard controller layout)
  const int device = SDL_JoystickAttachVirtual(
      SDL_JOYSTICK_TYPE_GAMECONTROLLER, SDL_CONTROLLER_AXIS_MAX, SDL_CONTROLLER_BUTTON_MAX, 0);
  ASSERT_GE(device, 0) << SDL_GetError();
  SDL_Joystick* stick = SDL_JoystickOpen(device);
  ASSERT_NE(stick, nullptr) << SDL_GetError();
  pump(pads);
  ASSERT_EQ(pads.count(), 1) << "hot-plug not seen";

  DriveSession session("paper-4", {});
  const auto drive = [&](double seconds) {
    const long n = std::lround(seconds / session.simulation().dt());
    for (long k = 0; k < n; ++k) {
      if (k % 16 == 0) {  // a 60 Hz window polls the pad about every 16 steps
        pump(pads);
        session.command_twist(gamepad_twist(pads.read(), {}, session.simulation().params().limits),
                              TwistFrame::base);
      }
      ASSERT_TRUE(session.step());
    }
  };
  // full left stick up with the deadman held: the base drives forward
  SDL_JoystickSetVirtualAxis(stick, SDL_CONTROLLER_AXIS_LEFTY, -32767);
  SDL_JoystickSetVirtualButton(stick, SDL_CONTROLLER_BUTTON_LEFTSHOULDER, 1);
  drive(2.0);
  const Pose2 moved = session.simulation().last().state.pose;
  EXPECT_GT(moved.x(), 0.4);
  EXPECT_NEAR(session.simulation().last().state.twist.x(),
              kNormalSpeedFraction * session.simulation().params().limits.linear_speed, 0.01);

  // deadman released, stick still up: the base ramps to a stop and stays
  SDL_JoystickSetVirtualButton(stick, SDL_CONTROLLER_BUTTON_LEFTSHOULDER, 0);
  drive(1.5);
  EXPECT_LT(session.simulation().last().state.twist.head<2>().norm(), 2e-3);
  const double stopped_at = session.simulation().last().state.pose.x();
  drive(0.5);
  EXPECT_NEAR(session.simulation().last().state.pose.x(), stopped_at, 1e-3);

  // unplugged with the deadman held: zero as well
  SDL_JoystickSetVirtualButton(stick, SDL_CONTROLLER_BUTTON_LEFTSHOULDER, 1);
  SDL_JoystickClose(stick);
  ASSERT_EQ(SDL_JoystickDetachVirtual(device), 0);
  pump(pads);
  EXPECT_EQ(pads.count(), 0);
  EXPECT_FALSE(pads.read().connected);
}

TEST_F(VirtualPad, UnknownButtonNameIsRefused) {
  try {
    Gamepads pads("shoulder", "rightshoulder");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--deadman: unknown game controller button 'shoulder'"),
              std::string::npos)
        << e.what();
  }
}

// ---- a keyboard reversal through the reference pipeline

// Left held 2 s at full speed (Shift), then right 2 s, then nothing, on the asymmetric cart,
// polled as a 60 Hz window polls the keys; then the recording replayed through a session, as the
// window replays it. Both keep the bounds of the scripted swerve: the reference within the
// acceleration limit, the grip use under 0.7, no fight between the wheels, and the same state.
struct Reversal {
  double max_reference_acceleration = 0;
  double max_grip_use = 0;
  double max_internal_force = 0;
  std::vector<double> state;
};

Reversal watch(DriveSession& session, const std::function<void(long)>& input, long steps) {
  Reversal r;
  for (long k = 0; k < steps; ++k) {
    input(k);
    if (!session.step()) break;
    const ControlStep& s = session.simulation().last();
    r.max_reference_acceleration =
        std::max(r.max_reference_acceleration, s.reference.acceleration.head<2>().norm());
    r.max_grip_use = std::max(r.max_grip_use, s.state.grip_use.maxCoeff());
    r.max_internal_force = std::max(r.max_internal_force, s.internal_force);
  }
  r.state = session.simulation().vehicle().state_vector();
  return r;
}

void expect_reversal_bounds(const Reversal& r) {
  EXPECT_LE(r.max_reference_acceleration, testing::kSwerveCartAcceleration * (1 + 1e-9));
  EXPECT_LT(r.max_grip_use, 0.7);
  EXPECT_LT(r.max_internal_force, 100.0);
}

TEST(Teleop, AKeyboardReversalKeepsTheSwervesBoundsLiveAndInTheReplay) {
  DriveSession session("paper-4-motors", testing::kSwerveCart);
  const Limits limits = session.simulation().params().limits;
  const long second = std::lround(1.0 / session.simulation().dt());
  const Reversal live = watch(
      session,
      [&](long k) {
        if (k % 16 != 0) return;
        KeyboardDrive keys;
        keys.fast = k < 4 * second;
        keys.left = k < 2 * second;
        keys.right = k >= 2 * second && k < 4 * second;
        session.command_twist(keyboard_twist(keys, limits), TwistFrame::base);
      },
      6 * second);
  expect_reversal_bounds(live);
  DriveSession replay(session.recording(), testing::kSwerveCart);
  const Reversal played = watch(
      replay, [](long) {}, 6 * second);
  expect_reversal_bounds(played);
  EXPECT_EQ(played.state, live.state);
  RecordProperty("max_grip_use", std::to_string(live.max_grip_use));
  RecordProperty("max_internal_force_N", std::to_string(live.max_internal_force));
}

// ---- live design edits

TEST(LiveEdit, InvalidEditKeepsTheLastValidVehicle) {
  DriveSession session("paper-4", {});
  session.command_twist({0.3, 0.0, 0.0}, TwistFrame::base);
  step_for(session, 1.0);
  const RobotParams before = session.simulation().params();
  const std::size_t events = session.recording().events.size();

  // a negative caster offset, and more modules than supported: refused with the message
  const std::optional<std::string> refused = session.edit_design({"geometry.caster_offset=-0.01"});
  ASSERT_TRUE(refused.has_value());
  EXPECT_NE(refused->find("caster_offset"), std::string::npos) << *refused;
  EXPECT_TRUE(session.edit_design(count_overrides(9)).has_value());
  step_for(session, 0.2);
  EXPECT_EQ(session.simulation().rebuilds(), 0);
  EXPECT_EQ(session.simulation().params().geometry.caster_offset, before.geometry.caster_offset);
  EXPECT_EQ(session.simulation().params().geometry.count, 4);
  EXPECT_EQ(session.recording().events.size(), events);          // nothing recorded
  EXPECT_GT(session.simulation().last().state.twist.x(), 0.29);  // still driving
}

TEST(LiveEdit, ChangingNSpacesTheSteerAxesEvenly) {
  const std::vector<std::string> sets = count_overrides(5);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0], "geometry.count=5");
  const RobotParams p = load_robot_file(asset_dir() / "robots" / "paper-4.toml", sets);
  ASSERT_EQ(p.geometry.count, 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(p.geometry.beta[static_cast<std::size_t>(i)], 2 * M_PI * i / 5, 1e-12) << i;
  }
}

TEST(LiveEdit, ValidEditRebuildsWhereTheBaseStandsAndReplaysExactly) {
  DriveSession session("paper-4", {});
  session.command_twist({0.3, 0.1, 0.2}, TwistFrame::base);
  step_for(session, 1.5);
  const Pose2 at = session.simulation().last().state.pose;

  // five modules: rebuilt in place at rest, with the analyses of the new design
  ASSERT_FALSE(session.edit_design(count_overrides(5)).has_value());
  ASSERT_TRUE(session.step());
  EXPECT_EQ(session.simulation().rebuilds(), 1);
  EXPECT_EQ(session.simulation().params().geometry.count, 5);
  EXPECT_LT((session.simulation().last().state.pose.head<2>() - at.head<2>()).norm(), 2e-3);
  const Snapshot s = session.snapshot(1.0, 60.0);
  EXPECT_EQ(s.wheels.size(), 5u);
  ASSERT_FALSE(s.design->polar_current.empty());
  EXPECT_EQ(s.design->polar_current.front().count, 5);  // the polar plot of the new design
  step_for(session, 1.0);                               // and drives on with the held request
  EXPECT_GT((session.simulation().last().state.pose.head<2>() - at.head<2>()).norm(), 0.1);

  // a caster offset change too, then the reset key: back at the origin
  ASSERT_FALSE(session.edit_design({"geometry.caster_offset=0.03"}).has_value());
  step_for(session, 0.5);
  session.reset_pose();
  step_for(session, 0.001);
  EXPECT_LT(session.simulation().last().state.pose.head<2>().norm(), 1e-3);
  step_for(session, 0.5);

  // the recording reproduces the session's final pose (to the last bit here)
  const Pose2 live = session.simulation().last().state.pose;
  EXPECT_LT((replayed_pose(session) - live).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Recording, EditsBeforeTheFirstStepAndControllerSwitchesReplay) {
  DriveSession session("paper-4", {"limits.linear_speed=0.8"});
  ASSERT_FALSE(session.edit_design({"geometry.radius=0.3"}).has_value());  // at t = 0
  session.command_twist({0.0, 0.4, 0.5}, TwistFrame::world);
  step_for(session, 1.0);
  session.toggle_controller();
  session.set_camera(CameraMode::top);
  step_for(session, 1.0);
  EXPECT_EQ(session.simulation().controller_mode(), ControllerMode::operational_space);
  EXPECT_EQ(session.simulation().params().geometry.base_radius, 0.3);
  EXPECT_EQ(session.simulation().params().limits.linear_speed, 0.8);
  EXPECT_EQ(session.view().camera.mode, CameraMode::top);
  const Pose2 live = session.simulation().last().state.pose;
  EXPECT_GT(live.y(), 0.3);
  EXPECT_LT((replayed_pose(session) - live).cwiseAbs().maxCoeff(), 1e-9);
}

// The Controller panel's torque law: switched mid-run in operational space, without a jump in the
// base's motion (the wrench is the same; only the internal part of the torques changes), recorded
// as a `set`, and replayed exactly.
TEST(Recording, TheTorqueLawSwitchesBumplesslyAndReplays) {
  DriveSession session("paper-4", {"controller.mode=\"operational_space\""});
  session.command_twist({0.0, 0.3, 0.0}, TwistFrame::base);
  step_for(session, 0.1);  // the casters still swing round: min_torque pushes the wheels apart
  session.set_torque_distribution(TorqueDistribution::min_torque);
  step_for(session, 0.05);
  EXPECT_EQ(session.simulation().params().controller.torque_distribution,
            TorqueDistribution::min_torque);
  EXPECT_GT(session.simulation().last().internal_force, 30.0);
  const Twist before = session.simulation().last().state.twist;
  session.set_torque_distribution(TorqueDistribution::zero_internal);
  step_for(session, 0.001);
  const Twist after = session.simulation().last().state.twist;
  // one step's change in the twist no larger than the acceleration limit allows, and then some
  EXPECT_LT((after - before).head<2>().norm(), 2.0 * 1.5 * 0.001 + 1e-4);
  step_for(session, 0.2);
  EXPECT_LT(session.simulation().last().internal_force, 20.0);
  EXPECT_NE(session.recording_text().find("controller.torque_distribution"), std::string::npos);
  const Pose2 live = session.simulation().last().state.pose;
  EXPECT_LT((replayed_pose(session) - live).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Recording, ReplayTakenOverKeepsWhatWasPlayedAndDropsTheRest) {
  DemoScript script = parse_demo_script(
      "robot = \"paper-4\"\nduration = 4.0\n[[event]]\nt = 0.0\n"
      "twist = [0.3, 0.0, 0.0]\n[[event]]\nt = 2.0\ntwist = [0.0, 0.3, 0.0]\n",
      "replay.toml", ".");
  DriveSession session(script, {});
  EXPECT_TRUE(session.replaying());
  step_for(session, 1.0);
  session.take_over();
  session.command_twist({0.0, 0.0, 0.5}, TwistFrame::base);
  step_for(session, 3.5);  // past the script's end: driving is open-ended
  const DemoScript r = session.recording();
  ASSERT_EQ(r.events.size(), 2u);  // the played twist, then the takeover's; the t = 2 one dropped
  EXPECT_EQ(r.events[1].t, session.recording().events[1].t);
  EXPECT_NEAR(r.duration, 4.5, 1e-9);
  const Pose2 live = session.simulation().last().state.pose;
  EXPECT_LT(std::abs(live.y()), 0.01);  // the dropped sideways twist never ran
  EXPECT_LT((replayed_pose(session) - live).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace omnicaster

namespace omnicaster {
namespace {

// A replay of figure8 in a session, played for `seconds`.
DriveSession figure8_replay(double seconds) {
  DriveSession session(load_demo_script(asset_dir() / "demos" / "figure8.toml"), {});
  step_for(session, seconds);
  return session;
}

// The final pose of a session played to the script's end.
Pose2 played_to_end(DriveSession& session) {
  while (session.step()) {
  }
  return session.simulation().last().state.pose;
}

TEST(ReplayKeys, CameraAndScreenshotChangeOnlyTheViewAndAreRecorded) {
  DriveSession plain = figure8_replay(5.0);
  const Pose2 expected = played_to_end(plain);

  DriveSession session = figure8_replay(5.0);
  session.set_camera(CameraMode::top);         // C
  session.record_screenshot("shot-0001.png");  // F12
  EXPECT_TRUE(session.replaying());
  EXPECT_EQ(session.view().camera.mode, CameraMode::top);
  const DemoScript recorded = session.recording();
  const auto camera = std::ranges::find_if(
      recorded.events, [](const ScriptEvent& e) { return e.camera == CameraMode::top; });
  ASSERT_NE(camera, recorded.events.end());
  EXPECT_NEAR(camera->t, 5.0, 1e-9);
  EXPECT_TRUE(std::ranges::any_of(
      recorded.events, [](const ScriptEvent& e) { return e.screenshot == "shot-0001.png"; }));
  // the events stay in time order, and the replay plays on to the same end
  EXPECT_TRUE(std::ranges::is_sorted(recorded.events, {}, &ScriptEvent::t));
  EXPECT_EQ(played_to_end(session), expected);
  EXPECT_TRUE(std::ranges::is_sorted(session.recording().events, {}, &ScriptEvent::t));
}

TEST(ReplayKeys, ControllerSwitchAndResetTakeTheReplayOverThenAct) {
  DriveSession tab = figure8_replay(5.0);
  const ControllerMode before = tab.simulation().controller_mode();
  tab.toggle_controller();  // Tab
  EXPECT_FALSE(tab.replaying());
  step_for(tab, 0.5);
  EXPECT_NE(tab.simulation().controller_mode(), before);
  EXPECT_LT((replayed_pose(tab) - tab.simulation().last().state.pose).cwiseAbs().maxCoeff(), 1e-9);

  DriveSession reset = figure8_replay(5.0);
  ASSERT_GT(reset.simulation().last().state.pose.head<2>().norm(), 0.1);
  reset.reset_pose();  // R
  EXPECT_FALSE(reset.replaying());
  step_for(reset, 0.01);  // the base is back at the origin (and the last request carries on)
  EXPECT_LT(reset.simulation().last().state.pose.head<2>().norm(), 0.005);
  EXPECT_EQ(reset.simulation().rebuilds(), 1);
}

TEST(ReplayKeys, ADesignEditTakesTheReplayOver) {
  DriveSession session = figure8_replay(2.0);
  ASSERT_FALSE(session.edit_field({"geometry.caster_offset", 0.03}).has_value());
  EXPECT_FALSE(session.replaying());
  step_for(session, 0.2);
  EXPECT_EQ(session.simulation().params().geometry.caster_offset, 0.03);
}

}  // namespace
}  // namespace omnicaster
