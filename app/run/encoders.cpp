#include "app/run/encoders.hpp"

#include <cmath>
#include <numbers>

namespace omnicaster {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// the angle rounded to one of `counts` per revolution (0: as it is)
double counted(double angle, int counts) {
  if (counts <= 0) return angle;
  const double step = kTwoPi / counts;
  return std::round(angle / step) * step;
}

}  // namespace

Encoders::Encoders(const Sensors& sensors, const Geometry& plant, const Geometry& model)
    : sensors_(sensors),
      zero_error_(plant.count),
      correction_(plant.count),
      last_angles_(JointVector::Zero(2 * plant.count)) {
  for (int i = 0; i < plant.count; ++i) {
    zero_error_[i] = plant.modules[static_cast<std::size_t>(i)].steer_offset;
    correction_[i] =
        i < model.count ? model.modules[static_cast<std::size_t>(i)].steer_offset : 0.0;
  }
}

JointReading Encoders::read(const VehicleState& state, const std::optional<SteerFault>& fault,
                            double dt) {
  const int n = static_cast<int>(state.steer.size());
  JointReading r{state.steer, measured_joint_rates(state), {}};
  // the steer encoders as zeroed on the plant (no change without a zero error)
  ModuleVector steer = state.steer;
  for (int i = 0; i < n && i < zero_error_.size(); ++i) {
    if (zero_error_[i] != 0.0) steer[i] = std::remainder(steer[i] + zero_error_[i], kTwoPi);
  }
  r.steer = steer;
  r.angles = JointVector(2 * n);
  for (int i = 0; i < n; ++i) {
    r.angles[drive_index(i)] = state.drive[i];
    r.angles[steer_index(i)] = steer[i];
  }
  if (sensors_.steer_counts > 0 || sensors_.drive_counts > 0) {
    JointVector& angles = r.angles;
    for (int i = 0; i < n; ++i) {
      angles[drive_index(i)] = counted(state.drive[i], sensors_.drive_counts);
      angles[steer_index(i)] = counted(steer[i], sensors_.steer_counts);
      r.steer[i] = angles[steer_index(i)];
    }
    if (primed_ && last_angles_.size() == angles.size()) {
      for (int i = 0; i < n; ++i) {
        if (sensors_.drive_counts > 0)
          r.rates[drive_index(i)] = (angles[drive_index(i)] - last_angles_[drive_index(i)]) / dt;
        if (sensors_.steer_counts > 0) {
          // the steer angle is wrapped: the change is the short way round
          r.rates[steer_index(i)] =
              std::remainder(angles[steer_index(i)] - last_angles_[steer_index(i)], kTwoPi) / dt;
        }
      }
    }
    last_angles_ = angles;
    primed_ = true;
  }
  for (int i = 0; i < n && i < correction_.size(); ++i) {
    if (correction_[i] != 0.0) r.steer[i] = std::remainder(r.steer[i] - correction_[i], kTwoPi);
  }
  if (fault && fault->module < n) r.steer[fault->module] += fault->offset;
  return r;
}

}  // namespace omnicaster
