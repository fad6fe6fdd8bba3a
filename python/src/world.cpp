// porca.World (a trial stepped from Python, sim::TrialRun), porca.Observation, porca.Command,
// porca.SpeedAction and porca.Rng.
#include <chrono>
#include <cmath>
#include <optional>
#include <set>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "core/input_error.h"
#include "core/output_file.h"
#include "core/text_format.h"
#include "sim/trial.h"
#include "sim/world.h"

namespace porca::python {

py::object to_python(const nlohmann::json& j) {
  if (j.is_null()) return py::none();
  return py::module_::import("json").attr("loads")(j.dump());
}

nlohmann::json to_json(const py::handle& value) {
  return nlohmann::json::parse(py::module_::import("json").attr("dumps")(value).cast<std::string>());
}

std::string type_name(const py::handle& value) {
  return py::str(py::type::of(value).attr("__name__")).cast<std::string>();
}

Rng& PyRng::get() const {
  if (!rng_) throw std::runtime_error("porca.Rng: this was the planner stream of a decision that is over");
  return *rng_;
}

void check_command(const sim::Command& c, const std::string& who) {
  const int a = static_cast<int>(c.action);
  if (a < -1 || a > 1) throw InputError(who + ": action " + std::to_string(a) + ": expected -1, 0 or 1 (porca.SpeedAction)");
  if (c.steering && !std::isfinite(*c.steering)) {
    throw InputError(who + ": steering " + format_double(*c.steering) + ": expected a finite angle in rad");
  }
  if (c.target_speed && !(std::isfinite(*c.target_speed) && *c.target_speed >= 0.0)) {
    throw InputError(who + ": target_speed " + format_double(*c.target_speed) + ": expected a finite speed >= 0 m/s");
  }
}

const char* interned_name(const std::string& name) {
  static std::mutex mutex;
  static auto* names = new std::set<std::string>;  // never freed: PlannerStat names outlive everything
  std::lock_guard lock(mutex);
  return names->insert(name).first->c_str();
}

sim::DecisionStats stats_from_python(const py::handle& stats, const std::string& who) {
  sim::DecisionStats out;
  if (stats.is_none()) return out;
  if (!py::isinstance<py::dict>(stats)) throw InputError(who + ".last_stats: expected a dict of name -> number");
  for (const auto& [k, v] : stats.cast<py::dict>()) {
    const std::string name = py::str(k).cast<std::string>();
    if (!py::isinstance<py::float_>(v) && !py::isinstance<py::int_>(v)) {
      throw InputError(who + ".last_stats['" + name + "']: expected a number");
    }
    const double x = v.cast<double>();
    if (!std::isfinite(x)) throw InputError(who + ".last_stats['" + name + "']: " + format_double(x) + ": expected a finite number");
    out.values.push_back({interned_name(name), x});
  }
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

py::array_t<double> rows(std::size_t n, std::size_t cols) {
  return py::array_t<double>({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(cols)});
}

py::array_t<double> path_points(const sim::Path& path) {
  auto a = rows(path.points().size(), 2);
  auto r = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    r(i, 0) = path.points()[static_cast<std::size_t>(i)].x();
    r(i, 1) = path.points()[static_cast<std::size_t>(i)].y();
  }
  return a;
}

/// Observation arrays, one row per pedestrian in the order the world lists them.
template <class F>
py::array_t<double> per_pedestrian(const ObservationHandle& o, std::size_t cols, F value) {
  auto a = rows(o.obs.pedestrians.size(), cols);
  auto r = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    for (py::ssize_t c = 0; c < r.shape(1); ++c) r(i, c) = value(o.obs.pedestrians[static_cast<std::size_t>(i)], c);
  }
  return a;
}

std::shared_ptr<const sim::Path> path_arg(const py::handle& arg) {
  if (arg.is_none()) return nullptr;
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(arg);
  if (!a || a.ndim() != 2 || a.shape(1) != 2) throw InputError("Command.path: expected an (N, 2) array of points in m");
  std::vector<Vec2> pts;
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    if (!std::isfinite(r(i, 0)) || !std::isfinite(r(i, 1))) throw InputError("Command.path: point " + std::to_string(i) + " is not finite");
    pts.emplace_back(r(i, 0), r(i, 1));
  }
  auto path = std::make_shared<const sim::Path>(std::move(pts));
  if (path->empty()) throw InputError("Command.path: expected at least two distinct points");
  return path;
}

sim::SpeedAction action_arg(const py::handle& arg) {
  if (py::isinstance<sim::SpeedAction>(arg)) return arg.cast<sim::SpeedAction>();
  if (py::isinstance<py::bool_>(arg) || !py::isinstance<py::int_>(arg)) {
    throw InputError("Command.action: expected a porca.SpeedAction or -1, 0, 1");
  }
  const long long a = arg.cast<long long>();
  if (a < -1 || a > 1) throw InputError("Command.action: " + std::to_string(a) + ": expected -1, 0 or 1");
  return static_cast<sim::SpeedAction>(a);
}

std::string planner_name_of(const py::handle& planner) {
  if (planner.is_none()) return "python";
  if (py::isinstance<py::str>(planner)) return planner.cast<std::string>();
  if (py::hasattr(planner, "name")) return py::str(planner.attr("name")).cast<std::string>();
  return type_name(planner);
}

/// A trial stepped from Python.
class PyWorld {
 public:
  PyWorld(const py::handle& scenario, std::uint64_t seed, const py::handle& planner, bool trace)
      : scenario_(scenario_arg(scenario)), context_(scenario_->context()) {
    if (trace) trace_ = std::make_shared<std::string>();
    run_ = std::make_shared<sim::TrialRun>(context_->shared_scenario(), planner_name_of(planner),
                                           context_->initial_path(), seed,
                                           planners::trial_options(*context_, trace_.get()));
  }

  ObservationHandle observe() {
    const sim::Observation* obs = nullptr;
    {
      py::gil_scoped_release release;  // may re-plan the path (hybrid A*)
      obs = &run_->observe();
    }
    observed_at_ = Clock::now();
    return {*obs, run_->path(), scenario_};
  }

  void step(const sim::Command& command, const py::handle& planner) {
    if (run_->done()) throw std::runtime_error("World.step: the trial is over (World.done)");
    check_command(command, "World.step");
    const double ms = observed_at_ ? std::chrono::duration<double, std::milli>(Clock::now() - *observed_at_).count() : 0.0;
    observed_at_.reset();
    sim::DecisionStats stats;
    nlohmann::json info = nullptr;
    if (!planner.is_none()) {
      if (py::isinstance<BuiltinPlanner>(planner)) {
        // A planner of the registry (porca.make_planner): its own statistics, as run_trial takes them.
        const auto& p = planner.cast<const BuiltinPlanner&>();
        stats = p.stats();
        if (trace_) info = p.decision_info();
      } else {
        const std::string who = planner_name_of(planner);
        if (py::hasattr(planner, "last_stats")) stats = stats_from_python(planner.attr("last_stats"), who);
        if (trace_ && py::hasattr(planner, "decision_info")) {
          const py::object i = planner.attr("decision_info");
          if (!i.is_none()) info = to_json(i);
        }
      }
    }
    py::gil_scoped_release release;
    run_->step(command, ms, stats, info);
  }

  bool done() const { return run_->done(); }
  bool reached_goal() const { return run_->reached_goal(); }
  int collisions() const { return run_->so_far().collisions; }
  double time() const { return run_->world().time(); }

  py::object result(bool timing) { return to_python(run_->result().to_json(timing)); }

  std::string trace() {
    if (!trace_) throw std::runtime_error("World.trace: the world was made without trace=True");
    if (!run_->done()) throw std::runtime_error("World.trace: the trial is not over");
    run_->result();  // completes the trace
    return *trace_;
  }

  PyRng planner_rng() { return PyRng(&run_->planner_rng(), run_); }
  const ScenarioRef& scenario() const { return scenario_; }

  /// The hidden ground truth, for instruments and rewards that need it (a planner never sees it):
  /// each pedestrian's id, present flag, position, velocity, intention (a goal index, or the stop
  /// intention) and goal point (NaN for the stop intention).
  py::dict truth() const {
    const auto& peds = run_->world().pedestrians();
    py::array_t<long long> ids(static_cast<py::ssize_t>(peds.size()));
    py::array_t<bool> present(static_cast<py::ssize_t>(peds.size()));
    auto pos = rows(peds.size(), 2), vel = rows(peds.size(), 2), goal = rows(peds.size(), 2);
    py::array_t<int> intentions(static_cast<py::ssize_t>(peds.size()));
    auto i_ = ids.mutable_unchecked<1>();
    auto in = intentions.mutable_unchecked<1>();
    auto pr = present.mutable_unchecked<1>();
    auto p = pos.mutable_unchecked<2>(), v = vel.mutable_unchecked<2>(), g = goal.mutable_unchecked<2>();
    for (std::size_t k = 0; k < peds.size(); ++k) {
      const auto i = static_cast<py::ssize_t>(k);
      i_(i) = peds[k].id;
      pr(i) = peds[k].present;
      p(i, 0) = peds[k].agent.position.x();
      p(i, 1) = peds[k].agent.position.y();
      v(i, 0) = peds[k].agent.velocity.x();
      v(i, 1) = peds[k].agent.velocity.y();
      const auto& goals = run_->scenario().goals;
      const int intention = peds[k].intention;
      const Vec2 nan(std::nan(""), std::nan(""));
      const Vec2 goal_point = peds[k].goal ? *peds[k].goal
                              : (intention >= 0 && intention < static_cast<int>(goals.size()))
                                  ? goals[static_cast<std::size_t>(intention)]
                                  : nan;  // the stop intention: no goal
      g(i, 0) = goal_point.x();
      g(i, 1) = goal_point.y();
      in(i) = intention;
    }
    py::dict d;
    d["ids"] = ids;
    d["present"] = present;
    d["positions"] = pos;
    d["velocities"] = vel;
    d["goals"] = goal;
    d["intentions"] = intentions;
    return d;
  }

 private:
  ScenarioRef scenario_;
  std::shared_ptr<const planners::ScenarioContext> context_;
  std::shared_ptr<std::string> trace_;
  std::shared_ptr<sim::TrialRun> run_;
  std::optional<Clock::time_point> observed_at_;
};

}  // namespace

void bind_world(py::module_& m) {
  py::enum_<sim::SpeedAction>(m, "SpeedAction", "The paper's speed actions (§V-B2).")
      .value("DECELERATE", sim::SpeedAction::kDecelerate)
      .value("MAINTAIN", sim::SpeedAction::kMaintain)
      .value("ACCELERATE", sim::SpeedAction::kAccelerate);

  py::class_<sim::Command>(m, "Command", "A decision: a speed action, or a target speed, optionally a steering angle and a new path.")
      .def(py::init([](const py::object& action, std::optional<double> steering, std::optional<double> target_speed,
                       const py::object& path) {
             sim::Command c;
             c.action = action_arg(action);
             c.steering = steering;
             c.target_speed = target_speed;
             c.path = path_arg(path);
             check_command(c, "porca.Command");
             return c;
           }),
           py::arg("action") = sim::SpeedAction::kMaintain, py::arg("steering") = py::none(),
           py::arg("target_speed") = py::none(), py::arg("path") = py::none())
      .def_property_readonly("action", [](const sim::Command& c) { return c.action; })
      .def_property_readonly("steering", [](const sim::Command& c) { return c.steering; }, "rad, or None: the path follower steers.")
      .def_property_readonly("target_speed", [](const sim::Command& c) { return c.target_speed; },
                             "m/s, or None: the action sets the speed.")
      .def_property_readonly("path", [](const sim::Command& c) -> py::object {
        if (!c.path) return py::none();
        return path_points(*c.path);
      })
      .def("__repr__", [](const sim::Command& c) {
        std::string s = "porca.Command(action=" + std::to_string(static_cast<int>(c.action));
        if (c.steering) s += ", steering=" + format_double(*c.steering);
        if (c.target_speed) s += ", target_speed=" + format_double(*c.target_speed);
        return s + ")";
      });

  py::class_<PyRng>(m, "Rng", "The project's random stream (xoshiro256**): the same numbers on every machine.")
      .def(py::init<std::uint64_t>(), py::arg("seed"))
      .def("uniform", [](const PyRng& r, double lo, double hi) { return r.get().uniform(lo, hi); },
           py::arg("lo") = 0.0, py::arg("hi") = 1.0, "Uniform in [lo, hi).")
      .def("normal", [](const PyRng& r, double mean, double std) { return mean + std * r.get().normal(); },
           py::arg("mean") = 0.0, py::arg("std") = 1.0)
      .def("integer", [](const PyRng& r, std::uint64_t n) {
        if (n == 0) throw InputError("Rng.integer: n must be >= 1");
        return r.get().below(n);
      }, py::arg("n"), "Uniform in {0, ..., n - 1}.")
      .def("next", [](const PyRng& r) { return r.get().next(); }, "64 random bits.");

  py::class_<ObservationHandle>(m, "Observation",
                                "What the vehicle's sensors give (never goals or patience). Units: m, s, rad, m/s.")
      .def_property_readonly("time", [](const ObservationHandle& o) { return o.obs.time; }, "s since the trial began.")
      .def_property_readonly("vehicle_pose", [](const ObservationHandle& o) {
        py::array_t<double> a(3);
        auto r = a.mutable_unchecked<1>();
        r(0) = o.obs.vehicle.position.x();
        r(1) = o.obs.vehicle.position.y();
        r(2) = o.obs.vehicle.heading;
        return a;
      }, "[x m, y m, heading rad] of the footprint's centre.")
      .def_property_readonly("vehicle_speed", [](const ObservationHandle& o) { return o.obs.speed; }, "m/s.")
      .def_property_readonly("path_arc", [](const ObservationHandle& o) { return o.obs.path_arc; }, "m along the path.")
      .def_property_readonly("path", [](const ObservationHandle& o) { return path_points(*o.path); },
                             "(K, 2) points of the path the vehicle follows.")
      .def_property_readonly("path_length", [](const ObservationHandle& o) { return o.path->length(); }, "m.")
      .def_property_readonly("pedestrian_ids", [](const ObservationHandle& o) {
        py::array_t<long long> a(static_cast<py::ssize_t>(o.obs.pedestrians.size()));
        auto r = a.mutable_unchecked<1>();
        for (py::ssize_t i = 0; i < r.shape(0); ++i) r(i) = o.obs.pedestrians[static_cast<std::size_t>(i)].id;
        return a;
      })
      .def_property_readonly("pedestrian_positions", [](const ObservationHandle& o) {
        return per_pedestrian(o, 2, [](const sim::ObservedPedestrian& p, py::ssize_t c) { return p.position[c]; });
      }, "(N, 2) m.")
      .def_property_readonly("pedestrian_velocities", [](const ObservationHandle& o) {
        return per_pedestrian(o, 2, [](const sim::ObservedPedestrian& p, py::ssize_t c) { return p.velocity[c]; });
      }, "(N, 2) m/s.")
      .def_property_readonly("pedestrian_radii", [](const ObservationHandle& o) {
        py::array_t<double> a(static_cast<py::ssize_t>(o.obs.pedestrians.size()));
        auto r = a.mutable_unchecked<1>();
        for (py::ssize_t i = 0; i < r.shape(0); ++i) r(i) = o.obs.pedestrians[static_cast<std::size_t>(i)].radius;
        return a;
      }, "(N,) m.")
      .def_property_readonly("vehicles", [](const ObservationHandle& o) {
        auto a = rows(o.obs.vehicles.size(), 7);
        auto r = a.mutable_unchecked<2>();
        for (py::ssize_t i = 0; i < r.shape(0); ++i) {
          const auto& v = o.obs.vehicles[static_cast<std::size_t>(i)];
          const double row[7] = {v.position.x(), v.position.y(), v.heading, v.velocity.x(), v.velocity.y(), v.length, v.width};
          for (py::ssize_t c = 0; c < 7; ++c) r(i, c) = row[c];
        }
        return a;
      }, "(M, 7) other recorded vehicles: x, y, heading, vx, vy, length, width.")
      .def_property_readonly("scenario", [](const ObservationHandle& o) { return o.scenario; })
      .def("__repr__", [](const ObservationHandle& o) {
        return "<porca.Observation t=" + format_double(o.obs.time) + " s, " + std::to_string(o.obs.pedestrians.size()) +
               " pedestrians>";
      });

  py::class_<PyWorld>(m, "World",
                      "One trial, stepped a planner period at a time: the world `porca run` drives. Records are "
                      "the CLI's: the same commands for the same (scenario, seed) give the same record.")
      .def(py::init<const py::handle&, std::uint64_t, const py::handle&, bool>(), py::arg("scenario"), py::arg("seed"),
           py::arg("planner") = py::none(), py::arg("trace") = false,
           "`planner`: the name the record carries (a name, or a planner whose .name is used; default 'python'). "
           "`trace`: keep the per-step trace (World.trace(), for porca replay).")
      .def("observe", &PyWorld::observe, "What the planner sees now; the decision's time runs from here to step().")
      .def("step", &PyWorld::step, py::arg("command"), py::arg("planner") = py::none(),
           "Applies a command for one planner period. `planner`: the planner that decided (its statistics go "
           "into the record, as in a benchmark).")
      .def_property_readonly("done", &PyWorld::done, "The goal reached or the time limit passed.")
      .def_property_readonly("time", &PyWorld::time, "s since the trial began.")
      .def_property_readonly("reached_goal", &PyWorld::reached_goal)
      .def_property_readonly("collisions", &PyWorld::collisions,
                             "Collisions so far (new contacts while moving toward the person, the paper's count).")
      .def_property_readonly("planner_rng", &PyWorld::planner_rng,
                             "The planner's stream of this trial (seed, 'planner'), as the CLI gives its planner.")
      .def_property_readonly("scenario", &PyWorld::scenario)
      .def("result", &PyWorld::result, py::arg("timing") = true,
           "The trial record, the line `porca run` prints (timing=False: without the wall-clock fields).")
      .def("trace", &PyWorld::trace, "The trace JSON (trace=True, after the end): input of porca replay/render.")
      .def("truth", &PyWorld::truth, "Hidden ground truth (goals included), for instruments and rewards.");

  m.def("write_file", [](const std::string& path, const std::string& content, bool force) {
    write_file_atomically(path, content, force ? Replace::kAllowed : Replace::kNever);
  }, py::arg("path"), py::arg("content"), py::arg("force") = false,
        "Writes a file atomically, refusing to replace one unless force (as the CLI's outputs).");
}

}  // namespace porca::python
