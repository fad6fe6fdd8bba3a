// Dynamic-Hybrid-A* (the paper's §VI-B baseline): hybrid A* with speed and time in the state and
// pedestrians, predicted at constant velocity, in the collision check; re-planned every planner
// period over a receding horizon. It steers and sets the speed itself. It models neither
// intentions nor interactions, and trusts its prediction (no uncertainty).
//
// State (x, y, heading, speed, t). Successors: steering_samples steering values x {ACCELERATE,
// MAINTAIN, DECELERATE}, each held for one planner period. A successor is kept when its footprint
// is clear of the static map and of every pedestrian's predicted disc (plus `safety_margin`) at
// `checks` instants along the period. Cost = time + speed_change_penalty per speed change +
// steer_penalty x |steer|/max_steer per second + lateral_penalty x offset from the path per
// second. Heuristic = remaining path length / v_max. A node at the horizon or the goal ends the
// search; the cheapest such plan's first move is taken. With no safe plan within the expansion
// budget: DECELERATE and follow the path (the safe fallback).
#pragma once

#include "planners/path/distance_grid.h"
#include "planners/planner_spec.h"
#include "sim/planner_interface.h"

namespace porca::planners {

/// Defaults; the ranges `--param` enforces are the entries of dynamic_hybrid_astar_fields().
struct DynamicHybridAStarParams {
  double horizon = 2.0;              ///< s: how far ahead each plan looks.
  int steering_samples = 5;          ///< Odd.
  double safety_margin = 0.1;        ///< m: clearance kept from predicted pedestrians.
  double static_margin = 0.1;        ///< m: clearance kept from the static map.
  int checks = 3;                    ///< Collision checks per period.
  double speed_change_penalty = 0.1; ///< s per ACCELERATE/DECELERATE.
  double steer_penalty = 0.2;        ///< s per s at full lock.
  double lateral_penalty = 0.5;      ///< s per s per m off the path.
  double cell = 0.3;                 ///< m: x-y cell of the closed set.
  int heading_bins = 36;
  long long max_expansions = 3000;   ///< Budget per decision.
  double range = 15.0;               ///< m: pedestrians farther than this are ignored.
};

const core::FieldTable<DynamicHybridAStarParams>& dynamic_hybrid_astar_fields();
const PlannerSpec& dynamic_hybrid_astar_spec();

class DynamicHybridAStar final : public sim::Planner {
 public:
  DynamicHybridAStar(sim::ScenarioPtr scenario, const DynamicHybridAStarParams& params);
  std::string_view name() const override { return "dynamic-hybrid-astar"; }
  sim::Command decide(const sim::Observation& obs, Rng& rng) override;
  const sim::DecisionStats& last_stats() const override { return stats_; }

 private:
  sim::ScenarioPtr scenario_;
  DynamicHybridAStarParams params_;
  DistanceGrid grid_;
  sim::DecisionStats stats_;
};

}  // namespace porca::planners
