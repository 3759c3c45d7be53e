// What the URDF and MJCF exports share (README.md, Export): the Bullet vehicle's bodies and joints
// (sim/vehicle_builder.cpp) with their masses from sim/vehicle_masses, placed in the chassis frame
// {B}, and the names of links, joints, actuators and sensors.
//
// The chassis frame is {B} at the height of the wheel centres at rest (r above the floor): x
// forward, z up, the origin on the base centre's vertical. Per module i (from 0):
//   chassis ─ suspension_i: prismatic along +z at S_i, q = the spring's compression from its free
//             length (positive lifts the wheel towards the chassis; q = sag at rest)
//             └─ steer_i: revolute about +z, angle φ_i (0: rolling along the outward radial)
//                └─ wheel_i: revolute about the axle u⊥_i, angle ρ_i (ρ̇ > 0 rolls along +u_i)
// Without the suspension the steer joint hangs from the chassis at S_i.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/name_table.hpp"
#include "core/dynamics/suspension.hpp"
#include "core/model/robot_params.hpp"
#include "sim/vehicle_masses.hpp"

namespace omnicaster {

enum class ExportFormat { urdf, mjcf };
inline constexpr NameTable<ExportFormat, 2> kExportFormats{{{
    {ExportFormat::urdf, "urdf"},
    {ExportFormat::mjcf, "mjcf"},
}}};

struct ExportModule {
  double beta;  // β_i: the steer frame's yaw at φ = 0 (x along the radial)
  // the steer joint at rest in the chassis frame: (S_i, r_i − r) [m], at the wheel centre's height
  Eigen::Vector3d steer_joint;
  double wheel_radius;   // r_i [m] (the module as built; r without an override)
  double caster_offset;  // b_i [m]: the wheel centre is at −b_i along the steer frame's x
};

struct ExportLayout {
  std::string robot;
  int count;
  double wheel_radius;   // r [m]
  double caster_offset;  // b [m]: the wheel centre is at −b along the steer frame's x
  double base_radius;    // h [m]
  bool suspension;
  SuspensionSpring spring;  // k, c, travel, sag (used when `suspension`)
  VehicleMasses masses;     // exactly the Bullet model's bodies
  double drive_armature;    // the motors' rotors on their joints, G² J [kg m²] (0: none)
  double steer_armature;
  Eigen::Vector3d chassis_com;  // the chassis's centre of mass in the chassis frame [m]
  std::vector<ExportModule> modules;
  Limits limits;
};

ExportLayout export_layout(const RobotParams& params);

// "suspension_2", "steer_0", …: links, bodies and joints are named after the joint's role.
std::string module_name(const char* role, int module);

// Text for an XML attribute value (&, <, > and quotes escaped) and for inside an XML comment
// (no "--").
std::string xml_attribute_text(const std::string& text);
std::string xml_comment_text(const std::string& text);

// A number as the shortest text that reads back to the same double ("0.1", "1e-09"; exact_text
// of app/files with −0 as "0").
std::string number_text_exact(double value);
// Three numbers separated by spaces.
std::string vector_text(const Eigen::Vector3d& v);

// The width of the wheel's cylinder in the visuals (the physics has a sphere of radius r and no
// width) [m].
double wheel_visual_width(const ExportLayout& layout);

}  // namespace omnicaster
