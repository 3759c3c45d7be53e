// Internal to sim/: the Bullet objects of one vehicle and who owns them (sim/README.md).
// The world only refers to bodies, colliders and constraints; this struct owns every one of them
// and takes them out of the world before anything is destroyed.
#pragma once

#include <memory>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "core/types.hpp"
#include "sim/vehicle_masses.hpp"

namespace omnicaster::sim_detail {

// Bullet link index of module i's fork ("steer i") and wheel ("wheel i").
inline int steer_link(int module) {
  return 2 * module;
}
inline int wheel_link(int module) {
  return 2 * module + 1;
}
// Bullet link driven by core joint j (order drive_1, steer_1, drive_2, ...).
inline int joint_link(int joint) {
  return joint % 2 == 0 ? wheel_link(joint / 2) : steer_link(joint / 2);
}

struct BulletWorld {
  // declaration order = reverse destruction order: the world goes before what it refers to
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btStaticPlaneShape> ground_shape;
  std::unique_ptr<btCollisionObject> ground;
  std::unique_ptr<btSphereShape> wheel_shape;
  std::unique_ptr<btBoxShape> chassis_shape;
  std::unique_ptr<btMultiBody> body;
  std::unique_ptr<btMultiBodyLinkCollider> chassis_collider;              // touches nothing
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> wheel_colliders;  // per module
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;             // per core joint
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  BulletWorld() = default;
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;
  ~BulletWorld();
};

// The world with the vehicle standing at `start` (x, y, θ of {B}), wheels touching the ground at
// steer angles φ = 0 (rolling direction along the outward radial).
std::unique_ptr<BulletWorld> build_world(const RobotParams& params, const VehicleMasses& masses,
                                         const Pose2& start);

}  // namespace omnicaster::sim_detail
