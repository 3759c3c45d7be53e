#include "ui/panels/ellipsoid_plot.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace omnicaster::widgets {

namespace {

constexpr int kRings = 16;     // latitude steps of the surface mesh
constexpr int kSegments = 32;  // longitude steps
constexpr int kSectionPoints = 72;

// the view's screen right, screen up and towards-the-viewer directions in (vx, vy, L ω)
struct Basis {
  Eigen::Vector3d right, up, toward;
};
Basis basis(const EllipsoidView& view) {
  const double yaw = view.yaw, pitch = std::clamp(view.pitch, -1.4, 1.4);
  const Eigen::Vector3d toward(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                               std::sin(pitch));
  const Eigen::Vector3d right(-std::sin(yaw), std::cos(yaw), 0.0);
  return {right, toward.cross(right), toward};
}

ImU32 shaded(ImU32 colour, float lighting, float alpha) {
  const ImVec4 c = ImGui::ColorConvertU32ToFloat4(colour);
  const float k = 0.45f + 0.55f * lighting;
  return ImGui::ColorConvertFloat4ToU32({c.x * k, c.y * k, c.z * k, alpha});
}

}  // namespace

ImVec2 project(const EllipsoidView& view, ImVec2 centre, double scale, const Eigen::Vector3d& x) {
  const Basis b = basis(view);
  return {centre.x + static_cast<float>(scale * x.dot(b.right)),
          centre.y - static_cast<float>(scale * x.dot(b.up))};
}

EllipsoidPicture ellipsoid_picture(const Ellipsoid& original, const Ellipse& original_section,
                                   const EllipsoidView& view, const plot::Box& box,
                                   double pixels_per_unit,
                                   const std::vector<PolytopeFace>* polytope) {
  EllipsoidPicture pic;
  pic.centre = box.centre();
  Ellipsoid e = original;
  Ellipse section = original_section;
  double reach = e.semi_axes[0];
  const bool with_polytope = polytope != nullptr && !polytope->empty();
  if (with_polytope) {
    std::vector<HalfSpace> halfspaces;
    reach = 0.0;
    for (const PolytopeFace& f : *polytope) {
      halfspaces.push_back({f.normal, f.normal.dot(f.corners.front())});
      for (const Eigen::Vector3d& c : f.corners) reach = std::max(reach, c.norm());
    }
    pic.ellipsoid_scale = inscribed_ellipsoid_scale(halfspaces, e.shape);
    e.shape /= pic.ellipsoid_scale * pic.ellipsoid_scale;
    e.semi_axes *= pic.ellipsoid_scale;
    section.semi_axes *= pic.ellipsoid_scale;
  }
  const double fit = 0.42 * std::min(box.width(), box.height()) / reach;
  pic.pixels_per_unit = pixels_per_unit > 0.0 ? pixels_per_unit : fit;
  const double scale = pic.pixels_per_unit;
  const Basis b = basis(view);
  // a light from the upper left, in front
  const Eigen::Vector3d light = (0.5 * b.toward + 0.6 * b.up - 0.45 * b.right).normalized();
  if (with_polytope) {
    for (const PolytopeFace& f : *polytope) {
      EllipsoidPicture::Face face;
      for (const Eigen::Vector3d& c : f.corners)
        face.corners.push_back(project(view, pic.centre, scale, c));
      face.lighting = static_cast<float>(std::abs(f.normal.dot(light)));
      (f.normal.dot(b.toward) > 0.0 ? pic.polytope_front : pic.polytope_back)
          .push_back(std::move(face));
    }
  }
  const Eigen::Matrix3d to_surface = e.directions * e.semi_axes.asDiagonal();
  const auto point = [&](int ring, int segment) {
    const double theta = std::numbers::pi * ring / kRings;
    const double phi = 2.0 * std::numbers::pi * segment / kSegments;
    return Eigen::Vector3d(to_surface * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                        std::sin(theta) * std::sin(phi),
                                                        std::cos(theta)));
  };
  for (int ring = 0; ring < kRings; ++ring) {
    for (int segment = 0; segment < kSegments; ++segment) {
      const std::array<Eigen::Vector3d, 4> q = {point(ring, segment), point(ring + 1, segment),
                                                point(ring + 1, segment + 1),
                                                point(ring, segment + 1)};
      for (const std::array<int, 3>& t : {std::array{0, 1, 2}, std::array{0, 2, 3}}) {
        const Eigen::Vector3d mid = (q[t[0]] + q[t[1]] + q[t[2]]) / 3.0;
        if ((q[t[1]] - q[t[0]]).cross(q[t[2]] - q[t[0]]).squaredNorm() < 1e-30) continue;  // pole
        // the surface normal is the gradient of xᵀ Q x
        const Eigen::Vector3d normal = (e.shape * mid).normalized();
        EllipsoidPicture::Triangle tri;
        for (int k = 0; k < 3; ++k) tri.corners[k] = project(view, pic.centre, scale, q[t[k]]);
        tri.depth = static_cast<float>(mid.dot(b.toward));
        tri.lighting = static_cast<float>(std::max(normal.dot(light), 0.0));
        pic.surface.push_back(tri);
      }
    }
  }
  std::sort(pic.surface.begin(), pic.surface.end(),
            [](const auto& a, const auto& c) { return a.depth < c.depth; });
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d end = e.semi_axes[k] * e.directions.col(k);
    pic.axes[k] = {project(view, pic.centre, scale, -end), project(view, pic.centre, scale, end)};
  }
  for (int k = 0; k < kSectionPoints; ++k) {
    const double t = 2.0 * std::numbers::pi * k / kSectionPoints;
    const Eigen::Vector2d v =
        section.directions *
        Eigen::Vector2d(section.semi_axes[0] * std::cos(t), section.semi_axes[1] * std::sin(t));
    pic.section.push_back(project(view, pic.centre, scale, Eigen::Vector3d(v.x(), v.y(), 0.0)));
  }
  for (int k = 0; k < 3; ++k) {
    pic.frame_axes[k] = project(view, pic.centre, scale, 1.15 * reach * Eigen::Vector3d::Unit(k));
  }
  return pic;
}

void ellipsoid_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                    const EllipsoidPlotInput& in) {
  if (!in.ellipsoid) return;
  const float em = theme.em();
  const plot::Box title =
      draw::text(list, theme, {box.centre().x, box.min.y}, in.title, theme.text_dim,
                 draw::Align::centre, draw::Align::start, 0.85f);
  const plot::Box area{{box.min.x, title.max.y + 0.2f * em}, box.max};
  if (area.height() < 2.0f * em || area.width() < 2.0f * em) return;
  const EllipsoidPicture pic =
      ellipsoid_picture(*in.ellipsoid, in.section, in.view, area, 0.0, in.polytope);
  list->PushClipRect(area.min, area.max, true);
  // the frame axes behind everything: vx, vy, L ω from the centre
  const char* names[3] = {in.planar_axes[0].c_str(), in.planar_axes[1].c_str(),
                          in.rate_axis.c_str()};
  for (int k = 0; k < 3; ++k) {
    list->AddLine(pic.centre, pic.frame_axes[k], theme.axis, theme.thin);
    const ImVec2 d{pic.frame_axes[k].x - pic.centre.x, pic.frame_axes[k].y - pic.centre.y};
    const float n = std::max(std::hypot(d.x, d.y), 1.0f);
    draw::text(
        list, theme,
        {pic.frame_axes[k].x + 0.5f * em * d.x / n, pic.frame_axes[k].y + 0.5f * em * d.y / n},
        names[k], theme.text_dim, d.x < -0.3f * n ? draw::Align::end : draw::Align::start,
        draw::Align::centre, 0.8f);
  }
  // the surface without ImGui's anti-aliased fringes, which would show every seam between
  // translucent triangles
  const ImDrawListFlags flags = list->Flags;
  // the polytope's faces: those turned away behind the ellipsoid, the others over it, faint
  // fills with their edges
  const ImU32 edge = draw::with_alpha(theme.text, 0.55f);
  const auto faces = [&](const std::vector<EllipsoidPicture::Face>& set, float alpha) {
    list->Flags &= ~ImDrawListFlags_AntiAliasedFill;
    for (const EllipsoidPicture::Face& f : set) {
      list->AddConvexPolyFilled(f.corners.data(), static_cast<int>(f.corners.size()),
                                shaded(theme.text_dim, f.lighting, alpha));
    }
    list->Flags = flags;
    for (const EllipsoidPicture::Face& f : set) {
      list->AddPolyline(f.corners.data(), static_cast<int>(f.corners.size()), edge,
                        ImDrawFlags_Closed, theme.thin);
    }
  };
  faces(pic.polytope_back, 0.10f);
  list->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  for (const EllipsoidPicture::Triangle& t : pic.surface) {
    list->AddTriangleFilled(t.corners[0], t.corners[1], t.corners[2],
                            shaded(in.colour, t.lighting, 0.42f));
  }
  list->Flags = flags;
  for (const auto& axis : pic.axes) list->AddLine(axis[0], axis[1], theme.text, theme.line);
  list->AddPolyline(pic.section.data(), static_cast<int>(pic.section.size()),
                    theme.series[kSectionSeries], ImDrawFlags_Closed, 1.5f * theme.line);
  faces(pic.polytope_front, 0.14f);
  list->PopClipRect();
}

}  // namespace omnicaster::widgets
