// What a planner declares about itself, in its own file: its name, one line of meaning, its
// parameter table (core/field_table.h: units, ranges, cross-field rules) and how to build it. The
// registry (registry.h) is a plain list of these; the CLI, the benchmark and the docs read
// nothing else, so a new planner is one file and one list entry (CONTRIBUTING.md).
//
// Parameters are read once per (run, scenario), by the same table reader as scenario files: the
// `--param NAME.KEY=VALUE` values of one planner become one object read in table order, so that
// the order of the flags never changes the verdict and a bound may name a field read before it
// (`reactive.d_far` is at least `d_near`) or a scenario field (`vehicle.max_speed`).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planners/planner_params.h"
#include "planners/trial_setup.h"
#include "core/field_table.h"
#include "sim/planner_interface.h"
#include "sim/scenario.h"
#include "sim/trial.h"

namespace porca::planners {

/// A planner configured for one scenario: its parameters read and checked, ready to build one
/// instance per trial (any thread).
struct ConfiguredPlanner {
  std::function<std::unique_ptr<sim::Planner>()> make;
  /// The configured value of a number or integer parameter by name (what a record shows).
  std::function<double(const std::string& param)> number;
};

/// A parameter the benchmark fills from another planner's trials when the user gives none: the
/// paper's Const-Speed drives at POMDP-PORCA's mean speed in the same scenario (§VI-B).
struct MatchedParameter {
  std::string param;  ///< This planner's parameter ("speed").
  std::string to;     ///< The planner whose trials set it ("pomdp-porca").
  /// What the value is the mean of, over `to`'s successful trials of the scenario; clamped into
  /// the parameter's range. With no success, the parameter's default.
  double (*of)(const sim::TrialResult&) = nullptr;
  /// The key under which trial lines, summary rows and the manifest record the value.
  std::string key;
};

struct PlannerSpec {
  std::string name;     ///< As the CLI spells it: lower case, words joined by '-'.
  std::string summary;  ///< One line for `porca list` and docs/PLANNERS.md.
  std::vector<core::FieldSpec> params;
  /// Reads this planner's values of `params` for `context`'s scenario. Throws InputError.
  std::function<ConfiguredPlanner(const PlannerParams& params, const ScenarioContext& context)> configure;
  std::optional<MatchedParameter> matched;
};

/// Resolves the scenario fields that planner tables name (sim::scenario_value on `scenario`).
core::Resolve resolver(const sim::Scenario& scenario);

/// `planner`'s values in `params` as one flag object for the table reader: each value as the
/// JSON its field's kind reads (a number, a word, true/false), or as the text it was when it is
/// not one, so that the reader's message names it.
JsonValue param_object(const std::vector<core::FieldSpec>& fields, const std::string& planner,
                            const PlannerParams& params, nlohmann::json& storage);

/// Reads `planner`'s parameters from `params` through `table` (defaults, ranges, rules).
/// Throws InputError "--param PLANNER.NAME=VALUE: expected ...".
template <class P>
P read_planner_params(const core::FieldTable<P>& table, const std::string& planner, const PlannerParams& params,
                      const core::Resolve& scenario) {
  nlohmann::json storage;
  JsonValue object = param_object(table.specs(), planner, params, storage);
  P out = table.defaults();
  table.read(object, out, scenario);
  return out;
}

/// The spec of a planner whose parameters are the struct P of `table`: `make` builds one for a
/// trial; `check` (optional) adds rules the table cannot say, throwing InputError.
template <class P>
PlannerSpec make_planner_spec(std::string name, std::string summary, const core::FieldTable<P>& table,
                              std::function<std::unique_ptr<sim::Planner>(const P&, const ScenarioContext&)> make,
                              std::function<void(const P&, const std::string& name)> check = {}) {
  PlannerSpec s;
  s.name = name;
  s.summary = std::move(summary);
  s.params = table.specs();
  s.configure = [&table, name, make = std::move(make), check = std::move(check)](
                    const PlannerParams& params, const ScenarioContext& context) {
    const P p = read_planner_params(table, name, params, resolver(context.scenario()));
    if (check) check(p, name);
    ConfiguredPlanner c;
    c.make = [p, make, &context] { return make(p, context); };
    c.number = [p, &table](const std::string& param) {
      for (const auto& f : table.fields()) {
        if (f.spec.name == param && f.get) return f.get(p);
      }
      throw std::logic_error("planner spec: no number parameter '" + param + "'");
    };
    return c;
  };
  return s;
}

}  // namespace porca::planners
