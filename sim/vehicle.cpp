// Stepping, actuation and sensing of the Bullet vehicle (sim/README.md).
#include "sim/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/control/controllers.hpp"
#include "core/dynamics/motors.hpp"
#include "core/dynamics/suspension.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "core/math/se2.hpp"
#include "sim/bullet_world.hpp"
#include "sim/eigen_from_bullet.hpp"

namespace omnicaster {

namespace {

constexpr double kSettleSeconds = 0.3;  // on the suspension, every joint held, before t = 0
// under velocity control the rolling resistance reaches 76% of c_rr N r at kResistanceRate (as
// the controller's compensation, core/control/controllers.hpp), so that it changes sign smoothly

double torque_limit(const Limits& limits, int joint) {
  return joint % 2 == 0 ? limits.drive_torque : limits.steer_torque;
}

// velocity of every body's centre of mass and its angular velocity, each in the body's own frame;
// index 0 is the chassis, Bullet link k is k + 1
struct LinkVelocities {
  btAlignedObjectArray<btVector3> omega, vel;
};

// The torques a joint with a motor may apply over the coming step, from its envelope at its speed
// q̇ (core/dynamics/motors.hpp). Where the stall line binds, the driving bound is taken at the speed
// the joint would reach by the step's end driven along that line (its inertia I, solved
// implicitly): explicitly, the line is a damper of rate G² η τ_stall / (ω₀ I) per second, which a
// step of a light joint in the air could overshoot at a coarse physics rate.
TorqueBounds step_torque_bounds(const RobotParams& params, int joint, double speed, double inertia,
                                double dt) {
  const Motor& m = *joint_motor(params, joint);
  const TorqueBounds now = joint_torque_bounds(params, joint, speed);
  const double gain = dt * m.gear_ratio * m.efficiency * m.stall_torque / inertia;
  const double ahead =
      (std::abs(speed) + gain) / (1.0 + gain * m.gear_ratio / m.no_load_speed);  // |q̇'|
  const double upper = speed >= 0.0 ? joint_torque_limit(params, joint, ahead, 1.0) : now.upper;
  const double lower = speed <= 0.0 ? -joint_torque_limit(params, joint, -ahead, -1.0) : now.lower;
  return {lower, upper};
}

LinkVelocities link_velocities(const btMultiBody& body) {
  LinkVelocities v;
  v.omega.resize(body.getNumLinks() + 1);
  v.vel.resize(body.getNumLinks() + 1);
  body.compTreeLinkVelocities(&v.omega[0], &v.vel[0]);
  return v;
}

// What the wheel–floor manifolds of the last step carried, per wheel.
struct WheelContacts {
  ModuleVector normal;    // Σ normal impulse / dt [N]
  ModuleVectors3 force;   // Σ friction impulse / dt on the wheel, world [N]
  ModuleVectors3 point;   // the contact point carrying the most load, world [m]
  ModuleVector friction;  // μ at that point
};

WheelContacts read_contacts(const sim_detail::BulletWorld& w, int n, double dt) {
  WheelContacts c{ModuleVector::Zero(n), ModuleVectors3::Zero(3, n), ModuleVectors3::Zero(3, n),
                  ModuleVector::Zero(n)};
  ModuleVector largest = ModuleVector::Constant(n, -1.0);
  const btCollisionDispatcher& dispatcher = *w.dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(m);
    // the wheel is body0 or body1; Bullet's impulses act on body0
    const bool wheel_first = manifold.getBody0()->getUserIndex() >= 0;
    const btCollisionObject* wheel = wheel_first ? manifold.getBody0() : manifold.getBody1();
    const int i = wheel->getUserIndex();
    if (i < 0 || i >= n) continue;
    const double sign = wheel_first ? 1.0 : -1.0;
    for (int k = 0; k < manifold.getNumContacts(); ++k) {
      const btManifoldPoint& point = manifold.getContactPoint(k);
      const double normal = point.getAppliedImpulse() / dt;
      c.normal[i] += normal;
      c.force.col(i) +=
          sign *
          (sim_detail::eigen(point.m_lateralFrictionDir1) * point.m_appliedImpulseLateral1 +
           sim_detail::eigen(point.m_lateralFrictionDir2) * point.m_appliedImpulseLateral2) /
          dt;
      if (normal > largest[i]) {
        largest[i] = normal;
        c.point.col(i) = sim_detail::eigen(point.getPositionWorldOnB());
        c.friction[i] = point.m_combinedFriction;
      }
    }
  }
  return c;
}

}  // namespace

JointVector measured_joint_rates(const VehicleState& state) {
  const int n = static_cast<int>(state.steer.size());
  JointVector q(2 * n);
  for (int i = 0; i < n; ++i) {
    q[drive_index(i)] = state.drive_rate[i];
    q[steer_index(i)] = state.steer_rate[i];
  }
  return q;
}

JointVector applied_joint_torques(const VehicleState& state) {
  const int n = static_cast<int>(state.steer.size());
  JointVector tau(2 * n);
  for (int i = 0; i < n; ++i) {
    tau[drive_index(i)] = state.drive_torque[i];
    tau[steer_index(i)] = state.steer_torque[i];
  }
  return tau;
}

Vehicle::Vehicle(const RobotParams& params, const World& world, const Pose2& start, double dt,
                 const ModuleVector& start_steer, const StepOptions& options)
    : params_(params), dt_(dt), options_(options) {
  if (const auto problems = validate(params); !problems.empty()) {
    throw std::invalid_argument("Vehicle: " + problems.front().key + " " +
                                problems.front().message);
  }
  if (const auto problems = validate(world); !problems.empty()) {
    throw std::invalid_argument("Vehicle: world " + problems.front().key + " " +
                                problems.front().message);
  }
  if (!(std::isfinite(dt) && dt > 0.0)) throw std::invalid_argument("Vehicle: dt must be > 0");
  if (!start.allFinite()) throw std::invalid_argument("Vehicle: start pose is not finite");
  masses_ = vehicle_masses(params_);
  world_ = sim_detail::build_world(params_, masses_, world, start, dt_);
  if (start_steer.size() != 0) {
    if (start_steer.size() != params_.geometry.count || !start_steer.allFinite())
      throw std::invalid_argument("Vehicle: the start's steer angles must be N finite numbers");
    for (int i = 0; i < params_.geometry.count; ++i)
      world_->body->setJointPos(world_->layout.steer(i), start_steer[i]);
  }
  last_normal_ = ModuleVector::Zero(params_.geometry.count);
  const int joints = 2 * params_.geometry.count;
  servo_integral_ = JointVector::Zero(joints);
  applied_torque_ = JointVector::Zero(joints);
  servo_wanted_ = JointVector::Zero(joints);
  feedforward_ = JointVector::Zero(joints);
  servo_integral_gain_ = JointVector::Zero(joints);
  servo_lower_ = JointVector::Zero(joints);
  servo_upper_ = JointVector::Zero(joints);
  for (int kind = 0; kind < 2; ++kind) {
    const Motor* motor = joint_motor(params_, kind);
    for (const bool ground : {false, true}) {
      const double inertia = loaded_joint_inertia(params_, kind, ground);
      servo_inertia_[kind][ground] = inertia;
      if (motor) servo_gains_[kind][ground] = velocity_servo_gains(*motor, inertia, dt_);
    }
    // explicit where every step is a contraction: the ground's gain on the airborne joint (the
    // step after a wheel leaves the floor) keeps its pole 1 − h K' / I_air ≥ 0
    if (motor && options_.explicit_servos) {
      const double gain =
          servo_step_gain(servo_gains_[kind][true], servo_inertia_[kind][true], dt_);
      servo_explicit_[kind] = dt_ * gain / servo_inertia_[kind][false] <= 1.0;
    }
  }
  // motors hold every joint still until the first command
  command_joint_rates(JointVector::Zero(2 * params_.geometry.count));
  settle();
}

Vehicle::~Vehicle() = default;
Vehicle::Vehicle(Vehicle&&) noexcept = default;
Vehicle& Vehicle::operator=(Vehicle&&) noexcept = default;

const World& Vehicle::world() const {
  return world_->world;
}

void Vehicle::settle() {
  const long long steps = std::llround(kSettleSeconds / dt_);
  for (long long k = 0; k < steps; ++k) step();
  steps_ = 0;
}

void Vehicle::command_joint_rates(const JointVector& rates, const JointVector& feedforward) {
  const int joints = 2 * params_.geometry.count;
  if (rates.size() != joints) throw std::invalid_argument("command_joint_rates: need 2N rates");
  if (feedforward.size() != 0 && feedforward.size() != joints)
    throw std::invalid_argument("command_joint_rates: need 2N feedforward torques or none");
  const bool with_feedforward = feedforward.size() == joints && feedforward.allFinite();
  // from torque mode, each velocity loop takes over at the torque its joint was applying
  if (mode_ == ActuationMode::torque) {
    for (int j = 0; j < joints; ++j)
      servo_integral_[j] = applied_torque_[j] - (with_feedforward ? feedforward[j] : 0.0);
  }
  mode_ = ActuationMode::velocity;
  command_ = rates;
  feedforward_ = with_feedforward ? feedforward : JointVector::Zero(joints);
  for (int j = 0; j < joints; ++j) {
    // a joint with a motor gets its loop (a row or a torque) for each step (prepare_actuators)
    if (joint_motor(params_, j) != nullptr) continue;
    world_->motors[static_cast<std::size_t>(j)]->set_target(rates[j],
                                                            torque_limit(params_.limits, j) * dt_);
  }
}

void Vehicle::command_joint_torques(const JointVector& torques) {
  const int joints = 2 * params_.geometry.count;
  if (torques.size() != joints)
    throw std::invalid_argument("command_joint_torques: need 2N torques");
  mode_ = ActuationMode::torque;
  command_ = torques;
  applied_torque_.resize(joints);
  for (int j = 0; j < joints; ++j) {
    // a non-finite command applies nothing rather than poisoning the state; a joint with a motor
    // is clamped to its envelope at each step (prepare_actuators), an ideal one to [limits] here
    const double limit = joint_motor(params_, j) ? std::numeric_limits<double>::infinity()
                                                 : torque_limit(params_.limits, j);
    applied_torque_[j] = std::isfinite(torques[j]) ? std::clamp(torques[j], -limit, limit) : 0.0;
    world_->motors[static_cast<std::size_t>(j)]->set_target(0.0, 0.0);  // motor off
  }
}

void Vehicle::prepare_actuators() {
  sim_detail::BulletWorld& w = *world_;
  for (int j = 0; j < command_.size(); ++j) {
    const Motor* motor = joint_motor(params_, j);
    if (motor == nullptr) continue;
    const int kind = j % 2;
    const bool ground = last_normal_[j / 2] > 0.0;
    const double speed = w.body->getJointVel(w.layout.joint(j));
    const TorqueBounds bounds =
        step_torque_bounds(params_, j, speed, servo_inertia_[kind][ground], dt_);
    if (mode_ == ActuationMode::torque) {
      applied_torque_[j] = std::clamp(command_[j], bounds.lower, bounds.upper);
      continue;
    }
    // the PI loop, implicit in the step's end rate: τ = K (q̇_cmd − q̇') + e^{−dt/T} τ_I + τ_ff
    // with K = K_p + dt K_i (the integral's own update over the step included)
    const ServoGains& gains = servo_gains_[kind][ground];
    const double gain = gains.proportional + dt_ * gains.integral;
    servo_integral_[j] *= std::exp(-dt_ / gains.leak_time);
    servo_integral_gain_[j] = gains.integral;
    servo_lower_[j] = bounds.lower;
    servo_upper_[j] = bounds.upper;
    if (servo_explicit_[kind]) {
      // solved with the joint's model inertia instead of by the solver: the same per-step pole
      // on that inertia, and one row fewer
      servo_wanted_[j] = servo_torque(gains, servo_inertia_[kind][ground], dt_, command_[j], speed,
                                      servo_integral_[j], feedforward_[j]);
      applied_torque_[j] = std::clamp(servo_wanted_[j], bounds.lower, bounds.upper);
      w.motors[static_cast<std::size_t>(j)]->set_target(0.0, 0.0);  // no row
      continue;
    }
    w.motors[static_cast<std::size_t>(j)]->set_servo(
        command_[j] + (servo_integral_[j] + feedforward_[j]) / gain, 1.0 / (dt_ * gain),
        bounds.lower * dt_, bounds.upper * dt_);
  }
}

void Vehicle::update_servo_integrals() {
  if (mode_ != ActuationMode::velocity) return;
  sim_detail::BulletWorld& w = *world_;
  for (int j = 0; j < command_.size(); ++j) {
    if (joint_motor(params_, j) == nullptr) continue;
    const double torque = servo_explicit_[j % 2]
                              ? servo_wanted_[j]
                              : w.motors[static_cast<std::size_t>(j)]->applied_impulse() / dt_;
    const double rate = w.body->getJointVel(w.layout.joint(j));
    servo_integral_[j] =
        servo_integral_after(servo_integral_gain_[j], dt_, servo_integral_[j], torque,
                             servo_lower_[j], servo_upper_[j], command_[j] - rate);
  }
}

void Vehicle::step() {
  sim_detail::BulletWorld& w = *world_;
  prepare_actuators();
  // the step clears joint torques: apply them again every time
  for (int j = 0; j < applied_torque_.size(); ++j) {
    if (mode_ == ActuationMode::torque ||
        (mode_ == ActuationMode::velocity && servo_explicit_[j % 2]))
      w.body->addJointTorque(w.layout.joint(j), applied_torque_[j]);
  }
  // rolling resistance, c_rr N r against each wheel's spin (N from the last step). Under torque
  // control it is Coulomb friction on the drive joint, solved implicitly by the idle drive motor
  // (a target of 0 with the resistance as its bound); under velocity control the motor holds the
  // rate, so the resistance is a torque it works against, smoothed through zero speed.
  for (int i = 0; i < params_.geometry.count; ++i) {
    const double torque = w.world.ground.rolling_resistance *
                          module_geometry(params_, i).wheel_radius * last_normal_[i];
    if (mode_ == ActuationMode::torque) {
      w.motors[static_cast<std::size_t>(drive_index(i))]->set_target(0.0, torque * dt_);
    } else {
      const double rate = w.body->getJointVel(w.layout.wheel(i));
      w.body->addJointTorque(w.layout.wheel(i), -torque * std::tanh(rate / kResistanceRate));
    }
  }
  w.inertia->begin_step();
  w.dynamics->stepSimulation(dt_, 0);  // exactly one fixed step of dt
  ++steps_;
  update_servo_integrals();
  last_normal_ = read_contacts(w, params_.geometry.count, dt_).normal;
}

VehicleState Vehicle::state() const {
  const sim_detail::BulletWorld& w = *world_;
  const btMultiBody& body = *w.body;
  const sim_detail::LinkLayout& layout = w.layout;
  const int n = params_.geometry.count;
  VehicleState s;
  s.time = time();

  // base: {B} origin (beside the chassis's centre of mass, at its height), its planar twist in
  // the chassis's own frame, and the IMU's angles
  const btTransform base = body.getBaseWorldTransform();
  const btMatrix3x3& R = base.getBasis();
  const double theta = std::atan2(R[1][0], R[0][0]);
  s.pitch = std::asin(std::clamp(-R[2][0], -1.0, 1.0));
  s.roll = std::atan2(R[2][1], R[2][2]);
  const btVector3 p_ComB = R * btVector3(-masses_.base_com.x(), -masses_.base_com.y(), 0.0);
  const btVector3 origin = base.getOrigin() + p_ComB;
  const btVector3 omega = body.getBaseOmega();
  const btVector3 v_origin = body.getBaseVel() + omega.cross(p_ComB);
  const btVector3 v_B = R.transpose() * v_origin;
  const btVector3 omega_B = R.transpose() * omega;
  s.pose = Pose2(origin.x(), origin.y(), theta);
  s.twist = Twist(v_B.x(), v_B.y(), omega_B.z());
  s.height = base.getOrigin().z();

  // joints
  s.steer.resize(n);
  s.steer_rate.resize(n);
  s.drive.resize(n);
  s.drive_rate.resize(n);
  s.steer_torque.resize(n);
  s.drive_torque.resize(n);
  s.suspension = ModuleVector::Zero(n);
  for (int i = 0; i < n; ++i) {
    s.steer[i] = wrap_angle(body.getJointPos(layout.steer(i)));
    s.steer_rate[i] = body.getJointVel(layout.steer(i));
    s.drive[i] = body.getJointPos(layout.wheel(i));
    s.drive_rate[i] = body.getJointVel(layout.wheel(i));
    if (layout.suspension) s.suspension[i] = body.getJointPos(layout.strut(i));
    if (mode_ == ActuationMode::velocity) {
      // what the motor applied during the last step: its loop's torque or its row's impulse
      const auto applied = [&](int j) {
        if (servo_explicit_[j % 2]) return applied_torque_[j];
        return w.motors[static_cast<std::size_t>(j)]->applied_impulse() / dt_;
      };
      s.drive_torque[i] = applied(drive_index(i));
      s.steer_torque[i] = applied(steer_index(i));
    } else {
      s.drive_torque[i] = applied_torque_[drive_index(i)];
      s.steer_torque[i] = applied_torque_[steer_index(i)];
    }
  }

  // contacts: the wheel–floor manifolds of the last step
  const WheelContacts contacts = read_contacts(w, n, dt_);
  s.normal_force = contacts.normal;
  s.contact_friction = contacts.friction;
  s.friction.resize(2, n);
  s.friction_force.resize(n);
  s.grip_use.resize(n);
  for (int i = 0; i < n; ++i) {
    const btVector3 f_B =
        R.transpose() * btVector3(contacts.force(0, i), contacts.force(1, i), contacts.force(2, i));
    s.friction.col(i) = Eigen::Vector2d(f_B.x(), f_B.y());
    s.friction_force[i] = contacts.force.col(i).norm();
    const double cone = contacts.friction[i] * contacts.normal[i];
    s.grip_use[i] = cone > 0.0 ? s.friction_force[i] / cone : 0.0;
    s.in_contact[static_cast<std::size_t>(i)] = s.normal_force[i] > 0.0;
  }

  // slip: the velocity of the wheel's material point where it touches (its lowest point when
  // airborne), along the floor
  const LinkVelocities v = link_velocities(body);
  s.slip_speed.resize(n);
  s.wheel_centre.resize(3, n);
  for (int i = 0; i < n; ++i) {
    const double r = module_geometry(params_, i).wheel_radius;
    const int k = layout.wheel(i);
    const btVector3 centre =
        w.wheel_colliders[static_cast<std::size_t>(i)]->getWorldTransform().getOrigin();
    s.wheel_centre.col(i) = sim_detail::eigen(centre);
    const btVector3 w_wheel = body.localDirToWorld(k, v.omega[k + 1]);
    const btVector3 v_wheel = body.localDirToWorld(k, v.vel[k + 1]);
    btVector3 arm(0, 0, -r);
    if (s.in_contact[static_cast<std::size_t>(i)]) {
      arm = btVector3(contacts.point(0, i), contacts.point(1, i), contacts.point(2, i)) - centre;
    }
    btVector3 v_point = v_wheel + w_wheel.cross(arm);
    // its tangential part: remove the component along the contact normal (−arm)
    const btVector3 normal = -arm.normalized();
    v_point -= normal * v_point.dot(normal);
    s.slip_speed[i] = v_point.length();
  }
  return s;
}

void Vehicle::set_motion(const Pose2& pose, const ModuleVector& steer, const Twist& twist,
                         const JointVector& rates, double lift) {
  const int n = params_.geometry.count;
  if (steer.size() != n || rates.size() != 2 * n) {
    throw std::invalid_argument("set_motion: need N steer angles and 2N rates");
  }
  sim_detail::BulletWorld& w = *world_;
  btMultiBody& body = *w.body;
  const btQuaternion yaw(btVector3(0, 0, 1), pose[2]);
  const btMatrix3x3 R(yaw);
  const btVector3 p_BCom = R * btVector3(masses_.base_com.x(), masses_.base_com.y(), 0.0);
  btTransform base;
  base.setIdentity();
  base.setOrigin(btVector3(pose[0], pose[1], lift) + p_BCom +
                 btVector3(0, 0, masses_.base_com.z()));
  base.setRotation(yaw);
  body.setBaseWorldTransform(base);
  const btVector3 omega(0, 0, twist[2]);
  body.setBaseOmega(omega);
  body.setBaseVel(R * btVector3(twist[0], twist[1], 0.0) + omega.cross(p_BCom));
  servo_integral_.setZero();  // the loops start afresh with the new motion
  const SuspensionSpring spring = resolve_suspension(params_);
  for (int i = 0; i < n; ++i) {
    if (w.layout.suspension) {
      body.setJointPos(w.layout.strut(i), spring.sag);
      body.setJointVel(w.layout.strut(i), 0.0);
    }
    body.setJointPos(w.layout.steer(i), steer[i]);
    body.setJointVel(w.layout.steer(i), rates[steer_index(i)]);
    body.setJointVel(w.layout.wheel(i), rates[drive_index(i)]);
  }
}

double Vehicle::kinetic_energy() const {
  return kinetic_energies().total;
}

double Vehicle::planar_kinetic_energy() const {
  return kinetic_energies().planar;
}

KineticEnergies Vehicle::kinetic_energies() const {
  const sim_detail::BulletWorld& w = *world_;
  const btMultiBody& body = *w.body;
  const LinkVelocities v = link_velocities(body);
  KineticEnergies out;
  // body k (−1: the chassis): local frames are principal, ½ m |v|² + ½ Σ I_k ω_k²; its planar
  // part is its horizontal motion and its turning about the world's vertical, and for a wheel its
  // spin about the axle (its local y): the motions the plane model has
  const auto add = [&](int k, double mass, const btVector3& inertia, bool wheel) {
    const btVector3& vel_local = v.vel[k + 1];
    const btVector3& omega_local = v.omega[k + 1];
    const auto rotational = [&](const btVector3& o) {
      return 0.5 * (inertia.x() * o.x() * o.x() + inertia.y() * o.y() * o.y() +
                    inertia.z() * o.z() * o.z());
    };
    out.total += 0.5 * mass * vel_local.length2() + rotational(omega_local);
    const btVector3 vel = body.localDirToWorld(k, vel_local);
    const btVector3 omega = body.localDirToWorld(k, omega_local);
    btVector3 turning(0, 0, omega.z());
    if (wheel) {
      const btVector3 axle = body.localDirToWorld(k, btVector3(0, 1, 0));
      turning += axle * omega.dot(axle);
    }
    out.planar += 0.5 * mass * (vel.x() * vel.x() + vel.y() * vel.y()) +
                  rotational(body.worldDirToLocal(k, turning));
  };
  add(-1, body.getBaseMass(), body.getBaseInertia(), false);
  for (int k = 0; k < body.getNumLinks(); ++k) {
    const bool wheel = k % w.layout.per_module() == w.layout.per_module() - 1;
    add(k, body.getLinkMass(k), body.getLinkInertia(k), wheel);
  }
  // the steer motors' rotors (the drives' turn in their wheels)
  const double rotors = w.inertia->kinetic_energy();
  out.total += rotors;
  out.planar += rotors;
  return out;
}

std::vector<double> Vehicle::state_vector() const {
  const btMultiBody& body = *world_->body;
  std::vector<double> x;
  x.reserve(13 + 2 * static_cast<std::size_t>(body.getNumLinks()));
  const btVector3& p = body.getBasePos();
  const btQuaternion& q = body.getWorldToBaseRot();
  const btVector3 v = body.getBaseVel();
  const btVector3 w = body.getBaseOmega();
  x.insert(x.end(), {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w(), v.x(), v.y(), v.z(), w.x(),
                     w.y(), w.z()});
  for (int k = 0; k < body.getNumLinks(); ++k) x.push_back(body.getJointPos(k));
  for (int k = 0; k < body.getNumLinks(); ++k) x.push_back(body.getJointVel(k));
  return x;
}

SolverStatistics Vehicle::solver_statistics() const {
  return world_->solver->statistics();
}

}  // namespace omnicaster
