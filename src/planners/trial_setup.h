// Puts a trial together: the path (the scenario's waypoints, or hybrid A* for "plan"), the
// planner by name, and sim::run_trial. The unit of work of `porca run`, `porca bench` and
// `porca sweep`.
//
// Re-planning: the paper re-plans its path at 3 Hz. The map is static, so from a pose on the
// current plan the best plan is the rest of that plan; we therefore check at every planner period
// and re-plan from the vehicle's pose when it has left the plan (lateral offset > 0.5 m or
// heading error > 0.5 rad, e.g. after Dynamic-Hybrid-A* steered around someone).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "planners/path/hybrid_astar.h"
#include "planners/planner_params.h"
#include "sim/scenario.h"
#include "sim/trial.h"

namespace porca::planners {

/// Everything trials of one scenario share: the path planner and the initial path, built once.
/// Immutable after construction: one instance serves any number of threads.
class ScenarioContext {
 public:
  /// Throws InputError when the scenario's path must be planned and no path exists.
  explicit ScenarioContext(sim::ScenarioPtr scenario);
  const sim::Scenario& scenario() const { return *scenario_; }
  const sim::ScenarioPtr& shared_scenario() const { return scenario_; }
  std::shared_ptr<const sim::Path> initial_path() const { return initial_path_; }
  /// Null for waypoint paths.
  const HybridAStar* path_planner() const { return astar_.get(); }
  double initial_plan_ms() const { return initial_plan_ms_; }

 private:
  sim::ScenarioPtr scenario_;
  std::unique_ptr<HybridAStar> astar_;
  std::shared_ptr<const sim::Path> initial_path_;
  double initial_plan_ms_ = 0.0;
};

/// The options of every trial of `context`: re-planning the path when it is planned, and the
/// trace when `trace` is set. A sim::TrialRun built with them and context.initial_path() steps
/// the trial run_trial_with() runs.
sim::TrialOptions trial_options(const ScenarioContext& context, std::string* trace = nullptr);

/// One trial of `planner` (built for `context`), re-planning the path when it must.
sim::TrialResult run_trial_with(const ScenarioContext& context, sim::Planner& planner, std::uint64_t seed,
                                std::string* trace = nullptr);

sim::TrialResult run_named_trial(const ScenarioContext& context, const std::string& planner,
                                 const PlannerParams& params, std::uint64_t seed,
                                 std::string* trace = nullptr);

/// Convenience: builds the context for one trial.
sim::TrialResult run_named_trial(sim::ScenarioPtr scenario, const std::string& planner,
                                 const PlannerParams& params, std::uint64_t seed,
                                 std::string* trace = nullptr);

}  // namespace porca::planners
