// Internal to sim/: the Bullet objects of one vehicle and its world, and who owns them
// (sim/README.md). The dynamics world only refers to bodies, colliders and constraints; this
// struct owns every one of them and takes them out of the world before anything is destroyed.
#pragma once

#include <memory>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"
#include "core/model/world.hpp"
#include "sim/joint_constraint.hpp"
#include "sim/joint_space_inertia.hpp"
#include "sim/suspension_constraint.hpp"
#include "sim/vehicle_masses.hpp"
#include "sim/vehicle_solver.hpp"

namespace omnicaster::sim_detail {

// Which Bullet link is which. With the suspension each module has three links: its strut
// ("suspension i", prismatic along the chassis z), its fork ("steer i") and its wheel
// ("wheel i"); without, the fork hangs from the chassis directly.
struct LinkLayout {
  bool suspension = true;

  int per_module() const { return suspension ? 3 : 2; }
  int strut(int module) const { return 3 * module; }  // with the suspension only
  int steer(int module) const { return per_module() * module + (suspension ? 1 : 0); }
  int wheel(int module) const { return steer(module) + 1; }
  // the link driven by core joint j (order drive_1, steer_1, drive_2, ...)
  int joint(int j) const { return j % 2 == 0 ? wheel(j / 2) : steer(j / 2); }
};

// The dispatcher that gives every wheel contact the floor's friction where it touches (a patch
// of wet floor, or the ground's): Bullet combines two colliders' coefficients once per contact
// point; here each point's is set from the world after every collision pass.
class FrictionDispatcher : public btCollisionDispatcher {
 public:
  FrictionDispatcher(btCollisionConfiguration* configuration, const World* world);
  const World& world() const { return *world_; }

 private:
  const World* world_;
};

struct BulletWorld {
  // declaration order = reverse destruction order: the world goes before what it refers to
  World world;
  LinkLayout layout;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<FrictionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<VehicleSolver> solver;
  std::unique_ptr<btStaticPlaneShape> ground_shape;
  std::unique_ptr<btCollisionObject> ground;
  std::vector<std::unique_ptr<btCollisionShape>> obstacle_shapes;
  std::vector<std::unique_ptr<btCollisionObject>> obstacles;
  std::vector<std::unique_ptr<btSphereShape>> wheel_shapes;  // one per wheel (r_i as built)
  std::unique_ptr<btBoxShape> chassis_shape;
  std::unique_ptr<btMultiBody> body;
  // the step's mass matrix and the motors' rotors on their joints (none without motors), for
  // the solver and the joint rows
  std::unique_ptr<JointSpaceInertia> inertia;
  std::unique_ptr<btMultiBodyLinkCollider> chassis_collider;              // touches nothing
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> wheel_colliders;  // per module
  // per core joint; in torque mode a drive joint's motor holds the rolling resistance
  std::vector<std::unique_ptr<JointMotor>> motors;
  std::vector<std::unique_ptr<SuspensionConstraint>> springs;  // per module
  std::unique_ptr<btMultiBodyDynamicsWorld> dynamics;

  BulletWorld() = default;
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;
  ~BulletWorld();
};

// The world with the vehicle standing at `start` (x, y, θ of {B}), at rest on its suspension's
// nominal sag, wheels touching the floor at steer angles φ = 0 (rolling direction along the
// outward radial), to be stepped at `dt`.
std::unique_ptr<BulletWorld> build_world(const RobotParams& params, const VehicleMasses& masses,
                                         const World& world, const Pose2& start, double dt);

}  // namespace omnicaster::sim_detail
