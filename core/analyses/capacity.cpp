#include "core/analyses/capacity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "core/base/check.hpp"
#include "core/dynamics/mass_distribution.hpp"
#include "core/dynamics/motors.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/dynamics/wheel_loads.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "core/kinematics/platform_kinematics.hpp"

namespace omnicaster {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Eigen::Vector2d perpendicular(const Eigen::Vector2d& v) {
  return {-v.y(), v.x()};
}

// The extreme points of {|f| ≤ c} ∩ [a_lo, a_hi] × [s_lo, s_hi} other than the arc's: the box's
// corners inside the disc and the circle's crossings of the box's edges (wheel frame).
std::vector<Eigen::Vector2d> clipped_disc_corners(double c, const Eigen::Vector4d& box) {
  std::vector<Eigen::Vector2d> out;
  for (const double a : {box[0], box[1]}) {
    for (const double s : {box[2], box[3]}) {
      if (a * a + s * s <= c * c) out.emplace_back(a, s);
    }
  }
  for (const double a : {box[0], box[1]}) {  // the edges a = const
    if (std::abs(a) > c) continue;
    const double s = std::sqrt(c * c - a * a);
    for (const double sign : {1.0, -1.0}) {
      if (sign * s >= box[2] && sign * s <= box[3]) out.emplace_back(a, sign * s);
    }
  }
  for (const double s : {box[2], box[3]}) {  // the edges s = const
    if (std::abs(s) > c) continue;
    const double a = std::sqrt(c * c - s * s);
    for (const double sign : {1.0, -1.0}) {
      if (sign * a >= box[0] && sign * a <= box[1]) out.emplace_back(sign * a, s);
    }
  }
  return out;
}

// max over wheel i's set of v · f (v in the wheel frame), and the f that attains it
double wheel_support(const CapacityProblem& p, ForceSet set, int i, const Eigen::Vector2d& v,
                     Eigen::Vector2d& best) {
  const double c = p.limits.grip[i];
  const Eigen::Vector4d& box = p.box[static_cast<std::size_t>(i)];
  const double norm = v.norm();
  const auto in_box = [&](const Eigen::Vector2d& f) {
    return f.x() >= box[0] && f.x() <= box[1] && f.y() >= box[2] && f.y() <= box[3];
  };
  if (set == ForceSet::actuators) {
    best = {v.x() >= 0.0 ? box[1] : box[0], v.y() >= 0.0 ? box[3] : box[2]};
    return v.dot(best);
  }
  // the disc's own maximiser, if the box allows it
  const Eigen::Vector2d arc = norm > 0.0 ? Eigen::Vector2d(c * v / norm) : Eigen::Vector2d::Zero();
  if (set == ForceSet::grip || in_box(arc)) {
    best = arc;
    return c * norm;
  }
  best = Eigen::Vector2d::Zero();
  double value = 0.0;  // 0 is in every set
  for (const Eigen::Vector2d& q : p.corners[static_cast<std::size_t>(i)]) {
    if (const double x = v.dot(q); x > value) value = x, best = q;
  }
  return value;
}

// The support function H(n) = Σ_i max_{f ∈ K_i} (T_iᵀ n) · f of a set with discs at n (scaled
// wrench space), its subgradient F = Σ T_i f_i*, and the forces f_i* (in {B}).
struct Support {
  double value = 0.0;
  Eigen::Vector3d wrench = Eigen::Vector3d::Zero();
  ContactForces forces;
};

// `with_forces` false leaves out the forces (the ray cast asks for them only at the end).
Support support(const CapacityProblem& p, ForceSet set, const Eigen::Vector3d& n,
                bool with_forces = true) {
  Support out;
  if (with_forces) out.forces = ContactForces::Zero(2 * p.modules);
  for (int i = 0; i < p.modules; ++i) {
    const Eigen::Vector2d& C = p.contact[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& u = p.heading[static_cast<std::size_t>(i)];
    // T_iᵀ n for T_i f = (f, (C × f) / L)
    const Eigen::Vector2d v(n.x() - n.z() * C.y() / p.length, n.y() + n.z() * C.x() / p.length);
    const Eigen::Vector2d local(v.dot(u), v.dot(perpendicular(u)));
    Eigen::Vector2d f_local;
    out.value += wheel_support(p, set, i, local, f_local);
    const Eigen::Vector2d f = f_local.x() * u + f_local.y() * perpendicular(u);
    if (with_forces) out.forces.segment<2>(2 * i) = f;
    out.wrench += Eigen::Vector3d(f.x(), f.y(), (C.x() * f.y() - C.y() * f.x()) / p.length);
  }
  return out;
}

// A nondecreasing function's crossing of zero (a convex function's minimum from its subgradient),
// bracketed from x0, then narrowed by regula falsi with the Illinois rule and bisection when it
// stalls. Returns the final bracket's ends with their evaluations, so that a caller can combine
// the two sides (the subgradient may jump across zero at a kink).
template <typename Eval>
struct Bracket {
  double lo, hi;
  Eval at_lo, at_hi;
};

template <typename Eval, typename F>
Bracket<Eval> zero_crossing(F&& evaluate, double x0, double step, double tolerance) {
  Eval e0 = evaluate(x0);
  Bracket<Eval> b{x0, x0, e0, e0};
  if (e0.slope == 0.0) return b;
  // expand until the sign changes
  const double direction = e0.slope < 0.0 ? 1.0 : -1.0;
  double x = x0;
  Eval e = e0;
  for (int k = 0; k < 200; ++k) {
    const double next = x + direction * step;
    Eval en = evaluate(next);
    if ((en.slope >= 0.0) == (direction > 0.0) || en.slope == 0.0) {
      if (direction > 0.0) {
        b = {x, next, e, en};
      } else {
        b = {next, x, en, e};
      }
      break;
    }
    x = next;
    e = en;
    step *= 2.0;
    b = {x, x, e, e};
  }
  if (b.lo == b.hi) return b;  // no crossing found: flat to the end of the search
  // Illinois: the working values fl, fh; the one kept twice in a row is halved
  double fl = b.at_lo.slope, fh = b.at_hi.slope;
  int side = 0, stalls = 0;
  double width = b.hi - b.lo;
  for (int k = 0; k < 200 && b.hi - b.lo > tolerance * (1.0 + std::abs(b.lo) + std::abs(b.hi));
       ++k) {
    double xm = (fl * b.hi - fh * b.lo) / (fl - fh);
    if (stalls >= 3 || !(xm > b.lo && xm < b.hi)) xm = 0.5 * (b.lo + b.hi), stalls = 0;
    Eval em = evaluate(xm);
    if (em.slope == 0.0) return {xm, xm, em, em};
    if (em.slope < 0.0) {
      b.lo = xm, b.at_lo = em, fl = em.slope;
      if (side == -1) fh *= 0.5;
      side = -1;
    } else {
      b.hi = xm, b.at_hi = em, fh = em.slope;
      if (side == 1) fl *= 0.5;
      side = 1;
    }
    // a bracket that does not halve in three steps is bisected
    if (b.hi - b.lo > 0.5 * width) {
      ++stalls;
    } else {
      width = b.hi - b.lo, stalls = 0;
    }
  }
  return b;
}

// One evaluation of the inner or outer problem: the slope of the convex function being minimised
// (the subgradient's component), the support there, and the support's wrench and forces combined
// so that the components already zeroed stay zero.
struct Evaluation {
  double slope;
  double value;
  Eigen::Vector3d wrench;
  ContactForces forces;
};

// The convex combination of a bracket's two sides whose slope is zero.
Evaluation combine(const Bracket<Evaluation>& b) {
  const double sl = b.at_lo.slope, sh = b.at_hi.slope;
  if (!(sh - sl > 0.0)) return b.at_lo;
  const double w = sh / (sh - sl);  // weight of the low side
  Evaluation out = b.at_lo;
  out.slope = 0.0;
  out.value = std::min(b.at_lo.value, b.at_hi.value);
  out.wrench = w * b.at_lo.wrench + (1.0 - w) * b.at_hi.wrench;
  out.forces = w * b.at_lo.forces + (1.0 - w) * b.at_hi.forces;
  return out;
}

// The extent along the unit direction d (scaled space) of a set with discs by casting the ray
// t d against the set through its support points (Minkowski portal refinement): a triangle of
// support points that the ray crosses, replaced vertex by vertex by the support point along its
// normal until that point lies on its plane. The crossing is a convex combination of support
// points, so a point of the set (a lower bound with its forces); the supporting plane through
// the last support point bounds the set (an upper bound). Empty when the origin is not inside the
// set, or the bounds have not met to kRayTolerance in kRaySteps: the caller then falls back on
// the dual.
constexpr double kRayTolerance = 1e-9;
constexpr int kRaySteps = 200;

struct SupportPoint {
  Eigen::Vector3d x;  // the point
  Eigen::Vector3d n;  // the direction it supports, to find its forces again
};

std::optional<WrenchExtent> ray_cast_extent(const CapacityProblem& p, ForceSet set,
                                            const Eigen::Vector3d& d) {
  const auto at = [&](const Eigen::Vector3d& n) {
    return SupportPoint{support(p, set, n, false).wrench, n};
  };
  const auto forces_at = [&](const SupportPoint& v) { return support(p, set, v.n).forces; };
  // whether d is in the cone of a, b (the ray passes on the inner side of the plane through 0, a,
  // b)
  const auto side = [&](const SupportPoint& a, const SupportPoint& b) {
    return d.dot(a.x.cross(b.x));
  };
  // portal discovery: v[0], v[1], v[2] with d in their cone, in that cyclic order
  SupportPoint b = at(d);
  const double along = b.x.dot(d);
  if (!(along > 0.0)) return std::nullopt;
  if (b.x.cross(d).norm() <= 1e-14 * b.x.norm()) return WrenchExtent{along, forces_at(b)};
  SupportPoint a = at(b.x.cross(d));
  if (!(side(a, b) > 0.0)) return std::nullopt;
  std::array<SupportPoint, 3> v{a, b, a};
  bool found = false;
  for (int k = 0; k < kRaySteps && !found; ++k) {
    SupportPoint c = at(v[0].x.cross(v[1].x));
    if (side(v[1], c) < 0.0) {
      v[0] = std::move(c);
    } else if (side(c, v[0]) < 0.0) {
      v[1] = std::move(c);
    } else {
      v[2] = std::move(c);
      found = true;
    }
  }
  if (!found) return std::nullopt;
  // portal refinement
  for (int k = 0; k < kRaySteps; ++k) {
    Eigen::Vector3d n = (v[1].x - v[0].x).cross(v[2].x - v[0].x);
    if (n.dot(d) < 0.0) n = -n;
    const double length = n.norm();
    if (!(length > 0.0)) return std::nullopt;
    n /= length;
    const double facing = n.dot(d);
    if (!(facing > 0.0)) return std::nullopt;
    SupportPoint next = at(n);
    const double lower = n.dot(v[0].x) / facing, upper = n.dot(next.x) / facing;
    if (upper - lower <= kRayTolerance * upper) {
      // t d = Σ λ_k v_k: the cone's coefficients μ (d = Σ μ_k v_k), normalised
      Eigen::Matrix3d V;
      V << v[0].x, v[1].x, v[2].x;
      const Eigen::Vector3d mu = V.fullPivLu().solve(d);
      const double total = mu.sum();
      if (!(total > 0.0) || !(mu.minCoeff() >= -1e-9 * total)) return std::nullopt;
      const Eigen::Vector3d lambda = mu.cwiseMax(0.0) / mu.cwiseMax(0.0).sum();
      ContactForces forces =
          lambda[0] * forces_at(v[0]) + lambda[1] * forces_at(v[1]) + lambda[2] * forces_at(v[2]);
      return WrenchExtent{std::min(1.0 / total, upper), std::move(forces)};
    }
    // the one of the three triangles with `next` whose cone holds d
    double best_margin = -kInfinity;
    int replaced = -1;
    for (int r = 0; r < 3; ++r) {
      std::array<const SupportPoint*, 3> t{&v[0], &v[1], &v[2]};
      t[static_cast<std::size_t>(r)] = &next;
      const double margin = std::min({side(*t[0], *t[1]), side(*t[1], *t[2]), side(*t[2], *t[0])});
      if (margin > best_margin) best_margin = margin, replaced = r;
    }
    v[static_cast<std::size_t>(replaced)] = std::move(next);
  }
  return std::nullopt;
}

constexpr double kRootTolerance = 1e-13;

// The extent along the unit direction d (scaled space) of a set with discs: t = min over
// n = d + a e1 + c e2 of H(n), by an inner crossing in c for each a and an outer one in a.
WrenchExtent disc_set_extent(const CapacityProblem& p, ForceSet set, const Eigen::Vector3d& d) {
  if (std::optional<WrenchExtent> cast = ray_cast_extent(p, set, d)) return std::move(*cast);
  // an orthonormal basis of the plane normal to d
  Eigen::Vector3d e1 = d.unitOrthogonal();
  const Eigen::Vector3d e2 = d.cross(e1);
  const auto inner = [&](double a) {
    const auto at_c = [&](double c) {
      const Support s = support(p, set, d + a * e1 + c * e2);
      return Evaluation{s.wrench.dot(e2), s.value, s.wrench, s.forces};
    };
    Evaluation e = combine(zero_crossing<Evaluation>(at_c, 0.0, 0.5, kRootTolerance));
    e.slope = e.wrench.dot(e1);  // the outer problem's slope: ∂/∂a at the inner minimum
    return e;
  };
  const Evaluation best = combine(zero_crossing<Evaluation>(inner, 0.0, 0.5, kRootTolerance));
  // the combined forces' wrench is along d; its length is the extent (≤ the dual value)
  return {std::max(0.0, best.wrench.dot(d)), best.forces};
}

// The zonotope's extent along the unit direction d: min over the facet normals n = g_a × g_b
// (either sign) facing d of h(n) / (n · d), h(n) = n · centre + Σ_j |n · g_j|.
double zonotope_extent(const CapacityProblem& p, const Eigen::Vector3d& d) {
  const auto& g = p.generators;
  double best = kInfinity;
  for (int a = 0; a < g.cols(); ++a) {
    for (int b = a + 1; b < g.cols(); ++b) {
      Eigen::Vector3d n = g.col(a).cross(g.col(b));
      if (!(n.norm() > 1e-12 * g.col(a).norm() * g.col(b).norm())) continue;
      const double facing = n.dot(d);
      if (facing == 0.0) continue;
      if (facing < 0.0) n = -n;
      double h = n.dot(p.centre);
      for (int j = 0; j < g.cols(); ++j) h += std::abs(n.dot(g.col(j)));
      best = std::min(best, h / std::abs(facing));
    }
  }
  return best;
}

Eigen::Vector3d scaled(const CapacityProblem& p, const Wrench& w) {
  return {w.x(), w.y(), w.z() / p.length};
}

}  // namespace

CapacityLimits capacity_limits_at(const RobotParams& params, const JointVector& joint_speeds,
                                  const ModuleVector& grip) {
  const int n = params.geometry.count;
  expect(joint_speeds.size() == 2 * n && grip.size() == n,
         "one speed per joint, one grip per module");
  CapacityLimits out{JointVector(2 * n), JointVector(2 * n), JointVector(2 * n), grip};
  for (int j = 0; j < 2 * n; ++j) {
    out.rate[j] = joint_top_speed(params, j);
    const TorqueBounds b = joint_torque_bounds(params, j, joint_speeds[j]);
    out.torque_lower[j] = std::min(b.lower, 0.0);
    out.torque_upper[j] = std::max(b.upper, 0.0);
  }
  for (int i = 0; i < n; ++i) out.grip[i] = std::max(out.grip[i], 0.0);
  return out;
}

CapacityLimits capacity_limits(const RobotParams& params, const ModuleVector& steer,
                               const Twist& twist, const ModuleVector& grip) {
  expect(steer.size() == params.geometry.count, "one steer angle per module");
  return capacity_limits_at(params, inverse_kinematics(params, steer, twist), grip);
}

std::optional<CapacityProblem> capacity_problem(const RobotParams& params,
                                                const ModuleVector& steer,
                                                const CapacityLimits& limits) {
  const int n = params.geometry.count;
  expect(steer.size() == n && limits.grip.size() == n && limits.rate.size() == 2 * n,
         "limits sized for the robot");
  CapacityProblem p;
  p.modules = n;
  p.length = params.geometry.base_radius;
  p.inverse_jacobian = augmented_inverse_jacobian(params, steer);
  if (!left_pseudo_inverse(p.inverse_jacobian)) return std::nullopt;
  p.task_space_inertia = task_space_inertia(params, steer);
  p.limits = limits;
  for (int i = 0; i < n; ++i) {
    const ModuleGeometry g = module_geometry(params, i);
    const double r = g.wheel_radius, b = g.caster_offset;
    const double psi = heading(g, steer[i]);
    p.contact.push_back(contact_point(g, steer[i]));
    p.heading.emplace_back(std::cos(psi), std::sin(psi));
    // τ_drive = r u · f, τ_steer = b u⊥ · f (core/README.md, Internal forces)
    const Eigen::Vector4d box(
        limits.torque_lower[drive_index(i)] / r, limits.torque_upper[drive_index(i)] / r,
        limits.torque_lower[steer_index(i)] / b, limits.torque_upper[steer_index(i)] / b);
    p.box.push_back(box);
    p.corners.push_back(clipped_disc_corners(limits.grip[i], box));
  }
  // the zonotope J_aug⁻ᵀ [lower, upper], in the scaled space
  const Eigen::Matrix3d S = Eigen::Vector3d(1.0, 1.0, 1.0 / p.length).asDiagonal();
  const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints> map =
      S * p.inverse_jacobian.transpose();
  const JointVector mid = 0.5 * (limits.torque_lower + limits.torque_upper);
  const JointVector half = 0.5 * (limits.torque_upper - limits.torque_lower);
  p.centre = map * mid;
  p.generators = map * half.asDiagonal();
  return p;
}

WrenchExtent wrench_extent_with_forces(const CapacityProblem& p, ForceSet set,
                                       const Wrench& direction) {
  const Eigen::Vector3d d = scaled(p, direction);
  const double length = d.norm();
  expect(std::isfinite(length), "a finite direction");
  if (length == 0.0) return {0.0, ContactForces::Zero(2 * p.modules)};
  WrenchExtent e = disc_set_extent(p, set, d / length);
  e.extent /= length;
  return e;
}

double wrench_extent(const CapacityProblem& p, ForceSet set, const Wrench& direction) {
  if (set != ForceSet::actuators) return wrench_extent_with_forces(p, set, direction).extent;
  const Eigen::Vector3d d = scaled(p, direction);
  const double length = d.norm();
  expect(std::isfinite(length), "a finite direction");
  if (length == 0.0) return 0.0;
  return zonotope_extent(p, d / length) / length;
}

double velocity_extent(const CapacityProblem& p, const Twist& direction) {
  const JointVector q = p.inverse_jacobian * direction;
  double best = kInfinity;
  for (int j = 0; j < q.size(); ++j) {
    if (std::abs(q[j]) > 0.0) best = std::min(best, p.limits.rate[j] / std::abs(q[j]));
  }
  return std::isfinite(best) ? best : 0.0;
}

double acceleration_extent(const CapacityProblem& p, ForceSet set, const TwistRate& direction) {
  // Λ⁻¹ F = t a  ⇔  F = t Λ a
  return wrench_extent(p, set, p.task_space_inertia * direction);
}

double capacity_scale(const CapacityProblem& p, const ContactForceMaps& maps,
                      const JointVector& torques) {
  expect(torques.size() == 2 * p.modules, "one torque per joint");
  if (!torques.allFinite()) return 0.0;
  double s = 1.0;
  for (int j = 0; j < torques.size(); ++j) {
    if (torques[j] > 0.0) s = std::min(s, p.limits.torque_upper[j] / torques[j]);
    if (torques[j] < 0.0) s = std::min(s, p.limits.torque_lower[j] / torques[j]);
  }
  const ContactForces f = contact_forces(maps, torques);
  for (int i = 0; i < p.modules; ++i) {
    const double force = f.segment<2>(2 * i).norm();
    if (force > 0.0) s = std::min(s, p.limits.grip[i] / force);
  }
  return std::max(s, 0.0);
}

JointVector saturate_to_capacity(const CapacityProblem& p, const ContactForceMaps& maps,
                                 const Wrench& force, const JointVector& torques, double margin) {
  expect(margin >= 0.0 && margin < 1.0, "a margin in [0, 1)");
  const double scale = capacity_scale(p, maps, torques);
  if (scale >= 1.0) return torques;
  if (!force.allFinite() || force.isZero(0.0)) return scale * torques;
  const WrenchExtent e = wrench_extent_with_forces(p, ForceSet::achievable, force);
  const double target = (1.0 - margin) * std::min(1.0, e.extent);  // of `force`
  if (scale >= target || !(e.extent > 0.0)) return scale * torques;
  // both make target · force: the extent's forces scaled down (inside: the set is convex and
  // holds 0), and the law's torques scaled alike (outside)
  const JointVector inside = joint_torques_of(maps, (target / e.extent) * e.forces);
  const JointVector law = target * torques;
  double lo = 0.0, hi = 1.0;  // the fraction of the law's: lo fits
  for (int k = 0; k < 20; ++k) {
    const double mid = 0.5 * (lo + hi);
    (capacity_scale(p, maps, inside + mid * (law - inside)) >= 1.0 ? lo : hi) = mid;
  }
  return inside + lo * (law - inside);
}

std::vector<HalfSpace> velocity_halfspaces(const CapacityProblem& p, double length) {
  expect(length > 0.0, "a positive length");
  const Eigen::Vector3d unscale(1.0, 1.0, 1.0 / length);  // ẋ = S⁻¹ y
  std::vector<HalfSpace> out;
  for (int j = 0; j < p.inverse_jacobian.rows(); ++j) {
    const Eigen::Vector3d n = p.inverse_jacobian.row(j).transpose().cwiseProduct(unscale);
    if (n.isZero(0.0)) continue;
    out.push_back({n, p.limits.rate[j]});
    out.push_back({-n, p.limits.rate[j]});
  }
  return out;
}

std::vector<HalfSpace> actuator_acceleration_halfspaces(const CapacityProblem& p, double length) {
  expect(length > 0.0, "a positive length");
  // the zonotope's generators and centre in y = S Λ⁻¹ F, F = S_w (scaled wrench)
  const Eigen::Matrix3d S = Eigen::Vector3d(1.0, 1.0, length).asDiagonal();
  const Eigen::Matrix3d S_w = Eigen::Vector3d(1.0, 1.0, p.length).asDiagonal();
  const Eigen::Matrix3d map = S * p.task_space_inertia.ldlt().solve(S_w);
  const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints> g = map * p.generators;
  const Eigen::Vector3d c = map * p.centre;
  std::vector<HalfSpace> out;
  for (int a = 0; a < g.cols(); ++a) {
    for (int b = a + 1; b < g.cols(); ++b) {
      const Eigen::Vector3d n = g.col(a).cross(g.col(b));
      if (!(n.norm() > 1e-12 * g.col(a).norm() * g.col(b).norm())) continue;
      double spread = 0.0;
      for (int k = 0; k < g.cols(); ++k) spread += std::abs(n.dot(g.col(k)));
      out.push_back({n, n.dot(c) + spread});
      out.push_back({-n, -n.dot(c) + spread});
    }
  }
  return out;
}

Capacity capacity(const CapacityProblem& p, const std::vector<double>& directions) {
  Capacity out;
  out.directions = directions;
  const auto fill = [&](Extents& e, auto&& extent) {
    for (const double theta : directions) {
      e.radial.push_back(extent(Eigen::Vector3d(std::cos(theta), std::sin(theta), 0.0)));
    }
    e.yaw = extent(Eigen::Vector3d::UnitZ());
  };
  fill(out.velocity, [&](const Eigen::Vector3d& d) { return velocity_extent(p, d); });
  for (const ForceSet set : {ForceSet::actuators, ForceSet::grip, ForceSet::achievable}) {
    const auto k = static_cast<std::size_t>(set);
    fill(out.wrench[k], [&](const Eigen::Vector3d& d) { return wrench_extent(p, set, d); });
    fill(out.acceleration[k],
         [&](const Eigen::Vector3d& d) { return acceleration_extent(p, set, d); });
  }
  return out;
}

Isotropic isotropic(const std::vector<double>& radial, const std::vector<double>& directions) {
  expect(!radial.empty() && radial.size() == directions.size(), "one extent per direction");
  const auto k =
      static_cast<std::size_t>(std::min_element(radial.begin(), radial.end()) - radial.begin());
  return {radial[k], directions[k]};
}

double max_slope(const RobotParams& params, const ModuleVector& steer, const ModuleVector& friction,
                 double heading, double guess) {
  const int n = params.geometry.count;
  expect(friction.size() == n, "one friction per module");
  const MassDistribution mass = mass_distribution(params, steer);
  const Eigen::Vector2d u(std::cos(heading), std::sin(heading));
  const Eigen::Vector3d& G = mass.center_of_mass;
  // the wrench that holds the weight's in-plane part m g sin α down the slope, at the centre of
  // mass: uphill, with its moment about the {B} origin
  const Wrench hold(u.x(), u.y(), G.x() * u.y() - G.y() * u.x());
  const auto loads = [&](double alpha) {
    const Eigen::Vector3d gravity(-kGravity * std::sin(alpha) * u.x(),
                                  -kGravity * std::sin(alpha) * u.y(), -kGravity * std::cos(alpha));
    return wheel_loads(params, steer, Eigen::Vector2d::Zero(), gravity);
  };
  // margin(α) > 0 while the base holds: the achievable extent along the holding wrench beyond
  // m g sin α, and no wheel off the ground
  // the joints' limits and the maps do not change with α, only the grip
  std::optional<CapacityProblem> problem = capacity_problem(
      params, steer, capacity_limits(params, steer, Twist::Zero(), ModuleVector::Zero(n)));
  if (!problem) return 0.0;
  const auto margin = [&](double alpha) {
    const ModuleVector N = loads(alpha);
    if (N.minCoeff() < 0.0) return N.minCoeff();
    for (int i = 0; i < n; ++i) {
      problem->limits.grip[i] = friction[i] * N[i];
      problem->corners[static_cast<std::size_t>(i)] =
          clipped_disc_corners(problem->limits.grip[i], problem->box[static_cast<std::size_t>(i)]);
    }
    return wrench_extent(*problem, ForceSet::achievable, hold) -
           mass.total_mass * kGravity * std::sin(alpha);
  };
  // the margin falls from its value on the level; a guess brackets it in two evaluations, then
  // regula falsi with the Illinois rule to 1e-7 rad
  constexpr double kSteepest = 0.5 * 3.141592653589793 - 1e-6, kWindow = 0.01;
  double lo = 0.0, hi = kSteepest, mlo = 0.0, mhi = 0.0;
  bool bracketed = false;
  if (guess > kWindow && guess < kSteepest - kWindow) {
    lo = guess - 0.5 * kWindow, hi = guess + 0.5 * kWindow;
    mlo = margin(lo);
    if (mlo > 0.0) {
      mhi = margin(hi);
      bracketed = !(mhi > 0.0);
      if (!bracketed) lo = hi, mlo = mhi, hi = kSteepest;
    } else {
      hi = lo, mhi = mlo, lo = 0.0;
    }
  }
  if (!bracketed) {
    if (lo == 0.0) {
      mlo = margin(0.0);
      if (!(mlo > 0.0)) return 0.0;
    }
    if (hi == kSteepest) {
      mhi = margin(kSteepest);
      if (mhi > 0.0) return kSteepest;
    }
  }
  int side = 0;
  for (int k = 0; k < 100 && hi - lo > 1e-7; ++k) {
    double mid = (mlo * hi - mhi * lo) / (mlo - mhi);
    if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
    const double m = margin(mid);
    if (m > 0.0) {
      lo = mid, mlo = m;
      if (side == 1) mhi *= 0.5;
      side = 1;
    } else {
      hi = mid, mhi = m;
      if (side == -1) mlo *= 0.5;
      side = -1;
    }
  }
  return lo;
}

std::vector<double> every_ten_degrees() {
  std::vector<double> out;
  for (int k = 0; k < 36; ++k) out.push_back(k * 10.0 * 3.141592653589793 / 180.0);
  return out;
}

std::optional<CapacityReport> capacity_report(const RobotParams& params, const ModuleVector& steer,
                                              const Twist& twist, const ModuleVector& friction,
                                              const std::vector<double>& directions,
                                              const std::vector<double>& headings) {
  const ModuleVector grip = friction.cwiseProduct(wheel_loads(params, steer));
  const auto problem = capacity_problem(params, steer, capacity_limits(params, steer, twist, grip));
  if (!problem) return std::nullopt;
  CapacityReport r;
  r.sets = capacity(*problem, directions);
  r.velocity = isotropic(r.sets.velocity.radial, directions);
  for (std::size_t k = 0; k < 3; ++k) {
    r.wrench[k] = isotropic(r.sets.wrench[k].radial, directions);
    r.acceleration[k] = isotropic(r.sets.acceleration[k].radial, directions);
  }
  r.slope_headings = headings;
  double guess = -1.0;  // each heading's slope brackets the next's
  for (const double heading : headings) {
    r.slopes.push_back(max_slope(params, steer, friction, heading, guess));
    guess = r.slopes.back();
  }
  return r;
}

}  // namespace omnicaster
