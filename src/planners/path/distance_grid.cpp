#include "planners/path/distance_grid.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "core/text_format.h"
#include "models/vehicle_footprint.h"

namespace porca::planners {

DistanceGrid::DistanceGrid(const sim::Scenario& s, double resolution)
    : resolution_(resolution), origin_(s.bounds.min), length_(s.vehicle.length),
      width_(s.vehicle.width) {
  const Vec2 size = s.bounds.max - s.bounds.min;
  const double cells = std::ceil(size.x() / resolution) * std::ceil(size.y() / resolution);
  if (!(cells <= static_cast<double>(kMaxDistanceGridCells))) {
    throw InputError(s.file + ": /world/bounds: a " + format_double(size.x()) + " x " + format_double(size.y()) +
                     " m world needs " + format_double(cells) + " cells of " + format_double(resolution) +
                     " m in the planners' distance grid; at most " + std::to_string(kMaxDistanceGridCells) +
                     " (a world of about " + format_double(std::floor(std::sqrt(static_cast<double>(kMaxDistanceGridCells)) * resolution)) +
                     " m square): a smaller world, or planners without a map grid");
  }
  cols_ = static_cast<int>(std::ceil(size.x() / resolution));
  rows_ = static_cast<int>(std::ceil(size.y() / resolution));
  dist_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), 0.0f);
  // Edges: obstacles and the four walls.
  std::vector<std::pair<Vec2, Vec2>> edges;
  for (const auto& poly : s.obstacles) {
    for (std::size_t i = 0; i < poly.size(); ++i) edges.emplace_back(poly[i], poly[(i + 1) % poly.size()]);
  }
  const Vec2 a = s.bounds.min, c = s.bounds.max, b(c.x(), a.y()), d(a.x(), c.y());
  edges.emplace_back(a, b);
  edges.emplace_back(b, c);
  edges.emplace_back(c, d);
  edges.emplace_back(d, a);
  for (int r = 0; r < rows_; ++r) {
    for (int q = 0; q < cols_; ++q) {
      const Vec2 p = origin_ + resolution * Vec2(q + 0.5, r + 0.5);
      double best = 1e30;
      for (const auto& [u, v] : edges) best = std::min(best, models::dist_sq_point_segment(u, v, p));
      double dist = std::sqrt(best);
      if (!s.bounds.contains(p) || sim::inside_any_obstacle(s.obstacles, p)) dist = -dist;
      dist_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(q)] =
          static_cast<float>(dist);
    }
  }
}

double DistanceGrid::clearance(const Vec2& p) const {
  const Vec2 g = (p - origin_) / resolution_;
  const int q = static_cast<int>(std::floor(g.x()));
  const int r = static_cast<int>(std::floor(g.y()));
  if (q < 0 || r < 0 || q >= cols_ || r >= rows_) return -1.0;
  return dist_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(q)] -
         resolution_ * M_SQRT1_2;
}

bool DistanceGrid::footprint_free(const sim::Pose& pose, double margin) const {
  models::VehicleAgent v;
  v.position = pose.position;
  v.heading = pose.heading;
  v.length = length_;
  v.width = width_;
  std::array<models::FootprintDisc, models::kMaxFootprintDiscs> discs;
  const int n = models::vehicle_discs(v, discs);
  for (int k = 0; k < n; ++k) {
    const auto& disc = discs[static_cast<std::size_t>(k)];
    if (clearance(disc.center) < disc.radius + margin) return false;
  }
  return true;
}

}  // namespace porca::planners
