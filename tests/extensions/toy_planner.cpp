// A contributor's planner, written as CONTRIBUTING.md says: this one file and one entry in a
// list (list.cpp). It drives on unless somebody is within `gap` of the vehicle, and reports how
// near the nearest person was as its own statistic.
#include <limits>
#include <memory>

#include "planners/planner_spec.h"
#include "toys.h"

namespace porca::toys {

namespace {

struct GapParams {
  double gap = 3.0;  ///< m: brake when anybody is closer than this to the vehicle's centre.
};

class StopAndGo final : public sim::Planner {
 public:
  explicit StopAndGo(const GapParams& p) : params_(p) {}
  std::string_view name() const override { return "toy-stop-and-go"; }
  sim::Command decide(const sim::Observation& obs, Rng&) override {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& p : obs.pedestrians) nearest = std::min(nearest, (p.position - obs.vehicle.position).norm());
    stats_.values = {{"nearest_m", std::isfinite(nearest) ? nearest : 0.0}};
    sim::Command c;
    c.action = nearest < params_.gap ? sim::SpeedAction::kDecelerate : sim::SpeedAction::kAccelerate;
    return c;
  }
  const sim::DecisionStats& last_stats() const override { return stats_; }

 private:
  GapParams params_;
  sim::DecisionStats stats_;
};

const core::FieldTable<GapParams>& gap_fields() {
  using F = core::Fields<GapParams>;
  static const core::FieldTable<GapParams> table(GapParams{}, {
      F::number("gap", "m", core::above(0.0, 50.0), &GapParams::gap, "brake when anybody is closer than this"),
  });
  return table;
}

}  // namespace

const planners::PlannerSpec& toy_planner_spec() {
  static const planners::PlannerSpec spec = planners::make_planner_spec<GapParams>(
      "toy-stop-and-go", "brakes while anybody is within gap, else speeds up (a test build's toy)", gap_fields(),
      [](const GapParams& p, const planners::ScenarioContext&) { return std::make_unique<StopAndGo>(p); });
  return spec;
}

}  // namespace porca::toys
