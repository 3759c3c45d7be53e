// The exported MJCF in MuJoCo, for the cross-checks (test_mujoco) and the side-by-side benchmark
// (bench_mujoco): loading, warnings, the state in the project's terms, and a demo script driven
// through the velocity actuators by the project's own kinematic controller.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "app/files/demo_script.hpp"
#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster::testing {

struct MujocoModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MujocoDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

struct Mujoco {
  std::unique_ptr<mjModel, MujocoModelDeleter> model;
  std::unique_ptr<mjData, MujocoDataDeleter> data;
  std::string error;  // mj_loadXML's error buffer: errors and compiler warnings

  // per module: qpos and qvel addresses of the joints (suspension −1 without)
  std::vector<int> suspension_qpos, steer_qpos, wheel_qpos;
  std::vector<int> suspension_dof, steer_dof, wheel_dof;
  int chassis_body = -1;
};

// Loads MJCF text through a temporary file (mj_loadXML); `model` is null on failure, with
// `error` saying why.
Mujoco load_mujoco(const std::string& mjcf);

// Warnings MuJoCo raised since the last call (mju_user_warning, counted process-wide) plus the
// warning counters in `data`.
int mujoco_warnings(const mjData& data);
std::vector<std::string> take_mujoco_warning_texts();

// The {B} pose (x, y, θ) and twist (in {B}) of the chassis.
Pose2 mujoco_pose(const Mujoco& mj);
Twist mujoco_twist(const Mujoco& mj);

// The settings a run uses, applied to the loaded model (app/cli/README.md, the race with MuJoCo).
enum class MujocoSettings {
  exported,         // the file's: elliptic cones, 10 noslip iterations, contacts of two steps
  mujoco_defaults,  // MuJoCo's defaults instead: pyramidal cones, no noslip, solref 0.02 1
  stiff_actuators,  // the file's with the velocity actuators' kv doubled (kv dt / I = 1)
  pi_loops,         // the file's with the velocity actuators off (kv 0), for MujocoServos::pi_loops
};
void apply_settings(Mujoco& mj, MujocoSettings settings);

struct MujocoRunResult {
  Pose2 final_pose = Pose2::Zero();
  double linear_rms = 0.0;   // ground-truth twist against the limited reference [m/s]
  double angular_rms = 0.0;  // [rad/s]
  long steps = 0;
  double wall_seconds = 0.0;  // the stepping and the controller only (after settling)
  // per step: the constraint rows the solver solved, the contacts' and the rest (joints'
  // own: equality, limits, friction loss), and its iterations
  double contact_rows = 0.0;
  double other_rows = 0.0;
  double iterations = 0.0;
  // at rest after settling: the largest |N_i − N_static_i| / N_static_i over the wheels, against
  // the statics of core/dynamics/wheel_loads.hpp at the settled steer angles
  double rest_load_error = 0.0;
};

// How the joints follow the controller's rates: through the file's velocity actuators (kv, a
// proportional loop), or through its motor actuators driven by the project's PI loops, torques
// from core/control/joint_servo.hpp (servo_torque, the gains and the loaded inertia of each
// joint, clamped to its envelope at its speed, the feedforward of control_step), as the Bullet
// vehicle's own explicit loops; needs MujocoSettings::pi_loops and a robot with motors.
enum class MujocoServos { velocity_actuators, pi_loops };

// The largest |N_i − N_static_i| / N_static_i of the loads `normal` on the wheels at `steer`.
double rest_load_error(const RobotParams& params, const ModuleVector& steer,
                       const ModuleVector& normal);

// The script's twist events (body frame) at its physics rate, kinematic controller: each step
// mj_step1, the joints read from the sensors, the reference advanced, q̇ = J_aug⁻¹(φ) ẋ_cmd with
// pose feedback on odometry (as app/run/simulation.cpp), ctrl set, mj_step2. Settles 0.3 s first
// with every rate held at 0, as the Bullet vehicle does.
MujocoRunResult run_script_in_mujoco(Mujoco& mj, const DemoScript& script,
                                     const RobotParams& params,
                                     MujocoServos servos = MujocoServos::velocity_actuators);

}  // namespace omnicaster::testing
