// How fast the base may move along a twist so that its casters can swing round in time
// (core/README.md, Feasible references).
//
// Along a fixed twist direction d (the twist t·d, t its speed along d, distance s with ds = t dt)
// each caster's steer angle follows a scalar equation of s alone, whatever the timing. With
// v_S = (d_x − d_w S_y, d_y + d_w S_x) the steer axis's velocity per unit t, k = |v_S| / b and
// c = d_w, the angle Δ from the wheel's rolling direction u to v_S obeys
//   dΔ/ds = c − k sin Δ,          and the steer rate is   φ̇ = t (k sin Δ − c).
// For k > |c| it settles at the stable angle sin Δ_s = c/k, cos Δ_s > 0 (the wheel trails); the
// other root, Δ_u = π − Δ_s, is the leading wheel, which the slightest disturbance swings round
// through the extreme |k sin Δ − c| at Δ = ±π/2. Distance along the swing is closed-form:
//   s(Δ) = |F(Δ) − F(Δ₀)| / √(k² − c²),   F(Δ) = ln |sin((Δ − Δ_s)/2) / cos((Δ + Δ_s)/2)|.
// So the speed along d has a limit curve t ≤ φ̇_max / |k sin Δ(s) − c|, and a base that brakes at
// a (in t per second) keeps under it from now on iff t ≤ min over s of √(limit(s)² + 2 a s): the
// phase-plane bound of a time-optimal parameterisation, evaluated along the swing ahead only.
#pragma once

#include <limits>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

struct SwingLimits {
  double steer_rate;  // φ̇_max the swing may use [rad/s]
  double braking;     // a: how fast t may fall [1/s] (the twist t·d loses a·d per second)
  // a wheel within this of leading [rad] is taken as this far off: its swing could start at any
  // moment (an exactly leading wheel, by the equation, never swings; a real one does)
  double unstable_margin;
};

// The largest t ≥ 0 such that the base moving at t·direction, braking along it at
// limits.braking from now on, keeps every |φ̇_i| ≤ limits.steer_rate (now and while the casters
// swing), at steer angles `steer` (module geometry as built); +∞ when no caster limits it. A wheel
// on the trailing side (|Δ − Δ_s| on the stable half) only needs its rate now; a wheel that
// circles for ever (|c| ≥ k: the rotation's centre within b of its steer axis) is bounded by its
// largest rate, φ̇_max / (k + |c|).
// `enough`: the caller needs the bound exactly only below it; a caster that can take that speed
// at every angle (φ̇_max ≥ enough (k + |c|)) is not followed along its swing, and what comes back
// is then some value ≥ `enough` (the pipeline asks at t = 1: most casters are skipped at once).
// @pre steer has one angle per module; direction finite; steer_rate and unstable_margin > 0,
//   braking ≥ 0.
double swing_speed_limit(const RobotParams& params, const ModuleVector& steer,
                         const Twist& direction, const SwingLimits& limits,
                         double enough = std::numeric_limits<double>::infinity());

}  // namespace omnicaster
