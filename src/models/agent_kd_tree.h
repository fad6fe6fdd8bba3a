// The k-nearest-neighbour index over agent positions that every ORCA step rebuilds.
//
// A k-d tree with leaves of at most ten agents, each inner node splitting its bounding box at
// the midpoint of the longer side, built in place over a permutation of the agents that persists
// from step to step. This is the reference ORCA library's tree, kept exactly: among neighbours at
// equal distance (common in lattice-like crowds), which ones are kept and in which order the LP
// sees them depends on the traversal order, and that order decides degenerate steps.
//
// Cost: build O(n log n), query O(log n + k) for bounded density; the per-agent cost does not
// grow with the crowd.
#pragma once

#include <span>
#include <vector>

#include "models/geometry.h"

namespace porca::models {

/// The nearest neighbours of one agent, nearest first (ties in tree order).
struct NeighborList {
  struct Entry {
    double dist_sq;
    int index;
  };
  std::vector<Entry> entries;

  /// Inserts an agent found at `dist_sq` (< `range_sq`) after the entries nearer or as near,
  /// keeping at most `capacity`; once full, `range_sq` shrinks to the last entry, which prunes
  /// the rest of the search.
  void insert(double dist_sq, int index, std::size_t capacity, double& range_sq) {
    if (entries.size() < capacity) entries.push_back({dist_sq, index});
    std::size_t k = entries.size() - 1;
    while (k != 0 && dist_sq < entries[k - 1].dist_sq) {
      entries[k] = entries[k - 1];
      --k;
    }
    entries[k] = {dist_sq, index};
    if (entries.size() == capacity) range_sq = entries.back().dist_sq;
  }
};

class AgentKdTree {
 public:
  /// Leaf size of the reference library: small leaves make queries cheap and builds deep.
  static constexpr int kMaxLeafSize = 10;

  /// Rebuilds the tree over `positions` (indexed like the agents). The permutation is kept
  /// between calls with the same number of agents; agents added at the end are appended to it,
  /// and any other change of count starts afresh from index order. With `threads` > 1 a large
  /// crowd's two halves are built side by side (disjoint items and nodes: the same tree).
  void build(std::span<const Vec2> positions, int threads = 1);

  /// The at most `max_neighbors` agents other than `self` strictly closer than sqrt(range_sq)
  /// to `position`, nearest first.
  ///
  /// `hint_range_sq` (m^2, 0 = none) is a guess at a smaller range that already holds
  /// `max_neighbors` agents, e.g. last step's farthest neighbour plus a step's motion. The
  /// search runs with it first and falls back to `range_sq` only when it comes back short; the
  /// answer is the same either way (whenever the short search fills up, every agent it pruned
  /// lies beyond its last entry, and the visit order, hence the order of ties, is unchanged),
  /// only cheaper: the full range prunes nothing until the list is full.
  void query(const Vec2& position, int self, double range_sq, int max_neighbors,
             NeighborList& out, double hint_range_sq = 0.0) const;

  std::size_t size() const { return items_.size(); }

 private:
  struct Item {
    double x, y;
    int index;
  };
  struct Node {
    std::size_t begin = 0;
    std::size_t end = 0;
    std::size_t left = 0;
    std::size_t right = 0;
    double min_x = 0, max_x = 0, min_y = 0, max_y = 0;
  };

  /// Crowds this small (a POMDP's twenty pedestrians) are queried by one scan of the items in
  /// tree order instead of a descent.
  bool scanned_whole() const { return items_.size() <= kMaxScan; }
  /// The most items one scan reads: a crowd scanned whole, or a leaf.
  static constexpr std::size_t kMaxScan = 2 * static_cast<std::size_t>(kMaxLeafSize);
  void build_node(std::size_t begin, std::size_t end, std::size_t node);
  /// Fills node's box and splits its items; false for a leaf. The children are then node + 1
  /// (items [begin, nodes_[node].right's begin)) and nodes_[node].right.
  bool split_node(std::size_t begin, std::size_t end, std::size_t node);
  void scan(const Vec2& position, int self, double& range_sq, std::size_t max_neighbors,
            std::size_t begin, std::size_t end, NeighborList& out) const;
  void query_node(const Vec2& position, int self, double& range_sq, std::size_t max_neighbors,
                  std::size_t node, NeighborList& out) const;

  std::vector<Item> items_;
  std::vector<Node> nodes_;
};

}  // namespace porca::models
