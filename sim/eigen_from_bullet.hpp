// Internal to sim/: Bullet's vectors and rotations as Eigen's, for the code that mixes the two.
#pragma once

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Core>

namespace omnicaster::sim_detail {

inline Eigen::Vector3d eigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

inline Eigen::Matrix3d eigen(const btMatrix3x3& r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = r[i][j];
  }
  return m;
}

}  // namespace omnicaster::sim_detail
