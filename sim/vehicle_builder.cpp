// Construction of the Bullet multibody from the robot parameters (core/README.md; sim/README.md).
//   base "chassis" ─┬─ "steer i": revolute about +z at S_i, joint angle = φ_i
//                   │    └─ "wheel i": revolute about the axle u⊥_i, joint angle = ρ_i
//                   └─ ... for every module
// Only the wheels collide, and only with the ground. The forks have no collider; the chassis has
// one that touches nothing (see add_chassis_collider).
#include <cmath>

#include "core/module_kinematics.hpp"
#include "sim/bullet_world.hpp"

namespace omnicaster::sim_detail {

namespace {

constexpr double kGravity = 9.81;        // [m/s²]
constexpr double kGroundFriction = 1.0;  // combined with the wheel's by product: 0.9
constexpr double kWheelFriction = 0.9;
constexpr double kMaxCoordinateVelocity = 1000.0;  // [rad/s]; Bullet's default 100 clamps silently
// PGS iterations: what limits tracking while the casters steer. Measured, paper base, 20 s
// figure-8 in velocity mode: 10 (Bullet's default) → 1.2 mm/s RMS twist error, 30 → 0.34 mm/s,
// 100 → 0.06 mm/s; steps/s fall as 32k, 22k, 8.6k.
constexpr int kSolverIterations = 30;
constexpr int kWheelGroup = btBroadphaseProxy::DefaultFilter;
constexpr int kGroundGroup = btBroadphaseProxy::StaticFilter;

btVector3 bt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

void add_ground(BulletWorld& w) {
  w.ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  w.ground = std::make_unique<btCollisionObject>();
  w.ground->setCollisionShape(w.ground_shape.get());
  w.ground->setFriction(kGroundFriction);
  w.ground->setRollingFriction(0.0);
  w.ground->setSpinningFriction(0.0);
  w.world->addCollisionObject(w.ground.get(), kGroundGroup, kWheelGroup);
}

// chassis base, then per module the fork and the wheel
void add_links(BulletWorld& w, const RobotParams& params, const VehicleMasses& masses) {
  const int n = params.geometry.count;
  const double b = params.geometry.caster_offset;
  w.body = std::make_unique<btMultiBody>(2 * n, masses.base_mass, bt(masses.base_inertia),
                                         /*fixedBase=*/false, /*canSleep=*/false);
  for (int i = 0; i < n; ++i) {
    const ModuleGeometry g = module_geometry(params, i);
    const Eigen::Vector2d p_ComS = steer_axis(g) - masses.base_com;  // steer axis from the base COM
    // fork frame at φ = 0: x along the outward radial (= u), z up; so the joint angle is φ
    w.body->setupRevolute(steer_link(i), masses.fork_mass, bt(masses.fork_inertia), -1,
                          btQuaternion(btVector3(0, 0, 1), -g.beta), btVector3(0, 0, 1),
                          btVector3(p_ComS.x(), p_ComS.y(), 0.0), btVector3(0, 0, 0), true);
    // wheel frame = fork frame at ρ = 0; spin about +u⊥ rolls the centre along +u at r ρ̇.
    // the centre trails the steer axis by the caster_offset b: S_i − b u
    w.body->setupRevolute(wheel_link(i), masses.wheel_mass, bt(masses.wheel_inertia), steer_link(i),
                          btQuaternion::getIdentity(), btVector3(0, 1, 0), btVector3(-b, 0, 0),
                          btVector3(0, 0, 0), true);
  }
  w.body->finalizeMultiDof();
  w.body->setLinearDamping(0.0);
  w.body->setAngularDamping(0.0);
  w.body->setMaxCoordinateVelocity(kMaxCoordinateVelocity);
  w.body->setCanSleep(false);
  w.body->setHasSelfCollision(false);
}

// a sphere of radius r per wheel: one contact point, free contact twist
void add_wheel_colliders(BulletWorld& w, const RobotParams& params) {
  const int n = params.geometry.count;
  w.wheel_shape = std::make_unique<btSphereShape>(params.geometry.wheel_radius);
  for (int i = 0; i < n; ++i) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(w.body.get(), wheel_link(i));
    collider->setCollisionShape(w.wheel_shape.get());
    collider->setFriction(kWheelFriction);
    collider->setRollingFriction(0.0);
    collider->setSpinningFriction(0.0);
    collider->setUserIndex(i);
    collider->setActivationState(DISABLE_DEACTIVATION);
    w.body->getLink(wheel_link(i)).m_collider = collider.get();
    w.wheel_colliders.push_back(std::move(collider));
  }
  // world transforms before the colliders enter the broadphase
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  w.body->forwardKinematics(world_to_local, local_origin);
  w.body->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  for (auto& collider : w.wheel_colliders) {
    w.world->addCollisionObject(collider.get(), kWheelGroup, kGroundGroup);
  }
}

// Bullet 3.24 puts a joint motor into the island of the collider of the link it drives or of that
// link's parent; a motor between two collider-less bodies is never solved (silently). The steer
// motors join fork and chassis, so the chassis gets a collider in no collision group: a thin
// plate over the steer axes, for bookkeeping (its mass and inertia are set explicitly, not from
// it).
void add_chassis_collider(BulletWorld& w, const RobotParams& params) {
  const double h = params.geometry.base_radius;
  w.chassis_shape =
      std::make_unique<btBoxShape>(btVector3(h, h, 0.25 * params.geometry.wheel_radius));
  w.chassis_collider = std::make_unique<btMultiBodyLinkCollider>(w.body.get(), -1);
  w.chassis_collider->setCollisionShape(w.chassis_shape.get());
  w.chassis_collider->setWorldTransform(w.body->getBaseWorldTransform());
  w.chassis_collider->setActivationState(DISABLE_DEACTIVATION);
  w.body->setBaseCollider(w.chassis_collider.get());
  w.world->addCollisionObject(w.chassis_collider.get(), 0, 0);
}

// one motor per joint, off until a mode switches it on
void add_motors(BulletWorld& w, int module_count) {
  for (int j = 0; j < 2 * module_count; ++j) {
    auto motor = std::make_unique<btMultiBodyJointMotor>(w.body.get(), joint_link(j), 0.0, 0.0);
    motor->finalizeMultiDof();  // allocates the rows: getAppliedImpulse() is valid before a step
    w.world->addMultiBodyConstraint(motor.get());
    w.motors.push_back(std::move(motor));
  }
}

}  // namespace

BulletWorld::~BulletWorld() {
  if (!world) return;
  for (auto& motor : motors) world->removeMultiBodyConstraint(motor.get());
  for (auto& collider : wheel_colliders) world->removeCollisionObject(collider.get());
  if (chassis_collider) world->removeCollisionObject(chassis_collider.get());
  if (body) world->removeMultiBody(body.get());
  if (ground) world->removeCollisionObject(ground.get());
}

std::unique_ptr<BulletWorld> build_world(const RobotParams& params, const VehicleMasses& masses,
                                         const Pose2& start) {
  auto w = std::make_unique<BulletWorld>();
  w->configuration = std::make_unique<btDefaultCollisionConfiguration>();
  w->dispatcher = std::make_unique<btCollisionDispatcher>(w->configuration.get());
  w->broadphase = std::make_unique<btDbvtBroadphase>();
  w->solver = std::make_unique<btMultiBodyConstraintSolver>();
  w->world = std::make_unique<btMultiBodyDynamicsWorld>(w->dispatcher.get(), w->broadphase.get(),
                                                        w->solver.get(), w->configuration.get());
  w->world->setGravity(btVector3(0, 0, -kGravity));
  w->world->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  w->world->getSolverInfo().m_numIterations = kSolverIterations;

  add_ground(*w);
  add_links(*w, params, masses);
  // chassis centre of mass at wheel-centre height r: the wheels just touch the ground
  const double theta = start[2];
  const Eigen::Vector2d& c = masses.base_com;
  const Eigen::Vector2d com =
      start.head<2>() + Eigen::Vector2d(std::cos(theta) * c.x() - std::sin(theta) * c.y(),
                                        std::sin(theta) * c.x() + std::cos(theta) * c.y());
  btTransform base;
  base.setIdentity();
  base.setOrigin(btVector3(com.x(), com.y(), params.geometry.wheel_radius));
  base.setRotation(btQuaternion(btVector3(0, 0, 1), theta));
  w->body->setBaseWorldTransform(base);
  w->world->addMultiBody(w->body.get());
  add_wheel_colliders(*w, params);
  add_chassis_collider(*w, params);
  add_motors(*w, params.geometry.count);
  return w;
}

}  // namespace omnicaster::sim_detail
