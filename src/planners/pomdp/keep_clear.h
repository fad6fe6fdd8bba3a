// Keep clear of narrow passages: pomdp-adaptive's second safety layer (docs/PLANNERS.md).
//
// Where the path runs past a wall with less than a person's width between the footprint and the
// wall, a vehicle that stops closes the passage. People who walk by forces straight at their goal
// (the social force crowd) then press into the gap beside it and stay there: every move would
// touch someone, and the vehicle stands for good (the plaza's social force world, where the
// oracle, POMDP-PORCA told the crowd's model, stands the same way). A driver's rule prevents it:
// do not enter a narrow passage unless it is clear. The rule looks only at the static map and
// the people seen now; the search still decides everything else, inside a passage included.
#pragma once

#include <vector>

#include "sim/planner_interface.h"
#include "sim/scenario.h"

namespace porca::planners {

struct KeepClearParams {
  /// Whether the rule acts at all (off: the search's action always stands).
  bool on = false;
  /// m, [0, 5]: a stretch of the path is narrow where the footprint passes a wall closer than
  /// this. 0.8 is a walker's width (0.6 m) with a hand's breadth to spare. Larger holds the
  /// vehicle before wider gaps (slower, in any crowd); smaller lets it stop where a person no
  /// longer fits past.
  double gap = 0.8;
  /// m, [0, 10]: the passage is clear when nobody is closer than this to the footprint anywhere
  /// along the narrow stretch. 1 m is about what a walker covers in the 1/3 s between two
  /// decisions plus their own radius and the stretch's entry, so that someone about to step in
  /// counts too. Larger waits for emptier passages.
  double margin = 1.0;
};

class KeepClear {
 public:
  KeepClear(const sim::Scenario& scenario, const KeepClearParams& params);

  /// Does `action` (0 ACCELERATE, 1 MAINTAIN, 2 DECELERATE) commit the vehicle to entering a
  /// narrow stretch ahead that is not clear? Committed means that braking every period from the
  /// next one on would no longer stop the footprint short of the stretch (control noise aside).
  /// Never true for DECELERATE, on a map without walls, or once the footprint is in a stretch.
  bool holds(const sim::Observation& obs, int action) const;
  bool on() const { return params_.on; }

 private:
  /// m: the gap between the footprint centred at arc `centre` of the path and the nearest wall.
  double wall_gap(const sim::Path& path, double centre) const;
  bool narrow(const sim::Path& path, double centre) const { return wall_gap(path, centre) < params_.gap; }
  /// Is anyone within margin of the footprint at any centre arc in [begin, end]?
  bool occupied(const sim::Observation& obs, double begin, double end) const;
  /// m: how far the footprint's centre travels while braking every period from `speed` to rest.
  double braking_distance(double speed) const;

  const sim::Scenario& scenario_;
  KeepClearParams params_;
  std::vector<sim::Vec2> wall_vertices_;
};

}  // namespace porca::planners
