// Stepping, actuation and sensing of the Bullet vehicle (sim/README.md).
#include "sim/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/se2.hpp"
#include "sim/bullet_world.hpp"

namespace omnicaster {

using sim_detail::joint_link;
using sim_detail::steer_link;
using sim_detail::wheel_link;

namespace {

Eigen::Vector3d eig(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

double torque_limit(const Limits& limits, int joint) {
  return joint % 2 == 0 ? limits.drive_torque : limits.steer_torque;
}

// velocity of every body's centre of mass and its angular velocity, each in the body's own frame;
// index 0 is the chassis, Bullet link k is k + 1
struct LinkVelocities {
  btAlignedObjectArray<btVector3> omega, vel;
};

LinkVelocities link_velocities(const btMultiBody& body) {
  LinkVelocities v;
  v.omega.resize(body.getNumLinks() + 1);
  v.vel.resize(body.getNumLinks() + 1);
  body.compTreeLinkVelocities(&v.omega[0], &v.vel[0]);
  return v;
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

Vehicle::Vehicle(const RobotParams& params, const Pose2& start, double dt)
    : params_(params), dt_(dt) {
  if (const auto problems = validate(params); !problems.empty()) {
    throw std::invalid_argument("Vehicle: " + problems.front().key + " " +
                                problems.front().message);
  }
  if (!(std::isfinite(dt) && dt > 0.0)) throw std::invalid_argument("Vehicle: dt must be > 0");
  if (!start.allFinite()) throw std::invalid_argument("Vehicle: start pose is not finite");
  masses_ = vehicle_masses(params_);
  world_ = sim_detail::build_world(params_, masses_, start);
  // motors hold every joint still until the first command
  command_joint_rates(JointVector::Zero(2 * params_.geometry.count));
}

Vehicle::~Vehicle() = default;
Vehicle::Vehicle(Vehicle&&) noexcept = default;
Vehicle& Vehicle::operator=(Vehicle&&) noexcept = default;

void Vehicle::command_joint_rates(const JointVector& rates) {
  const int joints = 2 * params_.geometry.count;
  if (rates.size() != joints) throw std::invalid_argument("command_joint_rates: need 2N rates");
  mode_ = ActuationMode::velocity;
  command_ = rates;
  for (int j = 0; j < joints; ++j) {
    btMultiBodyJointMotor& motor = *world_->motors[static_cast<std::size_t>(j)];
    motor.setVelocityTarget(rates[j]);
    motor.setMaxAppliedImpulse(torque_limit(params_.limits, j) * dt_);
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
    const double limit = torque_limit(params_.limits, j);
    // a non-finite command applies nothing rather than poisoning the state
    applied_torque_[j] = std::isfinite(torques[j]) ? std::clamp(torques[j], -limit, limit) : 0.0;
    world_->motors[static_cast<std::size_t>(j)]->setMaxAppliedImpulse(0.0);  // motor off
  }
}

void Vehicle::step() {
  // the step clears joint torques: apply them again every time
  if (mode_ == ActuationMode::torque) {
    for (int j = 0; j < applied_torque_.size(); ++j) {
      world_->body->addJointTorque(joint_link(j), applied_torque_[j]);
    }
  }
  world_->world->stepSimulation(dt_, 0);  // exactly one fixed step of dt
  ++steps_;
}

VehicleState Vehicle::state() const {
  const btMultiBody& body = *world_->body;
  const int n = params_.geometry.count;
  VehicleState s;
  s.time = time();

  // base: {B} origin and planar twist from the chassis centre of mass
  const btTransform base = body.getBaseWorldTransform();
  const btMatrix3x3& R = base.getBasis();
  const double theta = std::atan2(R[1][0], R[0][0]);
  const btVector3 p_ComB = R * btVector3(-masses_.base_com.x(), -masses_.base_com.y(), 0.0);
  const btVector3 origin = base.getOrigin() + p_ComB;
  const btVector3 omega = body.getBaseOmega();
  const btVector3 v_origin = body.getBaseVel() + omega.cross(p_ComB);
  s.pose = Pose2(origin.x(), origin.y(), theta);
  s.twist = world_to_base(Twist(v_origin.x(), v_origin.y(), omega.z()), theta);

  // joints
  s.steer.resize(n);
  s.steer_rate.resize(n);
  s.drive.resize(n);
  s.drive_rate.resize(n);
  s.steer_torque.resize(n);
  s.drive_torque.resize(n);
  for (int i = 0; i < n; ++i) {
    s.steer[i] = wrap_angle(body.getJointPos(steer_link(i)));
    s.steer_rate[i] = body.getJointVel(steer_link(i));
    s.drive[i] = body.getJointPos(wheel_link(i));
    s.drive_rate[i] = body.getJointVel(wheel_link(i));
    if (mode_ == ActuationMode::velocity) {
      // what the motor applied during the last step
      s.drive_torque[i] =
          world_->motors[static_cast<std::size_t>(drive_index(i))]->getAppliedImpulse(0) / dt_;
      s.steer_torque[i] =
          world_->motors[static_cast<std::size_t>(steer_index(i))]->getAppliedImpulse(0) / dt_;
    } else {
      s.drive_torque[i] = applied_torque_[drive_index(i)];
      s.steer_torque[i] = applied_torque_[steer_index(i)];
    }
  }

  // slip: velocity of the wheel's material point at the bottom, (0, 0, −r) from its centre
  const LinkVelocities v = link_velocities(body);
  s.slip_speed.resize(n);
  for (int i = 0; i < n; ++i) {
    const int k = wheel_link(i);
    const btVector3 w_wheel = body.localDirToWorld(k, v.omega[k + 1]);
    const btVector3 v_wheel = body.localDirToWorld(k, v.vel[k + 1]);
    const btVector3 v_bottom =
        v_wheel + w_wheel.cross(btVector3(0, 0, -params_.geometry.wheel_radius));
    s.slip_speed[i] = std::hypot(v_bottom.x(), v_bottom.y());
  }

  // contacts: the wheel–ground manifolds of the last step
  s.normal_force = ModuleVector::Zero(n);
  s.friction_force = ModuleVector::Zero(n);
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxModules> friction =
      Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxModules>::Zero(3, n);
  const btCollisionDispatcher& dispatcher = *world_->dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* wheel = manifold.getBody0();
    if (wheel == world_->ground.get()) wheel = manifold.getBody1();
    const int i = wheel->getUserIndex();
    if (i < 0 || i >= n) continue;
    for (int c = 0; c < manifold.getNumContacts(); ++c) {
      const btManifoldPoint& point = manifold.getContactPoint(c);
      s.normal_force[i] += point.getAppliedImpulse() / dt_;
      friction.col(i) += (eig(point.m_lateralFrictionDir1) * point.m_appliedImpulseLateral1 +
                          eig(point.m_lateralFrictionDir2) * point.m_appliedImpulseLateral2) /
                         dt_;
    }
  }
  for (int i = 0; i < n; ++i) {
    s.friction_force[i] = friction.col(i).norm();
    s.in_contact[static_cast<std::size_t>(i)] = s.normal_force[i] > 0.0;
  }
  return s;
}

double Vehicle::kinetic_energy() const {
  const btMultiBody& body = *world_->body;
  const LinkVelocities v = link_velocities(body);
  // local frames are principal: ½ m |v|² + ½ Σ I_k ω_k²
  auto body_energy = [](double mass, const btVector3& inertia, const btVector3& vel,
                        const btVector3& omega) {
    return 0.5 * mass * vel.length2() +
           0.5 * (inertia.x() * omega.x() * omega.x() + inertia.y() * omega.y() * omega.y() +
                  inertia.z() * omega.z() * omega.z());
  };
  double energy = body_energy(body.getBaseMass(), body.getBaseInertia(), v.vel[0], v.omega[0]);
  for (int k = 0; k < body.getNumLinks(); ++k) {
    energy +=
        body_energy(body.getLinkMass(k), body.getLinkInertia(k), v.vel[k + 1], v.omega[k + 1]);
  }
  return energy;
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

}  // namespace omnicaster
