#include "ui/panels/plot_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace omnicaster::plot {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

float lerp(float a, float b, double t) {
  return static_cast<float>(a + (b - a) * t);
}

int decimals_for(double step) {
  return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

}  // namespace

ImVec2 Transform::map(double data_x, double data_y) const {
  const double sx = x.hi != x.lo ? (data_x - x.lo) / (x.hi - x.lo) : 0.5;
  const double sy = y.hi != y.lo ? (data_y - y.lo) / (y.hi - y.lo) : 0.5;
  return {lerp(box.min.x, box.max.x, sx), lerp(box.max.y, box.min.y, sy)};
}

Transform square_transform(const Box& box, Interval both) {
  const float side = std::min(box.width(), box.height());
  const ImVec2 c = box.centre();
  return {
      {{c.x - 0.5f * side, c.y - 0.5f * side}, {c.x + 0.5f * side, c.y + 0.5f * side}}, both, both};
}

// --- axes ------------------------------------------------------------------------------------

double nice_step(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  const double nice = f <= 1.0 + 1e-9 ? 1.0 : f <= 2.0 + 1e-9 ? 2.0 : f <= 5.0 + 1e-9 ? 5.0 : 10.0;
  return nice * magnitude;
}

Ticks nice_ticks(Interval data, int target, bool expand) {
  if (data.hi < data.lo) std::swap(data.lo, data.hi);
  if (!(data.hi - data.lo > 1e-12 * std::max(1.0, std::abs(data.lo)))) {
    // a point: widen symmetrically
    const double pad = std::max(0.1 * std::abs(data.lo), 1e-9);
    data = {data.lo - pad, data.hi + pad};
  }
  Ticks out;
  out.step = nice_step((data.hi - data.lo) / std::max(target, 1));
  const double eps = 1e-9 * out.step;
  const long first = static_cast<long>(std::floor(data.lo / out.step + (expand ? 1e-9 : -1e-9)));
  const long last = static_cast<long>(std::ceil(data.hi / out.step - (expand ? 1e-9 : -1e-9)));
  out.range = expand ? Interval{first * out.step, last * out.step} : data;
  for (long k = first; k <= last; ++k) {
    const double v = k * out.step;
    if (v >= out.range.lo - eps && v <= out.range.hi + eps) out.values.push_back(v);
  }
  out.decimals = decimals_for(out.step);
  return out;
}

Ticks auto_range(std::span<const std::span<const double>> series, double min_span, int target) {
  double lo = kInf;
  double hi = -kInf;
  for (const auto& s : series) {
    for (const double v : s) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (lo > hi) {
    lo = -1.0;
    hi = 1.0;
  }
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  if (hi - lo < min_span) {
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * min_span;
    hi = mid + 0.5 * min_span;
  }
  return nice_ticks({lo, hi}, target, true);
}

std::string format_kappa(double kappa) {
  if (!std::isfinite(kappa)) return format_number(kappa, 0);
  const double d = std::abs(kappa - 1.0);
  const int decimals =
      d > 0 ? std::clamp(2 - static_cast<int>(std::floor(std::log10(d))), 2, 6) : 4;
  return format_number(kappa, decimals);
}

// --- which condition number --------------------------------------------------------------------

double ConditionChoice::of(const ConditionNumbers& cond) const {
  return quantity == Quantity::maneuverability ? cond.maneuverability : cond.inertia(metric);
}

std::string ConditionChoice::label() const {
  if (quantity == Quantity::maneuverability) return "maneuverability ellipse";
  return "inertia ellipse (" + std::string(kInertiaMetrics.name(metric)) + " Λv)";
}

// --- polar plot --------------------------------------------------------------------------------

float RadialScale::fraction(double kappa) const {
  if (!(kappa <= outer)) return 1.0f;  // above the scale, NaN or ∞: at the outer ring
  if (kappa <= 1.0) return inner_fraction;
  return lerp(inner_fraction, 1.0f, (kappa - 1.0) / (outer - 1.0));
}

RadialScale radial_scale(double max_kappa, float inner_fraction) {
  double span = std::isfinite(max_kappa) ? max_kappa - 1.0 : 0.0;
  if (!(span > 1e-12)) span = 1e-4;
  RadialScale out;
  const double step = nice_step(span / 4.0);
  const long rings = std::max(1L, static_cast<long>(std::ceil(span / step - 1e-9)));
  for (long k = 0; k <= rings; ++k) out.rings.push_back(1.0 + k * step);
  out.outer = out.rings.back();
  out.decimals = decimals_for(step);
  out.inner_fraction = inner_fraction;
  return out;
}

ImVec2 PolarFrame::point(double heading, double kappa) const {
  const double r = radius * scale.fraction(kappa);
  return {static_cast<float>(centre.x + r * std::cos(heading)),
          static_cast<float>(centre.y - r * std::sin(heading))};
}

std::vector<PolarCurve> polar_curves(std::span<const PolarSample> samples, ConditionChoice choice,
                                     const PolarFrame& frame) {
  // group by N, in first-appearance order
  std::vector<PolarCurve> curves;
  for (const PolarSample& s : samples) {
    auto it = std::find_if(curves.begin(), curves.end(),
                           [&](const PolarCurve& c) { return c.count == s.count; });
    if (it == curves.end()) {
      curves.push_back({s.count, {}, {}, {}});
      it = curves.end() - 1;
    }
    it->heading.push_back(s.heading);
    it->kappa.push_back(choice.of(s.cond));
  }
  // heading order, then screen points
  for (PolarCurve& c : curves) {
    std::vector<std::size_t> order(c.heading.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return c.heading[a] < c.heading[b]; });
    PolarCurve sorted{c.count, {}, {}, {}};
    for (const std::size_t k : order) {
      sorted.heading.push_back(c.heading[k]);
      sorted.kappa.push_back(c.kappa[k]);
      sorted.points.push_back(frame.point(c.heading[k], c.kappa[k]));
    }
    c = std::move(sorted);
  }
  return curves;
}

double max_condition(std::span<const PolarSample> samples, ConditionChoice choice) {
  double out = 1.0;
  for (const PolarSample& s : samples) {
    const double k = choice.of(s.cond);
    if (std::isfinite(k)) out = std::max(out, k);
  }
  return out;
}

// --- ellipses ----------------------------------------------------------------------------------

std::vector<Eigen::Vector2d> ellipse_points(const Ellipse& ellipse, int segments, double scale) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(std::max(segments, 0)));
  for (int k = 0; k < segments; ++k) {
    const double t = 2.0 * std::numbers::pi * k / segments;
    out.push_back(scale * (ellipse.semi_axes[0] * std::cos(t) * ellipse.directions.col(0) +
                           ellipse.semi_axes[1] * std::sin(t) * ellipse.directions.col(1)));
  }
  return out;
}

// --- design map ---------------------------------------------------------------------------------

double kappa_to_level(double kappa) {
  if (std::isnan(kappa)) return kappa;
  if (kappa == kInf) return kInf;
  const double d = kappa - 1.0;
  return d > std::pow(10.0, kLevelFloor) ? std::log10(d) : kLevelFloor;
}

double level_to_kappa(double level) {
  return 1.0 + std::pow(10.0, level);
}

DesignMap design_map(std::span<const DesignSample> grid, const Range& wheel_radius,
                     const Range& caster_offset, ConditionChoice choice) {
  DesignMap out{wheel_radius, caster_offset, {}, {}};
  if (wheel_radius.n < 1 || caster_offset.n < 1 ||
      grid.size() != static_cast<std::size_t>(wheel_radius.n) * caster_offset.n) {
    return out;
  }
  out.kappa.reserve(grid.size());
  out.level.reserve(grid.size());
  for (const DesignSample& s : grid) {
    out.kappa.push_back(choice.of(s.cond));
    out.level.push_back(kappa_to_level(out.kappa.back()));
  }
  return out;
}

namespace {

// matplotlib's viridis at 9 stops
constexpr std::array<std::array<int, 3>, 9> kViridis = {{{68, 1, 84},
                                                         {71, 44, 122},
                                                         {59, 81, 139},
                                                         {44, 113, 142},
                                                         {33, 144, 141},
                                                         {39, 173, 129},
                                                         {92, 200, 99},
                                                         {170, 220, 50},
                                                         {253, 231, 37}}};

}  // namespace

ImU32 viridis(double t) {
  if (std::isnan(t)) t = 0.0;
  const double x = std::clamp(t, 0.0, 1.0) * (kViridis.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(x), kViridis.size() - 2);
  const double f = x - static_cast<double>(k);
  int c[3];
  for (int ch = 0; ch < 3; ++ch) {
    c[ch] = static_cast<int>(
        std::lround(kViridis[k][ch] + (kViridis[k + 1][ch] - kViridis[k][ch]) * f));
  }
  return IM_COL32(c[0], c[1], c[2], 255);
}

double ColourScale::fraction(double level_value) const {
  if (std::isnan(level_value)) return 0.0;
  if (!(level.hi > level.lo)) return 0.5;
  return std::clamp((level_value - level.lo) / (level.hi - level.lo), 0.0, 1.0);
}

ImU32 ColourScale::colour(double level_value) const {
  if (std::isnan(level_value)) return IM_COL32(128, 128, 128, 255);
  return viridis(fraction(level_value));
}

ColourScale colour_scale(const DesignMap& map, double low_quantile) {
  std::vector<double> finite;
  for (const double v : map.level) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  if (finite.empty()) return {{-4.0, 0.0}};
  std::sort(finite.begin(), finite.end());
  const double lo = finite.front();
  const double hi = finite.back();
  if (hi - lo < 1e-9) return {{lo - 0.5, hi + 0.5}};
  const auto k = static_cast<std::size_t>(
      std::floor(std::clamp(low_quantile, 0.0, 1.0) * static_cast<double>(finite.size() - 1)));
  const double q = finite[k];
  if (q > lo && q < hi) return {{q, hi}, true};
  return {{lo, hi}};
}

Interval cell_extent(const Range& range) {
  if (range.n <= 1) {
    const double pad = range.lo != 0.0 ? 0.05 * std::abs(range.lo) : 0.5;
    return {range.lo - pad, range.lo + pad};
  }
  const double half = 0.5 * (range.hi - range.lo) / (range.n - 1);
  return {range.lo - half, range.hi + half};
}

namespace {

// the n + 1 cell edges of a node axis: the extent's ends and the midpoints between nodes
std::vector<double> cell_edges(const Range& range) {
  const Interval e = cell_extent(range);
  std::vector<double> out{e.lo};
  for (int k = 1; k < range.n; ++k) out.push_back(0.5 * (range.at(k - 1) + range.at(k)));
  out.push_back(e.hi);
  return out;
}

}  // namespace

std::vector<HeatCell> heat_cells(const DesignMap& map, const Transform& to_screen,
                                 const ColourScale& colours) {
  std::vector<HeatCell> out;
  if (map.empty()) return out;
  const std::vector<double> bx = cell_edges(map.b);
  const std::vector<double> ry = cell_edges(map.r);
  out.reserve(map.kappa.size());
  for (int i = 0; i < map.r.n; ++i) {
    for (int j = 0; j < map.b.n; ++j) {
      // screen y grows downward: the cell's top edge is the larger r
      const ImVec2 top_left =
          to_screen.map(bx[static_cast<std::size_t>(j)], ry[static_cast<std::size_t>(i + 1)]);
      const ImVec2 bottom_right =
          to_screen.map(bx[static_cast<std::size_t>(j + 1)], ry[static_cast<std::size_t>(i)]);
      out.push_back(
          {i, j, top_left, bottom_right, map.kappa_at(i, j), colours.colour(map.level_at(i, j))});
    }
  }
  return out;
}

std::vector<Segment> contour_segments(const DesignMap& map, double level) {
  std::vector<Segment> out;
  if (map.empty() || map.r.n < 2 || map.b.n < 2) return out;
  for (int i = 0; i + 1 < map.r.n; ++i) {
    for (int j = 0; j + 1 < map.b.n; ++j) {
      // corners counter-clockwise from bottom-left: (i, j), (i, j+1), (i+1, j+1), (i+1, j)
      const std::array<double, 4> v = {map.level_at(i, j), map.level_at(i, j + 1),
                                       map.level_at(i + 1, j + 1), map.level_at(i + 1, j)};
      if (std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); })) continue;
      const std::array<Eigen::Vector2d, 4> p = {Eigen::Vector2d(map.b.at(j), map.r.at(i)),
                                                Eigen::Vector2d(map.b.at(j + 1), map.r.at(i)),
                                                Eigen::Vector2d(map.b.at(j + 1), map.r.at(i + 1)),
                                                Eigen::Vector2d(map.b.at(j), map.r.at(i + 1))};
      int mask = 0;
      for (int k = 0; k < 4; ++k) mask |= (v[static_cast<std::size_t>(k)] >= level) << k;
      if (mask == 0 || mask == 15) continue;
      // edge e runs from corner e to corner e+1: bottom, right, top, left
      const auto crossing = [&](int e) -> Eigen::Vector2d {
        const std::size_t a = static_cast<std::size_t>(e);
        const std::size_t b = static_cast<std::size_t>((e + 1) % 4);
        const double den = v[b] - v[a];
        double t = std::isfinite(den) && den != 0.0 ? (level - v[a]) / den : 0.5;
        t = std::clamp(t, 0.0, 1.0);
        return p[a] + t * (p[b] - p[a]);
      };
      const auto add = [&](int e0, int e1) { out.push_back({crossing(e0), crossing(e1)}); };
      const bool centre_above = 0.25 * (v[0] + v[1] + v[2] + v[3]) >= level;
      switch (mask) {
        case 1:
        case 14:
          add(3, 0);
          break;
        case 2:
        case 13:
          add(0, 1);
          break;
        case 3:
        case 12:
          add(3, 1);
          break;
        case 4:
        case 11:
          add(1, 2);
          break;
        case 6:
        case 9:
          add(0, 2);
          break;
        case 7:
        case 8:
          add(3, 2);
          break;
        case 5:  // corners 0 and 2 above
          if (centre_above) {
            add(0, 1), add(2, 3);
          } else {
            add(3, 0), add(1, 2);
          }
          break;
        case 10:  // corners 1 and 3 above
          if (centre_above) {
            add(3, 0), add(1, 2);
          } else {
            add(0, 1), add(2, 3);
          }
          break;
        default:
          break;
      }
    }
  }
  return out;
}

std::vector<double> contour_levels(Interval level, bool include_threes) {
  std::vector<double> out;
  if (!(level.hi > level.lo) || !std::isfinite(level.lo) || !std::isfinite(level.hi)) return out;
  const double log3 = std::log10(3.0);
  for (long k = static_cast<long>(std::floor(level.lo));
       k <= static_cast<long>(std::ceil(level.hi)); ++k) {
    for (const double v : {static_cast<double>(k), k + log3}) {
      if (!include_threes && v != static_cast<double>(k)) continue;
      if (v > level.lo && v < level.hi) out.push_back(v);
    }
  }
  return out;
}

bool label_spot(std::span<const Segment> segments, const Transform& to_screen,
                std::span<const ImVec2> taken, float min_distance, float margin, ImVec2& spot) {
  bool found = false;
  float best = -1.0f;
  const Box& box = to_screen.box;
  for (const Segment& s : segments) {
    const ImVec2 m = to_screen.map(0.5 * (s.a + s.b));
    const float inside =
        std::min({m.x - box.min.x, box.max.x - m.x, m.y - box.min.y, box.max.y - m.y});
    if (inside < margin || inside <= best) continue;
    const bool free = std::all_of(taken.begin(), taken.end(), [&](const ImVec2& t) {
      return std::hypot(t.x - m.x, t.y - m.y) >= min_distance;
    });
    if (!free) continue;
    best = inside;
    spot = m;
    found = true;
  }
  return found;
}

// --- time series -------------------------------------------------------------------------------

std::vector<ImVec2> series_polyline(std::span<const double> t, std::span<const double> y,
                                    const Transform& to_screen) {
  const std::size_t n = std::min(t.size(), y.size());
  std::vector<ImVec2> out;
  const float width = std::max(1.0f, to_screen.box.width());
  if (static_cast<float>(n) <= 2.0f * width) {
    out.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      if (std::isfinite(t[k]) && std::isfinite(y[k])) out.push_back(to_screen.map(t[k], y[k]));
    }
    return out;
  }
  // min and max per pixel column, in time order
  const int columns = static_cast<int>(width) + 1;
  out.reserve(2 * static_cast<std::size_t>(columns));
  int column = -1;
  ImVec2 lo{};  // screen y down: the smallest value has the largest screen y
  ImVec2 hi{};
  std::size_t lo_k = 0;
  std::size_t hi_k = 0;
  const auto flush = [&] {
    if (column < 0) return;
    out.push_back(lo_k <= hi_k ? lo : hi);
    if (lo_k != hi_k) out.push_back(lo_k <= hi_k ? hi : lo);
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(t[k]) || !std::isfinite(y[k])) continue;
    const ImVec2 p = to_screen.map(t[k], y[k]);
    const int c = std::clamp(static_cast<int>(p.x - to_screen.box.min.x), 0, columns - 1);
    if (c != column) {
      flush();
      column = c;
      lo = hi = p;
      lo_k = hi_k = k;
      continue;
    }
    if (p.y > lo.y) lo = p, lo_k = k;
    if (p.y < hi.y) hi = p, hi_k = k;
  }
  flush();
  return out;
}

}  // namespace omnicaster::plot
