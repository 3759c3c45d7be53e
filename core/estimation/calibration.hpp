// Calibration of the base as built (core/README.md, Calibration): per module, the mounting angle
// β_i, radius h_i, wheel radius r_i, caster offset b_i and steer-encoder zero error δ_i that make
// the joints as read agree with the no-slip constraint at the twist of a pose reference.
//
// For a module at steer angle φ = φ_read − δ (heading ψ = β + φ) the steer axis moves, in {B},
// at v_S = v + ω ẑ × S with S = h (cos β, sin β). Rolling without slip, the wheel's centre moves
// at r ρ̇ along u = (cos ψ, sin ψ) and the fork turns at σ̇ = ω + φ̇ about S, so
//   e_along  = r ρ̇ − u · v_S = 0,   e_across = b (ω + φ̇) − u⊥ · v_S = 0   [m/s]
// (the rows of the module's inverse Jacobian times r and b). Each module's residuals depend only
// on its own five parameters: five small least-squares problems, solved by Eigen's
// Levenberg–Marquardt (unsupported/LevenbergMarquardt, MINPACK's algorithm) with central
// differences.
#pragma once

#include <array>
#include <numbers>
#include <span>
#include <vector>

#include "core/base/types.hpp"
#include "core/kinematics/module_kinematics.hpp"

namespace omnicaster {

// One moment of the drive as one module saw it: the base's twist in {B} from the pose reference,
// the steer angle as its encoder reads it and the joint rates as read.
struct ModuleSample {
  Twist twist;
  double steer_read;  // φ + δ [rad]
  double drive_rate;  // ρ̇ [rad/s]
  double steer_rate;  // φ̇ [rad/s]
};

enum class CalibrationParameter { angle, radius, wheel_radius, caster_offset, steer_offset };
inline constexpr int kCalibrationParameters = 5;
// (β, h, r, b, δ) [rad, m, m, m, rad]
using ModuleParameters = std::array<double, kCalibrationParameters>;

// What a drive must pin each parameter to for it to count as seen: a standard deviation above
// this is "not observable" (the drive did not move the module in a way that reveals it).
inline constexpr ModuleParameters kObservableStd = {0.5 * std::numbers::pi / 180.0, 0.002, 0.002,
                                                    0.002, 0.5 * std::numbers::pi / 180.0};

// What the no-slip model itself cannot know, as a standard deviation added in quadrature to the
// statistical one (a "type B" uncertainty): the contacts' creep while a caster turns against its
// scrub, which makes b look about 0.2% short, and the springs' sag and tilt under load. Measured
// on the simulated plants of tests/test_calibration.cpp (README.md, Calibration).
inline constexpr ModuleParameters kModelUncertainty = {0.01 * std::numbers::pi / 180.0, 3e-5, 1e-5,
                                                       3e-5, 0.01 * std::numbers::pi / 180.0};

// The least residual scatter the statistics assume [m/s]: a drive that fits perfectly (or a base
// standing still, whose residuals are all zero) still has its encoders' and pose reference's
// noise, so its standard deviations come from what it moved, not from a zero scatter.
inline constexpr double kResidualFloor = 1e-4;

struct ModuleCalibration {
  ModuleParameters estimate{};  // the unobservable ones keep their starting value
  // one standard deviation: the larger of the residuals' scatter through (JᵀJ)⁻¹ (the samples
  // counted as independent ones by the residuals' autocorrelation time) and a block jackknife's
  // (the fit without each twentieth of the drive in turn), with kModelUncertainty added
  ModuleParameters std{};
  std::array<bool, kCalibrationParameters> observable{};
  double residual_before = 0.0;  // RMS of e_along and e_across at the start [m/s]
  double residual_after = 0.0;   // at the estimate [m/s]
  int iterations = 0;
};

// The starting (believed) parameters of a module.
ModuleParameters module_parameters(const ModuleGeometry& geometry, double steer_offset);
// The residuals (e_along, e_across) of one sample at parameters p.
Eigen::Vector2d calibration_residual(const ModuleParameters& p, const ModuleSample& s);

// @pre at least 10 samples.
ModuleCalibration calibrate_module(const ModuleParameters& start,
                                   std::span<const ModuleSample> samples);

}  // namespace omnicaster
