// The vehicle's path: a polyline with arc lengths. Speed planners move along it; the path
// follower steers onto it; hybrid A* produces it.
#pragma once

#include <vector>

#include "models/geometry.h"

namespace porca::sim {

using models::Vec2;

class Path {
 public:
  Path() = default;
  /// Consecutive duplicate points are dropped. At least two distinct points make a usable path.
  explicit Path(std::vector<Vec2> points);

  bool empty() const { return points_.size() < 2; }
  const std::vector<Vec2>& points() const { return points_; }
  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }

  /// The point at arc length s (clamped to [0, length]).
  Vec2 point_at(double s) const;
  /// Unit tangent at arc length s.
  Vec2 tangent_at(double s) const;
  /// Arc length of the point of the path nearest to p. Searches the segments whose arc range
  /// meets [hint - window, hint + window] when window > 0 (so a path that doubles back is not
  /// jumped), else all.
  double project(const Vec2& p, double hint = 0.0, double window = -1.0) const;

 private:
  std::size_t segment_at(double s) const;
  std::vector<Vec2> points_;
  std::vector<double> arc_;
};

}  // namespace porca::sim
