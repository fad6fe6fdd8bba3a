// Hybrid A* (Dolgov, Thrun, Montemerlo, Diebel 2008/2010; docs/PLANNERS.md): A* over
// (x, y, heading) cells that keeps each node's continuous pose, so every path it returns is
// drivable by a forward-moving car with bounded steering.
//
//  - Successors: arcs of `step` m for `steer_samples` steering angles in [-max_steer, max_steer].
//  - Cost: length, plus `steer_penalty` x |steer| / max_steer per m, plus `steer_change_penalty`
//    per change of steering (smooth paths).
//  - Heuristic: max(turn-then-straight distance ignoring obstacles, 2-D grid distance with
//    obstacles), both lower bounds of the length; so it never exceeds the true cost.
//  - Analytic expansion: from each expanded node within `analytic_range` of the goal, a
//    turn-then-straight shot; taken when it is collision-free.
//  - Collision checks: the footprint's covering discs against a distance grid of the static map,
//    with a clearance `margin`, every `check_spacing` m along each arc.
// The goal is the scenario's vehicle goal, heading free. Forward only (a scooter in a crowd does
// not reverse; the paper's paths are forward).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planners/path/distance_grid.h"
#include "sim/path.h"
#include "sim/scenario.h"

namespace porca::planners {

struct HybridAStarParams {
  double cell = 0.5;                 ///< m, (0, 5]: x-y cell size of the search.
  int heading_bins = 72;             ///< [8, 360]: 5 degrees.
  double step = 0.8;                 ///< m, > cell diagonal so that a step leaves its cell.
  int steer_samples = 5;             ///< Odd, [3, 15].
  double steer_penalty = 0.05;       ///< Per m at full lock.
  double steer_change_penalty = 0.1; ///< Per change of steering.
  double margin = 0.1;               ///< m: clearance kept from the static map.
  double check_spacing = 0.2;        ///< m between collision checks along a motion.
  double analytic_range = 12.0;      ///< m: try the analytic shot within this of the goal.
  long long max_expansions = 400000; ///< Budget; the search also ends when the open set empties.
};

struct PathPlan {
  bool found = false;
  std::shared_ptr<const sim::Path> path;  ///< Polyline every ~0.2 m, ending at the goal.
  std::vector<sim::Pose> poses;           ///< The same points with headings.
  double length_m = 0.0;
  double cost = 0.0;
  long long nodes = 0;  ///< Expanded nodes.
  double ms = 0.0;
};

class HybridAStar {
 public:
  /// Builds the distance grid and the 2-D heuristic grid from the goal once.
  HybridAStar(sim::ScenarioPtr scenario, const HybridAStarParams& params = {});

  /// Plans from `start` to the scenario's vehicle goal. The start pose itself is not checked
  /// (the vehicle may have drifted close to an obstacle); everything after it is.
  PathPlan plan(const sim::Pose& start) const;

  /// The search heuristic at a pose (m).
  double heuristic(const sim::Pose& pose) const;
  /// The cost the search assigns to a path of poses (length + penalties), for tests.
  double turning_radius() const { return radius_; }
  const DistanceGrid& grid() const { return grid_; }
  bool pose_free(const sim::Pose& p) const { return grid_.footprint_free(p, params_.margin); }

 private:
  double grid_heuristic(const Vec2& p) const;
  /// A finishing move: the shorter turn-then-straight shot from `from` to the goal whose poses (at
  /// the check spacing) are all free. Its poses and length, or no poses when neither side is free.
  struct Shot {
    std::vector<sim::Pose> poses;
    double length = 0.0;
  };
  Shot analytic_shot(const sim::Pose& from) const;
  /// The search's (x, y, heading) cell of a pose, or -1 outside the grid.
  long long cell_of(const sim::Pose& p) const;

  struct SearchNode {
    sim::Pose pose;
    double g;    ///< Cost from the start.
    int parent;  ///< Index of the node it was reached from; -1 for the start.
    int steer;   ///< Index of the steering angle that reached it.
  };
  /// The steering angles of an expansion, evenly spaced across [-max_steer, max_steer].
  std::vector<double> steering_angles() const;
  /// Footprint checks along one step of arc (every check_spacing or closer).
  int checks_per_step() const;
  /// One step of arc from `from` at `steer`, its footprint checked along the way: the pose it
  /// ends at, or nothing when it hits the map.
  std::optional<sim::Pose> drive_step(const sim::Pose& from, double steer) const;
  /// Fills `result`'s path from the chain of nodes ending at `goal_node`, each arc re-driven at the
  /// check spacing, then `tail` (the analytic shot) or, without one, the goal point.
  void walk_back(const std::vector<SearchNode>& nodes, int goal_node, const std::vector<sim::Pose>& tail,
                 const std::vector<double>& steers, PathPlan& result) const;

  sim::ScenarioPtr scenario_;
  HybridAStarParams params_;
  DistanceGrid grid_;
  double radius_;
  Vec2 goal_;
  // 2-D Dijkstra distances from the goal (m), on the search's x-y cells; infinity if blocked.
  int hcols_ = 0, hrows_ = 0;
  std::vector<double> hdist_;
};

}  // namespace porca::planners
