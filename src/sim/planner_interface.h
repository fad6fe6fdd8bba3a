// What a planner sees and what it commands (docs/DESIGN.md, "data flow").
//
// The world drives the Planner interface; planners (src/planners/) implement it. An Observation
// holds what a vehicle's sensors give: its own pose, speed and path, and the pedestrians' ids,
// positions and velocities, never their goals or patience.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/agent.h"
#include "sim/path.h"
#include "core/rng.h"
#include "sim/scenario.h"

namespace porca::sim {

/// The paper's speed actions (§V-B2).
enum class SpeedAction : int { kDecelerate = -1, kMaintain = 0, kAccelerate = 1 };

struct ObservedPedestrian {
  int id = 0;
  Vec2 position = Vec2::Zero();  ///< m.
  Vec2 velocity = Vec2::Zero();  ///< m/s.
  double radius = 0.3;           ///< m: the tracker's size estimate.
};

struct Observation {
  double time = 0.0;  ///< s since the trial began.
  Pose vehicle;
  double speed = 0.0;  ///< m/s.
  const Path* path = nullptr;  ///< The path the vehicle follows (never null during a trial).
  double path_arc = 0.0;       ///< m: the vehicle's arc length along it.
  std::vector<ObservedPedestrian> pedestrians;  ///< The people in the scene now.
  /// Other vehicles in the scene (recorded ones, Scenario::recording): they drive their own way,
  /// whatever we do. Empty in the synthetic scenarios.
  std::vector<models::VehicleAgent> vehicles;
};

struct Command {
  SpeedAction action = SpeedAction::kMaintain;
  /// Set by planners that steer (Dynamic-Hybrid-A*): rad, clamped to the steering limit.
  /// Otherwise the path follower steers.
  std::optional<double> steering;
  /// Set by const-speed: the speed is set to this value directly (counts as no action).
  std::optional<double> target_speed;
  /// A new path to follow from now on (a re-planned path); empty keeps the current one.
  std::shared_ptr<const Path> path;
};

/// One statistic of a decision, named by the planner ("trials", "nodes", "depth", ...): the trial
/// record, the summary and `porca planner-bench` carry them without knowing the planner. Names
/// are string literals that outlive the planner (no allocation per decision).
struct PlannerStat {
  const char* name;
  double value;
};

/// Per-decision statistics: the two every planner has, then the planner's own.
struct DecisionStats {
  double ms = 0.0;       ///< Wall time of the decision (filled by the trial loop).
  bool timeout = false;  ///< The budget ran out before the search finished.
  std::vector<PlannerStat> values;

  /// The value named `name`, or 0 when the planner reports none.
  double value(std::string_view name) const {
    for (const auto& v : values) {
      if (name == v.name) return v.value;
    }
    return 0.0;
  }
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string_view name() const = 0;
  /// Called every planner period. `rng` is the planner's own stream.
  virtual Command decide(const Observation& observation, Rng& rng) = 0;
  /// Statistics of the last decision.
  virtual const DecisionStats& last_stats() const {
    static const DecisionStats none;
    return none;
  }
  /// What a replay shows of the last decision (traces store it per decision), or null. The POMDP
  /// planners: {"bounds": [[action, lower, upper], ...], "beliefs": [[id, [p per intention]], ...]}.
  virtual nlohmann::json decision_info() const { return nullptr; }
};

}  // namespace porca::sim
