// One trial end to end (docs/DESIGN.md, "data flow"): the world, the planner every
// planner period, the metrics, and on request a per-step trace.
//
// Streams: the crowd's initial state from derive_seed(seed, "crowd"), the world's noise and new
// goals from derive_seed(seed, "world"), the vehicle's control noise from (seed, "vehicle"), the
// planner's own stream from (seed, "planner"). So every planner meets the same crowd for the same
// seed, and a trial's numbers depend on nothing but (scenario, planner, parameters, seed).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/planner_interface.h"
#include "sim/scenario.h"

namespace porca::sim {

class World;

struct TrialResult {
  std::string scenario;
  std::string planner;
  std::uint64_t seed = 0;
  bool reached_goal = false;
  double travel_time_s = 0.0;  ///< Time to the goal (valid when reached_goal), else the time run.
  int collisions = 0;          ///< New contacts while moving toward the pedestrian.
  int contacts = 0;            ///< Every new vehicle-pedestrian contact while moving.
  bool collided = false;
  int accelerations = 0;       ///< ACCELERATE actions chosen.
  int decelerations = 0;       ///< DECELERATE actions chosen.
  double min_clearance_m = 0.0;  ///< Smallest footprint-to-pedestrian distance (negative: overlap).
  double distance_m = 0.0;     ///< Distance driven.
  double mean_speed = 0.0;     ///< distance_m / time run.
  int decisions = 0;
  double planning_ms_mean = 0.0, planning_ms_p50 = 0.0, planning_ms_p95 = 0.0,
         planning_ms_p99 = 0.0, planning_ms_max = 0.0;
  int timeouts = 0;            ///< Decisions whose budget ran out.
  /// The planner's own statistics (DecisionStats::values), each its mean per decision, in the
  /// order the planner first reported them.
  std::vector<std::pair<std::string, double>> planner_stats;
  /// The mean per decision of the planner statistic `name`; 0 when it reports none.
  double planner_stat(std::string_view name) const;
  /// The values of the metrics measured by meters (metric_spec.h), by metric name, in list order;
  /// each is a field of the trial record (null: nothing measured).
  std::vector<std::pair<std::string, std::optional<double>>> measures;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;  ///< sim_time_s / wall_time_s.
  int pedestrians = 0;
  /// Imported scenarios only (Scenario::recording): new overlaps of our footprint with a recorded
  /// vehicle while moving, and the recorded human driver's travel time on the same clip.
  int vehicle_contacts = 0;
  std::optional<double> human_travel_time_s;

  /// The fields of `porca run` and of one trials.jsonl line. wall-clock fields are the only
  /// ones that vary between identical runs.
  /// Without timing, only fields that are the same in every identical run (for traces).
  nlohmann::json to_json(bool with_timing = true) const;
  static TrialResult from_json(const nlohmann::json& j);
};

/// Sums of a planner's statistics over decisions, by name in first-reported order.
class PlannerStatSums {
 public:
  void add(const DecisionStats& stats);
  /// Means over `decisions` (a statistic a decision did not report counts as 0 there).
  std::vector<std::pair<std::string, double>> means(double decisions) const;

 private:
  std::vector<std::pair<std::string, double>> sums_;
};

struct TrialOptions {
  /// Called every planner period when the scenario's path is "plan": a new path from the
  /// vehicle's pose, or null to keep the current one.
  std::function<std::shared_ptr<const Path>(const Pose& pose, const Path& current)> replan;
  /// When set, the whole trial is written here as JSON (see docs/SCENARIOS.md, "trace").
  std::string* trace = nullptr;
  /// When set, called with the world once it is built and after every physics step: for
  /// instruments that compare a planner's view with the hidden ground truth (bench/belief_eval).
  std::function<void(const World&)> on_step;
};

/// Runs one trial. `path` is the initial path (the scenario's waypoints or a planned one).
TrialResult run_trial(const ScenarioPtr& scenario, Planner& planner,
                      std::shared_ptr<const Path> path, std::uint64_t seed,
                      const TrialOptions& options = {});

/// The scenario's waypoint path (throws InputError for "plan": the caller must plan it).
std::shared_ptr<const Path> waypoint_path(const Scenario& scenario);

}  // namespace porca::sim
