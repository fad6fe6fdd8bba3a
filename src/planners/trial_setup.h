// Puts a trial together: the path (the scenario's waypoints, or hybrid A* for "plan", re-planned
// at the planner period), the planner by name, and sim::run_trial. The unit of work of
// `porca run`, `porca bench` and `porca sweep`.
#pragma once

#include <cstdint>
#include <string>

#include "planners/planner_params.h"
#include "sim/scenario.h"
#include "sim/trial.h"

namespace porca::planners {

sim::TrialResult run_named_trial(const sim::Scenario& scenario, const std::string& planner,
                                 const PlannerParams& params, std::uint64_t seed,
                                 std::string* trace = nullptr);

}  // namespace porca::planners
