#include "planners/pomdp/keep_clear.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "models/vehicle_footprint.h"
#include "planners/pomdp/driving_pomdp.h"
#include "sim/vehicle.h"

namespace porca::planners {

namespace {

/// Arc step (m) of the scans along the path: a tenth of the default gap's spare breadth.
constexpr double kScanStep = 0.05;
/// Arc step (m) between the footprints that stand for a stretch when checking who is near it:
/// a quarter of a walker's width, so nobody slips between two of them.
constexpr double kOccupiedStep = 0.15;

models::Footprint footprint_at(const sim::Path& path, double centre, const sim::VehicleSpec& v) {
  return models::Footprint(path.point_at(centre), path.tangent_at(centre), 0.5 * v.length, 0.5 * v.width);
}

}  // namespace

KeepClear::KeepClear(const sim::Scenario& scenario, const KeepClearParams& params)
    : scenario_(scenario), params_(params) {}

double KeepClear::wall_gap(const sim::Path& path, double centre) const {
  // Between two shapes that do not overlap the least distance is from a vertex of one to the
  // other: the footprint's corners against the walls, the walls' vertices against the footprint.
  const models::Footprint f = footprint_at(path, centre, scenario_.vehicle);
  const sim::Vec2 along = f.half_length * f.axis, across = f.half_width * models::perp(f.axis);
  double gap = std::numeric_limits<double>::infinity();
  const std::array<sim::Vec2, 4> corners = {sim::Vec2(f.position + along + across), sim::Vec2(f.position + along - across),
                                            sim::Vec2(f.position - along + across), sim::Vec2(f.position - along - across)};
  for (const sim::Vec2& corner : corners) {
    gap = std::min(gap, sim::distance_to_obstacles(scenario_.obstacles, corner));
  }
  for (const auto& wall : scenario_.obstacles) {
    for (const sim::Vec2& v : wall) gap = std::min(gap, f.distance(v));
  }
  return gap;
}

bool KeepClear::occupied(const sim::Observation& obs, double begin, double end, double seconds,
                         const std::function<bool(std::size_t)>& trusted) const {
  const double period = scenario_.simulation.planner_period;
  const auto near = [&](const sim::ObservedPedestrian& p, const models::Footprint& f) {
    // Where they are and where they would be at each decision while the vehicle passes.
    for (double t = 0.0;; t = std::min(seconds, t + period)) {
      if (f.distance(p.position + t * p.velocity) - p.radius < params_.margin) return true;
      if (t >= seconds) return false;
    }
  };
  for (double c = begin;; c = std::min(end, c + kOccupiedStep)) {
    const models::Footprint f = footprint_at(*obs.path, c, scenario_.vehicle);
    for (std::size_t i = 0; i < obs.pedestrians.size(); ++i) {
      if (near(obs.pedestrians[i], f) && !(trusted && trusted(i))) return true;
    }
    if (c >= end) return false;
  }
}

bool KeepClear::holds(const sim::Observation& obs, int action,
                      const std::function<bool(std::size_t)>& trusted) const {
  if (!params_.on || action == 2 || scenario_.obstacles.empty() || obs.path == nullptr) return false;
  const sim::Path& path = *obs.path;
  const double here = obs.path_arc;
  if (narrow(path, here)) return false;  // inside: the search's to drive out
  const auto& v = scenario_.vehicle;
  const double period = scenario_.simulation.planner_period;
  const double speed =
      std::clamp(sim::commanded_speed(v, period, obs.speed, speed_action(action)), 0.0, v.max_speed);
  const double reach = std::min(path.length(), here + reach_to_stop(speed, v.acceleration * period, period));
  double entry = here + kScanStep;
  while (entry <= reach && !narrow(path, entry)) entry += kScanStep;
  if (entry > reach) return false;
  double exit = entry;
  while (exit + kScanStep <= path.length() && narrow(path, exit + kScanStep)) exit += kScanStep;
  return occupied(obs, entry, exit, params_.horizon, trusted);
}

}  // namespace porca::planners
