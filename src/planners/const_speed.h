// Const-Speed (the paper's §VI-B baseline): drives along the path at one speed, whatever the
// pedestrians do. The paper sets that speed to POMDP-PORCA's average speed in the same scenario
// (the benchmark does so); otherwise `const-speed.speed` or the scenario's vehicle.default_speed.
#pragma once

#include "planners/planner_spec.h"
#include "sim/planner_interface.h"

namespace porca::planners {

struct ConstSpeedParams {
  double speed = 0.0;  ///< m/s: the table's default is the scenario's vehicle.default_speed.
};

const core::FieldTable<ConstSpeedParams>& const_speed_fields();
const PlannerSpec& const_speed_spec();

class ConstSpeed final : public sim::Planner {
 public:
  explicit ConstSpeed(double speed) : speed_(speed) {}
  std::string_view name() const override { return "const-speed"; }
  sim::Command decide(const sim::Observation&, Rng&) override {
    sim::Command c;
    c.target_speed = speed_;
    return c;
  }
  double speed() const { return speed_; }

 private:
  double speed_;  ///< m/s, (0, max_speed].
};

}  // namespace porca::planners
