// Internal to sim/: the floor and the obstacles of the world (sim/README.md, The world).
#pragma once

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>

namespace omnicaster::sim_detail {

struct BulletWorld;

// Collision groups: wheels touch the floor and the obstacles, nothing else touches anything.
inline constexpr int kWheelGroup = btBroadphaseProxy::DefaultFilter;
inline constexpr int kFloorGroup = btBroadphaseProxy::StaticFilter;

// Adds the ground plane and every obstacle of `w.world` to `w.dynamics`.
void add_floor(BulletWorld& w);

}  // namespace omnicaster::sim_detail
