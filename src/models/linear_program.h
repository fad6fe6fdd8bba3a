// The ORCA linear program (van den Berg et al. 2011, §5.2; the paper's eq. (6)): the velocity
// closest to the preferred velocity inside the intersection of the ORCA half-planes and the speed
// disc, and, when that intersection is empty, the velocity that least violates the agent
// half-planes while keeping the obstacle half-planes hard.
//
// Incremental randomised-order-free 2-D LP (Seidel style, lines visited in the given order):
// expected O(m) for m half-planes. The visiting order and the tie rules follow the reference
// library exactly, because degenerate crowds (symmetric deadlocks, infeasible dense crossings)
// are decided by them.
#pragma once

#include <span>
#include <vector>

#include "models/half_plane.h"

namespace porca::models {

/// Scratch memory for the least-violation fallback, reused across calls to avoid allocation.
struct LpScratch {
  std::vector<Line> projected;
};

/// Solves the 1-D LP on line `line_no` against lines [0, line_no) and the disc of radius
/// `radius`. With `direction_opt` it maximises along `opt` (a unit direction) instead of
/// minimising the distance to `opt`. Returns false when that segment is empty.
bool solve_lp1(std::span<const Line> lines, std::size_t line_no, double radius, const Vec2& opt,
               bool direction_opt, Vec2& result);

/// The 2-D LP: closest point to `opt` (or farthest along the unit direction `opt` with
/// `direction_opt`) inside all half-planes and the disc. Returns lines.size() on success, or
/// the index of the first line whose 1-D problem was infeasible; `result` then holds the optimum
/// over the lines before it.
std::size_t solve_lp2(std::span<const Line> lines, double radius, const Vec2& opt,
                      bool direction_opt, Vec2& result);

/// The 3-D least-violation LP, solved as a sequence of 2-D ones: minimises the largest
/// violation of lines [num_hard, end) starting from `begin_line`, keeping lines [0, num_hard)
/// (the obstacles) hard. `result` is the LP2 result on entry.
void solve_lp3(std::span<const Line> lines, std::size_t num_hard, std::size_t begin_line,
               double radius, Vec2& result, LpScratch& scratch);

/// ORCA's new velocity: LP2, then LP3 when LP2 fails. Returns true when the half-planes had a
/// common point (no fallback was needed).
bool solve_orca_velocity(std::span<const Line> lines, std::size_t num_hard, double max_speed,
                         const Vec2& pref_velocity, Vec2& result, LpScratch& scratch);

}  // namespace porca::models
