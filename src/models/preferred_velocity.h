// The preferred velocity toward a goal: full preferred speed along the straight line, shortened
// on the last step so that the agent lands on the goal instead of oscillating around it.
#pragma once

#include "models/geometry.h"

namespace porca::models {

/// g = goal - position; pref_speed * g/|g| if |g| > pref_speed * dt, else g / dt (computed as
/// g * (1/dt), like the reference sample's driver). Zero at the goal.
inline Vec2 preferred_velocity_toward(const Vec2& position, const Vec2& goal, double pref_speed,
                                      double dt) {
  const Vec2 g = goal - position;
  const double d = std::sqrt(abs_sq(g));
  if (d > pref_speed * dt) return scaled_by_inverse(g, d) * pref_speed;
  return g * (1.0 / dt);
}

}  // namespace porca::models
