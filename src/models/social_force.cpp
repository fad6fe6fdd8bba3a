#include "models/social_force.h"

#include <algorithm>
#include <cmath>

#include "models/vehicle_footprint.h"

namespace porca::models {

namespace {

/// The point of segment [a, b] nearest to p.
Vec2 nearest_on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len_sq = abs_sq(ab);
  if (len_sq <= 0.0) return a;
  const double s = std::clamp(dot(p - a, ab) / len_sq, 0.0, 1.0);
  return a + s * ab;
}

/// The point of the footprint nearest to p (p itself when inside).
Vec2 nearest_on_footprint(const Footprint& f, const Vec2& p) {
  const Vec2 d = p - f.position;
  const double along = std::clamp(dot(d, f.axis), -f.half_length, f.half_length);
  const double across = std::clamp(det(f.axis, d), -f.half_width, f.half_width);
  return f.position + along * f.axis + across * perp(f.axis);
}

/// Limits the velocity's component toward `nearest` (a point of a wall or of the vehicle, at the
/// agent's own position it is skipped) to what closes the agent's gap to it in one step of dt.
void limit_approach(const Agent& a, const Vec2& nearest, double dt, Vec2& velocity) {
  const Vec2 away = a.position - nearest;
  const double dist = std::sqrt(abs_sq(away));
  if (dist <= 0.0) return;
  const Vec2 normal = away / dist;
  const double toward = -dot(velocity, normal);  // m/s
  const double allowed = std::max(0.0, dist - a.radius) / dt;
  if (toward > allowed) velocity += (toward - allowed) * normal;
}

}  // namespace

Vec2 SocialForce::interaction(const Vec2& position, const Vec2& velocity, const Vec2& other,
                              const Vec2& other_velocity, double distance) const {
  const Vec2 to_other = other - position;
  const double len = std::sqrt(abs_sq(to_other));
  if (len <= 0.0) return Vec2::Zero();
  const Vec2 e = to_other / len;
  const Vec2 d = params_.relative_velocity_weight * (velocity - other_velocity) + e;
  const double d_len = std::sqrt(abs_sq(d));
  if (d_len <= 0.0) return Vec2::Zero();  // an other receding exactly as fast as the weight says
  const Vec2 t = d / d_len;
  const Vec2 n = perp(t);
  const double range = params_.range_per_interaction * d_len;
  const double theta = std::atan2(det(t, e), dot(t, e));
  const double magnitude = params_.interaction_strength * std::exp(-distance / range);
  const double speed_part = std::exp(-sqr(params_.speed_angle_decay * range * theta));
  const double turn_part = std::exp(-sqr(params_.turn_angle_decay * range * theta));
  const double sign = theta > 0.0 ? 1.0 : (theta < 0.0 ? -1.0 : 0.0);
  return -magnitude * (speed_part * t + sign * turn_part * n);
}

Vec2 SocialForce::vehicle_force(const Agent& a, const VehicleShape& shape, const Vec2& velocity) const {
  const Footprint& f = shape.footprint;
  const Vec2 nearest = nearest_on_footprint(f, a.position);
  const double gap = std::sqrt(abs_sq(a.position - nearest));
  if (gap + a.radius >= params_.neighbor_dist) return Vec2::Zero();
  // Inside the rectangle the nearest point is the person's own centre: push from the centre.
  const Vec2 from = gap > 0.0 ? nearest : f.position;
  return interaction(a.position, a.velocity, from, velocity, gap + a.radius);
}

Vec2 SocialForce::wall_force(const Agent& a, const ObstacleSet& obstacles, ThreadScratch& scratch) const {
  scratch.obstacle_neighbors.clear();
  obstacles.query(a.position, sqr(params_.wall_dist), scratch.obstacle_neighbors);
  Vec2 force = Vec2::Zero();
  for (const auto& [dist_sq, v] : scratch.obstacle_neighbors) {
    const auto& edge = obstacles.vertex(v);
    const Vec2 nearest = nearest_on_segment(edge.point, obstacles.vertex(edge.next).point, a.position);
    const Vec2 away = a.position - nearest;
    const double dist = std::sqrt(abs_sq(away));
    if (dist <= 0.0) continue;
    force += params_.wall_strength * std::exp((a.radius - dist) / params_.wall_range) * (away / dist);
  }
  return force;
}

void SocialForce::keep_off_walls(const Agent& a, const ObstacleSet& obstacles, double dt,
                                 Vec2& velocity, ThreadScratch& scratch) const {
  // wall_force() has just listed the edges within wall_dist: reuse them when they cover every edge
  // a step can reach (the usual case); edges beyond that reach change nothing here.
  const double reach = a.radius + a.max_speed * dt;
  if (reach > params_.wall_dist) {
    scratch.obstacle_neighbors.clear();
    obstacles.query(a.position, sqr(reach), scratch.obstacle_neighbors);
  }
  for (const auto& [dist_sq, v] : scratch.obstacle_neighbors) {
    const auto& edge = obstacles.vertex(v);
    limit_approach(a, nearest_on_segment(edge.point, obstacles.vertex(edge.next).point, a.position),
                   dt, velocity);
  }
}

void SocialForce::keep_off_vehicle(const Agent& a, const VehicleShape& shape, double dt,
                                   Vec2& velocity) const {
  const Vec2 nearest = nearest_on_footprint(shape.footprint, a.position);
  // A centre already inside the rectangle: "toward" is toward the vehicle's centre.
  limit_approach(a, nearest == a.position ? shape.footprint.position : nearest, dt, velocity);
}

void SocialForce::compute(const CrowdView& crowd, double dt, std::span<AgentUpdate> out,
                          ModelWorkspace& ws) const {
  const std::size_t n = crowd.agents.size();
  SocialForceScratch& sc = ws.scratch<SocialForceScratch>();
  sc.positions.resize(n);
  for (std::size_t i = 0; i < n; ++i) sc.positions[i] = crowd.agents[i].position;
  sc.tree.build(sc.positions);
  ThreadScratch& scratch = sc.thread;
  sc.vehicle_shapes.clear();
  for (const VehicleAgent& v : crowd.vehicles) sc.vehicle_shapes.emplace_back(v);

  const double tau = params_.relaxation_time;
  const double decay = std::exp(-dt / tau);
  for (std::size_t i = 0; i < n; ++i) {
    const Agent& a = crowd.agents[i];
    if (!crowd.simulated.empty() && !crowd.simulated[i]) {
      out[i] = {preferred_velocity_within_max(a), a.patience, true};
      continue;
    }
    Vec2 force = Vec2::Zero();
    scratch.neighbors.entries.clear();
    sc.tree.query(a.position, static_cast<int>(i), sqr(params_.neighbor_dist), params_.max_neighbors,
                  scratch.neighbors);
    for (const auto& entry : scratch.neighbors.entries) {
      const Agent& b = crowd.agents[static_cast<std::size_t>(entry.index)];
      force += interaction(a.position, a.velocity, b.position, b.velocity, std::sqrt(entry.dist_sq));
    }
    for (std::size_t k = 0; k < crowd.vehicles.size(); ++k) {
      force += vehicle_force(a, sc.vehicle_shapes[k], crowd.vehicles[k].velocity);
    }
    if (crowd.obstacles && !crowd.obstacles->empty()) force += wall_force(a, *crowd.obstacles, scratch);

    const Vec2 target = a.pref_velocity + tau * force;
    Vec2 v = target + (a.velocity - target) * decay;
    if (abs_sq(v) > sqr(a.max_speed)) v = normalized(v) * a.max_speed;
    if (crowd.obstacles && !crowd.obstacles->empty()) keep_off_walls(a, *crowd.obstacles, dt, v, scratch);
    for (const VehicleShape& shape : sc.vehicle_shapes) keep_off_vehicle(a, shape, dt, v);
    out[i] = {v, a.patience, true};
  }
}

}  // namespace porca::models
