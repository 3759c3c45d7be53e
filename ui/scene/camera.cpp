#include "ui/scene/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace omnicaster {

namespace {

constexpr double kMaxPitch = std::numbers::pi / 2 - 0.002;

// the eye of an orbit camera about `target`: azimuth `yaw` CCW from world +x, elevation `pitch`
Eigen::Vector3d orbit_eye(const Eigen::Vector3d& target, double yaw, double pitch,
                          double distance) {
  return target + distance * Eigen::Vector3d(std::cos(pitch) * std::cos(yaw),
                                             std::cos(pitch) * std::sin(yaw), std::sin(pitch));
}

void check_camera(const CameraView& view, const Pose2& base_pose, int width, int height) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument("camera: bad image size " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (!base_pose.allFinite()) throw std::invalid_argument("camera: the base pose is not finite");
  if (!std::isfinite(view.yaw) || !std::isfinite(view.pitch) || !view.target.allFinite()) {
    throw std::invalid_argument("camera: yaw, pitch or target is not finite");
  }
  if (!(view.distance > 0.0) || !std::isfinite(view.distance)) {
    throw std::invalid_argument("camera: distance must be positive, got " +
                                std::to_string(view.distance));
  }
  if (!(view.fov_y > 0.0 && view.fov_y < std::numbers::pi)) {
    throw std::invalid_argument("camera: fov_y must be in (0, pi), got " +
                                std::to_string(view.fov_y));
  }
}

}  // namespace

double clamped_pitch(double pitch) {
  return std::clamp(pitch, 0.0, kMaxPitch);
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  // eye-space axes in world: x right, y up, z backwards (the eye looks down −z)
  const Eigen::Vector3d back = (eye - target).normalized();
  const Eigen::Vector3d right = up.cross(back).normalized();
  const Eigen::Vector3d true_up = back.cross(right);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = right.transpose();
  m.block<1, 3>(1, 0) = true_up.transpose();
  m.block<1, 3>(2, 0) = back.transpose();
  m(0, 3) = -right.dot(eye);
  m(1, 3) = -true_up.dot(eye);
  m(2, 3) = -back.dot(eye);
  return m;
}

Eigen::Matrix4d perspective(double fov_y, double aspect, double near_plane, double far_plane) {
  const double f = 1.0 / std::tan(fov_y / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  m(2, 3) = 2 * far_plane * near_plane / (near_plane - far_plane);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d orthographic(double half_width, double half_height, double near_plane,
                             double far_plane) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.0 / half_width;
  m(1, 1) = 1.0 / half_height;
  m(2, 2) = -2.0 / (far_plane - near_plane);
  m(2, 3) = -(far_plane + near_plane) / (far_plane - near_plane);
  return m;
}

ViewRegion framed_region(const ViewRegion& region, int width, int height) {
  const double w = width, h = height;
  const double x0 = std::clamp(region.x, 0.0, w), y0 = std::clamp(region.y, 0.0, h);
  const double x1 = std::clamp(region.x + region.w, 0.0, w);
  const double y1 = std::clamp(region.y + region.h, 0.0, h);
  if (region.empty() || !(x1 - x0 >= 16.0) || !(y1 - y0 >= 16.0)) return {0, 0, w, h};
  return {x0, y0, x1 - x0, y1 - y0};
}

CameraMatrices camera_matrices(const CameraView& view, const Pose2& base_pose, int width,
                               int height, const ViewRegion& requested) {
  check_camera(view, base_pose, width, height);
  const ViewRegion region = framed_region(requested, width, height);
  const double aspect = region.w / region.h;
  const Eigen::Vector3d base(base_pose.x(), base_pose.y(), 0.0);
  CameraMatrices c;
  c.orthographic = view.mode == CameraMode::top;
  if (c.orthographic) {
    // straight down from well above everything the scene draws; screen up = world +y
    c.target = base;
    const double height_above = std::max(view.distance, 4.0);
    c.eye = base + Eigen::Vector3d(0, 0, height_above);
    c.near_plane = 0.05;
    c.far_plane = height_above + 1.0;
    c.view = look_at(c.eye, c.target, Eigen::Vector3d::UnitY());
    const double half_height = view.distance * std::tan(view.fov_y / 2);
    c.projection = orthographic(half_height * aspect, half_height, c.near_plane, c.far_plane);
  } else {
    // orbit: follow turns with the base heading, fixed keeps its own target and world azimuth
    const bool follow = view.mode == CameraMode::follow;
    c.target = follow ? base : view.target;
    const double yaw = follow ? base_pose.z() + view.yaw : view.yaw;
    c.eye = orbit_eye(c.target, yaw, clamped_pitch(view.pitch), view.distance);
    c.near_plane = std::clamp(0.02 * view.distance, 0.01, 0.5);
    c.far_plane = std::max(120.0, 40.0 * view.distance);
    c.view = look_at(c.eye, c.target, Eigen::Vector3d::UnitZ());
    c.projection = perspective(view.fov_y, aspect, c.near_plane, c.far_plane);
  }
  // the region's normalised device coordinates [−1, 1]² into the frame's, applied in clip space
  // (x_ndc → a x_ndc + b, so x_clip → a x_clip + b w_clip): pixels y down, NDC y up
  Eigen::Matrix4d to_frame = Eigen::Matrix4d::Identity();
  to_frame(0, 0) = region.w / width;
  to_frame(0, 3) = (2.0 * region.x + region.w) / width - 1.0;
  to_frame(1, 1) = region.h / height;
  to_frame(1, 3) = 1.0 - (2.0 * region.y + region.h) / height;
  c.projection = to_frame * c.projection;
  c.ndc_scale = {to_frame(0, 0), to_frame(1, 1)};
  c.ndc_offset = {to_frame(0, 3), to_frame(1, 3)};
  c.view_proj = c.projection * c.view;
  return c;
}

Eigen::Vector2d project_to_pixel(const Eigen::Matrix4d& view_proj, const Eigen::Vector3d& world,
                                 int width, int height) {
  const Eigen::Vector4d clip = view_proj * world.homogeneous();
  if (!(clip.w() > 0.0)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  const double x_ndc = clip.x() / clip.w();
  const double y_ndc = clip.y() / clip.w();
  return {(x_ndc + 1.0) * 0.5 * width, (1.0 - y_ndc) * 0.5 * height};
}

std::optional<Eigen::Vector2d> floor_point(const Eigen::Matrix4d& view_proj,
                                           const Eigen::Vector2d& pixel, int width, int height) {
  const Eigen::Matrix4d to_world = view_proj.inverse();
  const double x_ndc = 2.0 * pixel.x() / width - 1.0, y_ndc = 1.0 - 2.0 * pixel.y() / height;
  const auto unproject = [&](double z_ndc) {
    const Eigen::Vector4d p = to_world * Eigen::Vector4d(x_ndc, y_ndc, z_ndc, 1.0);
    return Eigen::Vector3d(p.head<3>() / p.w());
  };
  const Eigen::Vector3d near = unproject(-1.0), far = unproject(1.0);
  const double dz = far.z() - near.z();
  if (!(std::abs(dz) > 1e-12)) return std::nullopt;
  const double f = -near.z() / dz;  // along the ray from the near plane
  if (!(f >= 0.0)) return std::nullopt;
  const Eigen::Vector3d hit = near + f * (far - near);
  if (!hit.allFinite()) return std::nullopt;
  return hit.head<2>().eval();
}

}  // namespace omnicaster
