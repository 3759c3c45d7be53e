#include "app/export/urdf_export.hpp"

#include <numbers>
#include <sstream>

#include "app/export/export_layout.hpp"
#include "core/base/number_text.hpp"

namespace omnicaster {

namespace {

using V3 = Eigen::Vector3d;

std::string attr(const char* name, double value) {
  return std::string(" ") + name + "=\"" + number_text_exact(value) + "\"";
}

void inertial(std::ostream& out, double mass, const V3& com, const V3& diagonal) {
  out << "    <inertial>\n      <origin xyz=\"" << vector_text(com) << "\" rpy=\"0 0 0\"/>\n"
      << "      <mass" << attr("value", mass) << "/>\n      <inertia" << attr("ixx", diagonal.x())
      << " ixy=\"0\" ixz=\"0\"" << attr("iyy", diagonal.y()) << " iyz=\"0\""
      << attr("izz", diagonal.z()) << "/>\n    </inertial>\n";
}

void cylinder_visual(std::ostream& out, const V3& at, const V3& rpy, double radius, double length) {
  out << "    <visual>\n      <origin xyz=\"" << vector_text(at) << "\" rpy=\"" << vector_text(rpy)
      << "\"/>\n      <geometry><cylinder" << attr("radius", radius) << attr("length", length)
      << "/></geometry>\n    </visual>\n";
}

void joint(std::ostream& out, const std::string& name, const char* type, const std::string& parent,
           const V3& xyz, const V3& rpy, const V3& axis) {
  out << "  <joint name=\"" << name << "\" type=\"" << type << "\">\n    <parent link=\"" << parent
      << "\"/>\n    <child link=\"" << name << "\"/>\n    <origin xyz=\"" << vector_text(xyz)
      << "\" rpy=\"" << vector_text(rpy) << "\"/>\n    <axis xyz=\"" << vector_text(axis)
      << "\"/>\n";
}

void header(std::ostream& out, const ExportLayout& l) {
  const VehicleMasses& m = l.masses;
  out << "<?xml version=\"1.0\"?>\n<!--\n  " << xml_comment_text(l.robot)
      << ": exported by omnicaster (README.md, Export) from the model its Bullet vehicle is built\n"
         "  from (sim/vehicle_masses, sim/vehicle_builder.cpp).\n\n"
         "  Contains: the chassis (the module shares m2 and the chassis extra, one rigid body),\n"
         "  and per module i (from 0) the strut (the suspension's moving part), the fork and the\n"
         "  wheel, with the Bullet bodies' masses and inertias; total mass "
      << number_text(m.total_mass)
      << " kg.\n"
         "  Frames: the chassis frame is {B} at the wheel centres' height at rest (x forward, y\n"
         "  left, z up). suspension_i is prismatic along +z at the steer axis S_i, its position "
         "the\n"
         "  spring's compression from its free length (";
  if (l.suspension) {
    out << "at rest " << number_text(l.spring.sag) << " m, stops at ";
    out << number_text(l.spring.sag - l.spring.travel) << " and "
        << number_text(l.spring.sag + l.spring.travel) << " m";
  } else {
    out << "this robot has no suspension: no suspension joints";
  }
  out << ");\n"
         "  steer_i is continuous about +z, angle phi_i from the outward radial; wheel_i is\n"
         "  continuous about the axle, angle rho_i, positive rho rolling the wheel forward along\n"
         "  its heading. The joint states mean what they mean in omnicaster and in its MJCF.\n";
  if (l.suspension) {
    out << "  Suspension: stiffness " << number_text(l.spring.stiffness)
        << " N/m per module (URDF has no tag for a spring: it is only here), damping "
        << number_text(l.spring.damping) << " N s/m (the dynamics tag).\n";
  }
  out << "  Limits: effort and velocity of steer and wheel joints from the robot's [limits]; the\n"
         "  suspension is passive (its effort is the spring's force at the upper stop).\n"
         "  Left out: the floor, its friction and rolling resistance, the controllers, the\n"
         "  encoders, and the wheel's width (the physics touches the floor with a sphere of "
         "radius\n"
         "  r, the collision here; the cylinder is only a visual).\n-->\n";
}

void module(std::ostream& out, const ExportLayout& l, int i) {
  const VehicleMasses& m = l.masses;
  const ExportModule& e = l.modules[static_cast<std::size_t>(i)];
  const double r = e.wheel_radius;
  const V3 zero = V3::Zero();
  const V3 z(0, 0, 1);
  std::string parent = "chassis";
  V3 steer_at = e.steer_joint;
  if (l.suspension) {
    const std::string name = module_name("suspension", i);
    out << "  <link name=\"" << name << "\">\n";
    inertial(out, m.strut_mass, zero, m.strut_inertia);
    cylinder_visual(out, V3(0, 0, 0.5 * r), zero, 0.15 * r, r);
    out << "  </link>\n";
    // at q = 0 (free length) the strut is sag below its place at rest
    joint(out, name, "prismatic", "chassis", e.steer_joint - V3(0, 0, l.spring.sag), zero, z);
    out << "    <limit" << attr("lower", l.spring.sag - l.spring.travel)
        << attr("upper", l.spring.sag + l.spring.travel)
        << attr("effort", l.spring.stiffness * (l.spring.sag + l.spring.travel))
        << attr("velocity", 10.0) << "/>\n    <dynamics" << attr("damping", l.spring.damping)
        << " friction=\"0\"/>\n  </joint>\n";
    parent = name;
    steer_at = zero;
  }
  const std::string steer = module_name("steer", i);
  out << "  <link name=\"" << steer << "\">\n";
  inertial(out, m.fork_mass, zero, m.fork_inertia);
  cylinder_visual(out, V3(-0.5 * e.caster_offset, 0, 0.5 * r), V3(0, 0.5 * std::numbers::pi, 0),
                  0.1 * r, e.caster_offset + 0.2 * r);
  out << "  </link>\n";
  joint(out, steer, "continuous", parent, steer_at, V3(0, 0, e.beta), z);
  out << "    <limit" << attr("effort", l.limits.steer_torque)
      << attr("velocity", l.limits.steer_rate) << "/>\n  </joint>\n";

  const std::string wheel = module_name("wheel", i);
  out << "  <link name=\"" << wheel << "\">\n";
  inertial(out, m.wheel_mass, zero, m.wheel_inertia);
  cylinder_visual(out, zero, V3(0.5 * std::numbers::pi, 0, 0), r, wheel_visual_width(l));
  out << "    <collision>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <geometry><sphere"
      << attr("radius", r) << "/></geometry>\n    </collision>\n  </link>\n";
  joint(out, wheel, "continuous", steer, V3(-e.caster_offset, 0, 0), zero, V3(0, 1, 0));
  out << "    <limit" << attr("effort", l.limits.drive_torque)
      << attr("velocity", l.limits.drive_rate) << "/>\n  </joint>\n";
}

}  // namespace

std::string urdf_text(const RobotParams& params) {
  const ExportLayout l = export_layout(params);
  std::ostringstream out;
  header(out, l);
  out << "<robot name=\"" << xml_attribute_text(l.robot) << "\">\n  <link name=\"chassis\">\n";
  inertial(out, l.masses.base_mass, l.chassis_com, l.masses.base_inertia);
  cylinder_visual(out, V3(0, 0, 0.5 * l.wheel_radius), V3::Zero(), l.base_radius,
                  0.25 * l.wheel_radius);
  out << "  </link>\n";
  for (int i = 0; i < l.count; ++i) module(out, l, i);
  out << "</robot>\n";
  return out.str();
}

}  // namespace omnicaster
