#include "planners/registry.h"

#include <algorithm>

#include "planners/const_speed.h"
#include "planners/planner_fields.h"
#include "planners/dynamic_hybrid_astar.h"
#include "planners/reactive.h"
#include "planners/pomdp/pomdp_planner.h"
#include "models/model_registry.h"
#include "planners/trial_setup.h"
#include "sim/input_error.h"

namespace porca::planners {

const std::vector<PlannerInfo>& planner_infos() {
  static const std::vector<PlannerInfo> infos = {
      {"const-speed", "drives the path at one speed (default: the scenario's vehicle.default_speed)",
       const_speed_fields().specs()},
      {"reactive", "brakes when the nearest pedestrian ahead in the path corridor is closer than d_near",
       reactive_fields().specs()},
      {"dynamic-hybrid-astar",
       "hybrid A* over (x, y, heading, speed, time) against constant-velocity pedestrians; steers",
       dynamic_hybrid_astar_fields().specs()},
      {"pomdp-pref-vel", "DESPOT on the intention POMDP with Pref-Vel pedestrians inside (intentions only)",
       pomdp_fields("pomdp-pref-vel").specs()},
      {"pomdp-porca", "DESPOT on the intention POMDP with PORCA pedestrians inside (the paper's planner)",
       pomdp_fields("pomdp-porca").specs()},
  };
  return infos;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const auto& i : planner_infos()) names.push_back(i.name);
  return names;
}

void validate_params(const PlannerParams& params) {
  for (const auto& [key, value] : params.values()) {
    const std::string planner = key.substr(0, key.find('.'));
    const std::string name = key.substr(key.find('.') + 1);
    const auto& infos = planner_infos();
    const auto it = std::find_if(infos.begin(), infos.end(),
                                 [&](const PlannerInfo& i) { return i.name == planner; });
    if (it == infos.end()) {
      std::string names;
      for (const auto& p : planner_names()) names += (names.empty() ? "" : ", ") + p;
      throw InputError("--param " + key + "=" + value + ": unknown planner '" + planner +
                       "' (planners: " + names + ")");
    }
    const bool known = std::any_of(it->params.begin(), it->params.end(),
                                   [&](const sim::FieldSpec& p) { return p.name == name; });
    if (!known) {
      std::string names;
      for (const auto& p : it->params) names += (names.empty() ? "" : ", ") + p.name;
      throw InputError("--param " + key + "=" + value + ": unknown parameter of " + planner +
                       " (its parameters: " + names + ")");
    }
  }
}

std::unique_ptr<sim::Planner> make_planner(const std::string& name, const ScenarioContext& context,
                                           const PlannerParams& params) {
  const auto& sc = context.scenario();
  const sim::Resolve scenario = resolver(sc);
  if (name == "const-speed") {
    return std::make_unique<ConstSpeed>(read_params(const_speed_fields(), name, params, scenario).speed);
  }
  if (name == "reactive") {
    return std::make_unique<Reactive>(sc.vehicle, read_params(reactive_fields(), name, params, scenario));
  }
  if (name == "dynamic-hybrid-astar") {
    const auto p = read_params(dynamic_hybrid_astar_fields(), name, params, scenario);
    if (p.steering_samples % 2 == 0) {
      throw InputError("--param dynamic-hybrid-astar.steering_samples=" + std::to_string(p.steering_samples) +
                       ": expected an odd number");
    }
    return std::make_unique<DynamicHybridAStar>(context.shared_scenario(), p);
  }
  if (name == "pomdp-porca" || name == "pomdp-pref-vel") {
    const auto c = read_params(pomdp_fields(name), name, params, scenario);
    if (c.despot.max_trials == 0 && c.despot.time_per_move <= 0.0) {
      throw InputError("--param " + name + ".time_per_move: must be > 0 when " + name + ".trials=0");
    }
    return std::make_unique<PomdpPlanner>(name, context.shared_scenario(), models::make_motion_model(c.motion_model, sc.crowd.params),
                                          c.despot, c.pomdp, c.belief);
  }
  std::string names;
  for (const auto& p : planner_names()) names += (names.empty() ? "" : ", ") + p;
  throw InputError("unknown planner '" + name + "' (planners: " + names + ")");
}

}  // namespace porca::planners
