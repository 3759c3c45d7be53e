// Internal to sim/: the vehicle's dynamics world, Bullet's btMultiBodyDynamicsWorld less one
// per-step pass it does not need (sim/README.md, Step cost).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

namespace omnicaster::sim_detail {

// Before its collision detection, Bullet predicts every link's pose at the step's end
// (predictMultiBodyTransforms: the positions integrated over the step and every link's transform
// recomputed) to set the link colliders' interpolation transforms, which only continuous
// collision detection and the interpolation of rendered poses read. This world uses neither (the
// wheels' contacts come from the discrete narrow phase at the poses the step starts from, and
// nothing is drawn from Bullet's interpolation), so the step leaves it out and is the same to
// the bit: the pinned figure-8 hashes hold.
class VehicleDynamicsWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;

 protected:
  void predictUnconstraintMotion(btScalar time_step) override {
    btDiscreteDynamicsWorld::predictUnconstraintMotion(time_step);  // rigid bodies: none here
  }
};

}  // namespace omnicaster::sim_detail
