#include "models/obstacle_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

namespace porca::models {
namespace {

/// Every edge the partition knows (cut pieces included: each vertex names the edge to its next),
/// checked one by one: the query's definition, without the partition.
std::vector<std::pair<double, int>> brute_force(const ObstacleSet& set, const Vec2& p, double range_sq) {
  std::vector<std::pair<double, int>> out;
  for (std::size_t i = 0; i < set.vertex_count(); ++i) {
    const auto& v1 = set.vertex(static_cast<int>(i));
    const auto& v2 = set.vertex(v1.next);
    const double d = dist_sq_point_segment(v1.point, v2.point, p);
    if (left_of(v1.point, v2.point, p) < 0.0 && d < range_sq) out.emplace_back(d, static_cast<int>(i));
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Random axis-aligned and slanted quadrilaterals, counter-clockwise, some crossing each
/// other's partition lines (so that edges are cut).
std::vector<Polygon> random_polygons(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> where(0.0, 40.0), size(0.5, 5.0), slant(-1.0, 1.0);
  std::vector<Polygon> polygons;
  for (int k = 0; k < count; ++k) {
    const Vec2 c(where(rng), where(rng));
    const double w = size(rng), h = size(rng), s = slant(rng);
    polygons.push_back({c + Vec2(-w, -h + s), c + Vec2(w, -h), c + Vec2(w, h - s), c + Vec2(-w, h)});
  }
  return polygons;
}

TEST(ObstacleSet, QueryEqualsEveryEdgeCheckedAlone) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> where(-5.0, 45.0), range(0.5, 12.0);
  long long found = 0;
  for (int scene = 0; scene < 20; ++scene) {
    const auto polygons = random_polygons(rng, 1 + scene % 8);
    const ObstacleSet set(polygons);
    for (int q = 0; q < 500; ++q) {
      const Vec2 p(where(rng), where(rng));
      const double r = range(rng);
      std::vector<std::pair<double, int>> got;
      set.query(p, r * r, got);
      // Nearest first; edges meeting at their nearest vertex tie, in partition order.
      for (std::size_t k = 1; k < got.size(); ++k) ASSERT_LE(got[k - 1].first, got[k].first);
      auto sorted = got;
      std::sort(sorted.begin(), sorted.end());
      ASSERT_EQ(sorted, brute_force(set, p, r * r)) << "scene " << scene << " query " << q;
      found += static_cast<long long>(got.size());
    }
  }
  EXPECT_GT(found, 1000);  // the queries do meet edges, not only empty space
}

TEST(ObstacleSet, AgentFarFromEveryEdgeSeesNone) {
  const std::vector<Polygon> square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const ObstacleSet set(square);
  std::vector<std::pair<double, int>> out;
  set.query(Vec2(5.0, 0.5), 16.0, out);  // 4 m from the nearest edge: not strictly within 4 m
  EXPECT_TRUE(out.empty());
  set.query(Vec2(4.9, 0.5), 16.0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].first, 3.9 * 3.9);
}

}  // namespace
}  // namespace porca::models
