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

/// One trial advanced a planner period at a time, for a caller that decides itself (the Python
/// module's World, a planner driven from outside). run_trial() is this loop with a Planner, so a
/// trial stepped here with the same commands gives the same record.
///
/// Each period: observe() (re-planning the path first when options.replan says so), the caller
/// decides, then step() with the command and the decision's statistics.
class TrialRun {
 public:
  /// `planner` is the name the record and the trace carry.
  TrialRun(const ScenarioPtr& scenario, std::string planner, std::shared_ptr<const Path> path,
           std::uint64_t seed, TrialOptions options = {});
  ~TrialRun();
  TrialRun(const TrialRun&) = delete;
  TrialRun& operator=(const TrialRun&) = delete;

  /// The goal reached or the time limit passed: step() is refused from then on.
  bool done() const;
  /// What the vehicle's sensors give now (a planner never sees more). The same object until the
  /// next step(); the first call of a period re-plans the path when it must.
  const Observation& observe();
  /// The planner's own stream, derived from (seed, "planner").
  Rng& planner_rng() { return planner_rng_; }
  /// Applies `command` for one planner period. `ms` is the decision's wall time as the caller
  /// measured it, `stats` the planner's statistics of it, `decision_info` what the trace stores
  /// for it (Planner::decision_info). Throws std::logic_error when done().
  void step(const Command& command, double ms, const DecisionStats& stats = {},
            const nlohmann::json& decision_info = nullptr);
  /// The record of the trial (once done(), the final one; before, the trial so far). The trace,
  /// when one was asked for, is completed by the first call after done().
  TrialResult result();
  const World& world() const { return *world_; }
  /// The counts so far (collisions, contacts, decisions, distance, ...); result() completes them.
  const TrialResult& so_far() const { return record_; }
  bool reached_goal() const { return reached_; }
  /// The path the vehicle follows now (observe() may have re-planned it).
  const std::shared_ptr<const Path>& path() const { return path_; }
  const Scenario& scenario() const { return *scenario_; }
  std::uint64_t seed() const { return seed_; }
  double time_limit() const;

 private:
  struct Meters;
  ScenarioPtr scenario_;
  std::uint64_t seed_;
  TrialOptions options_;
  Rng world_rng_, vehicle_rng_, planner_rng_;
  std::shared_ptr<const Path> path_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Meters> meters_;
  TrialResult record_;
  Observation obs_;
  const Path* replanned_ = nullptr;  ///< This period's new path, if observe() re-planned.
  bool observed_ = false;
  bool reached_ = false;
  bool finished_ = false;
  std::vector<double> planning_ms_;
  PlannerStatSums stat_sums_;
  double wall_start_s_ = 0.0;
};

/// Runs one trial. `path` is the initial path (the scenario's waypoints or a planned one).
TrialResult run_trial(const ScenarioPtr& scenario, Planner& planner,
                      std::shared_ptr<const Path> path, std::uint64_t seed,
                      const TrialOptions& options = {});

/// The scenario's waypoint path (throws InputError for "plan": the caller must plan it).
std::shared_ptr<const Path> waypoint_path(const Scenario& scenario);

}  // namespace porca::sim
