// Reactive-Controller (the paper's §VI-B baseline): brakes for the nearest pedestrian ahead.
// D = distance from the vehicle's footprint to the nearest pedestrian (disc) ahead of it within
// the path corridor; DECELERATE if D < d_near, ACCELERATE if D > d_far, else MAINTAIN. It models
// neither intentions nor interactions, so it waits for people who would have made way.
#pragma once

#include <limits>

#include "planners/planner_spec.h"
#include "sim/planner_interface.h"

namespace porca::planners {

/// Defaults; the ranges `--param` enforces are the entries of reactive_fields().
struct ReactiveParams {
  double d_near = 2.0;    ///< m: closer than this, brake. The paper gives none.
  double d_far = 4.0;     ///< m: farther than this, speed up.
  /// m, >= 0: the corridor is the path swept by the footprint, widened by this on each side.
  double corridor_margin = 0.5;
  double lookahead = 15.0;  ///< m along the path: pedestrians further ahead are ignored.
};

/// D of the paper for an observation; infinity when nobody is ahead in the corridor.
double nearest_ahead_distance(const sim::Observation& obs, const sim::VehicleSpec& vehicle,
                              const ReactiveParams& params);

const core::FieldTable<ReactiveParams>& reactive_fields();
const PlannerSpec& reactive_spec();

class Reactive final : public sim::Planner {
 public:
  Reactive(const sim::VehicleSpec& vehicle, const ReactiveParams& params)
      : vehicle_(vehicle), params_(params) {}
  std::string_view name() const override { return "reactive"; }
  sim::Command decide(const sim::Observation& obs, Rng&) override {
    const double d = nearest_ahead_distance(obs, vehicle_, params_);
    sim::Command c;
    c.action = d < params_.d_near   ? sim::SpeedAction::kDecelerate
               : d > params_.d_far ? sim::SpeedAction::kAccelerate
                                   : sim::SpeedAction::kMaintain;
    return c;
  }

 private:
  sim::VehicleSpec vehicle_;
  ReactiveParams params_;
};

}  // namespace porca::planners
