#include "planners/registry.h"

#include <algorithm>
#include <stdexcept>

#include "planners/const_speed.h"
#include "planners/dynamic_hybrid_astar.h"
#include "planners/pomdp/pomdp_planner.h"
#include "planners/reactive.h"
#include "core/input_error.h"

namespace porca::planners {

namespace {

std::vector<const PlannerSpec*>& planner_list() {
  static std::vector<const PlannerSpec*> specs = {
      &const_speed_spec(),
      &reactive_spec(),
      &dynamic_hybrid_astar_spec(),
      &pomdp_pref_vel_spec(),
      &pomdp_porca_spec(),
      &pomdp_adaptive_spec(),
  };
  return specs;
}

std::string joined_names() {
  std::string names;
  for (const auto& p : planner_names()) names += (names.empty() ? "" : ", ") + p;
  return names;
}

const PlannerSpec* find(const std::string& name) {
  for (const PlannerSpec* s : planner_list()) {
    if (s->name == name) return s;
  }
  return nullptr;
}

}  // namespace

const std::vector<const PlannerSpec*>& planner_specs() { return planner_list(); }

const std::vector<std::string>& paper_planner_names() {
  static const std::vector<std::string> names = {"const-speed", "reactive", "dynamic-hybrid-astar", "pomdp-pref-vel",
                                                 "pomdp-porca"};
  return names;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const PlannerSpec* s : planner_list()) names.push_back(s->name);
  return names;
}

const PlannerSpec& planner_spec(const std::string& name) {
  if (const PlannerSpec* s = find(name)) return *s;
  throw InputError("unknown planner '" + name + "' (planners: " + joined_names() + ")");
}

void add_planner(const PlannerSpec& spec) {
  if (find(spec.name)) throw std::invalid_argument("add_planner: a planner '" + spec.name + "' exists already");
  planner_list().push_back(&spec);
}

void validate_params(const PlannerParams& params) {
  for (const auto& [key, value] : params.values()) {
    const std::string planner = key.substr(0, key.find('.'));
    const std::string name = key.substr(key.find('.') + 1);
    const PlannerSpec* spec = find(planner);
    if (!spec) {
      throw InputError("--param " + key + "=" + value + ": unknown planner '" + planner +
                       "' (planners: " + joined_names() + ")");
    }
    const bool known = std::any_of(spec->params.begin(), spec->params.end(),
                                   [&](const core::FieldSpec& p) { return p.name == name; });
    if (!known) {
      std::string names;
      for (const auto& p : spec->params) names += (names.empty() ? "" : ", ") + p.name;
      throw InputError("--param " + key + "=" + value + ": unknown parameter of " + planner +
                       " (its parameters: " + names + ")");
    }
  }
}

ConfiguredPlanner configure_planner(const std::string& name, const ScenarioContext& context,
                                    const PlannerParams& params) {
  return planner_spec(name).configure(params, context);
}

std::unique_ptr<sim::Planner> make_planner(const std::string& name, const ScenarioContext& context,
                                           const PlannerParams& params) {
  return configure_planner(name, context, params).make();
}

}  // namespace porca::planners
