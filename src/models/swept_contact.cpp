#include "models/swept_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "models/vehicle_footprint.h"

namespace porca::models {

namespace {

/// m: while the vehicle turns, pieces of the step over which the pedestrian's position relative to
/// the footprint moves at most this far. Smaller: each piece is straighter (its bend, the only
/// source of a missed overlap, shrinks with the square); larger: fewer evaluations.
constexpr double kResolution = 0.02;
/// Bound on the pieces of one step (a pedestrian teleported by bad input must not hang a step).
constexpr int kMaxPieces = 4096;
/// Golden-section iterations per piece: the bracket shrinks to 0.618^48 ~ 1e-10 of the piece.
constexpr int kGoldenIterations = 48;
/// Bisection iterations for the first moment of overlap: 2^-40 ~ 1e-12 of the bracket.
constexpr int kBisections = 40;

/// The clearance g(t) of one pedestrian against the sweep.
class Clearance {
 public:
  Clearance(const SweptFootprint& f, const Vec2& start, const Vec2& end, double radius)
      : f_(f), v_(f.sweep()), start_(start), delta_(end - start), radius_(radius) {}

  /// An upper bound (m/s) on |dg/dt|: relative speed plus turn rate times the lever arm.
  double rate_bound() const {
    const double t = v_.duration;
    const double lever = (start_ - v_.position).norm() + delta_.norm() + v_.distance;
    return (delta_.norm() + v_.distance + std::fabs(v_.turn) * lever) / t;
  }

  double operator()(double t) const {
    Vec2 centre, axis;
    f_.pose(t, centre, axis);
    return Footprint(centre, axis, v_.half_length, v_.half_width).distance(point(t)) - radius_;
  }

  double duration() const { return v_.duration; }

  /// The pedestrian lies beyond the front edge at time t (see SweptContact::ahead).
  bool ahead(double t) const {
    Vec2 centre, axis;
    f_.pose(t, centre, axis);
    // In the footprint's frame: the vector from the nearest point of the rectangle to the centre
    // points forward exactly when the centre is past the front edge (outside), or in the front
    // half (inside). Decided on the coordinates, not on that vector: beside the vehicle the
    // vector is perpendicular to the heading, and its rounded dot product with the heading
    // (+-1e-17) would decide "ahead" by chance.
    const Vec2 d = point(t) - centre;
    const double along = dot(d, axis);
    const double across = dot(d, perp(axis));
    const bool inside = std::fabs(along) <= v_.half_length && std::fabs(across) <= v_.half_width;
    return inside ? along > 0.0 : along > v_.half_length;
  }

 private:
  Vec2 point(double t) const { return start_ + (t / v_.duration) * delta_; }

  const SweptFootprint& f_;
  const VehicleSweep& v_;
  Vec2 start_, delta_;
  double radius_;
};

struct Minimum {
  double t, g;
};

/// Golden-section search for the minimum of g on [a, b] (ga = g(a), gb = g(b) known); exact for a
/// convex g. Returns the best point seen, ends included.
Minimum golden_minimum(const Clearance& g, double a, double b, double ga, double gb) {
  constexpr double kInvPhi = 0.6180339887498949;
  Minimum best = ga <= gb ? Minimum{a, ga} : Minimum{b, gb};
  double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
  double g1 = g(x1), g2 = g(x2);
  for (int k = 0; k < kGoldenIterations; ++k) {
    if (g1 < best.g) best = {x1, g1};
    if (g2 < best.g) best = {x2, g2};
    if (g1 <= g2) {
      b = x2;
      x2 = x1;
      g2 = g1;
      x1 = b - kInvPhi * (b - a);
      g1 = g(x1);
    } else {
      a = x1;
      x1 = x2;
      g1 = g2;
      x2 = a + kInvPhi * (b - a);
      g2 = g(x2);
    }
  }
  if (g1 < best.g) best = {x1, g1};
  if (g2 < best.g) best = {x2, g2};
  return best;
}

/// m: a lower bound on g above this decides "no overlap" in golden_finds_overlap(); far above the
/// rounding of g's evaluations and of the bound's own arithmetic (about 1e-13 m at plaza
/// coordinates), so the points the full search would still evaluate are all above 0.
constexpr double kDecidedMargin = 1e-9;

/// A lower bound on a convex g over [a, b] from its values at a <= x1 < x2 <= b: a secant's
/// extension beyond its ends lies below a convex function. Left of x1 the secant (x1, x2) bounds
/// g, right of x2 too; between them the secants (a, x1) and (x2, b). -infinity when a secant is
/// degenerate (its ends coincide) or a value is not finite.
double convex_lower_bound(double a, double ga, double x1, double g1, double x2, double g2, double b,
                          double gb) {
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  if (!(x1 < x2) || !(a < x1) || !(x2 < b)) return kNone;
  const double s12 = (g2 - g1) / (x2 - x1);
  const double left = std::min(g1 + s12 * (a - x1), g1);
  const double right = std::min(g2, g2 + s12 * (b - x2));
  const double from_left = std::min(g1, g1 + (g1 - ga) / (x1 - a) * (x2 - x1));
  const double from_right = std::min(g2, g2 - (gb - g2) / (b - x2) * (x2 - x1));
  const double bound = std::min({left, right, std::max(from_left, from_right)});
  return std::isfinite(bound) ? bound : kNone;
}

/// Whether golden_minimum(g, a, b, ga, gb).g < 0, decided as soon as it is known: at the first
/// point the search evaluates below 0, or, for a convex g (`convex`: the vehicle drives
/// straight), once the points seen bound every later one above kDecidedMargin. The same points in
/// the same order as golden_minimum(), so the same answer wherever g is convex to within that
/// margin; a near miss 3 cm off takes a handful of evaluations instead of 48.
bool golden_finds_overlap(const Clearance& g, double a, double b, double ga, double gb, bool convex) {
  constexpr double kInvPhi = 0.6180339887498949;
  if (ga < 0.0 || gb < 0.0) return true;
  double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
  double g1 = g(x1), g2 = g(x2);
  if (g1 < 0.0 || g2 < 0.0) return true;
  for (int k = 0; k < kGoldenIterations; ++k) {
    if (convex && convex_lower_bound(a, ga, x1, g1, x2, g2, b, gb) > kDecidedMargin) return false;
    if (g1 <= g2) {
      b = x2;
      gb = g2;
      x2 = x1;
      g2 = g1;
      x1 = b - kInvPhi * (b - a);
      g1 = g(x1);
      if (g1 < 0.0) return true;
    } else {
      a = x1;
      ga = g1;
      x1 = x2;
      g1 = g2;
      x2 = a + kInvPhi * (b - a);
      g2 = g(x2);
      if (g2 < 0.0) return true;
    }
  }
  return false;
}

/// The step [0, duration] cut into `pieces` equal pieces, in order: visit(a, b, g(a), g(b), lower)
/// with `lower` the Lipschitz bound (g(a) + g(b) - rate (b - a)) / 2 on g over [a, b]. Stops at
/// the first visit that returns true, and returns whether one did.
template <class Visit>
bool for_each_piece(const Clearance& g, int pieces, double ga, double g_end, double rate, Visit visit) {
  const double duration = g.duration();
  double a = 0.0;
  for (int k = 1; k <= pieces; ++k) {
    const double b = k == pieces ? duration : duration * k / pieces;
    const double gb = k == pieces ? g_end : g(b);
    if (visit(a, b, ga, gb, 0.5 * (ga + gb - rate * (b - a)))) return true;
    a = b;
    ga = gb;
  }
  return false;
}

/// m: what the chord test (SweptFootprint::stays_clear) keeps between the disc and the footprint,
/// far above the rounding of the poses and of g's evaluations (about 1e-15 m).
constexpr double kClearMargin = 1e-6;

/// The segment from a to b misses the box [-hx, hx] x [-hy, hy] (the slab test).
bool segment_misses_box(const Vec2& a, const Vec2& b, double hx, double hy) {
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 2; ++k) {
    const double h = k == 0 ? hx : hy;
    const double from = a[k], d = b[k] - a[k];
    if (d == 0.0) {
      if (std::fabs(from) > h) return true;
      continue;
    }
    double f0 = (-h - from) / d, f1 = (h - from) / d;
    if (f0 > f1) std::swap(f0, f1);
    lo = std::max(lo, f0);
    hi = std::min(hi, f1);
    if (lo > hi) return true;
  }
  return false;
}

/// The first moment of overlap between `clear` (g >= 0) and `inside` (g < 0).
double first_overlap_between(const Clearance& g, double clear, double inside) {
  for (int k = 0; k < kBisections; ++k) {
    const double mid = 0.5 * (clear + inside);
    (g(mid) < 0.0 ? inside : clear) = mid;
  }
  return inside;
}

}  // namespace

SweptFootprint::SweptFootprint(const VehicleSweep& v)
    : v_(v), straight_(v.turn == 0.0), axis0_(std::cos(v.heading), std::sin(v.heading)),
      half_diagonal_(std::sqrt(v.half_length * v.half_length + v.half_width * v.half_width)) {
  centre0_ = v_.position;
  if (straight_) {
    centre1_ = v_.position + v_.distance * axis0_;
    axis1_ = axis0_;
  } else {
    centre1_ = v_.position + arc_displacement(v_.heading, v_.distance, v_.turn);
    axis1_ = Vec2(std::cos(v_.heading + v_.turn), std::sin(v_.heading + v_.turn));
  }
}

void SweptFootprint::pose(double t, Vec2& centre, Vec2& axis) const {
  if (t == 0.0) {
    centre = centre0_;
    axis = axis0_;
    return;
  }
  if (t == v_.duration) {
    centre = centre1_;
    axis = axis1_;
    return;
  }
  const double f = t / v_.duration;
  if (straight_) {
    centre = v_.position + (v_.distance * f) * axis0_;
    axis = axis0_;
    return;
  }
  centre = v_.position + arc_displacement(v_.heading, v_.distance * f, v_.turn * f);
  const double h = v_.heading + v_.turn * f;
  axis = Vec2(std::cos(h), std::sin(h));
}

bool SweptFootprint::stays_clear(const Vec2& start, const Vec2& end, double radius) const {
  // The disc's centre in the footprint's frame, q(t), at the step's two ends.
  const auto in_frame = [](const Vec2& p, const Vec2& centre, const Vec2& axis) {
    const Vec2 d = p - centre;
    return Vec2(dot(d, axis), dot(d, perp(axis)));
  };
  const Vec2 q0 = in_frame(start, centre0_, axis0_), q1 = in_frame(end, centre1_, axis1_);
  // q leaves its chord by at most T^2/8 max|q''|. In the frame turning at w = turn/T, with the
  // centre on its arc at v = distance/T (|c''| = v|w|) and the disc at constant velocity:
  // q'' = R^T w'' - 2 w J R^T w' - w^2 q, so T^2 |q''| <= d th + 2 th (|delta| + d) + th^2 rho,
  // th = |turn|, d = distance, rho a bound on |q|. Zero while driving straight: q is a line.
  double bend = 0.0;
  if (!straight_) {
    const double th = std::fabs(v_.turn), d = v_.distance, moved = (end - start).norm();
    const double rho = (start - v_.position).norm() + moved + d;
    bend = 0.125 * (d * th + 2.0 * th * (moved + d) + th * th * rho);
  }
  // Outside the box widened by radius + bend + margin, the chord keeps q outside the box widened
  // by radius + margin, which holds the disc's whole reach: g(t) > margin at every t.
  const double widen = radius + bend + kClearMargin;
  return segment_misses_box(q0, q1, v_.half_length + widen, v_.half_width + widen);
}

bool SweptFootprint::overlaps(const Vec2& start, const Vec2& end, double radius) const {
  // contact()'s steps for resolve_below = -infinity, where its search threshold (wanted()) is 0
  // until the first overlap ends it; only the search within a piece stops earlier.
  const Vec2 d = start - v_.position;
  if (const double reach = reach_bound(start, end, radius); abs_sq(d) > reach * reach) return false;
  if (stays_clear(start, end, radius)) return false;
  const Clearance g(*this, start, end, radius);
  const double duration = v_.duration;
  double ga = g(0.0);
  const double g_end = g(duration);
  if (ga < 0.0) return true;
  const double rate = g.rate_bound();
  const double total = rate * duration;
  if (0.5 * (ga + g_end - total) >= 0.0) return false;
  return for_each_piece(g, piece_count(total), ga, g_end, rate,
                        [&](double a, double b, double g_a, double g_b, double lower) {
                          return (lower < 0.0 || !std::isfinite(lower)) &&
                                 golden_finds_overlap(g, a, b, g_a, g_b, straight_);
                        });
}

double SweptFootprint::reach_bound(const Vec2& start, const Vec2& end, double radius) const {
  // A disc whose centre stays farther from the footprint's centre than the half-diagonal plus its
  // radius cannot touch it. The centres part by at most the two motions (the disc's bounded by
  // its L1 length): no square root for the many far ones.
  return half_diagonal_ + radius + std::fabs(end.x() - start.x()) + std::fabs(end.y() - start.y()) +
         v_.distance;
}

int SweptFootprint::piece_count(double total) const {
  if (straight_ || !std::isfinite(total)) return 1;
  return static_cast<int>(std::clamp(std::ceil(total / kResolution), 1.0, static_cast<double>(kMaxPieces)));
}

SweptContact swept_contact(const VehicleSweep& vehicle, const Vec2& start, const Vec2& end,
                           double radius, double resolve_below) {
  return SweptFootprint(vehicle).contact(start, end, radius, resolve_below);
}

SweptContact SweptFootprint::contact(const Vec2& start, const Vec2& end, double radius,
                                     double resolve_below) const {
  if (resolve_below <= 0.0) {
    const Vec2 d = start - v_.position;
    if (const double reach = reach_bound(start, end, radius); abs_sq(d) > reach * reach) {
      SweptContact far;
      far.min_clearance = std::sqrt(abs_sq(d)) - reach;  // a lower bound, > 0 >= resolve_below
      return far;
    }
    // Near ones whose path relative to the footprint passes it by: no search. Exact: where this
    // holds every g(t) the search would evaluate is positive, so it finds no overlap either.
    if (stays_clear(start, end, radius)) {
      SweptContact clear;
      clear.min_clearance = 0.0;  // a lower bound, >= resolve_below
      return clear;
    }
  }
  const Clearance g(*this, start, end, radius);
  const double duration = v_.duration;
  SweptContact out;
  double ga = g(0.0);
  const double g_end = g(duration);
  out.min_clearance = std::min(ga, g_end);
  out.overlap_at_end = g_end < 0.0;
  if (ga < 0.0) {
    out.first_overlap = 0.0;
    out.ahead = g.ahead(0.0);
  }
  const double rate = g.rate_bound();
  const double total = rate * duration;  // the most the clearance can change in the step
  const auto wanted = [&] {
    // A piece is searched when it could hold the first overlap, or a clearance below both the
    // best seen and the caller's interest.
    return std::max(out.overlapped() ? -std::numeric_limits<double>::infinity() : 0.0,
                    std::min(out.min_clearance, resolve_below));
  };
  if (0.5 * (ga + g_end - total) >= wanted()) return out;  // nothing in the step can matter
  for_each_piece(g, piece_count(total), ga, g_end, rate,
                 [&](double a, double b, double g_a, double g_b, double lower) {
                   if (lower < wanted() || !std::isfinite(lower)) {
                     const Minimum m = golden_minimum(g, a, b, g_a, g_b);
                     out.min_clearance = std::min(out.min_clearance, m.g);
                     if (!out.overlapped() && m.g < 0.0) {
                       out.first_overlap = g_a < 0.0 ? a : first_overlap_between(g, a, m.t);
                       out.ahead = g.ahead(out.first_overlap);
                     }
                   }
                   return out.overlapped() && resolve_below == -std::numeric_limits<double>::infinity();
                 });
  return out;
}

}  // namespace porca::models
