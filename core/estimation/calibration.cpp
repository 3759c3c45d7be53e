#include "core/estimation/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>

#include "core/base/check.hpp"

namespace omnicaster {

namespace {

constexpr std::size_t kJackknifeBlocks = 20;

// Parameters in units of what a calibration must reach (0.1°, 0.3 mm, 0.1 mm of r, 0.3 mm,
// 0.05°), so that the solver's steps and the observability test see them alike.
constexpr ModuleParameters kUnit = {0.1 * std::numbers::pi / 180.0, 3e-4, 1e-4, 3e-4,
                                    0.05 * std::numbers::pi / 180.0};

struct ResidualFunctor : Eigen::DenseFunctor<double> {
  ResidualFunctor(const ModuleParameters& start, std::span<const ModuleSample> samples,
                  const std::array<bool, kCalibrationParameters>& free)
      : Eigen::DenseFunctor<double>(count(free), 2 * static_cast<int>(samples.size())),
        start_(start),
        samples_(samples),
        free_(free) {}

  static int count(const std::array<bool, kCalibrationParameters>& free) {
    int n = 0;
    for (const bool f : free) n += f;
    return n;
  }

  // the free parameters, scaled, as offsets from the start
  ModuleParameters parameters(const Eigen::VectorXd& x) const {
    ModuleParameters p = start_;
    int k = 0;
    for (int j = 0; j < kCalibrationParameters; ++j) {
      if (free_[static_cast<std::size_t>(j)])
        p[static_cast<std::size_t>(j)] += x[k++] * kUnit[static_cast<std::size_t>(j)];
    }
    return p;
  }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    const ModuleParameters p = parameters(x);
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      f.segment<2>(2 * static_cast<Eigen::Index>(i)) = calibration_residual(p, samples_[i]);
    }
    return 0;
  }

  ModuleParameters start_;
  std::span<const ModuleSample> samples_;
  std::array<bool, kCalibrationParameters> free_;
};

// The integrated autocorrelation time of the series x[start], x[start + stride], … in samples
// (1 for white noise): 1 + 2 Σ ρ_k, summed while ρ_k stays positive (the initial positive
// sequence), at most `max_lag` lags.
double autocorrelation_time(const Eigen::VectorXd& x, Eigen::Index start, Eigen::Index stride,
                            Eigen::Index max_lag) {
  const Eigen::Index n = (x.size() - start + stride - 1) / stride;
  if (n < 4) return 1.0;
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) y[i] = x[start + i * stride];
  y.array() -= y.mean();
  const double c0 = y.squaredNorm();
  if (!(c0 > 0.0)) return 1.0;
  double tau = 1.0;
  for (Eigen::Index k = 1; k < std::min(max_lag, n - 1); ++k) {
    const double rho = y.head(n - k).dot(y.tail(n - k)) / c0;
    if (rho <= 0.0) break;
    tau += 2.0 * rho;
  }
  return tau;
}

double rms(const Eigen::VectorXd& f) {
  return f.size() ? std::sqrt(f.squaredNorm() / static_cast<double>(f.size())) : 0.0;
}

struct Fit {
  Eigen::VectorXd x;
  Eigen::VectorXd f;
  Eigen::MatrixXd jacobian;
  int iterations;
};

Fit fit(const ResidualFunctor& functor) {
  Eigen::NumericalDiff<ResidualFunctor, Eigen::Central> diff(functor);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<ResidualFunctor, Eigen::Central>> lm(diff);
  lm.setMaxfev(400);
  lm.setXtol(1e-12);
  lm.setFtol(1e-14);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(functor.inputs());
  if (x.size() > 0) lm.minimize(x);
  Fit out{x, Eigen::VectorXd(functor.values()), Eigen::MatrixXd(functor.values(), functor.inputs()),
          static_cast<int>(lm.iterations())};
  functor(x, out.f);
  if (x.size() > 0) diff.df(x, out.jacobian);
  return out;
}

}  // namespace

ModuleParameters module_parameters(const ModuleGeometry& g, double steer_offset) {
  return {g.beta, g.base_radius, g.wheel_radius, g.caster_offset, steer_offset};
}

Eigen::Vector2d calibration_residual(const ModuleParameters& p, const ModuleSample& s) {
  const double beta = p[0], h = p[1], r = p[2], b = p[3], delta = p[4];
  const double steer = s.steer_read - delta;
  const double psi = beta + steer;
  const double cp = std::cos(psi), sp = std::sin(psi);
  const double w = s.twist[2];
  // v_S = v + ω ẑ × S, S = h (cos β, sin β)
  const double vx = s.twist[0] - w * h * std::sin(beta);
  const double vy = s.twist[1] + w * h * std::cos(beta);
  return {r * s.drive_rate - (cp * vx + sp * vy), b * (w + s.steer_rate) - (-sp * vx + cp * vy)};
}

ModuleCalibration calibrate_module(const ModuleParameters& start,
                                   std::span<const ModuleSample> samples) {
  expect(samples.size() >= 10, "calibration needs at least 10 samples");
  expect(std::ranges::all_of(samples,
                             [](const ModuleSample& s) {
                               return s.twist.allFinite() && std::isfinite(s.steer_read) &&
                                      std::isfinite(s.drive_rate) && std::isfinite(s.steer_rate);
                             }),
         "calibration samples must be finite");
  ModuleCalibration out;
  out.estimate = start;
  std::array<bool, kCalibrationParameters> free{};
  free.fill(true);
  Eigen::VectorXd f0(2 * static_cast<Eigen::Index>(samples.size()));
  ResidualFunctor(start, samples, free)(Eigen::VectorXd::Zero(kCalibrationParameters), f0);
  out.residual_before = rms(f0);
  // fit everything, then drop what the drive cannot see and fit again, until all that is left
  // is pinned down
  for (int pass = 0; pass < kCalibrationParameters; ++pass) {
    if (std::ranges::none_of(free, [](bool f) { return f; })) break;  // nothing left to fit
    const ResidualFunctor functor(start, samples, free);
    const Fit result = fit(functor);
    out.iterations += result.iterations;
    const int m = functor.values(), n = functor.inputs();
    // the residuals are not white: slip and compliance run through whole manoeuvres, so the
    // samples count as fewer independent ones, by their autocorrelation time
    const double tau = std::max(autocorrelation_time(result.f, 0, 2, m / 8),
                                autocorrelation_time(result.f, 1, 2, m / 8));
    // (and never below the floor: a drive that fits perfectly, a standstill, still has the
    // encoders' and the pose reference's own noise)
    const double sigma2 = std::max(m > n ? tau * result.f.squaredNorm() / (m - n) : 0.0,
                                   kResidualFloor * kResidualFloor);
    // the covariance through the pseudo-inverse: a direction with no information has none
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(result.jacobian, Eigen::ComputeThinV);
    const Eigen::VectorXd s = svd.singularValues();
    Eigen::VectorXd inverse_square = Eigen::VectorXd::Zero(s.size());
    const double floor = s.size() ? 1e-9 * s[0] : 0.0;
    for (Eigen::Index k = 0; k < s.size(); ++k) {
      inverse_square[k] = s[k] > floor ? 1.0 / (s[k] * s[k]) : 1e300;
    }
    const Eigen::MatrixXd& V = svd.matrixV();
    const ModuleParameters p = functor.parameters(result.x);
    bool dropped = false;
    int k = 0;
    for (int j = 0; j < kCalibrationParameters; ++j) {
      const auto J = static_cast<std::size_t>(j);
      if (!free[J]) continue;
      const double variance =
          sigma2 * (V.row(k).array().square() * inverse_square.transpose().array()).sum();
      out.std[J] = std::sqrt(variance) * kUnit[J];
      out.estimate[J] = p[J];
      ++k;
      if (!(out.std[J] <= kObservableStd[J])) {
        free[J] = false;
        dropped = true;
      }
    }
    out.residual_after = rms(result.f);
    if (!dropped) break;
    for (int j = 0; j < kCalibrationParameters; ++j) {
      const auto J = static_cast<std::size_t>(j);
      if (!free[J]) out.estimate[J] = start[J];
    }
  }
  out.observable = free;
  // Systematic errors (the chassis tilting on its springs, the contacts' compliance) bias every
  // sample of a manoeuvre alike, so the scatter of the samples understates them. Block
  // jackknife: the fit again without each of kJackknifeBlocks contiguous stretches of the drive,
  // whose spread says how much the answer depends on which manoeuvres it saw.
  std::vector<ModuleParameters> leave_out;
  const std::size_t block = samples.size() / kJackknifeBlocks;
  if (block >= 2 && std::ranges::any_of(free, [](bool f) { return f; })) {
    for (std::size_t b = 0; b < kJackknifeBlocks; ++b) {
      std::vector<ModuleSample> rest(samples.begin(),
                                     samples.begin() + static_cast<std::ptrdiff_t>(b * block));
      rest.insert(rest.end(), samples.begin() + static_cast<std::ptrdiff_t>((b + 1) * block),
                  samples.end());
      const ResidualFunctor functor(start, rest, free);
      leave_out.push_back(functor.parameters(fit(functor).x));
    }
    for (int j = 0; j < kCalibrationParameters; ++j) {
      const auto J = static_cast<std::size_t>(j);
      if (!free[J]) continue;
      double mean = 0.0;
      for (const ModuleParameters& p : leave_out) mean += p[J];
      mean /= static_cast<double>(leave_out.size());
      double spread = 0.0;
      for (const ModuleParameters& p : leave_out) spread += (p[J] - mean) * (p[J] - mean);
      const double jackknife = std::sqrt(spread * static_cast<double>(kJackknifeBlocks - 1) /
                                         static_cast<double>(kJackknifeBlocks));
      out.std[J] = std::max(out.std[J], jackknife);
    }
  }
  for (int j = 0; j < kCalibrationParameters; ++j) {
    const auto J = static_cast<std::size_t>(j);
    if (free[J]) out.std[J] = std::hypot(out.std[J], kModelUncertainty[J]);
  }
  return out;
}

}  // namespace omnicaster
