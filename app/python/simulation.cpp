// A scripted run stepped from Python, and its frames (app/python/README.md, Simulation).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "app/files/input_error.hpp"
#include "app/files/robot_file.hpp"
#include "app/frames/design_analyses.hpp"
#include "app/frames/headless_renderer.hpp"
#include "app/frames/snapshot_recorder.hpp"
#include "app/python/arguments.hpp"
#include "app/python/inputs.hpp"
#include "app/python/to_python.hpp"
#include "app/reports/json_output.hpp"
#include "app/reports/scripted_run.hpp"
#include "core/base/number_text.hpp"
#include "core/base/units.hpp"

namespace omnicaster::python {

namespace py = pybind11;

namespace {

// (module, amount) of a fault; `what` names the amount.
std::pair<int, double> fault_pair(const py::handle& value, const std::string& name) {
  const Eigen::VectorXd v = vector_argument(value, name, 2, "(module, amount)");
  if (v[0] != std::floor(v[0]) || v[0] < 0) {
    throw InputError(name, 0, "the module is a whole number from 0, got " + number_text(v[0]));
  }
  // (the robot's own count is checked where the robot is known)
  if (v[0] >= 1000) {
    throw InputError(name, 0,
                     "module " + number_text(v[0]) + " does not exist (a robot has at most " +
                         std::to_string(kMaxModules) + ", numbered from 0)");
  }
  return {static_cast<int>(v[0]), v[1]};
}

// {"drive": (module, factor), "steer": (module, degrees)} as script fault fields.
void read_faults(const py::handle& faults, std::optional<DriveFault>& drive,
                 std::optional<SteerFault>& steer) {
  if (faults.is_none()) return;
  if (!py::isinstance<py::dict>(faults)) {
    throw InputError("faults", 0,
                     "expected {\"drive\": (module, factor), \"steer\": (module, deg)}");
  }
  for (const auto& [key, value] : faults.cast<py::dict>()) {
    const std::string k = py::str(key).cast<std::string>();
    if (k == "drive") {
      const auto [module, factor] = fault_pair(value, "faults[drive]");
      if (const std::string problem = drive_fault_problem(factor); !problem.empty()) {
        throw InputError("faults[drive]", 0, problem);
      }
      drive = DriveFault{module, factor};
    } else if (k == "steer") {
      const auto [module, degrees] = fault_pair(value, "faults[steer]");
      if (const std::string problem = steer_fault_problem(degrees); !problem.empty()) {
        throw InputError("faults[steer]", 0, problem);
      }
      steer = SteerFault{module, deg_to_rad(degrees)};
    } else {
      throw InputError("faults", 0, "unknown fault '" + k + "' (known: drive, steer)");
    }
  }
}

DemoScript script_argument(const py::handle& script) {
  if (py::isinstance<ScriptInput>(script)) return script.cast<const ScriptInput&>().script;
  if (py::isinstance<py::str>(script) || py::hasattr(script, "__fspath__")) {
    return load_demo_script(py::str(script).cast<std::string>());
  }
  throw InputError("script", 0, "expected a Script or a path to a demo script");
}

class PySimulation {
 public:
  PySimulation(const py::handle& script, const py::handle& robot, const py::handle& world,
               const py::handle& overrides, const py::handle& faults, const py::handle& controller,
               const py::handle& plant, int telemetry_every)
      : script_(script_argument(script)) {
    if (telemetry_every < 0) throw InputError("telemetry_every", 0, "must be 0 (none) or more");
    std::vector<std::string> all;
    if (!robot.is_none()) {
      const RobotInput r =
          py::isinstance<RobotInput>(robot)
              ? robot.cast<RobotInput>()
              : RobotInput{resolve_robot_path(py::str(robot).cast<std::string>()), "", {}, {}};
      script_.robot_path = r.path;
      script_.robot_text = r.text.empty() ? read_robot_text(r.path) : r.text;
      all = r.overrides;
    }
    for (std::string& o : override_list(overrides)) all.push_back(std::move(o));
    if (!world.is_none()) {
      use_world(script_, py::isinstance<WorldInput>(world)
                             ? world.cast<const WorldInput&>().name_or_path
                             : py::str(world).cast<std::string>());
    }
    if (!controller.is_none()) {
      const std::string mode = py::str(controller).cast<std::string>();
      const auto m = kControllerModes.find(mode);
      if (!m) {
        throw InputError("controller", 0,
                         "expected kinematic or operational_space, got '" + mode + "'");
      }
      script_.controller = *m;
    }
    if (!plant.is_none()) {
      use_plant(script_, py::isinstance<RobotInput>(plant)
                             ? plant.cast<const RobotInput&>().path.string()
                             : py::str(plant).cast<std::string>());
    }
    read_faults(faults, faults_.drive, faults_.steer);
    overrides_ = std::move(all);
    telemetry_every_ = telemetry_every;
    start(script_);
    view_.status_note = "headless (OSMesa)";
  }

  // Up to n steps (fewer at the script's end); the steps taken.
  long step(long n) {
    if (n < 0) throw InputError("n", 0, "must be 0 or more");
    const Simulation& sim = run_->simulation();
    long taken = 0;
    while (taken < n && !sim.done()) {
      const long chunk = std::min<long>(n - taken, 20000);
      {
        py::gil_scoped_release release;
        const auto start = std::chrono::steady_clock::now();
        for (long k = 0; k < chunk && !sim.done(); ++k, ++taken) {
          const int rebuilds = sim.rebuilds();
          run_->step();
          if (sim.rebuilds() != rebuilds) {
            recorder_->restart(compute_design_analyses(sim.params()));
          }
          recorder_->observe(sim.last());
        }
        wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    if (sim.divergence()) {
      std::ostringstream msg;
      msg << script_.source << ": diverged at t = " << sim.divergence()->t
          << " s: " << sim.divergence()->what;
      throw std::runtime_error(msg.str());
    }
    return taken;
  }

  // Steps until the script's end.
  long run_to_end() { return step(run_->simulation().total_steps() - run_->simulation().steps()); }

  py::dict state() const {
    const Simulation& sim = run_->simulation();
    const ControlStep& last = sim.last();
    const VehicleState& s = last.state;
    const auto vec = [](const auto& v) { return to_python(json_vector(v)); };
    py::dict d;
    d["t"] = sim.time();
    d["steps"] = sim.steps();
    d["done"] = sim.done();
    d["controller"] = std::string(kControllerModes.name(sim.controller_mode()));
    d["pose"] = vec(s.pose);
    d["twist"] = vec(s.twist);
    d["steer"] = vec(s.steer);
    d["steer_rate"] = vec(s.steer_rate);
    d["drive"] = vec(s.drive);
    d["drive_rate"] = vec(s.drive_rate);
    d["steer_torque"] = vec(s.steer_torque);
    d["drive_torque"] = vec(s.drive_torque);
    d["normal_force"] = vec(s.normal_force);
    d["grip_use"] = vec(s.grip_use);
    d["slip_speed"] = vec(s.slip_speed);
    d["height"] = s.height;
    d["roll"] = s.roll;
    d["pitch"] = s.pitch;
    d["reference_pose"] = vec(last.reference.pose);
    d["reference_twist"] = vec(last.reference.twist);
    d["odometry_pose"] = vec(last.odometry.pose);
    d["internal_force"] = last.internal_force;
    d["state_hash"] = state_hash(sim.vehicle().state_vector());
    return d;
  }

  py::dict telemetry() const { return columns_to_python(run_->telemetry()); }
  py::object summary() const { return to_python(run_->summary(wall_)); }

  // A `set` from now on, as a script event at this time.
  void set(const py::handle& overrides) {
    ScriptEvent e;
    e.set = override_list(overrides);
    if (e.set.empty()) throw InputError("overrides", 0, "needs at least one override");
    insert_now(std::move(e));
  }

  void fault(const py::handle& drive, const py::handle& steer) {
    ScriptEvent e;
    py::dict faults;
    if (!drive.is_none()) faults["drive"] = drive;
    if (!steer.is_none()) faults["steer"] = steer;
    if (faults.empty())
      throw InputError("fault", 0, "needs drive=(module, factor) or steer=(module, deg)");
    read_faults(faults, e.drive_fault, e.steer_fault);
    const int n = run_->simulation().params().geometry.count;
    for (const auto& [module, name] :
         {std::pair{e.drive_fault ? e.drive_fault->module : -1, "drive"},
          std::pair{e.steer_fault ? e.steer_fault->module : -1, "steer"}}) {
      if (module >= n) {
        throw InputError(name, 0,
                         "module " + std::to_string(module) + " does not exist (the robot has " +
                             std::to_string(n) + ", numbered from 0)");
      }
    }
    insert_now(std::move(e));
  }

  // The frame `render` writes at this moment: the 3D view and the panels, through OSMesa.
  py::array render_frame(const py::handle& panels, const py::handle& size, int fps) {
    if (fps < 1 || fps > 240) throw InputError("fps", 0, "must be a whole number from 1 to 240");
    int width = 1280, height = 720;
    if (!size.is_none()) {
      const Eigen::VectorXd wh = vector_argument(size, "size", 2, "(width, height)");
      width = static_cast<int>(wh[0]);
      height = static_cast<int>(wh[1]);
      if (wh[0] != width || wh[1] != height || width < 64 || height < 64 || width > 7680 ||
          height > 4320 || width % 2 || height % 2) {
        throw InputError("size", 0,
                         "expected (width, height), even numbers from 64x64 to 7680x4320");
      }
    }
    std::optional<PanelVisibility> shown;
    if (!panels.is_none()) {
      std::string names;
      if (py::isinstance<py::str>(panels)) {
        names = panels.cast<std::string>();
      } else {
        for (const py::handle p : py::iter(panels))
          names += (names.empty() ? "" : ",") + py::str(p).cast<std::string>();
        if (names.empty()) names = "none";
      }
      shown = parse_panels(names, "panels");
    }
    const Simulation& sim = run_->simulation();
    // the script's view events due by now, as `render` applies them
    const double t = sim.time();
    while (next_view_event_ < sim.script().events.size() &&
           sim.script().events[next_view_event_].t <= t + 1e-9) {
      apply_view_event(sim.script().events[next_view_event_++], view_);
    }
    ViewState view = view_;
    if (shown) view.panels = *shown;
    std::vector<unsigned char> rgb;
    {
      py::gil_scoped_release release;
      if (!renderer_ || renderer_->width() != width || renderer_->height() != height) {
        renderer_.reset();
        renderer_ = std::make_unique<HeadlessRenderer>(width, height);
      }
      rgb = renderer_->render(recorder_->snapshot(sim, view, 1.0, fps),
                              1.0f / static_cast<float>(fps));
    }
    py::array_t<unsigned char> out({height, width, 3});
    std::copy(rgb.begin(), rgb.end(), out.mutable_data());
    return out;
  }

  const Simulation& simulation() const { return run_->simulation(); }

 private:
  // The run of `script` from its start (the constructor's arguments otherwise). Replaces the
  // current run only once the new one is built: a bad input leaves it as it was.
  void start(const DemoScript& script) {
    std::unique_ptr<ScriptedRun> run;
    try {
      run = std::make_unique<ScriptedRun>(script, overrides_, faults_, telemetry_every_);
    } catch (const InputError& e) {
      // the faults' module is checked by the run: named as Python gave it
      if (e.file() == "--perturb-drive") throw InputError("faults[drive]", 0, e.message());
      if (e.file() == "--perturb-steer") throw InputError("faults[steer]", 0, e.message());
      throw;
    }
    check_start_clear(script.world, run->simulation().params());
    auto recorder =
        std::make_unique<SnapshotRecorder>(compute_design_analyses(run->simulation().params()),
                                           std::make_shared<const World>(script.world.world));
    script_ = script;
    run_ = std::move(run);
    recorder_ = std::move(recorder);
  }

  // An event now. Before the first step it is an event at t = 0 of the script, which builds the
  // robot (a `set` may change anything then): the run starts again from it, as a script with it.
  void insert_now(ScriptEvent e) {
    if (run_->simulation().steps() > 0) {
      run_->simulation().insert_event_now(std::move(e));
      return;
    }
    DemoScript script = script_;
    e.t = 0.0;
    auto at = script.events.begin();
    while (at != script.events.end() && at->t <= 0.0) ++at;
    script.events.insert(at, std::move(e));
    start(script);
  }

  DemoScript script_;
  std::vector<std::string> overrides_;
  Faults faults_;
  int telemetry_every_ = 1;
  std::unique_ptr<ScriptedRun> run_;
  std::unique_ptr<SnapshotRecorder> recorder_;
  ViewState view_;
  std::size_t next_view_event_ = 0;
  std::unique_ptr<HeadlessRenderer> renderer_;
  double wall_ = 0.0;
};

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PySimulation>(m, "Simulation",
                           "A demo script played on the Bullet vehicle, stepped from Python")
      .def(py::init<const py::handle&, const py::handle&, const py::handle&, const py::handle&,
                    const py::handle&, const py::handle&, const py::handle&, int>(),
           py::arg("script"), py::kw_only(), py::arg("robot") = py::none(),
           py::arg("world") = py::none(), py::arg("overrides") = py::none(),
           py::arg("faults") = py::none(), py::arg("controller") = py::none(),
           py::arg("plant") = py::none(), py::arg("telemetry_every") = 1,
           "The script (a Script or a path) with, in place of its own, `robot` (a Robot or a "
           "name) and `world`; `overrides` {\"section.key\": value} on top; `faults` "
           "{\"drive\": (module, factor), \"steer\": (module, deg)} from t = 0; `controller` the "
           "initial mode instead of the script's; `plant` the base as built (a Robot's file or a "
           "name: Bullet builds it, the controller uses the robot); a telemetry row "
           "every `telemetry_every` steps (0: none)")
      .def("step", &PySimulation::step, py::arg("n") = 1,
           "Up to n physics steps (fewer at the script's end); returns the number taken. Raises "
           "RuntimeError when the run diverges")
      .def("run", &PySimulation::run_to_end, "Steps to the script's end")
      .def_property_readonly("state", &PySimulation::state)
      .def_property_readonly("time", [](const PySimulation& s) { return s.simulation().time(); })
      .def_property_readonly("steps", [](const PySimulation& s) { return s.simulation().steps(); })
      .def_property_readonly("total_steps",
                             [](const PySimulation& s) { return s.simulation().total_steps(); })
      .def_property_readonly("dt", [](const PySimulation& s) { return s.simulation().dt(); })
      .def_property_readonly("done", [](const PySimulation& s) { return s.simulation().done(); })
      .def("telemetry", &PySimulation::telemetry,
           "The telemetry so far: a dict of arrays by the CSV's column names")
      .def("summary", &PySimulation::summary, "The keys of `simulate --json`")
      .def("set", &PySimulation::set, py::arg("overrides"),
           "Robot-file overrides from now on, as a script `set` event now")
      .def("fault", &PySimulation::fault, py::kw_only(), py::arg("drive") = py::none(),
           py::arg("steer") = py::none(),
           "A fault from now on: drive=(module, factor), steer=(module, degrees)")
      .def("render_frame", &PySimulation::render_frame, py::kw_only(),
           py::arg("panels") = py::none(), py::arg("size") = py::none(), py::arg("fps") = 30,
           "The frame `render` draws now, as an H×W×3 uint8 array (OSMesa)");
}

}  // namespace omnicaster::python
