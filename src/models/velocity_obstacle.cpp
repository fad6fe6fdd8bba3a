#include "models/velocity_obstacle.h"

#include <cmath>
#include <limits>

namespace porca::models {

AgentConstraint agent_constraint(const Vec2& position, const Vec2& velocity, double radius,
                                 const Vec2& other_position, const Vec2& other_velocity,
                                 double other_radius, double time_horizon, double dt,
                                 double responsibility) {
  AgentConstraint c;
  const Vec2 relative_position = other_position - position;
  const Vec2 relative_velocity = velocity - other_velocity;
  const double dist_sq = abs_sq(relative_position);
  const double combined_radius = radius + other_radius;
  const double combined_radius_sq = sqr(combined_radius);

  if (dist_sq > combined_radius_sq) {
    const double inv_time_horizon = 1.0 / time_horizon;
    // w: from the centre of the cut-off circle to the relative velocity.
    const Vec2 w = relative_velocity - inv_time_horizon * relative_position;
    const double w_length_sq = abs_sq(w);
    const double dot_product1 = dot(w, relative_position);

    if (dot_product1 < 0.0 && sqr(dot_product1) > combined_radius_sq * w_length_sq) {
      const double w_length = std::sqrt(w_length_sq);
      const Vec2 unit_w = scaled_by_inverse(w, w_length);
      c.line.direction = Vec2(unit_w.y(), -unit_w.x());
      c.u = (combined_radius * inv_time_horizon - w_length) * unit_w;
      c.region = VoRegion::kCutoffCircle;
    } else {
      const double leg = std::sqrt(dist_sq - combined_radius_sq);
      if (det(relative_position, w) > 0.0) {
        c.line.direction = scaled_by_inverse(
            Vec2(relative_position.x() * leg - relative_position.y() * combined_radius,
                 relative_position.x() * combined_radius + relative_position.y() * leg),
            dist_sq);
        c.region = VoRegion::kLeftLeg;
      } else {  // Exact ties go to the right leg, as in the reference library.
        c.line.direction = -scaled_by_inverse(
            Vec2(relative_position.x() * leg + relative_position.y() * combined_radius,
                 -relative_position.x() * combined_radius + relative_position.y() * leg),
            dist_sq);
        c.region = VoRegion::kRightLeg;
      }
      const double dot_product2 = dot(relative_velocity, c.line.direction);
      c.u = dot_product2 * c.line.direction - relative_velocity;
    }
  } else {
    // Already overlapping: leave the cut-off circle of one time step.
    const double inv_time_step = 1.0 / dt;
    const Vec2 w = relative_velocity - inv_time_step * relative_position;
    const double w_length = std::sqrt(abs_sq(w));
    if (!(w_length > 0.0)) {
      c.region = VoRegion::kUndefined;
      return c;
    }
    const Vec2 unit_w = scaled_by_inverse(w, w_length);
    c.line.direction = Vec2(unit_w.y(), -unit_w.x());
    c.u = (combined_radius * inv_time_step - w_length) * unit_w;
    c.region = VoRegion::kCollision;
  }
  c.line.point = velocity + responsibility * c.u;
  return c;
}

void append_obstacle_lines(const ObstacleSet& obstacles,
                           std::span<const std::pair<double, int>> neighbors,
                           const Vec2& position, const Vec2& velocity, double radius,
                           double time_horizon_obst, std::vector<Line>& lines) {
  const double inv_tau = 1.0 / time_horizon_obst;
  const double radius_sq = sqr(radius);
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const std::size_t first_line = lines.size();

  for (const auto& [dist_sq_unused, edge] : neighbors) {
    (void)dist_sq_unused;
    const ObstacleSet::Vertex* obstacle1 = &obstacles.vertex(edge);
    const ObstacleSet::Vertex* obstacle2 = &obstacles.vertex(obstacle1->next);
    const Vec2 relative_position1 = obstacle1->point - position;
    const Vec2 relative_position2 = obstacle2->point - position;

    // Already covered by an earlier obstacle line: both end points' cut-off discs lie beyond it.
    bool covered = false;
    for (std::size_t j = first_line; j < lines.size(); ++j) {
      const Line& l = lines[j];
      if (det(inv_tau * relative_position1 - l.point, l.direction) - inv_tau * radius >= -kEpsilon &&
          det(inv_tau * relative_position2 - l.point, l.direction) - inv_tau * radius >= -kEpsilon) {
        covered = true;
        break;
      }
    }
    if (covered) continue;

    const double dist_sq1 = abs_sq(relative_position1);
    const double dist_sq2 = abs_sq(relative_position2);
    const Vec2 obstacle_vector = obstacle2->point - obstacle1->point;
    const double s = dot(-relative_position1, obstacle_vector) / abs_sq(obstacle_vector);
    const double dist_sq_line = abs_sq(-relative_position1 - s * obstacle_vector);

    Line line;
    // Touching: a line through the origin, so the agent may not move further in.
    if (s < 0.0 && dist_sq1 <= radius_sq) {
      if (obstacle1->convex) {
        line.point = Vec2::Zero();
        line.direction = normalized(Vec2(-relative_position1.y(), relative_position1.x()));
        lines.push_back(line);
      }
      continue;
    }
    if (s > 1.0 && dist_sq2 <= radius_sq) {
      // The next edge handles this vertex unless the agent sees it from this edge's side.
      if (obstacle2->convex && det(relative_position2, obstacle2->unit_dir) >= 0.0) {
        line.point = Vec2::Zero();
        line.direction = normalized(Vec2(-relative_position2.y(), relative_position2.x()));
        lines.push_back(line);
      }
      continue;
    }
    if (s >= 0.0 && s <= 1.0 && dist_sq_line <= radius_sq) {
      line.point = Vec2::Zero();
      line.direction = -obstacle1->unit_dir;
      lines.push_back(line);
      continue;
    }

    // No collision: the legs of the truncated cone. Seen obliquely, one vertex makes both legs;
    // at a non-convex vertex the leg continues the cut-off line.
    Vec2 left_leg_direction;
    Vec2 right_leg_direction;
    const auto left_leg = [radius](const Vec2& rp, double d_sq, double leg) {
      return scaled_by_inverse(Vec2(rp.x() * leg - rp.y() * radius, rp.x() * radius + rp.y() * leg),
                               d_sq);
    };
    const auto right_leg = [radius](const Vec2& rp, double d_sq, double leg) {
      return scaled_by_inverse(
          Vec2(rp.x() * leg + rp.y() * radius, -rp.x() * radius + rp.y() * leg), d_sq);
    };
    if (s < 0.0 && dist_sq_line <= radius_sq) {
      if (!obstacle1->convex) continue;
      obstacle2 = obstacle1;
      const double leg1 = std::sqrt(dist_sq1 - radius_sq);
      left_leg_direction = left_leg(relative_position1, dist_sq1, leg1);
      right_leg_direction = right_leg(relative_position1, dist_sq1, leg1);
    } else if (s > 1.0 && dist_sq_line <= radius_sq) {
      if (!obstacle2->convex) continue;
      obstacle1 = obstacle2;
      const double leg2 = std::sqrt(dist_sq2 - radius_sq);
      left_leg_direction = left_leg(relative_position2, dist_sq2, leg2);
      right_leg_direction = right_leg(relative_position2, dist_sq2, leg2);
    } else {
      if (obstacle1->convex) {
        left_leg_direction = left_leg(relative_position1, dist_sq1, std::sqrt(dist_sq1 - radius_sq));
      } else {
        left_leg_direction = -obstacle1->unit_dir;
      }
      if (obstacle2->convex) {
        right_leg_direction =
            right_leg(relative_position2, dist_sq2, std::sqrt(dist_sq2 - radius_sq));
      } else {
        right_leg_direction = obstacle1->unit_dir;
      }
    }

    // A leg of a convex vertex may not point into the neighbouring edge: borrow that edge's
    // direction instead (a "foreign" leg, which adds no line if chosen).
    const ObstacleSet::Vertex& left_neighbor = obstacles.vertex(obstacle1->prev);
    bool left_leg_foreign = false;
    bool right_leg_foreign = false;
    if (obstacle1->convex && det(left_leg_direction, -left_neighbor.unit_dir) >= 0.0) {
      left_leg_direction = -left_neighbor.unit_dir;
      left_leg_foreign = true;
    }
    if (obstacle2->convex && det(right_leg_direction, obstacle2->unit_dir) <= 0.0) {
      right_leg_direction = obstacle2->unit_dir;
      right_leg_foreign = true;
    }

    const Vec2 left_cutoff = inv_tau * (obstacle1->point - position);
    const Vec2 right_cutoff = inv_tau * (obstacle2->point - position);
    const Vec2 cutoff_vec = right_cutoff - left_cutoff;
    const bool same_vertex = obstacle1 == obstacle2;

    // Project the current velocity onto the cone: a cut-off circle, the cut-off line or a leg.
    const double t = same_vertex ? 0.5 : dot(velocity - left_cutoff, cutoff_vec) / abs_sq(cutoff_vec);
    const double t_left = dot(velocity - left_cutoff, left_leg_direction);
    const double t_right = dot(velocity - right_cutoff, right_leg_direction);

    if ((t < 0.0 && t_left < 0.0) || (same_vertex && t_left < 0.0 && t_right < 0.0)) {
      const Vec2 unit_w = normalized(velocity - left_cutoff);
      line.direction = Vec2(unit_w.y(), -unit_w.x());
      line.point = left_cutoff + radius * inv_tau * unit_w;
      lines.push_back(line);
      continue;
    }
    if (t > 1.0 && t_right < 0.0) {
      const Vec2 unit_w = normalized(velocity - right_cutoff);
      line.direction = Vec2(unit_w.y(), -unit_w.x());
      line.point = right_cutoff + radius * inv_tau * unit_w;
      lines.push_back(line);
      continue;
    }

    const double dist_sq_cutoff = (t < 0.0 || t > 1.0 || same_vertex)
                                      ? kInfinity
                                      : abs_sq(velocity - (left_cutoff + t * cutoff_vec));
    const double dist_sq_left =
        t_left < 0.0 ? kInfinity : abs_sq(velocity - (left_cutoff + t_left * left_leg_direction));
    const double dist_sq_right =
        t_right < 0.0 ? kInfinity
                      : abs_sq(velocity - (right_cutoff + t_right * right_leg_direction));

    if (dist_sq_cutoff <= dist_sq_left && dist_sq_cutoff <= dist_sq_right) {
      line.direction = -obstacle1->unit_dir;
      line.point = left_cutoff + radius * inv_tau * perp(line.direction);
      lines.push_back(line);
    } else if (dist_sq_left <= dist_sq_right) {
      if (left_leg_foreign) continue;
      line.direction = left_leg_direction;
      line.point = left_cutoff + radius * inv_tau * perp(line.direction);
      lines.push_back(line);
    } else {
      if (right_leg_foreign) continue;
      line.direction = -right_leg_direction;
      line.point = right_cutoff + radius * inv_tau * perp(line.direction);
      lines.push_back(line);
    }
  }
}

}  // namespace porca::models
