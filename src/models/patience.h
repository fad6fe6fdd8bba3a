// PORCA's patience objective (paper §IV-C1, eq. (7)) and the patience dynamics.
//
//   v_new = argmin over v in ORCA_A of  |v - v_pref|^2 + (1/rho) | |v|^2 - |v_pref|^2 |
//
// Solved exactly. With s = |v_pref|, inside |v| <= s the objective is
// (1 - 1/rho)|v|^2 - 2 v.v_pref + const, linear for rho = 1 and concave for rho < 1; outside it is
// (1 + 1/rho)|v|^2 - 2 v.v_pref + const, convex with its free minimum inside |v| < s. So the minimum
// over the feasible region (half-planes and the speed disc) lies on its boundary, at one of:
// the region's vertices (ends of each line's feasible segment), the crossings of each line with
// the circle |v| = s, the convex piece's stationary point on each line, and on each circle
// (|v| = min(s, v_max), |v| = v_max) the point nearest in angle to v_pref. Evaluating these
// O(m) candidates, each found in O(m), gives the exact minimum in O(m^2) for m half-planes.
//
// Exact ties (the symmetric head-on, where both ends of a segment cost the same) go to the
// candidate farthest to the right of v_pref: pedestrians who keep right, as people in most
// places do, and a deterministic rule that breaks the deadlock ORCA cannot.
#pragma once

#include <span>

#include "models/half_plane.h"

namespace porca::models {

struct PatienceParams {
  /// In (0, 0.3]. Below this fraction of the preferred speed a pedestrian who wants to move
  /// counts as stuck (the paper's varsigma = 0.2 |v_pref|; it suggests (0, 0.3)).
  double threshold_ratio = 0.2;
  /// In [0.05, 0.15]. The lowest patience (the paper's rho_min = 0.1): at 0.1 the speed penalty
  /// is ten times the direction penalty.
  double min_patience = 0.1;
  /// s, > 0. Patience decays as exp(-t / decay_time) while stuck. The paper gives no rate; 1 s
  /// takes a stuck pedestrian from calm to rho_min in 2.3 s, about the time people wait before
  /// they look for a way around (shorter makes crowds jittery, longer keeps ORCA's freezing).
  double decay_time = 1.0;
};

/// The objective of eq. (7) at velocity v.
double patience_objective(const Vec2& v, const Vec2& pref_velocity, double patience);

/// The exact minimiser of eq. (7) over the half-planes and |v| <= max_speed. Returns false
/// (and leaves `result` alone) when the half-planes and the disc have no common point.
bool solve_patience_objective(std::span<const Line> lines, double max_speed,
                              const Vec2& pref_velocity, double patience, Vec2& result);

/// The patience after a step whose new speed is `new_speed` (m/s), for a pedestrian whose
/// preferred speed is `pref_speed` (0 = stop intention: patience stays 1), over `dt` seconds.
double next_patience(double patience, double new_speed, double pref_speed, double dt,
                     const PatienceParams& params);

}  // namespace porca::models
