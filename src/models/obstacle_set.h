// Static polygon obstacles in the form the ORCA obstacle half-planes need: a ring of vertices per
// polygon (each with its outgoing edge direction and convexity) and a binary space partition over
// the edges for the "which edges are near me" query.
//
// The partition is built the way the reference ORCA library builds its obstacle tree (the split
// edge that best balances the two sides; edges crossing the split line are cut in two, the cut
// point becoming a new convex vertex), because those cuts change the half-planes an agent gets.
// Built once per scenario; immutable afterwards, so any number of threads may query it.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "models/geometry.h"

namespace porca::models {

/// A polygon's vertices in counter-clockwise order (m). At least three, positive area.
using Polygon = std::vector<Vec2>;

class ObstacleSet {
 public:
  /// One vertex of an obstacle ring, and the edge that leaves it.
  struct Vertex {
    Vec2 point;
    Vec2 unit_dir;  ///< Unit direction of the edge to `next`.
    int next = -1;
    int prev = -1;
    bool convex = true;
  };

  ObstacleSet() = default;
  /// Polygons must be counter-clockwise with at least three vertices (validated by the caller).
  explicit ObstacleSet(std::span<const Polygon> polygons);

  bool empty() const { return vertices_.empty(); }
  const Vertex& vertex(int i) const { return vertices_[static_cast<std::size_t>(i)]; }
  std::size_t vertex_count() const { return vertices_.size(); }

  /// The edges (named by their first vertex) within sqrt(range_sq) of `position` whose outer
  /// side faces it, sorted by squared distance (ties in partition order), appended to `out` as
  /// (squared distance, vertex).
  void query(const Vec2& position, double range_sq,
             std::vector<std::pair<double, int>>& out) const;

 private:
  struct Bounds {
    double min_x, min_y, max_x, max_y;
  };

  struct Node {
    int vertex = -1;
    int left = -1;
    int right = -1;
    /// Every edge of the subtree (its split edge and both sides) lies in this box, so a query
    /// out of range of it skips the subtree: the near side is not descended for nothing.
    Bounds bounds{};
  };

  int build(std::vector<int> edges);
  void query_node(int node, const Vec2& position, double range_sq,
                  std::vector<std::pair<double, int>>& out) const;

  std::vector<Vertex> vertices_;
  std::vector<Node> nodes_;
  int root_ = -1;
  /// Each polygon's bounding box: an agent farther than the range from all of them sees no
  /// edge, and most agents of an open plaza are; the box test is cheaper than the partition's.
  std::vector<Bounds> bounds_;
};

}  // namespace porca::models
