#include "ui/panels/ellipsoids_panel.hpp"

#include <stdexcept>
#include <string>

#include "core/kinematics/platform_kinematics.hpp"

namespace omnicaster {

namespace {

// The faces for the angular axis scaled by `to` instead of `from`: y₃ times to / from, the normals
// turned alike.
std::vector<PolytopeFace> rescaled(const std::vector<PolytopeFace>& faces, double from, double to) {
  const Eigen::Vector3d stretch(1.0, 1.0, to / from), squeeze(1.0, 1.0, from / to);
  std::vector<PolytopeFace> out;
  for (const PolytopeFace& f : faces) {
    PolytopeFace g;
    for (const Eigen::Vector3d& c : f.corners) g.corners.push_back(c.cwiseProduct(stretch));
    g.normal = f.normal.cwiseProduct(squeeze).normalized();
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace

SnapshotEllipsoids snapshot_ellipsoids(const Snapshot& s, double length) {
  const double l = length > 0.0 ? length : s.params.geometry.base_radius;
  ModuleVector steer(static_cast<Eigen::Index>(s.wheels.size()));
  for (std::size_t i = 0; i < s.wheels.size(); ++i) {
    steer[static_cast<Eigen::Index>(i)] = s.wheels[i].steer;
  }
  SnapshotEllipsoids out{l, true, {}, {}, {}, {}, {}, {}};
  if (s.capacity && s.capacity->length > 0.0) {
    out.velocity_set = rescaled(s.capacity->velocity, s.capacity->length, l);
    out.acceleration_set = rescaled(s.capacity->acceleration, s.capacity->length, l);
  }
  try {
    out.inertia = inertia_ellipsoid(s.analysis.inertias.task_space, l);
    out.maneuverability = maneuverability_ellipsoid(augmented_inverse_jacobian(s.params, steer), l);
    out.inertia_section = section_at_zero_rate(out.inertia);
    out.maneuverability_section = section_at_zero_rate(out.maneuverability);
  } catch (const std::logic_error&) {  // a singular matrix: core's precondition
    out.valid = false;
  }
  return out;
}

void draw_ellipsoid_pair(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                         const Snapshot& s, const SnapshotEllipsoids& e,
                         const widgets::EllipsoidView& view) {
  const float em = theme.em();
  if (!e.valid) {
    draw::text(list, theme, box.centre(), "degenerate: J_aug⁻¹ loses rank here", theme.text_dim,
               draw::Align::centre, draw::Align::centre);
    return;
  }
  const float gap = 0.5f * em;
  const float lines_h = 2.6f * em;  // two lines of numbers under each plot
  const float half = 0.5f * (box.width() - gap);
  // a panel in the side column gets the short labels, a figure the long ones
  const bool compact = half < 16.0f * em;
  const std::string rate_axis =
      compact ? "L ω" : "L ω, L = " + format_value("%.0f", 1000.0 * e.length) + " mm";
  const auto number = [&](float x, float y, const std::string& text, ImU32 colour) {
    draw::text(list, theme, {x, y}, text, colour, draw::Align::start, draw::Align::start, 0.85f);
  };
  for (int k = 0; k < 2; ++k) {
    const bool inertia = k == 0;
    const float x0 = box.min.x + static_cast<float>(k) * (half + gap);
    const plot::Box plot_box{{x0, box.min.y}, {x0 + half, box.max.y - lines_h}};
    widgets::EllipsoidPlotInput in;
    in.ellipsoid = inertia ? &e.inertia : &e.maneuverability;
    in.section = inertia ? e.inertia_section : e.maneuverability_section;
    in.colour = theme.series[inertia ? 0 : 2];
    const std::vector<PolytopeFace>& set = inertia ? e.acceleration_set : e.velocity_set;
    if (!set.empty()) in.polytope = &set;
    in.title = set.empty() ? (inertia ? "inertia: ẋᵀ Λ ẋ = 1" : "maneuverability: |q̇| = 1")
               : compact ? (inertia ? "inertia, in the ẍ set" : "maneuverability, in the ẋ set")
                         : (inertia ? "inertia ẋᵀ Λ ẋ = c² in the motors' accelerations"
                                    : "maneuverability |q̇| = c in the velocity set");
    in.rate_axis = rate_axis;
    if (inertia && !set.empty()) {
      // the polytope is of accelerations: the axes are
      in.planar_axes = {"ax", "ay"};
      in.rate_axis =
          compact ? "L α" : "L α, L = " + format_value("%.0f", 1000.0 * e.length) + " mm";
    }
    in.view = view;
    widgets::ellipsoid_plot(list, theme, plot_box, in);
    // the scaled ellipsoid's κ beside the planar one it is compared with
    const float y = box.max.y - lines_h + 0.2f * em;
    const std::string solid =
        plot::format_kappa(inertia ? e.inertia.condition : e.maneuverability.condition);
    const std::string planar = plot::format_kappa(inertia ? s.analysis.inertia(s.metric).condition
                                                          : s.analysis.maneuverability.condition);
    const std::string metric = std::string(kInertiaMetrics.name(s.metric));
    if (compact) {
      number(x0, y, "κ 3D " + solid, theme.text);
      number(x0, y + 1.2f * em, "κ 2D " + planar + (inertia ? " " + metric : ""), theme.text_dim);
    } else {
      number(x0, y, (inertia ? "κ ellipsoid, Λ scaled " : "κ ellipsoid, J⁻¹ scaled ") + solid,
             theme.text);
      number(
          x0, y + 1.2f * em,
          (inertia ? "κ planar (" + metric + " Λv) " : std::string("κ planar (ω = 0) ")) + planar,
          theme.text_dim);
    }
  }
}

}  // namespace omnicaster
