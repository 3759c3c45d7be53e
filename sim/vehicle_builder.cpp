// Construction of the Bullet multibody from the robot parameters (sim/README.md).
//   base "chassis" ─┬─ "suspension i": prismatic along the chassis z at S_i, q = compression
//                   │    └─ "steer i": revolute about +z, joint angle = φ_i
//                   │         └─ "wheel i": revolute about the axle u⊥_i, joint angle = ρ_i
//                   └─ ... for every module
// Without the suspension the fork hangs from the chassis directly. Only the wheels collide, and
// only with the floor and the obstacles. Forks and struts have no collider; the chassis has one
// that touches nothing (see add_chassis_collider).
#include <cmath>

#include "core/dynamics/suspension.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "sim/bullet_world.hpp"
#include "sim/vehicle_dynamics_world.hpp"
#include "sim/world_builder.hpp"

namespace omnicaster::sim_detail {

namespace {

constexpr double kMaxCoordinateVelocity = 1000.0;  // [rad/s]; Bullet's default 100 clamps silently
// The PGS solver: at most kSolverIterations per step, stopping early once the largest squared
// impulse change of any row over an iteration is below (kSolverForceTolerance · dt)² (Bullet
// 3.24's multibody solver takes the maximum over its rows, not their sum). Most steps of a smooth
// run converge in a few iterations from the last step's impulses: Bullet's articulated warm
// starting for the normal contacts, VehicleSolver's for their friction. Measured on the
// paper base's 20 s figure-8 in velocity mode, with the suspension: 7.8 iterations a step on
// average (11.1 without the friction's warm start, 31 on a smooth figure-8 that turns all the
// time), 0.32 mm/s RMS twist error. A fixed 10 iterations (Bullet's default) gave 1.9 mm/s.
constexpr int kSolverIterations = 50;
constexpr double kSolverForceTolerance = 15.0;  // [N]

btVector3 bt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

// chassis base, then per module the strut (with the suspension), the fork and the wheel
void add_links(BulletWorld& w, const RobotParams& params, const VehicleMasses& masses) {
  const int n = params.geometry.count;
  const LinkLayout& layout = w.layout;
  const SuspensionSpring spring = resolve_suspension(params);
  const double drive_rotor = resolve_module_inertia(params).drive_rotor_inertia;
  w.body = std::make_unique<btMultiBody>(layout.per_module() * n, masses.base_mass,
                                         bt(masses.base_inertia), /*fixedBase=*/false,
                                         /*canSleep=*/false);
  for (int i = 0; i < n; ++i) {
    const ModuleGeometry g = module_geometry(params, i);  // as built: its own h, r, b
    const double b = g.caster_offset, r = g.wheel_radius;
    // the steer axis from the chassis's centre of mass; at rest the wheel centre is at height r
    const Eigen::Vector2d p_ComS = steer_axis(g) - masses.base_com.head<2>();
    const double down = r - masses.base_com.z();  // to the wheel centres' height at rest
    int fork_parent = -1;
    btVector3 fork_pivot(p_ComS.x(), p_ComS.y(), down);
    if (layout.suspension) {
      // the strut slides along the chassis z; q = 0 is the spring's free length, and the nominal
      // sag q = s0 puts the wheel centre at height r
      w.body->setupPrismatic(layout.strut(i), masses.strut_mass, bt(masses.strut_inertia), -1,
                             btQuaternion::getIdentity(), btVector3(0, 0, 1),
                             btVector3(p_ComS.x(), p_ComS.y(), down - spring.sag),
                             btVector3(0, 0, 0), true);
      fork_parent = layout.strut(i);
      fork_pivot = btVector3(0, 0, 0);
    }
    // fork frame at φ = 0: x along the outward radial (= u), z up; so the joint angle is φ
    w.body->setupRevolute(layout.steer(i), masses.fork_mass, bt(masses.fork_inertia), fork_parent,
                          btQuaternion(btVector3(0, 0, 1), -g.beta), btVector3(0, 0, 1), fork_pivot,
                          btVector3(0, 0, 0), true);
    // wheel frame = fork frame at ρ = 0; spin about +u⊥ rolls the centre along +u at r ρ̇.
    // the centre trails the steer axis by the caster_offset b: S_i − b u. The drive motor's rotor,
    // G² J reflected, spins with the wheel about its axle: in the wheel's own inertia it is the
    // armature exactly while the axle is level (sim/README.md, Motors)
    w.body->setupRevolute(layout.wheel(i), masses.wheel_mass,
                          bt(masses.wheel_inertia + Eigen::Vector3d(0, drive_rotor, 0)),
                          layout.steer(i), btQuaternion::getIdentity(), btVector3(0, 1, 0),
                          btVector3(-b, 0, 0), btVector3(0, 0, 0), true);
  }
  w.body->finalizeMultiDof();
  w.body->setLinearDamping(0.0);
  w.body->setAngularDamping(0.0);
  w.body->setMaxCoordinateVelocity(kMaxCoordinateVelocity);
  w.body->setCanSleep(false);
  w.body->setHasSelfCollision(false);
  if (layout.suspension) {
    for (int i = 0; i < n; ++i) w.body->setJointPos(layout.strut(i), spring.sag);
  }
}

// a sphere of radius r_i per wheel: one contact point, free contact twist
void add_wheel_colliders(BulletWorld& w, const RobotParams& params) {
  const int n = params.geometry.count;
  for (int i = 0; i < n; ++i) {
    w.wheel_shapes.push_back(
        std::make_unique<btSphereShape>(module_geometry(params, i).wheel_radius));
    auto collider = std::make_unique<btMultiBodyLinkCollider>(w.body.get(), w.layout.wheel(i));
    collider->setCollisionShape(w.wheel_shapes.back().get());
    collider->setFriction(1.0);  // the contact's μ is set per point from the world
    collider->setRollingFriction(0.0);
    collider->setSpinningFriction(0.0);
    collider->setUserIndex(i);
    collider->setActivationState(DISABLE_DEACTIVATION);
    w.body->getLink(w.layout.wheel(i)).m_collider = collider.get();
    w.wheel_colliders.push_back(std::move(collider));
  }
  // world transforms before the colliders enter the broadphase
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  w.body->forwardKinematics(world_to_local, local_origin);
  w.body->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  for (auto& collider : w.wheel_colliders) {
    w.dynamics->addCollisionObject(collider.get(), kWheelGroup, kFloorGroup);
  }
}

// Bullet 3.24 solves a constraint only in the island of a collider on its bodies; the joint rows
// take the multibody's first collider's island. So the chassis gets a collider in no collision
// group: a thin plate over the steer axes, for bookkeeping (its mass and inertia are set
// explicitly, not from it).
void add_chassis_collider(BulletWorld& w, const RobotParams& params) {
  const double h = params.geometry.base_radius;
  w.chassis_shape =
      std::make_unique<btBoxShape>(btVector3(h, h, 0.25 * params.geometry.wheel_radius));
  w.chassis_collider = std::make_unique<btMultiBodyLinkCollider>(w.body.get(), -1);
  w.chassis_collider->setCollisionShape(w.chassis_shape.get());
  w.chassis_collider->setWorldTransform(w.body->getBaseWorldTransform());
  w.chassis_collider->setActivationState(DISABLE_DEACTIVATION);
  w.body->setBaseCollider(w.chassis_collider.get());
  w.dynamics->addCollisionObject(w.chassis_collider.get(), 0, 0);
}

// one motor per joint, off until a mode switches it on; per module the suspension
void add_constraints(BulletWorld& w, const RobotParams& params) {
  const int n = params.geometry.count;
  for (int j = 0; j < 2 * n; ++j) {
    auto motor = std::make_unique<JointMotor>(w.body.get(), w.layout.joint(j));
    motor->finalizeMultiDof();  // allocates the rows: applied_impulse() is valid before a step
    w.dynamics->addMultiBodyConstraint(motor.get());
    w.motors.push_back(std::move(motor));
  }
  if (!w.layout.suspension) return;
  const SuspensionSpring spring = resolve_suspension(params);
  for (int i = 0; i < n; ++i) {
    auto s = std::make_unique<SuspensionConstraint>(
        w.body.get(), w.layout.strut(i), spring.stiffness, spring.damping,
        spring.sag - spring.travel, spring.sag + spring.travel);
    s->finalizeMultiDof();
    w.dynamics->addMultiBodyConstraint(s.get());
    w.springs.push_back(std::move(s));
  }
}

// the step's joint-space inertia, with the steer motors' rotors (G² J on each steer coordinate;
// the drives' are in their wheels, add_links), for the solver and every joint row
void add_inertia(BulletWorld& w, const RobotParams& params) {
  const ModuleInertia m = resolve_module_inertia(params);
  std::vector<int> links;
  std::vector<double> inertias;
  for (int i = 0; i < params.geometry.count; ++i) {
    links.push_back(w.layout.steer(i));
    inertias.push_back(m.steer_rotor_inertia);
  }
  w.inertia = std::make_unique<JointSpaceInertia>(w.body.get(), links, inertias);
  w.solver->set_inertia(w.inertia.get());
  for (auto& motor : w.motors) motor->set_inertia(w.inertia.get());
  for (auto& spring : w.springs) spring->set_inertia(w.inertia.get());
}

}  // namespace

BulletWorld::~BulletWorld() {
  if (!dynamics) return;
  for (auto& s : springs) dynamics->removeMultiBodyConstraint(s.get());
  for (auto& motor : motors) dynamics->removeMultiBodyConstraint(motor.get());
  for (auto& collider : wheel_colliders) dynamics->removeCollisionObject(collider.get());
  if (chassis_collider) dynamics->removeCollisionObject(chassis_collider.get());
  if (body) dynamics->removeMultiBody(body.get());
  for (auto& o : obstacles) dynamics->removeCollisionObject(o.get());
  if (ground) dynamics->removeCollisionObject(ground.get());
}

std::unique_ptr<BulletWorld> build_world(const RobotParams& params, const VehicleMasses& masses,
                                         const World& world, const Pose2& start, double dt) {
  auto w = std::make_unique<BulletWorld>();
  w->world = world;
  w->layout.suspension = params.suspension.enabled;
  w->configuration = std::make_unique<btDefaultCollisionConfiguration>();
  w->dispatcher = std::make_unique<FrictionDispatcher>(w->configuration.get(), &w->world);
  w->broadphase = std::make_unique<btDbvtBroadphase>();
  w->solver = std::make_unique<VehicleSolver>();
  w->dynamics = std::make_unique<VehicleDynamicsWorld>(w->dispatcher.get(), w->broadphase.get(),
                                                       w->solver.get(), w->configuration.get());
  w->dynamics->setGravity(btVector3(0, 0, -kGravity));
  w->dynamics->getSolverInfo().m_solverMode |=
      SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_USE_ARTICULATED_WARMSTARTING;
  w->dynamics->getSolverInfo().m_numIterations = kSolverIterations;
  w->dynamics->getSolverInfo().m_leastSquaresResidualThreshold =
      std::pow(kSolverForceTolerance * dt, 2);

  add_floor(*w);
  add_links(*w, params, masses);
  // the chassis's centre of mass at its height at rest, above the start pose
  const double theta = start[2];
  const Eigen::Vector2d c = masses.base_com.head<2>();
  const Eigen::Vector2d com =
      start.head<2>() + Eigen::Vector2d(std::cos(theta) * c.x() - std::sin(theta) * c.y(),
                                        std::sin(theta) * c.x() + std::cos(theta) * c.y());
  btTransform base;
  base.setIdentity();
  base.setOrigin(btVector3(com.x(), com.y(), masses.base_com.z()));
  base.setRotation(btQuaternion(btVector3(0, 0, 1), theta));
  w->body->setBaseWorldTransform(base);
  w->dynamics->addMultiBody(w->body.get());
  add_wheel_colliders(*w, params);
  add_chassis_collider(*w, params);
  add_constraints(*w, params);
  add_inertia(*w, params);
  return w;
}

}  // namespace omnicaster::sim_detail
