// The Python module `porca._porca` (docs/PYTHON.md): thin bindings over the libraries' own
// descriptors (planner, model and metric specs), the stepwise trial (sim::TrialRun) and the
// benchmark engine (bench::run_bench). Nothing here decides or measures: a trial driven from
// Python is the trial the CLI runs, so the records agree.
//
// The GIL: C++ work that may take long (a world step, a built-in planner's decision, a whole
// benchmark) runs with the GIL released; a Python planner called from the benchmark's threads
// takes it for its decision only.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include "core/rng.h"
#include "planners/planner_params.h"
#include "planners/trial_setup.h"
#include "sim/planner_interface.h"
#include "sim/scenario.h"

namespace porca::python {

namespace py = pybind11;
using sim::Vec2;

/// A loaded scenario as Python holds it: the compiled scenario, where it came from (so that a
/// benchmark can load it again in another process) and, built on first use, the trial context
/// (the path planner and the initial path) every world and planner of it shares.
class ScenarioHandle {
 public:
  ScenarioHandle(sim::ScenarioPtr scenario, std::string path, std::vector<std::string> settings)
      : scenario_(std::move(scenario)), path_(std::move(path)), settings_(std::move(settings)) {}
  const sim::ScenarioPtr& scenario() const { return scenario_; }
  const std::string& path() const { return path_; }
  const std::vector<std::string>& settings() const { return settings_; }
  /// Throws InputError when the scenario's path must be planned and there is none.
  std::shared_ptr<const planners::ScenarioContext> context() const;

 private:
  sim::ScenarioPtr scenario_;
  std::string path_;
  std::vector<std::string> settings_;
  mutable std::mutex mutex_;
  mutable std::shared_ptr<const planners::ScenarioContext> context_;
};
using ScenarioRef = std::shared_ptr<ScenarioHandle>;

/// Loads `path` (a file or a shipped scenario's name) with FIELD=VALUE settings applied.
ScenarioRef load_scenario(const std::string& path, const std::vector<std::string>& settings);
/// A scenario argument: a ScenarioHandle, or a name or path to load.
ScenarioRef scenario_arg(const py::handle& arg);

/// What a planner sees, as Python sees it: a copy of the observation, the path it points to kept
/// alive, and the scenario it belongs to (a built-in planner made without one configures itself
/// for it).
struct ObservationHandle {
  sim::Observation obs;
  std::shared_ptr<const sim::Path> path;
  ScenarioRef scenario;
};

/// porca.Rng: a stream Python can draw from. Either its own, or the planner stream of a world
/// or of one decision (then valid only as long as that world or decision).
class PyRng {
 public:
  explicit PyRng(std::uint64_t seed) : own_(std::make_shared<Rng>(seed)), rng_(own_.get()) {}
  PyRng(Rng* borrowed, std::shared_ptr<const void> owner) : owner_(std::move(owner)), rng_(borrowed) {}
  Rng& get() const;
  /// After a decision: the borrowed stream is gone, later draws raise.
  void invalidate() { rng_ = nullptr; }

 private:
  std::shared_ptr<Rng> own_;
  std::shared_ptr<const void> owner_;
  Rng* rng_;
};

/// porca.make_planner: a planner of the registry (built-in, or a Python planner registered by
/// porca.bench / porca.register_planner), driven from Python. Configured for a scenario given
/// at creation or, failing that, for the scenario of the first observation it decides on.
class BuiltinPlanner {
 public:
  BuiltinPlanner(std::string name, planners::PlannerParams params, ScenarioRef scenario);
  sim::Command decide(const ObservationHandle& obs, PyRng& rng);
  const std::string& name() const { return name_; }
  const sim::DecisionStats& stats() const;
  nlohmann::json decision_info() const;

 private:
  void configure(const ScenarioRef& scenario);
  std::string name_;
  planners::PlannerParams params_;
  ScenarioRef scenario_;
  std::shared_ptr<const planners::ScenarioContext> context_;
  std::unique_ptr<sim::Planner> planner_;
};

/// JSON between the two languages (through Python's json module: exact for numbers, strings,
/// lists and dicts, the only values records, statistics and decision infos hold).
py::object to_python(const nlohmann::json& j);
nlohmann::json to_json(const py::handle& value);
/// The name of `value`'s type, for messages.
std::string type_name(const py::handle& value);

/// Checks a command from Python (finite steering and target speed, a known action); throws
/// InputError naming `who`.
void check_command(const sim::Command& command, const std::string& who);

/// Names of planner statistics from Python, kept for the life of the process (PlannerStat holds
/// a const char*).
const char* interned_name(const std::string& name);
/// A dict of name -> number as a decision's statistics; throws InputError naming `who`.
sim::DecisionStats stats_from_python(const py::handle& stats, const std::string& who);

void bind_scenarios(py::module_& m);
void bind_world(py::module_& m);
void bind_planners(py::module_& m);
void bind_bench(py::module_& m);
void bind_metrics(py::module_& m);

}  // namespace porca::python
