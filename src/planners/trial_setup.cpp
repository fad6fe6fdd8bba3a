#include "planners/trial_setup.h"

#include "planners/registry.h"

namespace porca::planners {

sim::TrialResult run_named_trial(const sim::Scenario& scenario, const std::string& planner,
                                 const PlannerParams& params, std::uint64_t seed,
                                 std::string* trace) {
  auto p = make_planner(planner, scenario, params);
  sim::TrialOptions options;
  options.trace = trace;
  return sim::run_trial(scenario, *p, sim::waypoint_path(scenario), seed, options);
}

}  // namespace porca::planners
