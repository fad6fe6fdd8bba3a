// Keep clear of narrow passages: pomdp-adaptive's second safety layer (docs/PLANNERS.md).
//
// Where the path runs past a wall with less than a person's width between the footprint and the
// wall, a vehicle that stops closes the passage. People who walk by forces straight at their goal
// (the social force crowd) then press into the gap beside it and stay there: every move would
// touch someone, and the vehicle stands for good (the plaza's social force world, where the
// oracle, POMDP-PORCA told the crowd's model, stands the same way). A driver's rule prevents it:
// do not enter a narrow passage unless it is clear. The rule looks only at the static map, the
// people seen now and whom the belief trusts to make way; the search still decides everything
// else, inside a passage included.
#pragma once

#include <functional>

#include "sim/planner_interface.h"
#include "sim/scenario.h"

namespace porca::planners {

struct KeepClearParams {
  /// Whether the rule acts at all (off: the search's action always stands; pomdp-adaptive's
  /// default is on).
  bool on = false;
  /// m, [0, 5]: a stretch of the path is narrow where the footprint passes a wall closer than
  /// this. 0.8 is a walker's width (0.6 m) with a hand's breadth to spare. Larger holds the
  /// vehicle before wider gaps (slower, in any crowd); smaller lets it stop where a person no
  /// longer fits past.
  double gap = 0.8;
  /// m, [0, 10]: the passage is clear when nobody is (or, with a `horizon`, walking on at their
  /// velocity within it will be) closer than this to the footprint anywhere along the narrow
  /// stretch. 1 m: a walker's stride and a half beyond the footprint, about what a walker covers
  /// between two decisions and a bit. Larger waits for emptier passages; smaller lets in people
  /// who then wedge beside the vehicle.
  double margin = 1.0;
  /// s, [0, 10]: how far ahead people are also walked on at their velocity. 0: where they are
  /// now. Looking ahead would catch a walker about to step in (on present positions a walker
  /// 1.5 m off, heading for the passage, wedged in front once the vehicle was in: development
  /// trial 17, docs/PLANNERS.md), but in the social force plaza's streams the passages were then
  /// never clear: at 1 s the vehicle waited before them for good in 3 of 3 development trials,
  /// over the whole passage (about 7 s) in 5 of 5, where present positions arrived in 17 of 20.
  double horizon = 0.0;
  /// [0, 1]: someone the belief takes for PORCA with more than this is trusted to make way and
  /// does not occupy the passage. People who yield do not wedge themselves beside a standing
  /// vehicle, and a 150-person plaza seldom has an empty passage: counting them made the
  /// vehicle wait there even in a PORCA crowd (docs/PLANNERS.md). 0.9 is the confidence the
  /// belief's own evaluation asks of a classification (`porca belief-eval`, reach_p90); 1 trusts
  /// nobody.
  double trust = 0.9;
};

class KeepClear {
 public:
  KeepClear(const sim::Scenario& scenario, const KeepClearParams& params);

  /// Does `action` (0 ACCELERATE, 1 MAINTAIN, 2 DECELERATE) commit the vehicle to entering a
  /// narrow stretch ahead that is not clear? Committed means that braking every period from the
  /// next one on would no longer stop the footprint short of the stretch (control noise aside).
  /// Never true for DECELERATE, on a map without walls, or once the footprint is in a stretch.
  /// `trusted(i)`: is obs.pedestrians[i] trusted to make way (null: nobody is)?
  bool holds(const sim::Observation& obs, int action,
             const std::function<bool(std::size_t)>& trusted = nullptr) const;
  bool on() const { return params_.on; }
  const KeepClearParams& params() const { return params_; }

 private:
  /// m: the gap between the footprint centred at arc `centre` of the path and the nearest wall.
  double wall_gap(const sim::Path& path, double centre) const;
  bool narrow(const sim::Path& path, double centre) const { return wall_gap(path, centre) < params_.gap; }
  /// Is anyone (not trusted) within margin of the footprint at any centre arc in [begin, end],
  /// now or at their present velocity within `seconds`?
  bool occupied(const sim::Observation& obs, double begin, double end, double seconds,
                const std::function<bool(std::size_t)>& trusted) const;

  const sim::Scenario& scenario_;
  KeepClearParams params_;
};

}  // namespace porca::planners
