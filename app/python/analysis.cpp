// The analyses of one configuration and the design studies (app/python/README.md, Analyses).
#include <pybind11/stl.h>

#include "app/files/input_error.hpp"
#include "app/python/arguments.hpp"
#include "app/python/inputs.hpp"
#include "app/python/to_python.hpp"
#include "app/reports/analysis_report.hpp"
#include "app/reports/design_report.hpp"
#include "core/analyses/ellipsoids.hpp"
#include "core/base/units.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/platform_kinematics.hpp"

namespace omnicaster::python {

namespace py = pybind11;

namespace {

// The steer angles: `steer` [rad] or `steer_deg`, one per module; else every wheel along
// `heading` [rad] or `heading_deg` (0 by default).
ModuleVector steer_argument(const RobotParams& params, const py::handle& steer,
                            const py::handle& steer_deg, const py::handle& heading,
                            const py::handle& heading_deg) {
  const int given =
      !steer.is_none() + !steer_deg.is_none() + !heading.is_none() + !heading_deg.is_none();
  if (given > 1) {
    throw InputError("steer", 0, "give one of steer, steer_deg, heading and heading_deg");
  }
  const int n = params.geometry.count;
  const std::string what = std::to_string(n) + " angles (one per module)";
  if (!steer.is_none()) return vector_argument(steer, "steer", n, what);
  if (!steer_deg.is_none()) {
    ModuleVector deg = vector_argument(steer_deg, "steer_deg", n, what);
    for (int i = 0; i < n; ++i) deg[i] = deg_to_rad(deg[i]);
    return deg;
  }
  if (!heading.is_none()) return parallel_steer(params, number_argument(heading, "heading"));
  const double h = heading_deg.is_none() ? 0.0 : number_argument(heading_deg, "heading_deg");
  return parallel_steer(params, deg_to_rad(h));
}

Eigen::Vector3d triple(const py::handle& value, const std::string& name, const char* what) {
  return vector_argument(value, name, 3, what);
}

py::object analyze_py(const RobotInput& robot, const py::handle& steer, const py::handle& steer_deg,
                      const py::handle& heading, const py::handle& heading_deg,
                      const py::handle& twist, const py::handle& wrench,
                      const py::handle& truss_tensions, const std::string& world, bool capacity) {
  AnalysisRequest r;
  r.params = robot.params;
  r.steer = steer_argument(r.params, steer, steer_deg, heading, heading_deg);
  if (!twist.is_none()) {
    r.twist = triple(twist, "twist", "vx, vy, w (3 numbers)");
    r.twist_given = true;
  }
  if (!wrench.is_none()) r.wrench = triple(wrench, "wrench", "FX, FY, MZ (3 numbers)");
  if (!truss_tensions.is_none()) {
    r.truss_tensions = vector_argument(truss_tensions, "truss_tensions", -1, "2N - 3 tensions");
  }
  r.world = world;
  r.capacity = capacity;
  const AnalysisInputNames names{"twist", "wrench", "truss_tensions", "world", "steer"};
  nlohmann::json out;
  {
    py::gil_scoped_release release;
    out = analysis_json(analyze(r, names));
  }
  return to_python(out);
}

py::dict ellipse_py(const Ellipse& e) {
  py::dict d;
  d["semi_axes"] = to_python(json_vector(e.semi_axes));
  d["directions"] = to_python(json_rows(e.directions));
  d["condition"] = e.condition;
  return d;
}

py::dict ellipsoid_py(const Ellipsoid& e) {
  py::dict d;
  d["shape"] = to_python(json_rows(e.shape));
  d["semi_axes"] = to_python(json_vector(e.semi_axes));
  d["directions"] = to_python(json_rows(e.directions));
  d["condition"] = e.condition;
  return d;
}

Interval interval_argument(const py::handle& value, const std::string& name) {
  const Eigen::VectorXd v = vector_argument(value, name, 2, "(lo, hi) in metres");
  if (!(v[0] > 0 && v[1] >= v[0])) throw InputError(name, 0, "needs 0 < lo <= hi");
  return {v[0], v[1]};
}

double friction_argument(const py::handle& value) {
  const double mu = number_argument(value, "friction");
  if (!(mu > 0 && mu <= 10)) throw InputError("friction", 0, "must be in (0, 10]");
  return mu;
}

std::vector<int> counts_argument(const RobotParams& params, const std::vector<int>& counts) {
  for (const int n : counts) {
    const std::vector<ParamProblem> problems = validate(with_module_count(params, n));
    if (!problems.empty()) {
      throw InputError("counts", 0,
                       "N = " + std::to_string(n) + ": " + problems.front().key + " " +
                           problems.front().message);
    }
  }
  return counts;
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def("analyze", &analyze_py, py::arg("robot"), py::kw_only(), py::arg("steer") = py::none(),
        py::arg("steer_deg") = py::none(), py::arg("heading") = py::none(),
        py::arg("heading_deg") = py::none(), py::arg("twist") = py::none(),
        py::arg("wrench") = py::none(), py::arg("truss_tensions") = py::none(),
        py::arg("world") = "flat", py::arg("capacity") = false,
        "The keys of `analyze --json`: kinematics, inertias, condition numbers, wheel loads, the "
        "torque laws for a wrench, the capacity sets (capacity=True; at `twist` when given)");

  m.def(
      "inverse_jacobian",
      [](const RobotInput& robot, const py::handle& steer) {
        const ModuleVector s =
            steer_argument(robot.params, steer, py::none(), py::none(), py::none());
        return to_python(json_rows(augmented_inverse_jacobian(robot.params, s)));
      },
      py::arg("robot"), py::arg("steer"), "J_aug⁻¹ (2N×3): joint rates (ρ̇_1, φ̇_1, ...) of a twist");
  m.def(
      "inverse_kinematics",
      [](const RobotInput& robot, const py::handle& steer, const py::handle& twist) {
        const ModuleVector s =
            steer_argument(robot.params, steer, py::none(), py::none(), py::none());
        return to_python(json_vector(
            inverse_kinematics(robot.params, s, triple(twist, "twist", "vx, vy, w (3 numbers)"))));
      },
      py::arg("robot"), py::arg("steer"), py::arg("twist"));
  m.def(
      "forward_kinematics",
      [](const RobotInput& robot, const py::handle& steer, const py::handle& rates) -> py::object {
        const RobotParams& p = robot.params;
        const ModuleVector s = steer_argument(p, steer, py::none(), py::none(), py::none());
        const JointVector q =
            vector_argument(rates, "rates", 2 * p.geometry.count,
                            std::to_string(2 * p.geometry.count) + " joint rates");
        const auto fk = forward_kinematics(augmented_inverse_jacobian(p, s), q);
        if (!fk) return py::none();
        py::dict d;
        d["twist"] = to_python(json_vector(fk->twist));
        d["residual"] = to_python(json_vector(fk->residual));
        d["module_residual"] = to_python(json_vector(fk->module_residual));
        d["residual_norm"] = fk->residual_norm;
        return d;
      },
      py::arg("robot"), py::arg("steer"), py::arg("rates"),
      "The twist J_LPI q̇ and the rates' residual; None where the contact points coincide");
  m.def(
      "forward_jacobian",
      [](const RobotInput& robot, const py::handle& steer) -> py::object {
        const ModuleVector s =
            steer_argument(robot.params, steer, py::none(), py::none(), py::none());
        const auto j = left_pseudo_inverse(augmented_inverse_jacobian(robot.params, s));
        return j ? to_python(json_rows(*j)) : py::none();
      },
      py::arg("robot"), py::arg("steer"));
  m.def(
      "inertias",
      [](const RobotInput& robot, const py::handle& steer) {
        const ModuleVector s =
            steer_argument(robot.params, steer, py::none(), py::none(), py::none());
        const PlatformInertias in = platform_inertias(robot.params, s);
        py::dict d;
        d["task_space"] = to_python(json_rows(in.task_space));
        d["trans_paper"] = to_python(json_rows(in.trans_paper));
        d["trans_locked"] = to_python(json_rows(in.trans_locked));
        d["trans_free"] = to_python(json_rows(in.trans_free));
        d["rot_paper"] = in.rot_paper;
        d["rot_locked"] = in.rot_locked;
        return d;
      },
      py::arg("robot"), py::arg("steer"), "Λ_aug and the translational and rotational inertias");
  m.def(
      "ellipses",
      [](const RobotInput& robot, const py::handle& steer) {
        const ModuleVector s =
            steer_argument(robot.params, steer, py::none(), py::none(), py::none());
        const TaskSpaceAnalysis t = analyze_task_space(robot.params, s);
        py::dict d;
        d["inertia_paper"] = ellipse_py(t.inertia_paper);
        d["inertia_locked"] = ellipse_py(t.inertia_locked);
        d["inertia_free"] = ellipse_py(t.inertia_free);
        d["maneuverability"] = ellipse_py(t.maneuverability);
        return d;
      },
      py::arg("robot"), py::arg("steer"));
  m.def(
      "ellipsoids",
      [](const RobotInput& robot, const py::handle& steer, const py::handle& length) {
        const RobotParams& p = robot.params;
        const ModuleVector s = steer_argument(p, steer, py::none(), py::none(), py::none());
        const double L =
            length.is_none() ? p.geometry.base_radius : number_argument(length, "length");
        if (!(L > 0)) throw InputError("length", 0, "must be positive [m]");
        py::dict d;
        d["length"] = L;
        d["inertia"] = ellipsoid_py(inertia_ellipsoid(task_space_inertia(p, s), L));
        d["maneuverability"] =
            ellipsoid_py(maneuverability_ellipsoid(augmented_inverse_jacobian(p, s), L));
        return d;
      },
      py::arg("robot"), py::arg("steer"), py::arg("length") = py::none(),
      "Both ellipsoids over (vx, vy, L ω), L = h by default");

  m.def(
      "polar_sweep",
      [](const RobotInput& robot, const std::vector<int>& counts, double step_deg,
         const std::string& metric, const py::handle& friction) {
        const std::vector<int> n = counts_argument(robot.params, counts);
        if (!(step_deg > 0 && step_deg <= 90)) {
          throw InputError("step_deg", 0, "must be in (0, 90] degrees");
        }
        Table table;
        if (metric == "capacity") {
          const double mu = friction_argument(friction);
          py::gil_scoped_release release;
          table =
              capacity_polar_table(capacity_polar_sweep(robot.params, n, deg_to_rad(step_deg), mu));
        } else if (metric == "condition") {
          py::gil_scoped_release release;
          table = polar_table(polar_sweep(robot.params, n, deg_to_rad(step_deg)));
        } else {
          throw InputError("metric", 0, "expected condition or capacity, got '" + metric + "'");
        }
        return columns_to_python(table);
      },
      py::arg("robot"), py::kw_only(), py::arg("counts") = std::vector<int>{3, 4, 5},
      py::arg("step_deg") = 1.0, py::arg("metric") = "condition", py::arg("friction") = 0.9,
      "`sweep polar`'s table as columns: the condition numbers (or the isotropic accelerations) "
      "over the common heading");
  m.def(
      "design_search",
      [](const RobotInput& robot, const py::handle& offset_range, const py::handle& radius_range,
         const std::string& metric, const std::string& objective, const py::handle& friction) {
        const Interval offset = interval_argument(offset_range, "offset_range");
        std::optional<Interval> radius;
        if (!radius_range.is_none()) radius = interval_argument(radius_range, "radius_range");
        nlohmann::json out;
        if (objective == "acceleration") {
          const double mu = friction_argument(friction);
          py::gil_scoped_release release;
          out = design_json(acceleration_design(robot.params, offset, radius, mu));
        } else if (objective == "condition") {
          const auto m = kInertiaMetrics.find(metric);
          if (!m)
            throw InputError("metric", 0, "expected paper, locked or free, got '" + metric + "'");
          py::gil_scoped_release release;
          out = design_json(condition_design(robot.params, offset, radius, *m));
        } else {
          throw InputError("objective", 0,
                           "expected condition or acceleration, got '" + objective + "'");
        }
        return to_python(out);
      },
      py::arg("robot"), py::arg("offset_range"), py::kw_only(),
      py::arg("radius_range") = py::none(), py::arg("metric") = "paper",
      py::arg("objective") = "condition", py::arg("friction") = 0.9, "The keys of `design --json`");
}

}  // namespace omnicaster::python
