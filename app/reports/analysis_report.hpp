// `analyze`'s report of one configuration (README.md, Analyze): kinematics, inertias, condition
// numbers, wheel loads, the torque laws for a wrench and the capacity sets, computed once and
// given as JSON (the command line's --json and the Python package) or as a readable table.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/reports/capacity_report.hpp"
#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// The physical range of an analysis's twist and wrench: far beyond any base, and far from where
// the numbers stop being numbers.
inline constexpr double kMaxAnalysisSpeed = 100.0;   // |vx|, |vy| [m/s], |w| [rad/s]
inline constexpr double kMaxAnalysisWrench = 1.0e6;  // |Fx|, |Fy| [N], |Mz| [N m]

// What to analyse. The names of the inputs for messages: the command line's options or the
// Python package's arguments.
struct AnalysisRequest {
  RobotParams params;
  ModuleVector steer;                           // φ_i [rad], one per module
  Twist twist{0.3, 0.0, 0.0};                   // in {B}
  bool twist_given = false;                     // the capacity sets at this twist, else at rest
  std::optional<Wrench> wrench;                 // FX, FY, MZ in {B}: also the torque laws
  std::optional<TensionVector> truss_tensions;  // with the wrench: a fourth, commanded, law
  std::string world = "flat";  // the floor's friction under each wheel, for the grip
  bool capacity = false;
};
struct AnalysisInputNames {
  std::string twist = "--twist";
  std::string wrench = "--wrench";
  std::string truss_tensions = "--truss-tensions";
  std::string world = "--world";
  std::string steer = "--steer-deg";
};

// One torque law's answer for a wrench (core/README.md, Internal forces).
struct Distribution {
  std::string name;
  JointVector joint_torques;
  ContactForces contact_forces;
  TensionVector truss_tensions;
  double internal_force = 0.0;
};

// Everything `analyze` reports.
struct Analysis {
  RobotParams params;
  ModuleVector steer;
  Twist twist;
  InverseJacobian inverse_jacobian;
  JointVector rates;
  std::optional<ForwardJacobian> forward_jacobian;
  TaskSpaceAnalysis task;
  Eigen::Vector3d center_of_mass;  // (x, y) in {B}, z above the ground
  ModuleVector wheel_loads;        // static, flat ground, the sprung model [N]
  std::optional<Wrench> wrench;
  std::vector<Distribution> distributions;  // min_torque, zero_internal, grip_balanced[, commanded]
  ModuleVector grip;                        // μ_i N_i at rest, the world's μ under each wheel [N]
  bool capacity_requested = false;
  std::optional<CapacityReport> capacity;  // where J_LPI is defined
  VirtualTruss truss;
  std::vector<std::string> warnings;
};

// @throws InputError naming the input (`names`) for a twist or wrench outside the physical range,
//   a non-finite number, tensions without a wrench or not 2N − 3 of them, a steer list of the
//   wrong length, or a world that does not load.
Analysis analyze(const AnalysisRequest& request, const AnalysisInputNames& names = {});

nlohmann::json analysis_json(const Analysis& analysis);
void print_analysis(std::ostream& out, const Analysis& analysis);

}  // namespace omnicaster
