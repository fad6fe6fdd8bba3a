// porca.load_scenario, porca.Scenario and the tables of what there is: planners, models and
// metrics, each with its parameters as the specs declare them.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "core/field_table.h"
#include "core/input_error.h"
#include "planners/registry.h"
#include "sim/metric_spec.h"
#include "sim/model_spec.h"
#include "sim/scenario_settings.h"

namespace porca::python {

std::shared_ptr<const planners::ScenarioContext> ScenarioHandle::context() const {
  std::lock_guard lock(mutex_);
  if (!context_) context_ = std::make_shared<const planners::ScenarioContext>(scenario_);
  return context_;
}

ScenarioRef load_scenario(const std::string& path, const std::vector<std::string>& settings) {
  std::vector<sim::ScenarioSetting> parsed;
  for (const auto& item : settings) parsed.push_back(sim::parse_setting(item, "set"));
  const std::string file = sim::resolve_scenario_path(path);
  return std::make_shared<ScenarioHandle>(sim::load_scenario(file, parsed), file, settings);
}

ScenarioRef scenario_arg(const py::handle& arg) {
  if (py::isinstance<ScenarioHandle>(arg)) return arg.cast<ScenarioRef>();
  if (py::isinstance<py::str>(arg)) return load_scenario(arg.cast<std::string>(), {});
  // os.PathLike
  if (py::hasattr(arg, "__fspath__")) return load_scenario(py::str(arg.attr("__fspath__")()).cast<std::string>(), {});
  throw InputError("scenario: expected a porca.Scenario, a scenario name or a path, got " + type_name(arg));
}

namespace {

const char* kind_name(core::FieldKind kind) {
  switch (kind) {
    case core::FieldKind::kNumber: return "number";
    case core::FieldKind::kInteger: return "integer";
    case core::FieldKind::kChoice: return "choice";
    case core::FieldKind::kFlag: return "flag";
    case core::FieldKind::kText: return "text";
    case core::FieldKind::kValue: return "value";
  }
  return "?";
}

py::list parameter_table(const std::vector<core::FieldSpec>& specs) {
  py::list out;
  for (const auto& s : specs) {
    py::dict d;
    d["name"] = s.name;
    d["kind"] = kind_name(s.kind);
    d["unit"] = s.unit;
    d["range"] = s.range_text();
    d["default"] = s.default_text;
    d["meaning"] = s.meaning;
    if (!s.choices.empty()) d["choices"] = s.choices;
    out.append(d);
  }
  return out;
}

/// Planner or model specs as Python sees them: name, summary, parameter table.
template <class Spec>
py::list spec_list(const std::vector<const Spec*>& specs) {
  py::list out;
  for (const Spec* s : specs) {
    py::dict d;
    d["name"] = s->name;
    d["summary"] = s->summary;
    d["params"] = parameter_table(s->params);
    out.append(d);
  }
  return out;
}

/// The settings as FIELD=VALUE strings: a list of them, or a dict {field: value} (values as
/// JSON, strings as they are).
std::vector<std::string> settings_arg(const py::handle& arg) {
  std::vector<std::string> out;
  if (arg.is_none()) return out;
  if (py::isinstance<py::dict>(arg)) {
    const py::module_ json = py::module_::import("json");
    for (const auto& [k, v] : arg.cast<py::dict>()) {
      const std::string value = py::isinstance<py::str>(v) ? v.cast<std::string>()
                                                            : json.attr("dumps")(v).cast<std::string>();
      out.push_back(py::str(k).cast<std::string>() + "=" + value);
    }
    return out;
  }
  if (py::isinstance<py::str>(arg)) return {arg.cast<std::string>()};
  for (const auto& item : arg) out.push_back(py::str(item).cast<std::string>());
  return out;
}

py::array_t<double> points(const std::vector<Vec2>& ps) {
  py::array_t<double> a({static_cast<py::ssize_t>(ps.size()), py::ssize_t{2}});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    r(static_cast<py::ssize_t>(i), 0) = ps[i].x();
    r(static_cast<py::ssize_t>(i), 1) = ps[i].y();
  }
  return a;
}

}  // namespace

void bind_scenarios(py::module_& m) {
  py::class_<ScenarioHandle, ScenarioRef>(m, "Scenario",
                                          "A validated, compiled scenario (porca.load_scenario). Immutable: "
                                          "with_settings() gives an edited copy.")
      .def_property_readonly("name", [](const ScenarioHandle& s) { return s.scenario()->name; })
      .def_property_readonly("path", &ScenarioHandle::path, "The file it was read from.")
      .def_property_readonly("settings", &ScenarioHandle::settings, "The FIELD=VALUE settings applied.")
      .def_property_readonly("description", [](const ScenarioHandle& s) { return s.scenario()->description; })
      .def_property_readonly("bounds", [](const ScenarioHandle& s) {
        const auto& b = s.scenario()->bounds;
        return std::vector<double>{b.min.x(), b.min.y(), b.max.x(), b.max.y()};
      }, "[x_min, y_min, x_max, y_max] in m.")
      .def_property_readonly("goals", [](const ScenarioHandle& s) { return points(s.scenario()->goals); },
                             "The intentions' goal points, (K, 2) in m.")
      .def_property_readonly("vehicle_start", [](const ScenarioHandle& s) {
        const auto& p = s.scenario()->vehicle.start;
        return std::vector<double>{p.position.x(), p.position.y(), p.heading};
      }, "[x m, y m, heading rad].")
      .def_property_readonly("vehicle_goal", [](const ScenarioHandle& s) {
        const auto& g = s.scenario()->vehicle.goal;
        return std::vector<double>{g.x(), g.y()};
      })
      .def_property_readonly("max_speed", [](const ScenarioHandle& s) { return s.scenario()->vehicle.max_speed; },
                             "m/s.")
      .def_property_readonly("planner_period", [](const ScenarioHandle& s) { return s.scenario()->simulation.planner_period; },
                             "s between decisions.")
      .def_property_readonly("time_limit", [](const ScenarioHandle& s) { return s.scenario()->simulation.time_limit; },
                             "s.")
      .def_property_readonly("crowd_model", [](const ScenarioHandle& s) { return s.scenario()->crowd.model; })
      .def("with_settings", [](const ScenarioHandle& s, const py::object& settings) {
        auto all = s.settings();
        for (auto& x : settings_arg(settings)) all.push_back(std::move(x));
        return load_scenario(s.path(), all);
      }, py::arg("settings"), "A copy with more FIELD=VALUE settings applied (as `--set`).")
      .def("__repr__", [](const ScenarioHandle& s) { return "<porca.Scenario '" + s.scenario()->name + "'>"; });

  m.def("load_scenario", [](const std::string& path, const py::object& settings) {
    return load_scenario(path, settings_arg(settings));
  }, py::arg("path"), py::arg("set") = py::none(),
        "Reads and validates a scenario file (or a shipped scenario by name). `set`: FIELD=VALUE "
        "strings or a {field: value} dict, applied before validation as `porca bench --set` does. "
        "Raises porca.InputError naming the file, the field, the value and the allowed range.");

  m.def("shipped_scenarios", [] {
    std::vector<std::string> names;
    for (const auto& f : sim::shipped_scenarios()) names.push_back(std::filesystem::path(f).stem().string());
    return names;
  });

  m.def("planners", [] { return spec_list(planners::planner_specs()); },
        "Every planner: name, summary and parameter table.");
  m.def("models", [] { return spec_list(sim::model_specs()); },
        "Every crowd motion model: name, summary and parameter table (the keys of crowd.params).");

  m.def("metrics", [] {
    py::list out;
    for (const sim::MetricSpec* s : sim::metric_specs()) {
      py::dict d;
      d["name"] = s->name;
      d["unit"] = s->unit;
      d["meaning"] = s->meaning;
      d["source"] = s->source;
      d["over"] = s->over == sim::Over::kAllTrials ? "all trials" : "successful trials";
      d["aggregate"] = sim::aggregate_text(s->how);
      d["table2"] = s->table2;
      out.append(d);
    }
    return out;
  }, "Every metric of the summary: name, unit, meaning, source, trials counted, aggregate.");
}

}  // namespace porca::python
