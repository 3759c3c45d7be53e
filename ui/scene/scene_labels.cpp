// The 3D view's text, through ImGui's draw list: the legend, the 1 m lines' values along the
// frame's edges, the truss members' tensions, and the module numbers beside their rings (the
// suspect of the fault isolation marked).
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/kinematics/module_kinematics.hpp"
#include "ui/format.hpp"
#include "ui/scene/backdrop.hpp"
#include "ui/scene/camera.hpp"
#include "ui/scene/scene_geometry.hpp"
#include "ui/scene/scene_renderer.hpp"

namespace omnicaster {

namespace {

constexpr float kMargin = 6.0f;  // [px] labels stay this far inside the image

ImU32 colour(palette::Rgb c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha));
}

bool inside(const Eigen::Vector2d& p, const ViewRegion& r) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && p.x() >= r.x + kMargin &&
         p.y() >= r.y + kMargin && p.x() <= r.x + r.w - kMargin && p.y() <= r.y + r.h - kMargin;
}

std::string metres(long k) {
  // a true minus sign, as the rest of the interface writes it
  return (k < 0 ? "\u2212" + std::to_string(-k) : std::to_string(k)) + " m";
}

// a label's box on screen
struct Box {
  ImVec2 min, max;
  bool overlaps(const Box& o, float gap) const {
    return min.x < o.max.x + gap && o.min.x < max.x + gap && min.y < o.max.y + gap &&
           o.min.y < max.y + gap;
  }
};

// the part of the floor segment a–b in front of the eye, in pixels; false if none
bool project_floor_segment(const CameraMatrices& camera, Eigen::Vector3d a, Eigen::Vector3d b,
                           int width, int height, Eigen::Vector2d& pa, Eigen::Vector2d& pb) {
  if (!camera.orthographic) {
    // eye-space depth is affine along the segment: keep where it is beyond twice the near plane
    const auto depth = [&](const Eigen::Vector3d& p) {
      return -(camera.view.row(2).head<3>().dot(p) + camera.view(2, 3)) - 2 * camera.near_plane;
    };
    const double da = depth(a), db = depth(b);
    if (da < 0 && db < 0) return false;
    if (da < 0) a += (da / (da - db)) * (b - a);
    if (db < 0) b += (db / (db - da)) * (a - b);
  }
  pa = project_to_pixel(camera.view_proj, a, width, height);
  pb = project_to_pixel(camera.view_proj, b, width, height);
  return pa.allFinite() && pb.allFinite();
}

// Liang–Barsky: the segment p–q clipped to the rectangle lo–hi; false if it misses it
bool clip_to_rect(Eigen::Vector2d& p, Eigen::Vector2d& q, const Eigen::Vector2d& lo,
                  const Eigen::Vector2d& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = q - p;
  for (int axis = 0; axis < 2; ++axis) {
    for (const double sign : {-1.0, 1.0}) {
      // sign·(p + t d) ≤ sign·bound
      const double bound = sign < 0 ? -lo[axis] : hi[axis];
      const double num = bound - sign * p[axis], den = sign * d[axis];
      if (std::abs(den) < 1e-12) {
        if (num < 0) return false;
        continue;
      }
      const double t = num / den;
      if (den > 0)
        t1 = std::min(t1, t);
      else
        t0 = std::max(t0, t);
    }
  }
  if (t0 > t1) return false;
  const Eigen::Vector2d start = p + t0 * d, end = p + t1 * d;
  p = start;
  q = end;
  return true;
}

// the 1 m lines' values where they leave the view nearest the camera (the lower end on screen),
// like a ruler along the frame's edges; none under the legend or crowding another
void grid_labels(ImDrawList* list, const Snapshot& s, const CameraMatrices& camera, int width,
                 int height, const ViewRegion& region, const Box& legend_box) {
  double reach = fog_range(s.camera).start;
  if (camera.orthographic) {
    const double half_height = s.camera.distance * std::tan(s.camera.fov_y / 2);
    reach = std::hypot(half_height, half_height * region.w / region.h) + 1.0;
  }
  const float size = ImGui::GetFontSize() * 0.86f;
  ImFont* font = ImGui::GetFont();
  const Eigen::Vector2d lo(region.x + kMargin, region.y + kMargin);
  const Eigen::Vector2d hi(region.x + region.w - kMargin, region.y + region.h - kMargin);
  std::vector<Box> placed = {legend_box};
  const Eigen::Vector2d t = camera.target.head<2>();
  for (int axis = 0; axis < 2; ++axis) {
    const auto first = static_cast<long>(std::ceil(t[axis] - reach));
    const auto last = static_cast<long>(std::floor(t[axis] + reach));
    for (long k = first; k <= last; ++k) {
      Eigen::Vector3d a(0, 0, 0), b(0, 0, 0);
      a[axis] = b[axis] = static_cast<double>(k);
      a[1 - axis] = t[1 - axis] - reach;
      b[1 - axis] = t[1 - axis] + reach;
      Eigen::Vector2d pa, pb;
      if (!project_floor_segment(camera, a, b, width, height, pa, pb)) continue;
      if (!clip_to_rect(pa, pb, lo, hi)) continue;
      const Eigen::Vector2d p =
          (pa.y() > pb.y() + 0.5 || (std::abs(pa.y() - pb.y()) <= 0.5 && pa.x() < pb.x())) ? pa
                                                                                           : pb;
      const std::string text = std::string(axis == 0 ? "x = " : "y = ") + metres(k);
      const ImVec2 extent = font->CalcTextSizeA(size, FLT_MAX, 0.0f, text.c_str());
      // the box beside the point, inside the frame: above it at the bottom edge, to its right at
      // the left edge, to its left at the right edge, below it at the top
      ImVec2 at(static_cast<float>(p.x()) - 0.5f * extent.x,
                static_cast<float>(p.y()) - extent.y - 3.0f);
      if (p.x() <= lo.x() + 0.5)
        at = ImVec2(static_cast<float>(p.x()) + 4.0f, static_cast<float>(p.y()) - 0.5f * extent.y);
      else if (p.x() >= hi.x() - 0.5)
        at = ImVec2(static_cast<float>(p.x()) - extent.x - 4.0f,
                    static_cast<float>(p.y()) - 0.5f * extent.y);
      else if (p.y() <= lo.y() + 0.5)
        at = ImVec2(static_cast<float>(p.x()) - 0.5f * extent.x, static_cast<float>(p.y()) + 3.0f);
      at.x = std::clamp(at.x, static_cast<float>(lo.x()) - 4.0f,
                        static_cast<float>(hi.x()) - extent.x + 4.0f);
      at.y = std::clamp(at.y, static_cast<float>(lo.y()) - 4.0f,
                        static_cast<float>(hi.y()) - extent.y + 4.0f);
      const Box box{ImVec2(at.x - 3, at.y - 1), ImVec2(at.x + extent.x + 3, at.y + extent.y + 1)};
      const bool crowded = std::any_of(placed.begin(), placed.end(),
                                       [&](const Box& other) { return box.overlaps(other, 6.0f); });
      if (crowded) continue;
      placed.push_back(box);
      list->AddRectFilled(box.min, box.max, colour(palette::kFloor, 0.85f), 3.0f);
      list->AddText(font, size, at, colour(palette::kGridMajor), text.c_str());
    }
  }
}

// "1" … "N" just outside each module's ring, at deck height
void module_labels(ImDrawList* list, const Snapshot& s, const CameraMatrices& camera, int width,
                   int height, const ViewRegion& region) {
  const RobotLayout layout = robot_layout(s.params);
  const float size = ImGui::GetFontSize() * 0.86f;
  ImFont* font = ImGui::GetFont();
  for (int i = 0; i < s.params.geometry.count; ++i) {
    const ModuleGeometry g = module_geometry(s.params, i);
    const Eigen::Vector2d radial(std::cos(g.beta), std::sin(g.beta));
    const Eigen::Vector2d p_B =
        steer_axis(g) + (layout.well_radius + layout.ring_width + 0.035) * radial;
    const Eigen::Vector2d p_W = base_to_world_point(s.pose, p_B);
    const Eigen::Vector2d p = project_to_pixel(
        camera.view_proj, Eigen::Vector3d(p_W.x(), p_W.y(), layout.deck_top), width, height);
    if (!inside(p, region)) continue;
    const std::string text = std::to_string(i + 1);
    const ImVec2 extent = font->CalcTextSizeA(size, FLT_MAX, 0.0f, text.c_str());
    const ImVec2 centre(static_cast<float>(p.x()), static_cast<float>(p.y()));
    const bool suspect = s.suspect == i;
    const float radius = 0.5f * std::max(extent.x, extent.y) + 3.0f;
    list->AddCircleFilled(centre, radius,
                          colour(suspect ? palette::kGripLost : palette::kFork, 0.9f), 16);
    list->AddText(font, size, ImVec2(centre.x - 0.5f * extent.x, centre.y - 0.5f * extent.y),
                  colour(palette::kFrontMarker), text.c_str());
    if (suspect) {  // the fault isolation's verdict beside the number
      const char* verdict = "suspect";
      const ImVec2 at(centre.x + radius + 4.0f, centre.y - 0.5f * extent.y);
      const ImVec2 box = font->CalcTextSizeA(size, FLT_MAX, 0.0f, verdict);
      list->AddRectFilled(ImVec2(at.x - 3.0f, at.y - 1.0f),
                          ImVec2(at.x + box.x + 3.0f, at.y + box.y + 1.0f),
                          colour(palette::kGripLost, 0.9f), 3.0f);
      list->AddText(font, size, at, colour(palette::kFrontMarker), verdict);
    }
  }
}

// a route's waypoints, numbered from 0 (the start), with a tick along each one's heading; a stop
// is a square, a waypoint passed through a disc
void waypoint_labels(ImDrawList* list, const Snapshot& s, const CameraMatrices& camera, int width,
                     int height, const ViewRegion& region) {
  if (!s.route) return;
  const float size = ImGui::GetFontSize() * 0.8f;
  ImFont* font = ImGui::GetFont();
  for (std::size_t k = 0; k < s.route->waypoints.size(); ++k) {
    const RouteDrawing::Waypoint& w = s.route->waypoints[k];
    const Eigen::Vector2d p = project_to_pixel(
        camera.view_proj, Eigen::Vector3d(w.pose.x(), w.pose.y(), 0.0), width, height);
    if (!inside(p, region)) continue;
    const Eigen::Vector2d ahead =
        w.pose.head<2>() + 0.3 * Eigen::Vector2d(std::cos(w.pose.z()), std::sin(w.pose.z()));
    const Eigen::Vector2d q = project_to_pixel(
        camera.view_proj, Eigen::Vector3d(ahead.x(), ahead.y(), 0.0), width, height);
    const ImVec2 centre(static_cast<float>(p.x()), static_cast<float>(p.y()));
    if (q.allFinite()) {
      list->AddLine(centre, ImVec2(static_cast<float>(q.x()), static_cast<float>(q.y())),
                    colour(palette::kFork, 0.9f), 2.5f);
    }
    const std::string text = std::to_string(k);
    const ImVec2 extent = font->CalcTextSizeA(size, FLT_MAX, 0.0f, text.c_str());
    const float r = 0.5f * std::max(extent.x, extent.y) + 3.0f;
    const ImU32 fill = colour(palette::kRouteSlow, 0.95f);
    if (w.stop) {
      list->AddRectFilled(ImVec2(centre.x - r, centre.y - r), ImVec2(centre.x + r, centre.y + r),
                          fill, 2.0f);
      list->AddRect(ImVec2(centre.x - r, centre.y - r), ImVec2(centre.x + r, centre.y + r),
                    colour(palette::kFork), 2.0f, 0, 1.5f);
    } else {
      list->AddCircleFilled(centre, r, fill, 16);
      list->AddCircle(centre, r, colour(palette::kFork), 16, 1.5f);
    }
    list->AddText(font, size, ImVec2(centre.x - 0.5f * extent.x, centre.y - 0.5f * extent.y),
                  colour(palette::kFork), text.c_str());
  }
}

// each truss member's tension at its middle, in the member's colour, from a few newtons up
void truss_labels(ImDrawList* list, const Snapshot& s, const CameraMatrices& camera, int width,
                  int height, const ViewRegion& region) {
  if (!s.overlays.truss || s.truss.empty()) return;
  const BodyPoses poses(s);
  const double full = truss_full_scale(s.params);
  const float size = ImGui::GetFontSize() * 0.78f;
  ImFont* font = ImGui::GetFont();
  for (const TrussMemberSnapshot& m : s.truss) {
    if (!std::isfinite(m.tension) || std::abs(m.tension) < 2.0 ||
        m.from >= s.params.geometry.count || m.to >= s.params.geometry.count) {
      continue;
    }
    const Eigen::Vector3d mid = 0.5 * (poses.contact(s, m.from) + poses.contact(s, m.to));
    const Eigen::Vector2d p = project_to_pixel(camera.view_proj, mid, width, height);
    if (!inside(p, region)) continue;
    const std::string text = format_value("%+.0f", m.tension) + " N";
    const ImVec2 extent = font->CalcTextSizeA(size, FLT_MAX, 0.0f, text.c_str());
    const ImVec2 at(static_cast<float>(p.x()) - 0.5f * extent.x,
                    static_cast<float>(p.y()) - 0.5f * extent.y);
    list->AddRectFilled(ImVec2(at.x - 3.0f, at.y - 1.0f),
                        ImVec2(at.x + extent.x + 3.0f, at.y + extent.y + 1.0f),
                        IM_COL32(255, 255, 255, 215), 3.0f);
    list->AddText(font, size, at, colour(truss_colour(m.tension, full)), text.c_str());
  }
}

// bottom left: what each colour is, and the scales of the ellipses and the force arrows
Box legend(ImDrawList* list, const Snapshot& s, const ViewRegion& region) {
  enum class Swatch { line, loop, gradient, area };  // an ellipse; slow to fast; a keep-out
  struct Row {
    palette::Rgb swatch;
    Swatch kind;
    std::string text;
  };
  std::vector<Row> rows;
  rows.push_back({palette::kTrailTruth, Swatch::line, "ground-truth path"});
  rows.push_back({palette::kTrailOdometry, Swatch::line, "odometry path"});
  if (s.route && !s.route->path.empty()) {
    rows.push_back({palette::kRouteSlow, Swatch::gradient,
                    s.overlays.margin ? std::string("planned path: amber at a limit to teal with "
                                                    "half of every limit to spare")
                                      : "planned path: amber at rest to teal at " +
                                            format_value("%.2f", s.route->top_speed) + " m/s"});
    rows.push_back({palette::kFootprint, Swatch::line, "footprint along the plan"});
  }
  if (s.route && !s.route->obstacles.empty())
    rows.push_back({palette::kKeepOut, Swatch::area, "kept out of"});
  const Ellipse& inertia = s.analysis.inertia(s.metric);
  const DrawnEllipse di = drawn_ellipse(inertia);
  std::string inertia_text =
      "inertia ellipse (" + std::string(kInertiaMetrics.name(s.metric)) + ")";
  inertia_text += di.valid ? ": 0.6 m \u2259 " + format_value("%.3g", inertia.semi_axes[0]) +
                                 " 1/kg, \u03ba " + format_value("%.3g", inertia.condition)
                           : ": degenerate";
  rows.push_back({palette::kInertia, Swatch::loop, inertia_text});
  const Ellipse& maneuver = s.analysis.maneuverability;
  const DrawnEllipse dm = drawn_ellipse(maneuver);
  std::string maneuver_text = "maneuverability";
  maneuver_text += dm.valid
                       ? ": 0.6 m \u2259 " + format_value("%.3g", maneuver.semi_axes[0]) +
                             " m/s per rad/s, \u03ba " + format_value("%.3g", maneuver.condition)
                       : ": degenerate";
  rows.push_back({palette::kManeuverability, Swatch::loop, maneuver_text});
  rows.push_back({palette::kSteerArrow, Swatch::line, "steer direction (along u)"});
  if (s.overlays.loads) {
    rows.push_back({palette::kForce, Swatch::line,
                    "contact force: 0.3 m \u2259 " +
                        format_value("%.0f", nominal_wheel_load(s.params)) + " N"});
  }
  if (s.overlays.grip) {
    rows.push_back(
        {palette::kGripLow, Swatch::loop, "grip ring: filled by |f| / \u03bcN, red when sliding"});
  }
  if (s.overlays.truss && !s.truss.empty()) {
    const std::string full = format_value("%.0f", truss_full_scale(s.params));
    rows.push_back({palette::kTrussTension, Swatch::line,
                    "truss: red pulls apart, blue pushes, full at " + full + " N; internal " +
                        format_value("%.0f", s.internal_force) + " N"});
  }

  ImFont* font = ImGui::GetFont();
  const float size = ImGui::GetFontSize() * 0.86f;
  const float line = size + 4.0f, swatch = 22.0f, pad = 7.0f;
  float text_width = 0.0f;
  for (const Row& r : rows) {
    text_width = std::max(text_width, font->CalcTextSizeA(size, FLT_MAX, 0.0f, r.text.c_str()).x);
  }
  const auto left = static_cast<float>(region.x) + 10.0f;
  const auto bottom = static_cast<float>(region.y + region.h) - 10.0f;
  const ImVec2 top_left(left, bottom - 2 * pad - line * rows.size());
  const ImVec2 bottom_right(left + 2 * pad + swatch + 6.0f + text_width, bottom);
  list->AddRectFilled(top_left, bottom_right, IM_COL32(255, 255, 255, 200), 5.0f);
  list->AddRect(top_left, bottom_right, colour(palette::kGridMinor, 0.9f), 5.0f);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const float y = top_left.y + pad + line * k;
    const ImVec2 mid(top_left.x + pad + 0.5f * swatch, y + 0.5f * line);
    const ImVec2 left_end(mid.x - 0.5f * swatch, mid.y), right_end(mid.x + 0.5f * swatch, mid.y);
    if (rows[k].kind == Swatch::gradient) {
      list->AddLine(left_end, mid, colour(palette::kRouteSlow), 3.0f);
      list->AddLine(mid, right_end, colour(palette::kRouteFast), 3.0f);
    } else if (rows[k].kind == Swatch::area) {
      list->AddRectFilled(ImVec2(left_end.x, mid.y - 0.3f * line),
                          ImVec2(right_end.x, mid.y + 0.3f * line), colour(rows[k].swatch, 0.7f));
    } else if (rows[k].kind == Swatch::loop) {
      // ImGui 1.86 has no ellipse primitive: a squashed polygon
      std::array<ImVec2, 20> points;
      for (std::size_t j = 0; j < points.size(); ++j) {
        const float t = 6.2831853f * j / points.size();
        points[j] =
            ImVec2(mid.x + 0.45f * swatch * std::cos(t), mid.y + 0.22f * swatch * std::sin(t));
      }
      list->AddPolyline(points.data(), static_cast<int>(points.size()), colour(rows[k].swatch),
                        ImDrawFlags_Closed, 2.0f);
    } else {
      list->AddLine(left_end, right_end, colour(rows[k].swatch), 3.0f);
    }
    list->AddText(font, size, ImVec2(top_left.x + pad + swatch + 6.0f, y + 2.0f),
                  IM_COL32(40, 44, 52, 255), rows[k].text.c_str());
  }
  return {top_left, bottom_right};
}

}  // namespace

void SceneRenderer::draw_labels(ImDrawList* draw_list, const Snapshot& snapshot, int width,
                                int height, const ViewRegion& requested) {
  const ViewRegion region = framed_region(requested, width, height);
  const CameraMatrices camera =
      camera_matrices(snapshot.camera, snapshot.pose, width, height, region);
  const Box legend_box = legend(draw_list, snapshot, region);
  grid_labels(draw_list, snapshot, camera, width, height, region, legend_box);
  truss_labels(draw_list, snapshot, camera, width, height, region);
  waypoint_labels(draw_list, snapshot, camera, width, height, region);
  module_labels(draw_list, snapshot, camera, width, height, region);
}

}  // namespace omnicaster
