#include "tests/support/mujoco_run.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "core/control/control_step.hpp"
#include "core/control/joint_servo.hpp"
#include "core/dynamics/motors.hpp"
#include "core/dynamics/wheel_loads.hpp"
#include "core/estimation/odometry.hpp"
#include "core/math/se2.hpp"
#include "core/model/robot_params.hpp"
#include "core/planning/reference_pipeline.hpp"

namespace omnicaster::testing {

namespace {

std::mutex warning_mutex;
std::vector<std::string> warning_texts;

void count_warning(const char* text) {
  const std::lock_guard<std::mutex> lock(warning_mutex);
  warning_texts.emplace_back(text);
}

int id_of(const mjModel* m, int type, const std::string& name) {
  return mj_name2id(m, type, name.c_str());
}

}  // namespace

Mujoco load_mujoco(const std::string& mjcf) {
  mju_user_warning = count_warning;
  Mujoco mj;
  char path[] = "/tmp/omnicaster_mjcf_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  close(fd);
  {
    std::ofstream out(path);
    out << mjcf;
  }
  char error[1000] = "";
  mj.model.reset(mj_loadXML(path, nullptr, error, sizeof(error)));
  std::filesystem::remove(path);
  mj.error = error;
  if (!mj.model) return mj;
  mj.data.reset(mj_makeData(mj.model.get()));
  const mjModel* m = mj.model.get();
  mj.chassis_body = id_of(m, mjOBJ_BODY, "chassis");
  for (int i = 0;; ++i) {
    const int steer = id_of(m, mjOBJ_JOINT, "steer_" + std::to_string(i));
    if (steer < 0) break;
    const int wheel = id_of(m, mjOBJ_JOINT, "wheel_" + std::to_string(i));
    const int strut = id_of(m, mjOBJ_JOINT, "suspension_" + std::to_string(i));
    mj.steer_qpos.push_back(m->jnt_qposadr[steer]);
    mj.steer_dof.push_back(m->jnt_dofadr[steer]);
    mj.wheel_qpos.push_back(m->jnt_qposadr[wheel]);
    mj.wheel_dof.push_back(m->jnt_dofadr[wheel]);
    mj.suspension_qpos.push_back(strut < 0 ? -1 : m->jnt_qposadr[strut]);
    mj.suspension_dof.push_back(strut < 0 ? -1 : m->jnt_dofadr[strut]);
  }
  return mj;
}

int mujoco_warnings(const mjData& data) {
  int count = 0;
  for (int k = 0; k < mjNWARNING; ++k) count += data.warning[k].number;
  const std::lock_guard<std::mutex> lock(warning_mutex);
  return count + static_cast<int>(warning_texts.size());
}

std::vector<std::string> take_mujoco_warning_texts() {
  const std::lock_guard<std::mutex> lock(warning_mutex);
  std::vector<std::string> out;
  out.swap(warning_texts);
  return out;
}

Pose2 mujoco_pose(const Mujoco& mj) {
  const mjtNum* q = mj.data->qpos;  // the free joint first: x y z, then w x y z
  const double yaw =
      std::atan2(2.0 * (q[3] * q[6] + q[4] * q[5]), 1.0 - 2.0 * (q[5] * q[5] + q[6] * q[6]));
  return Pose2(q[0], q[1], yaw);
}

Twist mujoco_twist(const Mujoco& mj) {
  // the free joint's velocity: the body origin's ({B}'s) in the world, the angular in the body
  const mjtNum* v = mj.data->qvel;
  const mjtNum* R = mj.data->xmat + 9 * mj.chassis_body;  // body to world, row major
  const double vx = R[0] * v[0] + R[3] * v[1] + R[6] * v[2];
  const double vy = R[1] * v[0] + R[4] * v[1] + R[7] * v[2];
  return Twist(vx, vy, v[5]);
}

void apply_settings(Mujoco& mj, MujocoSettings settings) {
  mjModel* m = mj.model.get();
  if (settings == MujocoSettings::mujoco_defaults) {
    m->opt.cone = mjCONE_PYRAMIDAL;
    m->opt.noslip_iterations = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      m->geom_solref[mjNREF * g] = 0.02;
      m->geom_solref[mjNREF * g + 1] = 1.0;
    }
  } else if (settings == MujocoSettings::stiff_actuators || settings == MujocoSettings::pi_loops) {
    const double scale = settings == MujocoSettings::pi_loops ? 0.0 : 2.0;
    for (int k = 0; k < m->nu; ++k) {
      if (m->actuator_biasprm[mjNBIAS * k + 2] == 0.0) continue;  // a motor
      m->actuator_gainprm[mjNGAIN * k] *= scale;
      m->actuator_biasprm[mjNBIAS * k + 2] *= scale;
    }
  }
}

double rest_load_error(const RobotParams& params, const ModuleVector& steer,
                       const ModuleVector& normal) {
  const ModuleVector statics = wheel_loads(params, steer);
  return ((normal - statics).array().abs() / statics.array()).maxCoeff();
}

namespace {

// Σ of the contacts' normal forces on each wheel's body [N]
ModuleVector mujoco_wheel_loads(const Mujoco& mj, int n) {
  const mjModel* m = mj.model.get();
  const mjData* d = mj.data.get();
  std::vector<int> wheel_bodies;
  for (const int dof : mj.wheel_dof) wheel_bodies.push_back(m->dof_bodyid[dof]);
  ModuleVector out = ModuleVector::Zero(n);
  for (int c = 0; c < d->ncon; ++c) {
    mjtNum force[6];
    mj_contactForce(m, d, c, force);
    for (int i = 0; i < n; ++i) {
      const int wheel_body = wheel_bodies[static_cast<std::size_t>(i)];
      if (m->geom_bodyid[d->contact[c].geom1] == wheel_body ||
          m->geom_bodyid[d->contact[c].geom2] == wheel_body)
        out[i] += force[0];
    }
  }
  return out;
}

// the project's velocity loops on MuJoCo's motor actuators (MujocoServos::pi_loops)
struct PiLoops {
  JointVector integral, wanted, lower, upper;
  std::vector<ServoGains> gains;
  std::vector<double> inertia;
};

}  // namespace

MujocoRunResult run_script_in_mujoco(Mujoco& mj, const DemoScript& script,
                                     const RobotParams& params, MujocoServos servos) {
  mjModel* m = mj.model.get();
  mjData* d = mj.data.get();
  const int n = params.geometry.count;
  const double dt = m->opt.timestep;
  const bool pi = servos == MujocoServos::pi_loops;
  if (pi && (drive_motor(params) == nullptr || steer_motor(params) == nullptr))
    throw std::invalid_argument("run_script_in_mujoco: PI loops need a robot with motors");
  PiLoops loops{JointVector::Zero(2 * n),
                JointVector::Zero(2 * n),
                JointVector::Zero(2 * n),
                JointVector::Zero(2 * n),
                {},
                {}};
  for (int j = 0; pi && j < 2 * n; ++j) {
    // on the ground: the inertia each joint moves with the base (the figure-8 never lifts a wheel)
    loops.inertia.push_back(loaded_joint_inertia(params, j, true));
    loops.gains.push_back(velocity_servo_gains(*joint_motor(params, j), loops.inertia.back(), dt));
  }
  const auto joint_rate = [&](int j) {
    const std::size_t i = static_cast<std::size_t>(j / 2);
    return d->qvel[j % 2 == 0 ? mj.wheel_dof[i] : mj.steer_dof[i]];
  };
  // the loops' torques for rates `command` (and feedforward) into the motor actuators
  const auto drive_joints = [&](const JointVector& command, const JointVector& feedforward) {
    for (int j = 0; j < 2 * n; ++j) {
      const ServoGains& g = loops.gains[static_cast<std::size_t>(j)];
      const double rate = joint_rate(j);
      const TorqueBounds bounds = joint_torque_bounds(params, j, rate);
      loops.integral[j] *= std::exp(-dt / g.leak_time);
      loops.wanted[j] =
          servo_torque(g, loops.inertia[static_cast<std::size_t>(j)], dt, command[j], rate,
                       loops.integral[j], feedforward.size() == 2 * n ? feedforward[j] : 0.0);
      loops.lower[j] = bounds.lower;
      loops.upper[j] = bounds.upper;
      d->ctrl[j] = 0.0;
      d->ctrl[2 * n + j] = std::clamp(loops.wanted[j], bounds.lower, bounds.upper);
    }
  };
  const auto update_integrals = [&](const JointVector& command) {
    for (int j = 0; j < 2 * n; ++j) {
      loops.integral[j] = servo_integral_after(
          loops.gains[static_cast<std::size_t>(j)].integral, dt, loops.integral[j], loops.wanted[j],
          loops.lower[j], loops.upper[j], command[j] - joint_rate(j));
    }
  };
  mj_resetData(m, d);
  // settle on the springs with every rate held at 0
  for (int k = 0; k < m->nu; ++k) d->ctrl[k] = 0.0;
  const long settle = std::lround(0.3 / dt);
  const JointVector still = JointVector::Zero(2 * n);
  for (long k = 0; k < settle; ++k) {
    if (pi) drive_joints(still, {});
    mj_step(m, d);
    if (pi) update_integrals(still);
  }

  // the joints as read: sensors per module (suspension pos, vel,) steer pos, vel, wheel pos, vel
  const int per_module = mj.suspension_qpos[0] < 0 ? 4 : 6;
  const int first = per_module - 4;
  auto read = [&](ModuleVector& steer, JointVector& rates) {
    for (int i = 0; i < n; ++i) {
      const mjtNum* s = d->sensordata + per_module * i + first;
      steer[i] = wrap_angle(s[0]);
      rates[steer_index(i)] = s[1];
      rates[drive_index(i)] = s[3];
    }
  };

  MujocoRunResult out;
  mj_forward(m, d);  // the contacts' forces of the settled state
  {
    ModuleVector settled(n);
    for (int i = 0; i < n; ++i)
      settled[i] = wrap_angle(d->qpos[mj.steer_qpos[static_cast<std::size_t>(i)]]);
    out.rest_load_error = rest_load_error(params, settled, mujoco_wheel_loads(mj, n));
  }
  MotionRequest request;
  ReferenceState reference;
  reference.reference.pose = mujoco_pose(mj);
  OdometryEstimate odometry;
  odometry.pose = reference.reference.pose;
  odometry.module_residual = ModuleVector::Zero(n);
  const long steps = std::lround(script.duration * script.physics_rate);
  std::size_t next_event = 0;
  ModuleVector steer(n);
  JointVector rates(2 * n);
  double linear_sq = 0.0, angular_sq = 0.0;
  const auto start = std::chrono::steady_clock::now();
  mj_step1(m, d);
  read(steer, rates);
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    while (next_event < script.events.size() && script.events[next_event].t <= t + 0.5 * dt) {
      const ScriptEvent& e = script.events[next_event++];
      if (e.twist)
        request = {MotionRequest::Kind::twist, *e.twist, e.frame == TwistFrame::world,
                   Pose2::Zero()};
    }
    // the reference without the capacity (no contact forces are read here), the kinematic law's
    // rates for MuJoCo's velocity actuators
    advance_reference(params, ControllerMode::kinematic, {steer, rates, {}, nullptr, nullptr},
                      request, dt, reference);
    const ControlReading reading{steer, rates, odometry.pose, odometry.twist, 0.0, 0.0,
                                 {},    {},    nullptr};
    const auto command =
        control_step(params, ControllerMode::kinematic, reference.reference, reading);
    if (pi) {
      drive_joints(command->rates, command->feedforward);
    } else {
      for (int j = 0; j < 2 * n; ++j) d->ctrl[j] = command->rates[j];
    }
    mj_step2(m, d);
    for (int r = 0; r < d->nefc; ++r) {
      const bool contact = d->efc_type[r] == mjCNSTR_CONTACT_FRICTIONLESS ||
                           d->efc_type[r] == mjCNSTR_CONTACT_PYRAMIDAL ||
                           d->efc_type[r] == mjCNSTR_CONTACT_ELLIPTIC;
      (contact ? out.contact_rows : out.other_rows) += 1.0;
    }
    out.iterations += d->solver_iter;
    mj_step1(m, d);  // positions, velocities and sensors of the new state
    read(steer, rates);
    if (pi) update_integrals(command->rates);
    odometry = update_odometry(params, odometry, steer, rates, dt);
    const Twist e = mujoco_twist(mj) - reference.reference.twist;
    linear_sq += e.head<2>().squaredNorm();
    angular_sq += e[2] * e[2];
  }
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.steps = steps;
  out.final_pose = mujoco_pose(mj);
  out.linear_rms = std::sqrt(linear_sq / static_cast<double>(steps));
  out.angular_rms = std::sqrt(angular_sq / static_cast<double>(steps));
  out.contact_rows /= static_cast<double>(steps);
  out.other_rows /= static_cast<double>(steps);
  out.iterations /= static_cast<double>(steps);
  return out;
}

}  // namespace omnicaster::testing
