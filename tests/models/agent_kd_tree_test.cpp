#include "models/agent_kd_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace porca::models {
namespace {

TEST(AgentKdTree, MatchesBruteForceKNearest) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-30.0, 30.0);
  std::vector<Vec2> positions(500);
  for (Vec2& p : positions) p = Vec2(coord(rng), coord(rng));
  AgentKdTree tree;
  tree.build(positions);
  NeighborList found;
  for (int i = 0; i < 500; i += 7) {
    for (const int k : {1, 5, 10, 40}) {
      tree.query(positions[static_cast<std::size_t>(i)], i, sqr(6.0), k, found);
      std::vector<std::pair<double, int>> all;
      for (int j = 0; j < 500; ++j) {
        const double d = abs_sq(positions[static_cast<std::size_t>(j)] - positions[static_cast<std::size_t>(i)]);
        if (j != i && d < 36.0) all.emplace_back(d, j);
      }
      std::sort(all.begin(), all.end());
      if (all.size() > static_cast<std::size_t>(k)) all.resize(static_cast<std::size_t>(k));
      ASSERT_EQ(found.entries.size(), all.size());
      for (std::size_t n = 0; n < all.size(); ++n) {
        EXPECT_EQ(found.entries[n].index, all[n].second);
        EXPECT_EQ(found.entries[n].dist_sq, all[n].first);
      }
    }
  }
}

TEST(AgentKdTree, TwoThreadsBuildTheSameTree) {
  // The halves of a large crowd are built side by side: every answer, ties and their order
  // included, must be the serial tree's, over steps that reuse the permutation. A lattice with
  // exact distance ties, and a random crowd.
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(0.0, 120.0);
  for (const bool lattice : {true, false}) {
    std::vector<Vec2> points;
    for (int i = 0; i < 4000; ++i) {
      points.push_back(lattice ? Vec2(1.5 * (i % 64), 1.5 * (i / 64)) : Vec2(u(gen), u(gen)));
    }
    AgentKdTree serial, parallel;
    for (int step = 0; step < 3; ++step) {
      serial.build(points, 1);
      parallel.build(points, 2);
      NeighborList a, b;
      for (int i = 0; i < 4000; i += 7) {
        serial.query(points[static_cast<std::size_t>(i)], i, 25.0, 10, a);
        parallel.query(points[static_cast<std::size_t>(i)], i, 25.0, 10, b);
        ASSERT_EQ(a.entries.size(), b.entries.size());
        for (std::size_t k = 0; k < a.entries.size(); ++k) {
          ASSERT_EQ(a.entries[k].index, b.entries[k].index) << lattice << " " << step << " " << i;
        }
      }
      for (auto& p : points) p += Vec2(0.3 * std::sin(p.y()), 0.3 * std::cos(p.x()));
    }
  }
}

TEST(AgentKdTree, NeighbourDistanceIsStrict) {
  const std::vector<Vec2> positions = {Vec2(0, 0), Vec2(3, 0), Vec2(2.5, 0)};
  AgentKdTree tree;
  tree.build(positions);
  NeighborList found;
  tree.query(positions[0], 0, 9.0, 10, found);
  ASSERT_EQ(found.entries.size(), 1u);
  EXPECT_EQ(found.entries[0].index, 2);
}

TEST(AgentKdTree, CoincidentCrowdBuildsAndQueries) {
  // 50 agents on one point: the partition cannot split them; it must still terminate.
  const std::vector<Vec2> positions(50, Vec2(1.0, 1.0));
  AgentKdTree tree;
  tree.build(positions);
  NeighborList found;
  tree.query(positions[3], 3, 1.0, 10, found);
  EXPECT_EQ(found.entries.size(), 10u);
  for (const auto& e : found.entries) EXPECT_NE(e.index, 3);
}

TEST(AgentKdTree, GrowingAndShrinkingCrowds) {
  AgentKdTree tree;
  std::vector<Vec2> positions = {Vec2(0, 0), Vec2(1, 0)};
  tree.build(positions);
  positions.push_back(Vec2(0.5, 0));
  tree.build(positions);
  NeighborList found;
  tree.query(positions[0], 0, 100.0, 10, found);
  EXPECT_EQ(found.entries.size(), 2u);
  EXPECT_EQ(found.entries[0].index, 2);
  positions.resize(1);
  tree.build(positions);
  tree.query(positions[0], 0, 100.0, 10, found);
  EXPECT_TRUE(found.entries.empty());
}

TEST(AgentKdTree, RangeHintNeverChangesTheAnswer) {
  // A lattice (many exact distance ties, where the visit order decides who is kept) and a random
  // crowd; hints too small (fall back), about right, and larger than the range.
  std::vector<Vec2> lattice;
  for (int x = 0; x < 15; ++x) {
    for (int y = 0; y < 12; ++y) lattice.emplace_back(0.8 * x, 0.8 * y);
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(0.0, 20.0);
  std::vector<Vec2> scattered(300);
  for (Vec2& p : scattered) p = Vec2(coord(rng), coord(rng));
  for (const auto* positions : {&lattice, &scattered}) {
    AgentKdTree tree;
    tree.build(*positions);
    NeighborList plain;
    NeighborList hinted;
    int fell_back = 0;
    for (std::size_t i = 0; i < positions->size(); ++i) {
      const Vec2& p = (*positions)[i];
      const int self = static_cast<int>(i);
      tree.query(p, self, 100.0, 10, plain);
      ASSERT_EQ(plain.entries.size(), 10u);
      for (const double hint : {0.01, 0.5 * plain.entries.back().dist_sq,
                                plain.entries.back().dist_sq, 1.0001 * plain.entries.back().dist_sq,
                                4.0 * plain.entries.back().dist_sq, 200.0}) {
        tree.query(p, self, 100.0, 10, hinted, hint);
        if (hint <= plain.entries.back().dist_sq) ++fell_back;
        ASSERT_EQ(hinted.entries.size(), plain.entries.size());
        for (std::size_t n = 0; n < plain.entries.size(); ++n) {
          EXPECT_EQ(hinted.entries[n].index, plain.entries[n].index) << "agent " << i << " hint " << hint;
          EXPECT_EQ(hinted.entries[n].dist_sq, plain.entries[n].dist_sq);
        }
      }
    }
    EXPECT_GT(fell_back, 0);
  }
}

}  // namespace
}  // namespace porca::models
