#include "planners/path/dubins.h"

#include <cmath>

namespace porca::planners {

namespace {
double wrap_2pi(double a) {
  a = std::fmod(a, 2.0 * M_PI);
  return a < 0 ? a + 2.0 * M_PI : a;
}

}  // namespace

std::optional<TurnThenStraight> turn_then_straight_side(const sim::Pose& from, const Vec2& goal,
                                                        double radius, int turn) {
  const Vec2 normal(-std::sin(from.heading), std::cos(from.heading));  // left of the heading
  const Vec2 centre = from.position + turn * radius * normal;
  const Vec2 d = goal - centre;
  const double dist = d.norm();
  if (dist < radius) return std::nullopt;
  const double phi = std::atan2(d.y(), d.x());
  const double alpha = std::acos(radius / dist);
  const double start_angle = std::atan2(from.position.y() - centre.y(), from.position.x() - centre.x());
  const double tangent_angle = turn > 0 ? phi - alpha : phi + alpha;
  const double swept = turn > 0 ? wrap_2pi(tangent_angle - start_angle) : wrap_2pi(start_angle - tangent_angle);
  TurnThenStraight p;
  p.turn = turn;
  p.arc = radius * (swept > 2.0 * M_PI - 1e-12 ? 0.0 : swept);
  p.straight = std::sqrt(std::max(0.0, dist * dist - radius * radius));
  return p;
}

std::optional<TurnThenStraight> turn_then_straight(const sim::Pose& from, const Vec2& goal,
                                                   double radius) {
  const auto left = turn_then_straight_side(from, goal, radius, +1);
  const auto right = turn_then_straight_side(from, goal, radius, -1);
  if (!left || !right) return std::nullopt;  // inside a circle: a CC path may be shorter
  return left->length() <= right->length() ? left : right;
}

double dubins_point_lower_bound(const sim::Pose& from, const Vec2& goal, double radius) {
  const auto p = turn_then_straight(from, goal, radius);
  return p ? p->length() : (goal - from.position).norm();
}

std::vector<sim::Pose> sample(const sim::Pose& from, const TurnThenStraight& p, double radius,
                              double spacing) {
  std::vector<sim::Pose> out;
  const double total = p.length();
  const int n = std::max(1, static_cast<int>(std::ceil(total / spacing)));
  const Vec2 normal(-std::sin(from.heading), std::cos(from.heading));
  const Vec2 centre = from.position + p.turn * radius * normal;
  const double start_angle = std::atan2(from.position.y() - centre.y(), from.position.x() - centre.x());
  for (int k = 1; k <= n; ++k) {
    const double s = total * k / n;
    sim::Pose q;
    if (s <= p.arc) {
      const double a = start_angle + p.turn * s / radius;
      q.position = centre + radius * Vec2(std::cos(a), std::sin(a));
      q.heading = std::remainder(from.heading + p.turn * s / radius, 2.0 * M_PI);
    } else {
      const double a = start_angle + p.turn * p.arc / radius;
      const Vec2 t = centre + radius * Vec2(std::cos(a), std::sin(a));
      const double h = from.heading + p.turn * p.arc / radius;
      q.position = t + (s - p.arc) * Vec2(std::cos(h), std::sin(h));
      q.heading = std::remainder(h, 2.0 * M_PI);
    }
    out.push_back(q);
  }
  return out;
}

}  // namespace porca::planners
