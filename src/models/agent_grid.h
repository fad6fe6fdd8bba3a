// A uniform grid over agent positions: the fast path of the neighbour search.
//
// The k-d tree (agent_kd_tree.h) defines the answer: the max_neighbors nearest agents, ties in
// its visit order. Whenever there are no ties, that answer is simply "the k nearest, sorted", and
// a grid finds it with fewer and more predictable steps than the tree's descent (the profile is
// in docs/performance-history.md). So the grid answers only when the answer is
// unique (at least k agents in range and no two of the first k + 1 at exactly the same distance)
// and says so; otherwise the caller asks the tree. Exact ties are common in lattice-like test
// crowds and all but absent in a walking crowd.
//
// Cost: build O(n + cells); a query visits the cells that meet the square around its range.
#pragma once

#include <span>
#include <vector>

#include "models/agent_kd_tree.h"
#include "models/geometry.h"

namespace porca::models {

class AgentGrid {
 public:
  /// Rebuilds the grid over `positions` with square cells of `cell_size` m (> 0), enlarged when
  /// the crowd is spread so far that there would be more than about eight cells per agent.
  void build(std::span<const Vec2> positions, double cell_size);

  /// The `max_neighbors` (> 0) agents other than `self` strictly closer than sqrt(range_sq),
  /// nearest first, when that answer is unique (see above): then returns true and fills `out`.
  /// Returns false when fewer are in range or distances tie; `out` is then unspecified.
  bool query_unique(const Vec2& position, int self, double range_sq, int max_neighbors,
                    NeighborList& out) const;

 private:
  struct Item {
    double x, y;
    int index;
  };

  double min_x_ = 0.0;
  double min_y_ = 0.0;
  double inv_cell_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<int> cell_start_;  ///< nx * ny + 1 offsets into items_, row-major by y.
  std::vector<Item> items_;
};

}  // namespace porca::models
