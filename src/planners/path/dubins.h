// The shortest forward path with bounded curvature from a pose to a point, heading free, when
// the point lies outside both turning circles: a circular arc then a straight line (Dubins
// 1957; Bui, Boissonnat, Soueres, Laumond 1994 for the free terminal heading). Hybrid A* uses it
// as its obstacle-free heuristic and for its analytic expansion.
#pragma once

#include <optional>
#include <vector>

#include "sim/scenario.h"

namespace porca::planners {

using sim::Vec2;

struct TurnThenStraight {
  int turn = 0;           ///< +1 left (counter-clockwise), -1 right.
  double arc = 0.0;       ///< m along the circle.
  double straight = 0.0;  ///< m.
  double length() const { return arc + straight; }
};

/// The shorter of the left and right turn-then-straight paths to `goal` with turning radius
/// `radius`; nullopt when the goal is inside a turning circle (then another shape is shorter).
std::optional<TurnThenStraight> turn_then_straight(const sim::Pose& from, const Vec2& goal,
                                                   double radius);

/// The turn-then-straight path turning to one side (+1 left, -1 right); nullopt when the goal is
/// inside that side's circle. A valid path, not always the shortest.
std::optional<TurnThenStraight> turn_then_straight_side(const sim::Pose& from, const Vec2& goal,
                                                        double radius, int turn);

/// A lower bound on the length of any forward path of curvature <= 1/radius from `from` to
/// `goal`: the turn-then-straight length when it exists, else the straight-line distance.
double dubins_point_lower_bound(const sim::Pose& from, const Vec2& goal, double radius);

/// Poses along a turn-then-straight path every `spacing` m (the first excluded, the last
/// included).
std::vector<sim::Pose> sample(const sim::Pose& from, const TurnThenStraight& p, double radius,
                              double spacing);

}  // namespace porca::planners
