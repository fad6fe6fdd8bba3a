#include "planners/registry.h"

#include <algorithm>

#include "planners/const_speed.h"
#include "sim/input_error.h"

namespace porca::planners {

const std::vector<PlannerInfo>& planner_infos() {
  static const std::vector<PlannerInfo> infos = {
      {"const-speed",
       "drives the path at one speed (default: the scenario's vehicle.default_speed)",
       {{"speed", "m/s, (0, vehicle.max_speed]; default vehicle.default_speed"}}},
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

std::unique_ptr<sim::Planner> make_planner(const std::string& name, const sim::Scenario& scenario,
                                           const PlannerParams& params) {
  const auto& veh = scenario.vehicle;
  if (name == "const-speed") {
    return std::make_unique<ConstSpeed>(
        params.number(name, "speed", veh.default_speed, 1e-3, veh.max_speed));
  }
  std::string names;
  for (const auto& p : planner_names()) names += (names.empty() ? "" : ", ") + p;
  throw InputError("unknown planner '" + name + "' (planners: " + names + ")");
}

}  // namespace porca::planners
