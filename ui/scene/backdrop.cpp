#include "ui/scene/backdrop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ui/scene/palette.hpp"

namespace omnicaster {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr float kMajorWidth = 1.4f;  // [px]
constexpr float kMinorWidth = 1.0f;
constexpr float kAxisWidth = 2.6f;
constexpr int kFogRings = 6;
constexpr int kFogSectors = 72;
constexpr double kHorizonRadius = 5000.0;  // [m] the last fog ring: below a pixel from the horizon
constexpr int kSkyRows = 8;

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

palette::Rgb mix(palette::Rgb a, palette::Rgb b, double t) {
  const auto f = static_cast<float>(t);
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

void build_grid(const CameraMatrices& camera, const CameraView& view, const Pose2& base, int width,
                int height, LineMesh& minor_grid, LineMesh& grid) {
  const Eigen::Vector2d t = camera.target.head<2>();
  // how far the lines reach about the target: the view's corners (top) or the fog's end
  double reach = fog_range(view).end;
  if (camera.orthographic) {
    // the frame seen through the framed region's camera: its half extents over the region's
    // share of the frame, twice that for an off-centre region
    const double half_height = view.distance * std::tan(view.fov_y / 2);
    reach =
        2.0 * std::hypot(half_height, half_height * width / height) / camera.ndc_scale.y() + 1.0;
  }

  // 0.1 m lines: chords of the disc about the base (the shader fades them towards its edge)
  const Eigen::Vector2d b = base.head<2>();
  const double radius = kMinorGridRadius;
  for (int axis = 0; axis < 2; ++axis) {
    const auto first = static_cast<long>(std::ceil((b[axis] - radius) * 10));
    const auto last = static_cast<long>(std::floor((b[axis] + radius) * 10));
    for (long k = first; k <= last; ++k) {
      if (k % 10 == 0) continue;  // a 1 m line
      const double offset = 0.1 * k - b[axis];
      const double half_chord = std::sqrt(std::max(radius * radius - offset * offset, 0.0));
      Eigen::Vector3d p0(0, 0, 0), p1(0, 0, 0);
      p0[axis] = p1[axis] = 0.1 * k;
      p0[1 - axis] = b[1 - axis] - half_chord;
      p1[1 - axis] = b[1 - axis] + half_chord;
      minor_grid.segment(p0, p1, kMinorWidth, palette::kGridMinor, 1.0f, 1.0f);
    }
  }

  // 1 m lines, then the world axes over them
  for (const bool axes : {false, true}) {
    for (int axis = 0; axis < 2; ++axis) {
      const auto first = static_cast<long>(std::ceil(t[axis] - reach));
      const auto last = static_cast<long>(std::floor(t[axis] + reach));
      for (long k = first; k <= last; ++k) {
        if ((k == 0) != axes) continue;
        Eigen::Vector3d p0(0, 0, 0), p1(0, 0, 0);
        p0[axis] = p1[axis] = static_cast<double>(k);
        p0[1 - axis] = t[1 - axis] - reach;
        p1[1 - axis] = t[1 - axis] + reach;
        // the line x = 0 is the world y axis (green), y = 0 the x axis (red)
        const palette::Rgb colour = !axes       ? palette::kGridMajor
                                    : axis == 0 ? palette::kWorldAxisY
                                                : palette::kWorldAxisX;
        grid.segment(p0, p1, axes ? kAxisWidth : kMajorWidth, colour, 1.0f, 1.0f);
      }
    }
  }
}

// the sky: rows from the horizon up to the top of the frame, coloured by their elevation
void build_sky(const CameraMatrices& camera, const CameraView& view, int height,
               std::vector<FlatVertex>& sky) {
  if (camera.orthographic) return;
  Eigen::Vector3d ahead = camera.target - camera.eye;
  ahead.z() = 0;
  if (ahead.norm() < 1e-9) return;  // straight down
  const Eigen::Vector4d horizon = camera.view_proj * Eigen::Vector4d(ahead.x(), ahead.y(), 0, 0);
  if (!(horizon.w() > 0)) return;
  // a few pixels below the horizon too, under the last fog ring's sub-pixel gap
  const double y_horizon = horizon.y() / horizon.w() - 6.0 / height;
  if (y_horizon >= 1.0) return;
  const double pitch = clamped_pitch(view.pitch);
  const double tan_half = std::tan(view.fov_y / 2);
  const auto row = [&](int k, float x) -> FlatVertex {
    const double y = y_horizon + (1.0 - y_horizon) * k / kSkyRows;
    // the frame's NDC y back to the framed region's, where the frustum is symmetric
    const double v = (y - camera.ndc_offset.y()) / camera.ndc_scale.y();
    const double elevation = std::atan(v * tan_half) - pitch;
    const palette::Rgb c =
        mix(palette::kHorizon, palette::kZenith, smoothstep(0.0, 0.55, elevation));
    return {{x, static_cast<float>(y), 0.0f}, {c.r, c.g, c.b, 1.0f}};
  };
  for (int k = 0; k < kSkyRows; ++k) {
    const FlatVertex bl = row(k, -1), br = row(k, 1), tl = row(k + 1, -1), tr = row(k + 1, 1);
    sky.insert(sky.end(), {bl, br, tr, bl, tr, tl});
  }
}

// fog: rings about the target from the fog's start, opacity rising as a smoothstep, out to a
// ring so far that it ends within a pixel of the horizon
void build_fog(const CameraMatrices& camera, const CameraView& view, FlatMesh& fog) {
  if (camera.orthographic) return;
  const FogRange range = fog_range(view);
  const Eigen::Vector2d c = camera.target.head<2>();
  std::vector<double> radii, alphas;
  for (int j = 0; j <= kFogRings; ++j) {
    radii.push_back(range.start + (range.end - range.start) * j / kFogRings);
    alphas.push_back(smoothstep(0.0, 1.0, static_cast<double>(j) / kFogRings));
  }
  radii.push_back(kHorizonRadius);
  alphas.push_back(1.0);
  for (std::size_t j = 0; j + 1 < radii.size(); ++j) {
    for (int k = 0; k < kFogSectors; ++k) {
      const double a0 = kTwoPi * k / kFogSectors, a1 = kTwoPi * (k + 1) / kFogSectors;
      const auto at = [&](double r, double a) {
        return Eigen::Vector3d(c.x() + r * std::cos(a), c.y() + r * std::sin(a), 0.0);
      };
      const auto inner = static_cast<float>(alphas[j]), outer = static_cast<float>(alphas[j + 1]);
      fog.triangle(at(radii[j], a0), at(radii[j + 1], a0), at(radii[j + 1], a1), palette::kHorizon,
                   inner, outer, outer);
      fog.triangle(at(radii[j], a0), at(radii[j + 1], a1), at(radii[j], a1), palette::kHorizon,
                   inner, outer, inner);
    }
  }
}

}  // namespace

FogRange fog_range(const CameraView& view) {
  return {6.0 + 2.0 * view.distance, 16.0 + 5.0 * view.distance};
}

void build_backdrop(const CameraMatrices& camera, const CameraView& view, const Pose2& base_pose,
                    int width, int height, Backdrop& backdrop) {
  backdrop.clear();
  backdrop.fade_centre = camera.target.head<2>();
  backdrop.fade_start = backdrop.fade_end = 0.0;
  if (!camera.orthographic) {
    // 1 m lines across the view at distance d from an eye at height H are about H f / d² pixels
    // apart (f: the focal length in pixels): fade them from where that is 10 px to 5 px
    const double eye_height = std::max(camera.eye.z(), 0.05);
    const double focal = height / (2 * std::tan(view.fov_y / 2));
    const FogRange fog = fog_range(view);
    backdrop.fade_start = std::min(std::sqrt(eye_height * focal / 10.0), fog.start);
    backdrop.fade_end = std::min(std::sqrt(eye_height * focal / 5.0), fog.end);
    backdrop.fade_end = std::max(backdrop.fade_end, backdrop.fade_start + 1.0);
  }
  build_sky(camera, view, height, backdrop.sky);
  backdrop.minor_fade_centre = base_pose.head<2>();
  build_grid(camera, view, base_pose, width, height, backdrop.minor_grid, backdrop.grid);
  build_fog(camera, view, backdrop.fog);
}

}  // namespace omnicaster
