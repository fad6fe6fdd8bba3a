// Planners across the language boundary, both ways: porca.make_planner (a planner of the
// registry decided from Python) and porca.register_planner (a Python class entered into the
// registry, so that porca.bench, its resume, shards and merge treat it as any other planner).
#include <deque>

#include <pybind11/stl.h>

#include "bindings.h"
#include "core/field_table.h"
#include "core/input_error.h"
#include "planners/registry.h"

namespace porca::python {

namespace {

/// A Python object with decide(obs, rng) -> porca.Command, as the trial loop sees it. The GIL is
/// taken for the decision only, so C++ planners in other threads run on.
class PythonPlanner final : public sim::Planner {
 public:
  PythonPlanner(py::object instance, std::string name, ScenarioRef scenario)
      : instance_(std::move(instance)), name_(std::move(name)), scenario_(std::move(scenario)) {}
  ~PythonPlanner() override {
    py::gil_scoped_acquire gil;
    instance_ = py::object();
  }

  std::string_view name() const override { return name_; }

  sim::Command decide(const sim::Observation& observation, Rng& rng) override {
    py::gil_scoped_acquire gil;
    // A copy of the path too: a planner may keep the observation past its decision.
    ObservationHandle obs{observation, std::make_shared<const sim::Path>(observation.path->points()), scenario_};
    obs.obs.path = obs.path.get();
    py::object py_rng = py::cast(PyRng(&rng, nullptr));
    py::object result;
    try {
      result = instance_.attr("decide")(py::cast(std::move(obs)), py_rng);
    } catch (py::error_already_set& e) {
      py_rng.cast<PyRng&>().invalidate();
      throw std::runtime_error("planner '" + name_ + "': decide raised " + e.what());
    }
    py_rng.cast<PyRng&>().invalidate();
    if (!py::isinstance<sim::Command>(result)) {
      throw InputError("planner '" + name_ + "': decide returned " + type_name(result) + ", expected a porca.Command");
    }
    sim::Command command = result.cast<sim::Command>();
    check_command(command, "planner '" + name_ + "'");
    try {
      stats_ = stats_from_python(py::getattr(instance_, "last_stats", py::none()), "planner '" + name_ + "'");
      const py::object info = py::getattr(instance_, "decision_info", py::none());
      info_ = info.is_none() ? nlohmann::json(nullptr) : to_json(info);
    } catch (py::error_already_set& e) {
      throw std::runtime_error("planner '" + name_ + "': " + e.what());
    }
    return command;
  }

  const sim::DecisionStats& last_stats() const override { return stats_; }
  nlohmann::json decision_info() const override { return info_; }

 private:
  py::object instance_;
  std::string name_;
  ScenarioRef scenario_;
  sim::DecisionStats stats_;
  nlohmann::json info_;
};

/// A registered Python planner: its class, its parameter table (numbers and integers, in the
/// order declared) and the spec the registry holds. Entries live as long as the process (the
/// registry keeps pointers), so the class is held by a reference never released.
struct PythonEntry {
  std::string name;
  py::object* cls;
  core::FieldTable<std::vector<double>> table;
  planners::PlannerSpec spec;
};

std::deque<PythonEntry>& entries() {
  static auto* list = new std::deque<PythonEntry>;
  return *list;
}

core::FieldTable<std::vector<double>> table_of(const py::list& params) {
  std::vector<double> defaults;
  std::vector<core::Field<std::vector<double>>> fields;
  for (const auto& item : params) {
    const auto p = item.cast<py::dict>();
    core::Field<std::vector<double>> f;
    const std::size_t i = defaults.size();
    f.spec.name = p["name"].cast<std::string>();
    f.spec.kind = p["integer"].cast<bool>() ? core::FieldKind::kInteger : core::FieldKind::kNumber;
    f.spec.unit = p["unit"].cast<std::string>();
    f.spec.range = core::in(p["lo"].cast<double>(), p["hi"].cast<double>());
    f.spec.meaning = p["meaning"].cast<std::string>();
    f.get = [i](const std::vector<double>& v) { return v[i]; };
    f.set = [i](std::vector<double>& v, double x) { v[i] = x; };
    defaults.push_back(p["default"].cast<double>());
    fields.push_back(std::move(f));
  }
  return core::FieldTable<std::vector<double>>(std::move(defaults), std::move(fields));
}

/// Enters `cls` into the registry under `name` (once: the same class again is a no-op).
void register_planner(const std::string& name, const std::string& summary, const py::object& cls, const py::list& params) {
  for (const auto& e : entries()) {
    if (e.name != name) continue;
    if (e.cls->is(cls)) return;
    throw InputError("porca.register_planner: the name '" + name + "' is taken by another class (" +
                     py::str(e.cls->attr("__qualname__")).cast<std::string>() + ")");
  }
  for (const auto& known : planners::planner_names()) {
    if (known == name) throw InputError("porca.register_planner: '" + name + "' is a built-in planner's name");
  }
  if (name.empty() || name.find_first_of(".=, ") != std::string::npos) {
    throw InputError("porca.register_planner: name '" + name + "': expected a word without '.', '=', ',' or spaces");
  }
  PythonEntry& e = entries().emplace_back(PythonEntry{name, new py::object(cls), table_of(params), {}});
  const PythonEntry* entry = &e;
  e.spec = planners::make_planner_spec<std::vector<double>>(
      name, summary, e.table,
      [entry](const std::vector<double>& values, const planners::ScenarioContext& context) -> std::unique_ptr<sim::Planner> {
        py::gil_scoped_acquire gil;
        py::dict kwargs;
        const auto& fields = entry->table.fields();
        for (std::size_t i = 0; i < fields.size(); ++i) {
          if (fields[i].spec.kind == core::FieldKind::kInteger) {
            kwargs[py::str(fields[i].spec.name)] = static_cast<long long>(values[i]);
          } else {
            kwargs[py::str(fields[i].spec.name)] = values[i];
          }
        }
        py::object instance;
        try {
          instance = (*entry->cls)(**kwargs);
        } catch (py::error_already_set& err) {
          throw std::runtime_error("planner '" + entry->name + "': its constructor raised " + err.what());
        }
        auto scenario = std::make_shared<ScenarioHandle>(context.shared_scenario(), context.scenario().file,
                                                         std::vector<std::string>{});
        return std::make_unique<PythonPlanner>(std::move(instance), entry->name, std::move(scenario));
      });
  planners::add_planner(e.spec);
}

}  // namespace

BuiltinPlanner::BuiltinPlanner(std::string name, planners::PlannerParams params, ScenarioRef scenario)
    : name_(std::move(name)), params_(std::move(params)) {
  planners::planner_spec(name_);  // an unknown name fails here, listing the known ones
  planners::validate_params(params_);
  if (scenario) configure(scenario);
}

void BuiltinPlanner::configure(const ScenarioRef& scenario) {
  context_ = scenario->context();
  planner_ = planners::make_planner(name_, *context_, params_);
  scenario_ = scenario;
}

sim::Command BuiltinPlanner::decide(const ObservationHandle& obs, PyRng& rng) {
  if (!planner_) {
    if (!obs.scenario) throw InputError("planner '" + name_ + "': the observation carries no scenario");
    configure(obs.scenario);
  } else if (obs.scenario && obs.scenario->scenario() != scenario_->scenario()) {
    throw InputError("planner '" + name_ + "' was made for scenario '" + scenario_->scenario()->name +
                     "', not '" + obs.scenario->scenario()->name + "': make one per scenario");
  }
  Rng& r = rng.get();
  py::gil_scoped_release release;
  return planner_->decide(obs.obs, r);
}

const sim::DecisionStats& BuiltinPlanner::stats() const {
  static const sim::DecisionStats none;
  return planner_ ? planner_->last_stats() : none;
}

nlohmann::json BuiltinPlanner::decision_info() const { return planner_ ? planner_->decision_info() : nullptr; }

namespace {

planners::PlannerParams params_arg(const std::string& planner, const py::handle& params) {
  planners::PlannerParams out;
  if (params.is_none()) return out;
  if (!py::isinstance<py::dict>(params)) throw InputError("params: expected a dict {name: value}");
  for (const auto& [k, v] : params.cast<py::dict>()) {
    const std::string key = py::str(k).cast<std::string>();
    std::string value;
    if (py::isinstance<py::bool_>(v)) {
      value = v.cast<bool>() ? "true" : "false";
    } else {
      value = py::str(v).cast<std::string>();
    }
    out.add(planner + "." + key + "=" + value);
  }
  return out;
}

}  // namespace

void bind_planners(py::module_& m) {
  py::class_<BuiltinPlanner>(m, "RegisteredPlanner",
                             "A planner of the registry driven from Python (porca.make_planner).")
      .def("decide", &BuiltinPlanner::decide, py::arg("observation"), py::arg("rng"))
      .def_property_readonly("name", &BuiltinPlanner::name)
      .def_property_readonly("last_stats", [](const BuiltinPlanner& p) {
        py::dict d;
        for (const auto& v : p.stats().values) d[py::str(v.name)] = v.value;
        return d;
      }, "The last decision's statistics (name -> value).")
      .def_property_readonly("decision_info", [](const BuiltinPlanner& p) { return to_python(p.decision_info()); });

  m.def("make_planner", [](const std::string& name, const py::object& params, const py::object& scenario) {
    return BuiltinPlanner(name, params_arg(name, params), scenario.is_none() ? nullptr : scenario_arg(scenario));
  }, py::arg("name"), py::arg("params") = py::none(), py::arg("scenario") = py::none(),
        "A planner by name with {param: value} (as --param NAME.param=value). Made for `scenario`, or for the "
        "scenario of the first observation it decides on.");

  m.def("_register_planner", &register_planner, py::arg("name"), py::arg("summary"), py::arg("cls"), py::arg("params"));
}

}  // namespace porca::python
