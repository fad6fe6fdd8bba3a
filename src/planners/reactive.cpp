#include "planners/reactive.h"

#include <cmath>

#include "models/vehicle_footprint.h"

namespace porca::planners {

double nearest_ahead_distance(const sim::Observation& obs, const sim::VehicleSpec& vehicle,
                              const ReactiveParams& params) {
  double best = std::numeric_limits<double>::infinity();
  if (obs.path == nullptr) return best;
  const sim::Path& path = *obs.path;
  models::VehicleAgent v;
  v.position = obs.vehicle.position;
  v.heading = obs.vehicle.heading;
  v.length = vehicle.length;
  v.width = vehicle.width;
  const double front = obs.path_arc + 0.5 * vehicle.length;
  for (const auto& p : obs.pedestrians) {
    if ((p.position - v.position).norm() > params.lookahead + vehicle.length) continue;
    const double s = path.project(p.position, obs.path_arc + 0.5 * params.lookahead,
                                  0.5 * params.lookahead + vehicle.length);
    if (s < front - 0.5 * vehicle.length || s > obs.path_arc + params.lookahead) continue;
    const double lateral = (path.point_at(s) - p.position).norm();
    if (lateral > 0.5 * vehicle.width + p.radius + params.corridor_margin) continue;
    // Ahead of the vehicle's centre, and not behind its heading.
    const sim::Vec2 axis(std::cos(v.heading), std::sin(v.heading));
    if ((p.position - v.position).dot(axis) <= 0.0) continue;
    best = std::min(best, models::distance_to_footprint(v, p.position) - p.radius);
  }
  return best;
}

}  // namespace porca::planners
