#include "planners/registry.h"

#include <algorithm>

#include "planners/const_speed.h"
#include "planners/dynamic_hybrid_astar.h"
#include "planners/reactive.h"
#include "planners/trial_setup.h"
#include "sim/input_error.h"

namespace porca::planners {

const std::vector<PlannerInfo>& planner_infos() {
  static const std::vector<PlannerInfo> infos = {
      {"const-speed",
       "drives the path at one speed (default: the scenario's vehicle.default_speed)",
       {{"speed", "m/s, (0, vehicle.max_speed]; default vehicle.default_speed"}}},
      {"reactive",
       "brakes when the nearest pedestrian ahead in the path corridor is closer than d_near",
       {{"d_near", "m, (0, 50]; default 2"},
        {"d_far", "m, [d_near, 50]; default 4"},
        {"corridor_margin", "m, [0, 10]; default 0.5"},
        {"lookahead", "m, (0, 100]; default 15"}}},
      {"dynamic-hybrid-astar",
       "hybrid A* over (x, y, heading, speed, time) against constant-velocity pedestrians; steers",
       {{"horizon", "s, (0, 20]; default 2"},
        {"steering_samples", "odd, [1, 9]; default 5"},
        {"safety_margin", "m, [0, 2]; default 0.1"},
        {"max_expansions", "[1, 1e7]; default 3000"},
        {"speed_change_penalty", "s, [0, 10]; default 0.1"},
        {"lateral_penalty", "s/(s m), [0, 10]; default 0.5"}}},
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
                                   [&](const ParamInfo& p) { return p.name == name; });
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
  const auto& veh = context.scenario().vehicle;
  if (name == "const-speed") {
    return std::make_unique<ConstSpeed>(
        params.number(name, "speed", veh.default_speed, 1e-3, veh.max_speed));
  }
  if (name == "reactive") {
    ReactiveParams p;
    p.d_near = params.number(name, "d_near", p.d_near, 1e-3, 50.0);
    p.d_far = params.number(name, "d_far", std::max(p.d_far, p.d_near), p.d_near, 50.0);
    p.corridor_margin = params.number(name, "corridor_margin", p.corridor_margin, 0.0, 10.0);
    p.lookahead = params.number(name, "lookahead", p.lookahead, 1e-3, 100.0);
    return std::make_unique<Reactive>(veh, p);
  }
  if (name == "dynamic-hybrid-astar") {
    DynamicHybridAStarParams p;
    p.horizon = params.number(name, "horizon", p.horizon, 1e-3, 20.0);
    p.steering_samples =
        static_cast<int>(params.integer(name, "steering_samples", p.steering_samples, 1, 9));
    if (p.steering_samples % 2 == 0) {
      throw InputError("--param dynamic-hybrid-astar.steering_samples=" +
                       std::to_string(p.steering_samples) + ": expected an odd number");
    }
    p.safety_margin = params.number(name, "safety_margin", p.safety_margin, 0.0, 2.0);
    p.max_expansions = params.integer(name, "max_expansions", p.max_expansions, 1, 10000000);
    p.speed_change_penalty =
        params.number(name, "speed_change_penalty", p.speed_change_penalty, 0.0, 10.0);
    p.lateral_penalty = params.number(name, "lateral_penalty", p.lateral_penalty, 0.0, 10.0);
    return std::make_unique<DynamicHybridAStar>(context.scenario(), p);
  }
  std::string names;
  for (const auto& p : planner_names()) names += (names.empty() ? "" : ", ") + p;
  throw InputError("unknown planner '" + name + "' (planners: " + names + ")");
}

}  // namespace porca::planners
