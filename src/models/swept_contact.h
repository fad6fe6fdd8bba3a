// Contact between the vehicle's footprint and a pedestrian's disc over one step, in continuous
// time: the one collision test of the project. The world's metrics (contacts, collisions,
// min_clearance_m) and the POMDP's collision test both call it, so the planner is judged by the
// test it plans with.
//
// Within a step the vehicle holds its speed and its turn rate, so its footprint's centre runs
// along a circular arc (a line when it does not turn): exactly the kinematic bicycle with the
// steering held (sim/vehicle.h uses arc_displacement() below for its own step), and the POMDP's
// step along its path. A pedestrian moves on the straight segment between its positions at the
// step's ends (Box2D integrates each step with one constant velocity). The clearance
//     g(t) = distance(pedestrian's centre at t, footprint rectangle at t) - radius
// is then a function of time with a known bound L on its rate of change (relative speed plus the
// turn rate times the lever arm), and an overlap is g(t) < 0 at any moment, not only at the
// step's ends: a pedestrian at 2 m/s crossing a corner between two step ends is caught.
//
// How g is minimised: while the vehicle drives straight, the pedestrian's position relative to
// the footprint moves on a line, and the distance to a convex set along a line is convex, so a
// golden-section search over the whole step is exact (to 1e-9 s). While it turns, the relative
// path bends slightly; the step is cut into pieces over which the relative position moves at most
// `kResolution` (2 cm), each piece is nearly straight (for the scooter it leaves its chord by less
// than 1e-5 m), and a piece is searched only when its Lipschitz bound (g_a + g_b - L dt) / 2 says
// it could hold an overlap or a new minimum. So anything reported as an overlap is one (g < 0 was
// evaluated there), and an overlap is missed only if it is shallower than the pieces' bend.
#pragma once

#include "models/geometry.h"

namespace porca::models {

/// Displacement of a body that travels `distance` (m) along an arc while its heading turns from
/// `heading` by `turn` (rad): the exact constant-curvature motion, a chord of length
/// distance * sin(turn/2) / (turn/2) in the direction heading + turn/2 (a line for turn == 0).
/// Written with the half angle so that it stays accurate for tiny turns.
inline Vec2 arc_displacement(double heading, double distance, double turn) {
  const double half = 0.5 * turn;
  // sin(x)/x; below 1e-4 its Taylor series to x^2 is exact in double precision.
  const double sinc = std::fabs(half) < 1e-4 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double chord = distance * sinc;
  return Vec2(chord * std::cos(heading + half), chord * std::sin(heading + half));
}

/// The vehicle's footprint over one step.
struct VehicleSweep {
  Vec2 position = Vec2::Zero();  ///< m: the footprint's centre at the step's start.
  double heading = 0.0;          ///< rad, at the step's start.
  double distance = 0.0;         ///< m, >= 0: travelled along the arc during the step.
  double turn = 0.0;             ///< rad: heading change over the step.
  double duration = 1.0;         ///< s, > 0.
  double half_length = 0.77;     ///< m.
  double half_width = 0.435;     ///< m.

  double speed() const { return distance / duration; }
};

/// What one pedestrian's disc did against the footprint during one step.
struct SweptContact {
  /// m: the smallest clearance g(t) over the step (negative: overlap depth), exact to about
  /// 1e-9 m when it is below the caller's `resolve_below`; otherwise only known to be at least
  /// resolve_below (a lower bound at least that large is returned).
  double min_clearance = 0.0;
  /// s: the first moment of overlap in [0, duration]; negative when the disc never overlaps.
  double first_overlap = -1.0;
  /// At first_overlap: the pedestrian lies beyond the footprint's front edge (the vector from the
  /// footprint's nearest point to the pedestrian's centre points forward), so the vehicle, which
  /// moves forward, moves toward them. Meaningless without an overlap.
  bool ahead = false;
  /// The disc overlaps the footprint at the step's end.
  bool overlap_at_end = false;

  bool overlapped() const { return first_overlap >= 0.0; }
};

/// A sweep with its end poses resolved once, for the many pedestrians of one step.
class SweptFootprint {
 public:
  explicit SweptFootprint(const VehicleSweep& sweep);
  /// swept_contact() of one disc against this sweep.
  SweptContact contact(const Vec2& start, const Vec2& end, double radius, double resolve_below) const;
  /// contact(start, end, radius, -infinity).overlapped(), the same answer (test
  /// SweptContact.OverlapsAnswersAsTheFullSearch), sooner: a straight sweep's search for the
  /// minimum stops once its points bound g above 0 (distance to the box is convex along the
  /// line the disc then follows in the footprint's frame), and any search at its first overlap.
  /// For callers that need only whether (the POMDP's collision test), not when or how deep.
  bool overlaps(const Vec2& start, const Vec2& end, double radius) const;
  const VehicleSweep& sweep() const { return v_; }
  /// The footprint's centre and unit heading at time t in [0, duration].
  void pose(double t, Vec2& centre, Vec2& axis) const;
  /// A cheap sufficient test that the disc never overlaps during the step (g(t) > 1e-6 m for
  /// every t): its path relative to the footprint, within a bound on its bend of the chord
  /// between the step's ends, misses the footprint's box widened by the radius.
  bool stays_clear(const Vec2& start, const Vec2& end, double radius) const;

 private:
  /// m: the centres' distance beyond which the disc cannot touch the footprint in the step.
  double reach_bound(const Vec2& start, const Vec2& end, double radius) const;
  /// How many pieces the step is searched in, given the most g can change over it (m).
  int piece_count(double total) const;

  VehicleSweep v_;
  bool straight_;
  Vec2 axis0_, centre0_, centre1_, axis1_;
  double half_diagonal_;
};

/// The contact of a disc moving from `start` to `end` (m) with radius `radius` against the
/// footprint's sweep. `resolve_below` (m) bounds the work: a minimum clearance above it is not
/// searched for (+infinity: always resolve it; 0: only overlaps matter; -infinity: only whether
/// and when the disc first overlaps, stopping there).
SweptContact swept_contact(const VehicleSweep& vehicle, const Vec2& start, const Vec2& end,
                           double radius, double resolve_below);

}  // namespace porca::models
