#include "app/export/export_layout.hpp"

#include "app/files/toml_helpers.hpp"
#include "core/kinematics/module_kinematics.hpp"

namespace omnicaster {

ExportLayout export_layout(const RobotParams& params) {
  ExportLayout out;
  out.robot = params.name;
  out.count = params.geometry.count;
  out.wheel_radius = params.geometry.wheel_radius;
  out.caster_offset = params.geometry.caster_offset;
  out.base_radius = params.geometry.base_radius;
  out.suspension = params.suspension.enabled;
  out.spring = resolve_suspension(params);
  out.masses = vehicle_masses(params);
  const ModuleInertia inertia = resolve_module_inertia(params);
  out.drive_armature = inertia.drive_rotor_inertia;
  out.steer_armature = inertia.steer_rotor_inertia;
  out.limits = params.limits;
  // the Bullet chassis's centre of mass sits com_height above the floor; the frame is at r
  out.chassis_com = out.masses.base_com;
  out.chassis_com.z() -= out.wheel_radius;
  for (int i = 0; i < out.count; ++i) {
    const ModuleGeometry g = module_geometry(params, i);
    const Eigen::Vector2d s = steer_axis(g);
    out.modules.push_back({g.beta, Eigen::Vector3d(s.x(), s.y(), g.wheel_radius - out.wheel_radius),
                           g.wheel_radius, g.caster_offset});
  }
  return out;
}

std::string module_name(const char* role, int module) {
  return std::string(role) + "_" + std::to_string(module);
}

std::string xml_attribute_text(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string xml_comment_text(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += c;
  }
  return out;
}

std::string number_text_exact(double value) {
  return value == 0.0 ? "0" : toml_helpers::exact_text(value);  // −0 written as 0
}

std::string vector_text(const Eigen::Vector3d& v) {
  return number_text_exact(v.x()) + " " + number_text_exact(v.y()) + " " + number_text_exact(v.z());
}

double wheel_visual_width(const ExportLayout& layout) {
  return 0.5 * layout.wheel_radius;
}

}  // namespace omnicaster
