// A half-plane of permitted velocities: the ORCA constraint of one neighbour (paper eq. (4)).
#pragma once

#include "models/geometry.h"

namespace porca::models {

/// The permitted velocities lie to the left of the directed line through `point` along
/// `direction` (a unit vector): { v : det(direction, v - point) >= 0 }.
struct Line {
  Vec2 point = Vec2::Zero();      ///< m/s: a velocity on the boundary.
  Vec2 direction = Vec2::UnitX(); ///< unit vector; permitted side is its left.

  /// How far v lies outside the half-plane (m/s); <= 0 when v is permitted.
  double violation(const Vec2& v) const { return det(direction, point - v); }
};

}  // namespace porca::models
