#include "app/export/mjcf_export.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "app/export/export_layout.hpp"
#include "core/base/number_text.hpp"
#include "core/control/joint_servo.hpp"
#include "core/dynamics/mass_distribution.hpp"

namespace omnicaster {

namespace {

using V3 = Eigen::Vector3d;
using Q = Eigen::Quaterniond;

std::string attr(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + value + "\"";
}
std::string attr(const char* name, double value) {
  return attr(name, number_text_exact(value));
}
std::string pair_text(double lo, double hi) {
  return number_text_exact(lo) + " " + number_text_exact(hi);
}
std::string quat_text(const Q& q) {
  return number_text_exact(q.w()) + " " + number_text_exact(q.x()) + " " +
         number_text_exact(q.y()) + " " + number_text_exact(q.z());
}
Q about(const V3& axis, double angle) {
  return Q(Eigen::AngleAxisd(angle, axis));
}

void inertial(std::ostream& out, const std::string& indent, double mass, const V3& com,
              const V3& diagonal) {
  out << indent << "<inertial" << attr("pos", vector_text(com)) << attr("mass", mass)
      << attr("diaginertia", vector_text(diagonal)) << "/>\n";
}

// a visual-only geom: no contacts, no mass (the compiler takes inertias from <inertial>)
std::string visual(const char* type, const std::string& size, const V3& pos, const Q& quat) {
  return std::string("<geom") + attr("type", type) + attr("size", size) +
         attr("pos", vector_text(pos)) + attr("quat", quat_text(quat)) +
         " contype=\"0\" conaffinity=\"0\" group=\"1\" rgba=\"0.6 0.6 0.65 1\"/>";
}

// a static solid of the world: touches the wheels only
void solid(std::ostream& out, const std::string& name, const char* type, const std::string& size,
           const V3& pos, const Q& quat, double friction) {
  out << "    <geom" << attr("name", name) << attr("type", type) << attr("size", size)
      << attr("pos", vector_text(pos)) << attr("quat", quat_text(quat))
      << attr("friction", number_text_exact(friction) + " 0 0")
      << " contype=\"0\" conaffinity=\"1\" condim=\"3\"/>\n";
}

// as sim/world_builder.cpp: a box whose top face (length × width) is centred at `top_centre`
// (obstacle frame), tilted by `slope` about local y, `depth` thick below it
void slab(std::ostream& out, const std::string& name, const Obstacle& o, const V3& top_centre,
          double length, double slope, double depth, double friction) {
  const Q yaw = about(V3::UnitZ(), o.yaw);
  const Q tilt = about(V3::UnitY(), -slope);
  const V3 centre_local = top_centre + tilt * V3(0, 0, -0.5 * depth);
  const V3 centre = yaw * centre_local + V3(o.position.x(), o.position.y(), 0);
  solid(out, name, "box", vector_text(V3(0.5 * length, 0.5 * o.width, 0.5 * depth)), centre,
        yaw * tilt, friction);
}

void obstacle(std::ostream& out, const Obstacle& o, std::size_t k, double friction) {
  const std::string name = "obstacle_" + std::to_string(k);
  const Q yaw = about(V3::UnitZ(), o.yaw);
  const V3 origin(o.position.x(), o.position.y(), 0);
  switch (o.kind) {
    case ObstacleKind::step:
      solid(out, name, "box", vector_text(V3(0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * o.height)),
            origin + V3(0, 0, 0.5 * o.height), yaw, friction);
      break;
    case ObstacleKind::ramp: {
      const double slope = std::atan2(o.height, o.length);
      const double slant = std::hypot(o.length, o.height);
      const double mid = 0.5 * o.top + 0.5 * o.length;
      slab(out, name + "_up", o, V3(-mid, 0, 0.5 * o.height), slant, slope, o.height, friction);
      slab(out, name + "_down", o, V3(mid, 0, 0.5 * o.height), slant, -slope, o.height, friction);
      if (o.top > 0)
        slab(out, name + "_top", o, V3(0, 0, o.height), o.top, 0.0, o.height, friction);
      break;
    }
    case ObstacleKind::bump:
      // MuJoCo's cylinder runs along its z: turned onto the obstacle's y
      solid(out, name, "cylinder", pair_text(o.radius, 0.5 * o.length), origin,
            yaw * about(V3::UnitX(), 0.5 * std::numbers::pi), friction);
      break;
    case ObstacleKind::patch:
      out << "    <!-- " << name << ": a patch of friction " << number_text(o.friction)
          << " has no geometry and is left out -->\n";
      break;
  }
}

// the motor's rotor on a joint, G² J (none without a motor)
std::string armature(double inertia) {
  return inertia > 0.0 ? attr("armature", inertia) : std::string();
}

void header(std::ostream& out, const ExportLayout& l, const World& world) {
  out << "<!--\n  " << xml_comment_text(l.robot) << " in the world '"
      << xml_comment_text(world.name)
      << "': exported by omnicaster (README.md, Export) for MuJoCo 2.2 from the model its\n"
         "  Bullet vehicle is built from (sim/vehicle_masses, sim/vehicle_builder.cpp).\n\n"
         "  Contains: a free-floating chassis (the module shares m2 and the chassis extra, one\n"
         "  rigid body; its frame is {B} at the wheel centres' height at rest: x forward, y left,\n"
         "  z up) and per module i (from 0) the strut, fork and wheel bodies with the Bullet\n"
         "  bodies' masses and inertias (total "
      << number_text(l.masses.total_mass)
      << " kg). Joints: suspension_i, a slide along +z\n"
         "  at the steer axis, its position the spring's compression from its free length (ref,\n"
         "  the rest position, is the mean sag; stiffness and damping are the robot's spring);\n"
         "  steer_i, a hinge about +z, angle phi_i from the outward radial; wheel_i, a hinge "
         "about\n"
         "  the axle, angle rho_i, positive rho rolling the wheel forward along its heading. A\n"
         "  joint state means what it means in omnicaster and in its URDF. A joint with a motor\n"
         "  carries its rotor reflected through the gear, G^2 J, as its armature. Each wheel "
         "touches the\n"
         "  floor as a sphere of radius r (as in Bullet); the floor and every solid obstacle have\n"
         "  the ground's friction (condim 3: sliding friction only).\n"
         "  Actuators: a velocity actuator per joint, in the order wheel_0, steer_0, wheel_1, ...\n"
         "  (ctrl: the rate within [limits], force within the torque limit), then a motor per "
         "joint\n"
         "  in the same order (ctrl: the torque). For torque control, set the velocity actuators'\n"
         "  kv (gainprm[0] and -biasprm[2]) to 0. Sensors: jointpos and jointvel of every joint.\n"
         "  Options: Euler at the robot's physics step; elliptic friction cones, 10 noslip\n"
         "  iterations and contacts with a time constant of two steps (solref), so that MuJoCo\n"
         "  tracks as omnicaster's Bullet vehicle does. With MuJoCo's defaults (pyramidal cones,\n"
         "  no noslip, solref 0.02 1) the wheels creep: 35 times the Bullet twist error on the\n"
         "  figure-8. The velocity actuators' kv is the joint's loaded inertia over two steps.\n"
         "  Left out: rolling resistance, the patches of other friction, the controllers and the\n"
         "  encoders. Cylinders are visuals only (group 1).\n-->\n";
}

void module(std::ostream& out, const ExportLayout& l, int i) {
  const VehicleMasses& m = l.masses;
  const ExportModule& e = l.modules[static_cast<std::size_t>(i)];
  const double r = e.wheel_radius;
  const V3 zero = V3::Zero();
  const Q identity = Q::Identity();
  std::string in = "      ";
  if (l.suspension) {
    out << in << "<body" << attr("name", module_name("suspension", i))
        << attr("pos", vector_text(e.steer_joint)) << ">\n";
    in += "  ";
    out << in << "<joint" << attr("name", module_name("suspension", i))
        << " type=\"slide\" axis=\"0 0 1\"" << attr("ref", l.spring.sag) << " limited=\"true\""
        << attr("range", pair_text(l.spring.sag - l.spring.travel, l.spring.sag + l.spring.travel))
        << attr("stiffness", l.spring.stiffness) << attr("springref", 0.0)
        << attr("damping", l.spring.damping) << "/>\n";
    inertial(out, in, m.strut_mass, zero, m.strut_inertia);
    out << in << visual("cylinder", pair_text(0.15 * r, 0.5 * r), V3(0, 0, 0.5 * r), identity)
        << "\n";
  }
  const V3 steer_at = l.suspension ? zero : e.steer_joint;
  out << in << "<body" << attr("name", module_name("steer", i))
      << attr("pos", vector_text(steer_at)) << attr("quat", quat_text(about(V3::UnitZ(), e.beta)))
      << ">\n";
  in += "  ";
  out << in << "<joint" << attr("name", module_name("steer", i))
      << " type=\"hinge\" axis=\"0 0 1\" limited=\"false\"" << armature(l.steer_armature) << "/>\n";
  inertial(out, in, m.fork_mass, zero, m.fork_inertia);
  out << in
      << visual("cylinder", pair_text(0.1 * r, 0.5 * e.caster_offset + 0.1 * r),
                V3(-0.5 * e.caster_offset, 0, 0.5 * r), about(V3::UnitY(), 0.5 * std::numbers::pi))
      << "\n";
  out << in << "<body" << attr("name", module_name("wheel", i))
      << attr("pos", vector_text(V3(-e.caster_offset, 0, 0))) << ">\n";
  const std::string wheel_in = in + "  ";
  out << wheel_in << "<joint" << attr("name", module_name("wheel", i))
      << " type=\"hinge\" axis=\"0 1 0\" limited=\"false\"" << armature(l.drive_armature) << "/>\n";
  inertial(out, wheel_in, m.wheel_mass, zero, m.wheel_inertia);
  // the wheel's own friction is 0: MuJoCo takes the larger of the two geoms', the floor's
  out << wheel_in << "<geom" << attr("name", module_name("wheel", i)) << " type=\"sphere\""
      << attr("size", r)
      << " friction=\"0 0 0\" contype=\"1\" conaffinity=\"0\" condim=\"3\" rgba=\"0.2 0.2 0.2 "
         "1\"/>\n";
  out << wheel_in
      << visual("cylinder", pair_text(r, 0.5 * wheel_visual_width(l)), zero,
                about(V3::UnitX(), 0.5 * std::numbers::pi))
      << "\n";
  out << in << "</body>\n";
  in.resize(in.size() - 2);
  out << in << "</body>\n";
  if (l.suspension) {
    in.resize(in.size() - 2);
    out << in << "</body>\n";
  }
}

void actuators(std::ostream& out, const ExportLayout& l, const RobotParams& params,
               double timestep) {
  const double kv_drive = drive_velocity_gain(params, timestep);
  const double kv_steer = steer_velocity_gain(params, timestep);
  const Limits& lim = l.limits;
  out << "  <actuator>\n";
  for (int i = 0; i < l.count; ++i) {
    for (const bool drive : {true, false}) {
      const std::string joint = module_name(drive ? "wheel" : "steer", i);
      const double rate = drive ? lim.drive_rate : lim.steer_rate;
      const double torque = drive ? lim.drive_torque : lim.steer_torque;
      out << "    <velocity" << attr("name", joint + "_velocity") << attr("joint", joint)
          << attr("kv", drive ? kv_drive : kv_steer) << " ctrllimited=\"true\""
          << attr("ctrlrange", pair_text(-rate, rate)) << " forcelimited=\"true\""
          << attr("forcerange", pair_text(-torque, torque)) << "/>\n";
    }
  }
  for (int i = 0; i < l.count; ++i) {
    for (const bool drive : {true, false}) {
      const std::string joint = module_name(drive ? "wheel" : "steer", i);
      const double torque = drive ? lim.drive_torque : lim.steer_torque;
      out << "    <motor" << attr("name", joint + "_motor") << attr("joint", joint)
          << " gear=\"1\" ctrllimited=\"true\"" << attr("ctrlrange", pair_text(-torque, torque))
          << "/>\n";
    }
  }
  out << "  </actuator>\n";
}

void sensors(std::ostream& out, const ExportLayout& l) {
  out << "  <sensor>\n";
  for (int i = 0; i < l.count; ++i) {
    for (const char* role : {"suspension", "steer", "wheel"}) {
      if (!l.suspension && std::string(role) == "suspension") continue;
      const std::string joint = module_name(role, i);
      out << "    <jointpos" << attr("name", joint + "_pos") << attr("joint", joint) << "/>\n"
          << "    <jointvel" << attr("name", joint + "_vel") << attr("joint", joint) << "/>\n";
    }
  }
  out << "  </sensor>\n";
}

}  // namespace

double drive_velocity_gain(const RobotParams& params, double timestep) {
  // the load each wheel moves, its rotor included (core/control/joint_servo.hpp)
  return loaded_joint_inertia(params, drive_index(0), true) / (kVelocitySteps * timestep);
}

double steer_velocity_gain(const RobotParams& params, double timestep) {
  return loaded_joint_inertia(params, steer_index(0), true) / (kVelocitySteps * timestep);
}

std::string mjcf_text(const RobotParams& params, const World& world, const MjcfOptions& options) {
  const ExportLayout l = export_layout(params);
  std::ostringstream out;
  header(out, l, world);
  out << "<mujoco" << attr("model", xml_attribute_text(l.robot)) << ">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "  <option" << attr("timestep", options.timestep)
      << attr("gravity", vector_text(V3(0, 0, -kGravity))) << " integrator=\"Euler\""
      << " cone=\"elliptic\"" << attr("noslip_iterations", std::to_string(kNoslipIterations))
      << "/>\n  <default>\n    <geom"
      << attr("solref", pair_text(kContactSteps * options.timestep, 1.0)) << "/>\n  </default>\n"
      << "  <worldbody>\n";
  const double mu = world.ground.friction;
  solid(out, "floor", "plane", "0 0 1", V3::Zero(), Q::Identity(), mu);
  for (std::size_t k = 0; k < world.obstacles.size(); ++k) obstacle(out, world.obstacles[k], k, mu);
  out << "    <body name=\"chassis\"" << attr("pos", vector_text(V3(0, 0, l.wheel_radius)))
      << ">\n      <freejoint name=\"chassis\"/>\n";
  inertial(out, "      ", l.masses.base_mass, l.chassis_com, l.masses.base_inertia);
  out << "      "
      << visual("cylinder", pair_text(l.base_radius, 0.125 * l.wheel_radius),
                V3(0, 0, 0.5 * l.wheel_radius), Q::Identity())
      << "\n";
  for (int i = 0; i < l.count; ++i) module(out, l, i);
  out << "    </body>\n  </worldbody>\n";
  actuators(out, l, params, options.timestep);
  sensors(out, l);
  out << "</mujoco>\n";
  return out.str();
}

}  // namespace omnicaster
