#include "sim/path.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace porca::sim {

Path::Path(std::vector<Vec2> points) {
  for (const auto& p : points) {
    if (points_.empty() || (p - points_.back()).norm() > 1e-9) points_.push_back(p);
  }
  arc_.assign(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    arc_[i] = arc_[i - 1] + (points_[i] - points_[i - 1]).norm();
  }
}

std::size_t Path::segment_at(double s) const {
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - arc_.begin() - 1, 0));
  return std::min(i, points_.size() - 2);
}

Vec2 Path::point_at(double s) const {
  if (points_.empty()) return Vec2::Zero();
  if (points_.size() == 1) return points_[0];
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segment_at(s);
  const double seg = arc_[i + 1] - arc_[i];
  const double t = seg > 0 ? (s - arc_[i]) / seg : 0.0;
  return points_[i] + t * (points_[i + 1] - points_[i]);
}

Vec2 Path::tangent_at(double s) const {
  if (points_.size() < 2) return Vec2(1.0, 0.0);
  const std::size_t i = segment_at(std::clamp(s, 0.0, length()));
  return (points_[i + 1] - points_[i]).normalized();
}

double Path::project(const Vec2& p, double hint, double window) const {
  if (points_.size() < 2) return 0.0;
  double best_d = std::numeric_limits<double>::infinity();
  double best_s = 0.0;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    if (window > 0 && (arc_[i + 1] < hint - window || arc_[i] > hint + window)) continue;
    const Vec2 a = points_[i];
    const Vec2 d = points_[i + 1] - a;
    const double len_sq = d.squaredNorm();
    const double t = std::clamp((p - a).dot(d) / len_sq, 0.0, 1.0);
    const double dist = (a + t * d - p).squaredNorm();
    if (dist < best_d) {
      best_d = dist;
      best_s = arc_[i] + t * std::sqrt(len_sq);
    }
  }
  return best_s;
}

}  // namespace porca::sim
