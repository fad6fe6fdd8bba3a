#include "planners/const_speed.h"

namespace porca::planners {

const core::FieldTable<ConstSpeedParams>& const_speed_fields() {
  using F = core::Fields<ConstSpeedParams>;
  static const core::FieldTable<ConstSpeedParams> table(ConstSpeedParams{}, {
      F::number("speed", "m/s", core::above(0.0, "vehicle.max_speed"), &ConstSpeedParams::speed,
                "the one speed it drives (the benchmark sets POMDP-PORCA's average speed, as the paper does)")
          .default_from("vehicle.default_speed"),
  });
  return table;
}

const PlannerSpec& const_speed_spec() {
  static const PlannerSpec spec = [] {
    PlannerSpec s = make_planner_spec<ConstSpeedParams>(
        "const-speed", "drives the path at one speed (default: the scenario's vehicle.default_speed)",
        const_speed_fields(),
        [](const ConstSpeedParams& p, const ScenarioContext&) { return std::make_unique<ConstSpeed>(p.speed); });
    s.matched = MatchedParameter{"speed", "pomdp-porca", [](const sim::TrialResult& r) { return r.mean_speed; },
                                 "const_speed"};
    return s;
  }();
  return spec;
}

}  // namespace porca::planners
