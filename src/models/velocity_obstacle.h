// ORCA half-planes (van den Berg et al. 2011; the paper's eqs. (3)-(4)): for a neighbouring agent,
// the smallest change u of the relative velocity that leaves the truncated velocity obstacle, and
// the half-plane through v + responsibility * u; for a polygon edge, the half-plane that keeps the
// agent off the edge for the obstacle horizon, with the obstacle taking no share.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "models/half_plane.h"
#include "models/obstacle_set.h"

namespace porca::models {

/// Which part of the velocity obstacle's boundary the relative velocity was projected onto.
enum class VoRegion { kCutoffCircle, kLeftLeg, kRightLeg, kCollision, kUndefined };

/// The ORCA half-plane of one neighbour, with the geometry that produced it (for tests and
/// for the changing responsibility).
struct AgentConstraint {
  Line line;
  Vec2 u = Vec2::Zero();  ///< m/s: smallest change of relative velocity that avoids collision.
  VoRegion region = VoRegion::kUndefined;
};

/// The ORCA constraint for an agent at `position` with velocity `velocity` and radius `radius`
/// against a neighbour (`other_*`), over horizon `time_horizon` (s, > 0). When the two overlap,
/// the cut-off circle of the time step `dt` (s, > 0) is used instead, pushing them apart within
/// one step. `responsibility` in [0, 1] is the share of u this agent takes (0.5 = reciprocal).
///
/// Returns kUndefined (and no usable line) when the pair overlaps exactly with the relative
/// velocity that makes w = 0 (for instance coincident agents at the same velocity): no direction
/// separates them, and the reference library's line there is NaN, which its LP ignores. We drop
/// the constraint instead of building a NaN, which gives the same velocity.
AgentConstraint agent_constraint(const Vec2& position, const Vec2& velocity, double radius,
                                 const Vec2& other_position, const Vec2& other_velocity,
                                 double other_radius, double time_horizon, double dt,
                                 double responsibility);

/// Appends to `lines` the obstacle half-planes of the edges in `neighbors` (from
/// ObstacleSet::query, nearest first) for an agent at `position` with velocity `velocity` and
/// radius `radius`, over `time_horizon_obst` (s, > 0). An edge whose velocity obstacle is
/// already covered by earlier lines adds nothing.
void append_obstacle_lines(const ObstacleSet& obstacles,
                           std::span<const std::pair<double, int>> neighbors,
                           const Vec2& position, const Vec2& velocity, double radius,
                           double time_horizon_obst, std::vector<Line>& lines);

}  // namespace porca::models
