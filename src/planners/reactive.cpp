#include "planners/reactive.h"

#include <array>
#include <cmath>

#include "models/vehicle_footprint.h"

namespace porca::planners {

double nearest_ahead_distance(const sim::Observation& obs, const sim::VehicleSpec& vehicle,
                              const ReactiveParams& params) {
  double best = std::numeric_limits<double>::infinity();
  if (obs.path == nullptr) return best;
  const sim::Path& path = *obs.path;
  const models::VehicleAgent v = sim::vehicle_agent(vehicle, obs.vehicle);
  const double front = obs.path_arc + 0.5 * vehicle.length;
  // A disc in the corridor ahead: a pedestrian, or one of another vehicle's covering discs.
  const auto consider = [&](const sim::Vec2& position, double radius) {
    if ((position - v.position).norm() > params.lookahead + vehicle.length) return;
    const double s = path.project(position, obs.path_arc + 0.5 * params.lookahead,
                                  0.5 * params.lookahead + vehicle.length);
    if (s < front - 0.5 * vehicle.length || s > obs.path_arc + params.lookahead) return;
    const double lateral = (path.point_at(s) - position).norm();
    if (lateral > 0.5 * vehicle.width + radius + params.corridor_margin) return;
    // Ahead of the vehicle's centre, and not behind its heading.
    const sim::Vec2 axis(std::cos(v.heading), std::sin(v.heading));
    if ((position - v.position).dot(axis) <= 0.0) return;
    best = std::min(best, models::distance_to_footprint(v, position) - radius);
  };
  for (const auto& p : obs.pedestrians) consider(p.position, p.radius);
  for (const auto& other : obs.vehicles) {
    std::array<models::FootprintDisc, models::kMaxFootprintDiscs> discs;
    const int n = models::vehicle_discs(other, discs);
    for (int k = 0; k < n; ++k) consider(discs[static_cast<std::size_t>(k)].center, discs[static_cast<std::size_t>(k)].radius);
  }
  return best;
}

const core::FieldTable<ReactiveParams>& reactive_fields() {
  using F = core::Fields<ReactiveParams>;
  using core::above;
  using core::in;
  static const core::FieldTable<ReactiveParams> table(ReactiveParams{}, {
      F::number("d_near", "m", above(0.0, 50.0), &ReactiveParams::d_near,
                "brake when the nearest pedestrian ahead in the corridor is closer (the paper gives none)"),
      F::number("d_far", "m", in("d_near", 50.0), &ReactiveParams::d_far, "speed up when they are farther"),
      F::number("corridor_margin", "m", in(0.0, 10.0), &ReactiveParams::corridor_margin,
                "the corridor is the footprint's sweep along the path, widened by this on each side"),
      F::number("lookahead", "m", above(0.0, 100.0), &ReactiveParams::lookahead,
                "pedestrians further ahead along the path are ignored"),
  });
  return table;
}

const PlannerSpec& reactive_spec() {
  static const PlannerSpec spec = make_planner_spec<ReactiveParams>(
      "reactive", "brakes when the nearest pedestrian ahead in the path corridor is closer than d_near",
      reactive_fields(), [](const ReactiveParams& p, const ScenarioContext& context) {
        return std::make_unique<Reactive>(context.scenario().vehicle, p);
      });
  return spec;
}

}  // namespace porca::planners
