// Plane geometry shared by every motion model: 2-D vectors in double precision and the few
// operations the velocity-obstacle construction needs.
//
// The reference ORCA library (RVO2) divides a vector by a scalar by multiplying with the
// reciprocal; we do the same (`scaled_by_inverse`) so that our double-precision results agree
// with its double-precision build to the last few bits, not merely to 1e-6.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace porca::models {

/// A point or a velocity in the ground plane: metres, or metres per second.
using Vec2 = Eigen::Vector2d;

/// Two values closer than this are treated as equal by the LP (lines within this of parallel are
/// parallel). The reference library's value; changing it changes which degenerate cases agree.
inline constexpr double kEpsilon = 1e-5;

inline double sqr(double x) { return x * x; }

/// The 2-D cross product (z of a x b): > 0 when b is counter-clockwise of a.
inline double det(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

inline double dot(const Vec2& a, const Vec2& b) { return a.x() * b.x() + a.y() * b.y(); }

inline double abs_sq(const Vec2& a) { return dot(a, a); }

/// v / s, computed as v * (1 / s) like the reference library.
inline Vec2 scaled_by_inverse(const Vec2& v, double s) {
  const double inv = 1.0 / s;
  return Vec2(v.x() * inv, v.y() * inv);
}

/// v / |v|. Undefined (NaN) for the zero vector: callers decide what a zero vector means.
inline Vec2 normalized(const Vec2& v) { return scaled_by_inverse(v, std::sqrt(abs_sq(v))); }

/// Signed area test: > 0 when c lies to the left of the directed line a -> b.
inline double left_of(const Vec2& a, const Vec2& b, const Vec2& c) { return det(a - c, b - a); }

/// Squared distance from point c to the segment a-b.
inline double dist_sq_point_segment(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double r = dot(c - a, b - a) / abs_sq(b - a);
  if (r < 0.0) return abs_sq(c - a);
  if (r > 1.0) return abs_sq(c - b);
  return abs_sq(c - (a + r * (b - a)));
}

/// Squared distance from (x, y) to the box [min_x, max_x] x [min_y, max_y]; 0 inside.
inline double dist_sq_point_box(double x, double y, double min_x, double min_y, double max_x,
                                double max_y) {
  return sqr(std::max(0.0, min_x - x)) + sqr(std::max(0.0, x - max_x)) +
         sqr(std::max(0.0, min_y - y)) + sqr(std::max(0.0, y - max_y));
}

/// The vector rotated by +90 degrees (counter-clockwise).
inline Vec2 perp(const Vec2& v) { return Vec2(-v.y(), v.x()); }

}  // namespace porca::models
