#include "models/agent_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "models/agent_kd_tree.h"

namespace porca::models {
namespace {

// Whenever the grid answers, its answer is the tree's, entry for entry.
// `full` counts the queries with at least k agents in range.
void expect_agrees_with_tree(const std::vector<Vec2>& positions, double cell, int k,
                             int& answered, int& declined, int& full) {
  AgentKdTree tree;
  tree.build(positions);
  AgentGrid grid;
  grid.build(positions, cell);
  NeighborList from_tree;
  NeighborList from_grid;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const int self = static_cast<int>(i);
    for (const double range_sq : {1.0, 6.0, 25.0, 400.0}) {
      tree.query(positions[i], self, range_sq, k, from_tree);
      if (from_tree.entries.size() == static_cast<std::size_t>(k)) ++full;
      if (!grid.query_unique(positions[i], self, range_sq, k, from_grid)) {
        ++declined;
        continue;
      }
      ++answered;
      ASSERT_EQ(from_grid.entries.size(), from_tree.entries.size());
      for (std::size_t n = 0; n < from_tree.entries.size(); ++n) {
        EXPECT_EQ(from_grid.entries[n].index, from_tree.entries[n].index);
        EXPECT_EQ(from_grid.entries[n].dist_sq, from_tree.entries[n].dist_sq);
      }
    }
  }
}

TEST(AgentGrid, AnswersLikeTheTreeInARandomCrowd) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(0.0, 40.0);
  std::uniform_real_distribution<double> y(0.0, 30.0);
  std::vector<Vec2> positions(300);
  for (Vec2& p : positions) p = Vec2(x(rng), y(rng));
  for (const double cell : {0.5, 2.5, 50.0}) {
    int answered = 0;
    int declined = 0;
    int full = 0;
    expect_agrees_with_tree(positions, cell, 10, answered, declined, full);
    // Declines only for lack of neighbours in range (random positions do not tie).
    EXPECT_EQ(answered, full);
    EXPECT_GT(answered, 500);
    EXPECT_GT(declined, 0);
  }
}

TEST(AgentGrid, DeclinesTiesThatTheTreeOrdersByItsVisit) {
  std::vector<Vec2> lattice;
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 10; ++j) lattice.emplace_back(i, j);
  }
  int answered = 0;
  int declined = 0;
  int full = 0;
  expect_agrees_with_tree(lattice, 2.5, 10, answered, declined, full);
  // On a unit lattice the 10 nearest always tie somewhere (4 at distance 1, 4 at sqrt 2, ...).
  EXPECT_EQ(answered, 0);
  EXPECT_GT(declined, 0);
  // One nearest neighbour in a slightly jittered lattice is unique again.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (Vec2& p : lattice) p += Vec2(jitter(rng), jitter(rng));
  answered = declined = full = 0;
  expect_agrees_with_tree(lattice, 2.5, 1, answered, declined, full);
  EXPECT_EQ(answered, full);
  EXPECT_GT(answered, 300);
}

TEST(AgentGrid, SurvivesSpreadDegenerateAndNonFiniteCrowds) {
  AgentGrid grid;
  NeighborList out;
  grid.build(std::vector<Vec2>{}, 2.5);
  EXPECT_FALSE(grid.query_unique(Vec2(0, 0), -1, 100.0, 3, out));
  // Far apart: the cell grows instead of allocating 4e10 cells.
  const std::vector<Vec2> spread = {Vec2(0, 0), Vec2(1e6, 1e6), Vec2(1, 0), Vec2(0, 2)};
  grid.build(spread, 0.005);
  ASSERT_TRUE(grid.query_unique(spread[0], 0, 100.0, 2, out));
  EXPECT_EQ(out.entries[0].index, 2);
  EXPECT_EQ(out.entries[1].index, 3);
  // Everyone on one point: ties, declined.
  const std::vector<Vec2> same(30, Vec2(1, 1));
  grid.build(same, 2.5);
  EXPECT_FALSE(grid.query_unique(same[0], 0, 1.0, 5, out));
  // A NaN agent leaves everything to the tree rather than indexing out of range.
  std::vector<Vec2> bad = spread;
  bad.emplace_back(std::numeric_limits<double>::quiet_NaN(), 0.0);
  grid.build(bad, 2.5);
  EXPECT_FALSE(grid.query_unique(bad[0], 0, 100.0, 2, out));
  grid.build(spread, 2.5);
  EXPECT_FALSE(grid.query_unique(Vec2(std::numeric_limits<double>::infinity(), 0), -1, 100.0, 2, out));
}

}  // namespace
}  // namespace porca::models
