// The world's floor and obstacles as Bullet colliders, and the friction of each contact
// (sim/README.md, The world). Every obstacle is static and made of primitives whose contact with
// a sphere Bullet computes exactly: boxes (steps, and a ramp's slopes and top) and a cylinder (a
// bump). A patch has no collider: it changes the floor's friction inside its footprint.
#include <cmath>

#include "sim/bullet_world.hpp"
#include "sim/world_builder.hpp"

namespace omnicaster::sim_detail {

namespace {

constexpr double kMargin = 1e-3;  // [m], collision margin of the obstacles' shapes

// After Bullet's own narrow phase for a pair, each contact point gets the floor's μ where it is.
void friction_near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                            const btDispatcherInfo& info) {
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
  if (pair.m_algorithm == nullptr) return;
  const World& world = static_cast<FrictionDispatcher&>(dispatcher).world();
  btManifoldArray manifolds;
  pair.m_algorithm->getAllContactManifolds(manifolds);
  for (int m = 0; m < manifolds.size(); ++m) {
    btPersistentManifold& manifold = *manifolds[m];
    for (int c = 0; c < manifold.getNumContacts(); ++c) {
      btManifoldPoint& point = manifold.getContactPoint(c);
      const btVector3& p = point.getPositionWorldOnB();
      point.m_combinedFriction = friction_at(world, Eigen::Vector2d(p.x(), p.y()));
      point.m_combinedRollingFriction = 0;
      point.m_combinedSpinningFriction = 0;
    }
  }
}

btTransform placed(const btVector3& origin, const btQuaternion& rotation) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(origin);
  t.setRotation(rotation);
  return t;
}

void add_static(BulletWorld& w, std::unique_ptr<btCollisionShape> shape, const btTransform& at) {
  shape->setMargin(kMargin);
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(shape.get());
  object->setWorldTransform(at);
  object->setFriction(1.0);  // the contact's μ is set per point (friction_near_callback)
  w.dynamics->addCollisionObject(object.get(), kFloorGroup, kWheelGroup);
  w.obstacle_shapes.push_back(std::move(shape));
  w.obstacles.push_back(std::move(object));
}

// A box whose top face is the rectangle of `length` × `width` centred at `top_centre` (local
// obstacle frame: x along, y across), tilted by `slope` about local y, `depth` thick below it.
void add_slab(BulletWorld& w, const Obstacle& o, const btVector3& top_centre, double length,
              double slope, double depth) {
  const btQuaternion yaw(btVector3(0, 0, 1), o.yaw);
  const btQuaternion tilt(btVector3(0, 1, 0), -slope);  // rising along +x for a positive slope
  const btQuaternion rotation = yaw * tilt;
  // from the top face's centre down its normal by half the depth
  const btVector3 centre_local = top_centre + quatRotate(tilt, btVector3(0, 0, -0.5 * depth));
  const btVector3 centre =
      quatRotate(yaw, centre_local) + btVector3(o.position.x(), o.position.y(), 0);
  add_static(w, std::make_unique<btBoxShape>(btVector3(0.5 * length, 0.5 * o.width, 0.5 * depth)),
             placed(centre, rotation));
}

void add_obstacle(BulletWorld& w, const Obstacle& o) {
  const btQuaternion yaw(btVector3(0, 0, 1), o.yaw);
  const btVector3 origin(o.position.x(), o.position.y(), 0);
  switch (o.kind) {
    case ObstacleKind::step:
      add_static(w,
                 std::make_unique<btBoxShape>(
                     btVector3(0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * o.height)),
                 placed(origin + btVector3(0, 0, 0.5 * o.height), yaw));
      break;
    case ObstacleKind::ramp: {
      // up a slope, along the top, down a slope; each slope a tilted box whose top face is the
      // slope itself, reaching from the floor to the top's edge
      const double slope = std::atan2(o.height, o.length);
      const double slant = std::hypot(o.length, o.height);
      const double half_top = 0.5 * o.top;
      const double mid = half_top + 0.5 * o.length;  // the slopes' centres, along x
      add_slab(w, o, btVector3(-mid, 0, 0.5 * o.height), slant, slope, o.height);
      add_slab(w, o, btVector3(mid, 0, 0.5 * o.height), slant, -slope, o.height);
      if (o.top > 0) add_slab(w, o, btVector3(0, 0, o.height), o.top, 0.0, o.height);
      break;
    }
    case ObstacleKind::bump:
      // a cylinder along local y (Bullet's cylinder axis), its centre on the floor
      add_static(w,
                 std::make_unique<btCylinderShape>(btVector3(o.radius, 0.5 * o.length, o.radius)),
                 placed(origin, yaw));
      break;
    case ObstacleKind::patch:
      break;  // friction only
  }
}

}  // namespace

FrictionDispatcher::FrictionDispatcher(btCollisionConfiguration* configuration, const World* world)
    : btCollisionDispatcher(configuration), world_(world) {
  setNearCallback(friction_near_callback);
}

void add_floor(BulletWorld& w) {
  w.ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  w.ground = std::make_unique<btCollisionObject>();
  w.ground->setCollisionShape(w.ground_shape.get());
  w.ground->setFriction(1.0);  // the contact's μ is set per point (friction_near_callback)
  w.ground->setRollingFriction(0.0);
  w.ground->setSpinningFriction(0.0);
  w.dynamics->addCollisionObject(w.ground.get(), kFloorGroup, kWheelGroup);
  for (const Obstacle& o : w.world.obstacles) add_obstacle(w, o);
}

}  // namespace omnicaster::sim_detail
