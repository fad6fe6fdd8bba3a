#include "planners/trial_setup.h"

#include <cmath>

#include "planners/registry.h"
#include "core/input_error.h"

namespace porca::planners {

ScenarioContext::ScenarioContext(sim::ScenarioPtr scenario) : scenario_(scenario) {
  if (!scenario->path.plan) {
    initial_path_ = sim::waypoint_path(*scenario);
    return;
  }
  astar_ = std::make_unique<HybridAStar>(scenario);
  const auto plan = astar_->plan(scenario->vehicle.start);
  if (!plan.found) {
    throw InputError(scenario->file + ": /vehicle/goal: no path from /vehicle/start to the goal (" +
                     std::to_string(plan.nodes) +
                     " nodes expanded): it is enclosed or too narrow for the footprint");
  }
  initial_path_ = plan.path;
  initial_plan_ms_ = plan.ms;
}

sim::TrialResult run_named_trial(const ScenarioContext& context, const std::string& planner,
                                 const PlannerParams& params, std::uint64_t seed,
                                 std::string* trace) {
  auto p = make_planner(planner, context, params);
  return run_trial_with(context, *p, seed, trace);
}

sim::TrialOptions trial_options(const ScenarioContext& context, std::string* trace) {
  sim::TrialOptions options;
  options.trace = trace;
  if (const HybridAStar* astar = context.path_planner()) {
    options.replan = [astar](const sim::Pose& pose,
                             const sim::Path& current) -> std::shared_ptr<const sim::Path> {
      const double s = current.project(pose.position);
      const double offset = (current.point_at(s) - pose.position).norm();
      const sim::Vec2 t = current.tangent_at(s);
      const double heading_error =
          std::fabs(std::remainder(std::atan2(t.y(), t.x()) - pose.heading, 2.0 * M_PI));
      if (offset <= 0.5 && heading_error <= 0.5) return nullptr;
      const auto plan = astar->plan(pose);
      return plan.found ? plan.path : nullptr;
    };
  }
  return options;
}

sim::TrialResult run_trial_with(const ScenarioContext& context, sim::Planner& planner, std::uint64_t seed,
                                std::string* trace) {
  return sim::run_trial(context.shared_scenario(), planner, context.initial_path(), seed,
                        trial_options(context, trace));
}

sim::TrialResult run_named_trial(sim::ScenarioPtr scenario, const std::string& planner,
                                 const PlannerParams& params, std::uint64_t seed,
                                 std::string* trace) {
  const ScenarioContext context(std::move(scenario));
  return run_named_trial(context, planner, params, seed, trace);
}

}  // namespace porca::planners
