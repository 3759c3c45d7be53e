#include "app/reports/analysis_report.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "app/files/input_error.hpp"
#include "app/files/world_file.hpp"
#include "app/reports/json_output.hpp"
#include "core/base/units.hpp"
#include "core/control/controllers.hpp"
#include "core/dynamics/mass_distribution.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/dynamics/wheel_loads.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "core/math/se2.hpp"
#include "core/model/motion_ranges.hpp"
#include "core/model/robot_ranges.hpp"
#include "core/model/world.hpp"
#include "core/planning/command_limits.hpp"

namespace omnicaster {

namespace {

// A number for the readable table; round-off residue (|v| < 1e-12) prints as 0.
std::string fixed(double v, int digits = 4) {
  if (std::abs(v) < 1e-12) v = 0.0;
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

// Each of the three numbers finite and within ±`bound`.
void check_bounded(const Eigen::Vector3d& v, const std::string& name, const std::string& what,
                   double bound, const std::string& range) {
  for (const double x : v) {
    if (!(std::abs(x) <= bound)) {
      std::ostringstream text;
      text << std::setprecision(17) << v[0] << ',' << v[1] << ',' << v[2];
      throw InputError(name, 0,
                       what + ": each must be within " + range + " (a physical range), got '" +
                           text.str() + "'");
    }
  }
}

Distribution distribution(const ContactForceMaps& maps, const std::string& name,
                          const JointVector& torques) {
  const ContactForces f = contact_forces(maps, torques);
  return {name, torques, f, truss_tensions(maps, f), internal_force_norm(maps, f)};
}

// The wrench's torques by each law; empty where the maps are (forward kinematics undefined).
void distribute(const AnalysisRequest& r, const AnalysisInputNames& names, Analysis& a) {
  if (!r.wrench) {
    if (r.truss_tensions) {
      throw InputError(names.truss_tensions, 0,
                       "needs " + names.wrench + " (the wrench they go with)");
    }
    return;
  }
  check_bounded(*r.wrench, names.wrench, "FX,FY,MZ", kMaxAnalysisWrench, "±1e6 N (N m for MZ)");
  a.wrench = *r.wrench;
  const int members = 2 * a.params.geometry.count - 3;
  if (r.truss_tensions) {
    if (r.truss_tensions->size() != members) {
      throw InputError(names.truss_tensions, 0,
                       "needs 2N - 3 = " + std::to_string(members) +
                           " tensions (one per truss member), got " +
                           std::to_string(r.truss_tensions->size()));
    }
    for (const double t : *r.truss_tensions) {
      const std::string problem = range_problem(t, robot_key_range("controller.truss_tensions"));
      if (!problem.empty()) throw InputError(names.truss_tensions, 0, "each " + problem);
    }
  }
  const auto maps = contact_force_maps(a.params, a.steer);
  if (!maps || !a.forward_jacobian) return;  // warned about with the forward kinematics
  a.truss = maps->truss;
  a.distributions.push_back(
      distribution(*maps, "min_torque", joint_torques(*a.forward_jacobian, *a.wrench)));
  a.distributions.push_back(distribution(
      *maps, "zero_internal", distribute_torques(*maps, *a.wrench, TensionVector::Zero(members))));
  a.distributions.push_back(distribution(
      *maps, "grip_balanced",
      distribute_torques_by_grip(*maps, *a.wrench, TensionVector::Zero(members), a.grip)));
  if (r.truss_tensions) {
    a.distributions.push_back(
        distribution(*maps, "commanded", distribute_torques(*maps, *a.wrench, *r.truss_tensions)));
  }
}

void print_matrix(std::ostream& out, const std::string& title, const Eigen::MatrixXd& m) {
  out << title << '\n';
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out << "  ";
    for (Eigen::Index j = 0; j < m.cols(); ++j) out << column(fixed(m(i, j), 5), 12);
    out << '\n';
  }
}

void print_distributions(std::ostream& out, const Analysis& a) {
  if (!a.wrench) return;
  const Wrench& w = *a.wrench;
  out << "\ntorques for the wrench (" << fixed(w[0]) << " N, " << fixed(w[1]) << " N, "
      << fixed(w[2]) << " N m) in {B}";
  if (a.distributions.empty()) {
    out << ": undefined (forward kinematics is)\n";
    return;
  }
  out << "; truss members";
  for (int k = 0; k < a.truss.count; ++k) {
    const TrussMember& m = a.truss.members[static_cast<std::size_t>(k)];
    out << " (" << m.from << "," << m.to << ")";
  }
  out << '\n';
  for (const Distribution& d : a.distributions) {
    out << "  " << d.name << ": internal force " << fixed(d.internal_force, 5) << " N\n"
        << "    drive, steer torque (N m):";
    for (int i = 0; i < a.params.geometry.count; ++i) {
      out << "  " << fixed(d.joint_torques[drive_index(i)]) << ", "
          << fixed(d.joint_torques[steer_index(i)]);
    }
    out << "\n    contact force fx, fy (N):";
    for (int i = 0; i < a.params.geometry.count; ++i) {
      out << "  " << fixed(d.contact_forces[2 * i], 5) << ", "
          << fixed(d.contact_forces[2 * i + 1], 5);
    }
    out << "\n    truss tensions (N):";
    for (int k = 0; k < d.truss_tensions.size(); ++k) out << ' ' << fixed(d.truss_tensions[k], 5);
    out << '\n';
  }
}

}  // namespace

Analysis analyze(const AnalysisRequest& r, const AnalysisInputNames& names) {
  Analysis a;
  a.params = r.params;
  if (r.steer.size() != a.params.geometry.count) {
    throw InputError(names.steer, 0,
                     "needs " + std::to_string(a.params.geometry.count) +
                         " angles (one per module), got " + std::to_string(r.steer.size()));
  }
  for (const double phi : r.steer) {
    if (const std::string problem = range_problem(rad_to_deg(phi), kSteerAngleRange);
        !problem.empty()) {
      throw InputError(names.steer, 0, "each angle " + problem);
    }
  }
  a.steer = r.steer;
  check_bounded(r.twist, names.twist, "vx,vy,w", kMaxAnalysisSpeed, "±100 m/s (rad/s for w)");
  a.twist = r.twist;
  a.inverse_jacobian = augmented_inverse_jacobian(a.params, a.steer);
  a.rates = a.inverse_jacobian * a.twist;
  a.forward_jacobian = left_pseudo_inverse(a.inverse_jacobian);
  a.task = analyze_task_space(a.params, a.steer);
  a.center_of_mass = mass_distribution(a.params, a.steer).center_of_mass;
  a.wheel_loads = wheel_loads(a.params, a.steer);
  // the base at the world's origin, heading along x: {B} is the world there
  const World world = load_world(r.world, {}, names.world, 0, "").world;
  a.grip = ModuleVector(a.params.geometry.count);
  ModuleVector friction(a.params.geometry.count);
  for (int i = 0; i < a.params.geometry.count; ++i) {
    const Eigen::Vector2d c = contact_point(module_geometry(a.params, i), a.steer[i]);
    friction[i] = friction_at(world, c);
    a.grip[i] = friction[i] * a.wheel_loads[i];
  }
  distribute(r, names, a);
  a.capacity_requested = r.capacity;
  if (r.capacity) {
    a.capacity = capacity_report(a.params, a.steer, r.twist_given ? a.twist : Twist::Zero(),
                                 friction, every_ten_degrees(), every_ten_degrees());
  }

  if (!a.forward_jacobian) {
    a.warnings.push_back("forward kinematics undefined: the contact points coincide (spread " +
                         fixed(contact_point_spread(a.params, a.steer), 3) +
                         " m), so a rotation about them moves no joint");
  }
  const Limits& l = a.params.limits;
  for (int i = 0; i < a.params.geometry.count; ++i) {
    const double drive = a.rates[drive_index(i)], steer = a.rates[steer_index(i)];
    if (std::abs(drive) > l.drive_rate) {
      a.warnings.push_back("module " + std::to_string(i) + " drive rate " + fixed(drive) +
                           " rad/s exceeds limits.drive_rate " + fixed(l.drive_rate));
    }
    if (std::abs(steer) > l.steer_rate) {
      a.warnings.push_back("module " + std::to_string(i) + " steer rate " + fixed(steer) +
                           " rad/s exceeds limits.steer_rate " + fixed(l.steer_rate));
    }
  }
  const double scale = saturate_twist(a.params, a.steer, a.twist).scale;
  if (scale < 1.0) {
    a.warnings.push_back("the twist is beyond the limits: the controller would scale it by " +
                         fixed(scale));
  }
  return a;
}

nlohmann::json analysis_json(const Analysis& a) {
  using nlohmann::json;
  json modules = json::array();
  for (int i = 0; i < a.params.geometry.count; ++i) {
    const ModuleGeometry g = module_geometry(a.params, i);
    const ModuleRates q = module_rates(g, a.steer[i], a.twist);
    modules.push_back({{"beta", g.beta},
                       {"steer", a.steer[i]},
                       {"heading", wrap_angle(heading(g, a.steer[i]))},
                       {"contact_point", json_vector(contact_point(g, a.steer[i]))},
                       {"drive_rate", q.drive_rate},
                       {"steer_rate", q.steer_rate},
                       {"twist_rate", q.twist_rate}});
  }
  const PlatformInertias& in = a.task.inertias;
  json out;
  out["modules"] = modules;
  out["inverse_jacobian"] = json_rows(a.inverse_jacobian);
  out["forward_jacobian"] = a.forward_jacobian ? json_rows(*a.forward_jacobian) : json(nullptr);
  out["forward_twist"] =
      a.forward_jacobian ? json_vector(Twist(*a.forward_jacobian * a.rates)) : json(nullptr);
  out["task_space_inertia"] = json_rows(in.task_space);
  out["kinetic_energy"] = kinetic_energy(in.task_space, a.twist);
  out["translational_inertia"] = {{"paper", json_rows(in.trans_paper)},
                                  {"locked", json_rows(in.trans_locked)},
                                  {"free", json_rows(in.trans_free)}};
  out["rotational_inertia"] = {{"paper", in.rot_paper}, {"locked", in.rot_locked}};
  out["condition_number"] = {{"inertia_paper", json_number(a.task.inertia_paper.condition)},
                             {"inertia_locked", json_number(a.task.inertia_locked.condition)},
                             {"inertia_free", json_number(a.task.inertia_free.condition)},
                             {"maneuverability", json_number(a.task.maneuverability.condition)}};
  out["maneuverability_axes"] = json_vector(a.task.maneuverability.semi_axes);
  out["center_of_mass"] = json_vector(a.center_of_mass);
  out["wheel_loads"] = json_vector(a.wheel_loads);
  if (a.wrench) {
    json laws = json::object();
    for (const Distribution& d : a.distributions) {
      json forces = json::array();
      for (int i = 0; i < a.params.geometry.count; ++i) {
        forces.push_back(json_vector(Eigen::Vector2d(d.contact_forces.segment<2>(2 * i))));
      }
      laws[d.name] = {{"joint_torques", json_vector(d.joint_torques)},
                      {"contact_forces", forces},
                      {"truss_tensions", json_vector(d.truss_tensions)},
                      {"internal_force", d.internal_force}};
    }
    json members = json::array();
    for (int k = 0; k < a.truss.count; ++k) {
      members.push_back({a.truss.members[static_cast<std::size_t>(k)].from,
                         a.truss.members[static_cast<std::size_t>(k)].to});
    }
    out["wrench"] = json_vector(*a.wrench);
    out["torque_distribution"] = a.distributions.empty() ? json(nullptr) : laws;
    out["truss_members"] = members;
  }
  if (a.capacity_requested)
    out["capacity"] = a.capacity ? capacity_json(*a.capacity) : json(nullptr);
  out["warnings"] = a.warnings;
  return out;
}

void print_analysis(std::ostream& out, const Analysis& a) {
  const Geometry& g = a.params.geometry;
  out << a.params.name << ": N = " << g.count << ", h = " << g.base_radius
      << " m, r = " << g.wheel_radius << " m, b = " << g.caster_offset << " m\n";
  out << "twist (vx, vy, w) = (" << a.twist[0] << " m/s, " << a.twist[1] << " m/s, " << a.twist[2]
      << " rad/s) in {B}\n\n";
  out << "module   beta_deg  steer_deg  heading_deg   contact_x   contact_y  drive_rate  "
         "steer_rate  twist_rate\n";
  for (int i = 0; i < g.count; ++i) {
    const ModuleGeometry mg = module_geometry(a.params, i);
    const ModuleRates q = module_rates(mg, a.steer[i], a.twist);
    const Eigen::Vector2d c = contact_point(mg, a.steer[i]);
    out << std::setw(6) << i << column(fixed(rad_to_deg(mg.beta)), 11)
        << column(fixed(rad_to_deg(a.steer[i])), 11)
        << column(fixed(rad_to_deg(wrap_angle(heading(mg, a.steer[i])))), 13)
        << column(fixed(c[0]), 12) << column(fixed(c[1]), 12) << column(fixed(q.drive_rate), 12)
        << column(fixed(q.steer_rate), 12) << column(fixed(q.twist_rate), 12) << '\n';
  }
  out << "  (rates in rad/s; contact points in m)\n\n";
  if (a.forward_jacobian) {
    const Twist fk = *a.forward_jacobian * a.rates;
    out << "forward twist J_LPI q = (" << fixed(fk[0], 6) << ", " << fixed(fk[1], 6) << ", "
        << fixed(fk[2], 6) << ")\n";
  } else {
    out << "forward twist: undefined\n";
  }
  const PlatformInertias& in = a.task.inertias;
  print_matrix(out, "task-space inertia Λ_aug (kg, kg m, kg m²):", in.task_space);
  out << "kinetic energy ½ ẋᵀ Λ_aug ẋ = " << fixed(kinetic_energy(in.task_space, a.twist), 6)
      << " J\n";
  print_matrix(out, "translational inertia, paper (Eq 19 summed, kg):", in.trans_paper);
  print_matrix(out, "translational inertia, locked (rigid, yaw held, kg):", in.trans_locked);
  print_matrix(out, "translational inertia, free (rigid, yaw free, kg):", in.trans_free);
  out << "rotational inertia: paper " << fixed(in.rot_paper, 6) << " kg m², locked "
      << fixed(in.rot_locked, 6) << " kg m²\n";
  out << "condition numbers: inertia paper " << fixed(a.task.inertia_paper.condition, 6)
      << ", locked " << fixed(a.task.inertia_locked.condition, 6) << ", free "
      << fixed(a.task.inertia_free.condition, 6) << ", maneuverability "
      << fixed(a.task.maneuverability.condition, 6) << '\n';
  out << "maneuverability semi-axes (m/s per unit ‖q̇‖): "
      << fixed(a.task.maneuverability.semi_axes[0], 6) << ", "
      << fixed(a.task.maneuverability.semi_axes[1], 6) << '\n';
  out << "centre of mass (x, y in {B}, height): (" << fixed(a.center_of_mass.x(), 5) << ", "
      << fixed(a.center_of_mass.y(), 5) << ", " << fixed(a.center_of_mass.z(), 5) << ") m\n";
  out << "wheel loads at rest, flat ground (N):";
  for (int i = 0; i < g.count; ++i) out << ' ' << fixed(a.wheel_loads[i], 5);
  out << '\n';
  print_distributions(out, a);
  if (a.capacity) print_capacity(out, *a.capacity);
  for (const std::string& w : a.warnings) out << "warning: " << w << '\n';
}

}  // namespace omnicaster
