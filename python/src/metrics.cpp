// porca.register_metric: a metric computed by a Python function from each trial's record, entered
// into the metric list as a C++ metric is (sim/metric_spec.h), so that summary.json, summary.csv,
// the plots and porca.metrics() carry it.
#include <cmath>
#include <deque>
#include <map>

#include <pybind11/stl.h>

#include "bindings.h"
#include "core/input_error.h"
#include "core/text_format.h"
#include "sim/metric_spec.h"
#include "sim/trial.h"

namespace porca::python {

namespace {

struct PythonMetric {
  sim::MetricSpec spec;
  py::object* of;  ///< Never released: the metric list keeps the spec for the process's life.
};

std::deque<PythonMetric>& python_metrics() {
  static auto* list = new std::deque<PythonMetric>;
  return *list;
}

sim::Aggregate aggregate_arg(const std::string& how) {
  static const std::map<std::string, sim::Aggregate> names = {
      {"rate", sim::Aggregate::kRate}, {"mean", sim::Aggregate::kMean},    {"average", sim::Aggregate::kAverage},
      {"count", sim::Aggregate::kCount}, {"min", sim::Aggregate::kMin}, {"max", sim::Aggregate::kMax},
      {"median", sim::Aggregate::kMedian}};
  const auto it = names.find(how);
  if (it == names.end()) {
    throw InputError("register_metric: aggregate '" + how + "': expected rate | mean | average | count | min | max | median");
  }
  return it->second;
}

/// The function's value for one trial: a finite number, or None (the trial does not count).
std::optional<double> call_metric(const py::object& of, const std::string& name, const sim::TrialResult& r) {
  py::gil_scoped_acquire gil;
  py::object value;
  try {
    value = of(to_python(r.to_json()));
  } catch (py::error_already_set& e) {
    throw std::runtime_error("metric '" + name + "': its function raised " + e.what());
  }
  if (value.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? 1.0 : 0.0;
  if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value)) {
    throw InputError("metric '" + name + "': its function returned " + type_name(value) +
                     ", expected a number or None");
  }
  const double x = value.cast<double>();
  if (!std::isfinite(x)) throw InputError("metric '" + name + "': its function returned " + format_double(x));
  return x;
}

void register_metric(const std::string& name, const py::object& of, const std::string& unit, const std::string& meaning,
                     const std::string& source, const std::string& aggregate, const std::string& over,
                     const std::string& plot_title) {
  for (const auto& m : python_metrics()) {
    if (m.spec.name != name) continue;
    if (m.of->is(of)) return;
    throw InputError("register_metric: the name '" + name + "' is taken by another function");
  }
  for (const sim::MetricSpec* m : sim::metric_specs()) {
    if (m->name == name) throw InputError("register_metric: '" + name + "' is a built-in metric's name");
  }
  if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
    throw InputError("register_metric: name '" + name + "': expected lower case letters, digits and '_'");
  }
  if (!PyCallable_Check(of.ptr())) throw InputError("register_metric: '" + name + "': `of` must be callable");
  if (over != "all" && over != "successful") {
    throw InputError("register_metric: over '" + over + "': expected all | successful");
  }
  PythonMetric& m = python_metrics().emplace_back(PythonMetric{{}, new py::object(of)});
  m.spec.name = name;
  m.spec.unit = unit;
  m.spec.meaning = meaning;
  m.spec.source = source;
  m.spec.how = aggregate_arg(aggregate);
  m.spec.over = over == "all" ? sim::Over::kAllTrials : sim::Over::kSuccessfulTrials;
  m.spec.plot_title = plot_title;
  const py::object* fn = m.of;
  m.spec.of = [fn, name](const sim::TrialResult& r) { return call_metric(*fn, name, r); };
  sim::add_metric(m.spec);
}

}  // namespace

void bind_metrics(py::module_& m) {
  m.def("register_metric", &register_metric, py::arg("name"), py::arg("of"), py::arg("unit") = "",
        py::arg("meaning") = "", py::arg("source") = "ours", py::arg("aggregate") = "mean", py::arg("over") = "all",
        py::arg("plot_title") = "",
        "Adds a metric: `of(record) -> number | None` on each trial's record (the dict of trials.jsonl); "
        "`aggregate`: rate | mean | average | count | min | max | median; `over`: all | successful trials. "
        "Summaries (summary.json, summary.csv) and plots written from then on carry it.");
}

}  // namespace porca::python
