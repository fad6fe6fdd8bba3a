#include "models/obstacle_set.h"

#include <algorithm>

namespace porca::models {

namespace {
/// Relative margin of the subtree-box skip in query_node(): far above the rounding of a squared
/// distance (1e-16 relative), far below any gap that matters.
constexpr double kBoxSkipMargin = 1e-9;
}  // namespace

ObstacleSet::ObstacleSet(std::span<const Polygon> polygons) {
  for (const Polygon& polygon : polygons) {
    Bounds b{polygon[0].x(), polygon[0].y(), polygon[0].x(), polygon[0].y()};
    for (const Vec2& p : polygon) {
      b.min_x = std::min(b.min_x, p.x());
      b.min_y = std::min(b.min_y, p.y());
      b.max_x = std::max(b.max_x, p.x());
      b.max_y = std::max(b.max_y, p.y());
    }
    bounds_.push_back(b);
    const int first = static_cast<int>(vertices_.size());
    const int n = static_cast<int>(polygon.size());
    for (int i = 0; i < n; ++i) {
      const Vec2& prev_point = polygon[static_cast<std::size_t>(i == 0 ? n - 1 : i - 1)];
      const Vec2& point = polygon[static_cast<std::size_t>(i)];
      const Vec2& next_point = polygon[static_cast<std::size_t>(i == n - 1 ? 0 : i + 1)];
      Vertex v;
      v.point = point;
      v.unit_dir = normalized(next_point - point);
      v.prev = first + (i == 0 ? n - 1 : i - 1);
      v.next = first + (i == n - 1 ? 0 : i + 1);
      v.convex = left_of(prev_point, point, next_point) >= 0.0;
      vertices_.push_back(v);
    }
  }
  std::vector<int> edges(vertices_.size());
  for (std::size_t i = 0; i < edges.size(); ++i) edges[i] = static_cast<int>(i);
  root_ = build(std::move(edges));
}

int ObstacleSet::build(std::vector<int> edges) {
  if (edges.empty()) return -1;

  // Which side of edge i's supporting line edge j lies on: left, right, or both (crossing).
  enum class Side { kLeft, kRight, kBoth };
  const auto side_of = [this](int i, int j, double& j1_left_of_i) {
    const Vec2& i1 = vertices_[static_cast<std::size_t>(i)].point;
    const Vec2& i2 = vertices_[static_cast<std::size_t>(vertices_[static_cast<std::size_t>(i)].next)].point;
    const Vec2& j1 = vertices_[static_cast<std::size_t>(j)].point;
    const Vec2& j2 = vertices_[static_cast<std::size_t>(vertices_[static_cast<std::size_t>(j)].next)].point;
    j1_left_of_i = left_of(i1, i2, j1);
    const double j2_left_of_i = left_of(i1, i2, j2);
    if (j1_left_of_i >= -kEpsilon && j2_left_of_i >= -kEpsilon) return Side::kLeft;
    if (j1_left_of_i <= kEpsilon && j2_left_of_i <= kEpsilon) return Side::kRight;
    return Side::kBoth;
  };
  const auto balance = [](std::size_t a, std::size_t b) {
    return std::make_pair(std::max(a, b), std::min(a, b));
  };

  // Choose the split edge that minimises (larger side, smaller side), first one on ties.
  std::size_t optimal = 0;
  std::size_t min_left = edges.size();
  std::size_t min_right = edges.size();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    std::size_t left_size = 0;
    std::size_t right_size = 0;
    for (std::size_t j = 0; j < edges.size(); ++j) {
      if (i == j) continue;
      double unused = 0.0;
      switch (side_of(edges[i], edges[j], unused)) {
        case Side::kLeft: ++left_size; break;
        case Side::kRight: ++right_size; break;
        case Side::kBoth: ++left_size; ++right_size; break;
      }
      if (balance(left_size, right_size) >= balance(min_left, min_right)) break;
    }
    if (balance(left_size, right_size) < balance(min_left, min_right)) {
      min_left = left_size;
      min_right = right_size;
      optimal = i;
    }
  }

  std::vector<int> left_edges;
  std::vector<int> right_edges;
  left_edges.reserve(min_left);
  right_edges.reserve(min_right);
  const int split = edges[optimal];
  for (std::size_t j = 0; j < edges.size(); ++j) {
    if (j == optimal) continue;
    const int e = edges[j];
    double j1_left_of_i = 0.0;
    switch (side_of(split, e, j1_left_of_i)) {
      case Side::kLeft: left_edges.push_back(e); break;
      case Side::kRight: right_edges.push_back(e); break;
      case Side::kBoth: {
        // Cut edge e where it crosses the split line; the cut point is a new convex vertex.
        const Vec2 i1 = vertices_[static_cast<std::size_t>(split)].point;
        const Vec2 i2 = vertices_[static_cast<std::size_t>(vertices_[static_cast<std::size_t>(split)].next)].point;
        const int e2 = vertices_[static_cast<std::size_t>(e)].next;
        const Vec2 j1 = vertices_[static_cast<std::size_t>(e)].point;
        const Vec2 j2 = vertices_[static_cast<std::size_t>(e2)].point;
        const double t = det(i2 - i1, j1 - i1) / det(i2 - i1, j1 - j2);
        Vertex cut;
        cut.point = j1 + t * (j2 - j1);
        cut.prev = e;
        cut.next = e2;
        cut.convex = true;
        cut.unit_dir = vertices_[static_cast<std::size_t>(e)].unit_dir;
        const int cut_index = static_cast<int>(vertices_.size());
        vertices_.push_back(cut);
        vertices_[static_cast<std::size_t>(e)].next = cut_index;
        vertices_[static_cast<std::size_t>(e2)].prev = cut_index;
        if (j1_left_of_i > 0.0) {
          left_edges.push_back(e);
          right_edges.push_back(cut_index);
        } else {
          right_edges.push_back(e);
          left_edges.push_back(cut_index);
        }
        break;
      }
    }
  }

  const int node = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{split, -1, -1, {}});
  const int left = build(std::move(left_edges));
  const int right = build(std::move(right_edges));
  // The split edge is final now (only edges still in a list are cut), and so are the sides'.
  const Vec2& a = vertices_[static_cast<std::size_t>(split)].point;
  const Vec2& b = vertices_[static_cast<std::size_t>(vertices_[static_cast<std::size_t>(split)].next)].point;
  Bounds box{std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()), std::max(a.y(), b.y())};
  for (const int side : {left, right}) {
    if (side < 0) continue;
    const Bounds& s = nodes_[static_cast<std::size_t>(side)].bounds;
    box = {std::min(box.min_x, s.min_x), std::min(box.min_y, s.min_y), std::max(box.max_x, s.max_x),
           std::max(box.max_y, s.max_y)};
  }
  Node& n = nodes_[static_cast<std::size_t>(node)];
  n.left = left;
  n.right = right;
  n.bounds = box;
  return node;
}

void ObstacleSet::query(const Vec2& position, double range_sq,
                        std::vector<std::pair<double, int>>& out) const {
  // Every edge (and every cut of one) lies in its polygon's box, so it is no nearer than the box.
  const double x = position.x();
  const double y = position.y();
  const bool near_any = std::any_of(bounds_.begin(), bounds_.end(), [&](const Bounds& b) {
    return dist_sq_point_box(x, y, b.min_x, b.min_y, b.max_x, b.max_y) < range_sq;
  });
  if (near_any) query_node(root_, position, range_sq, out);
}

void ObstacleSet::query_node(int node, const Vec2& position, double range_sq,
                             std::vector<std::pair<double, int>>& out) const {
  if (node < 0) return;
  const Node& n = nodes_[static_cast<std::size_t>(node)];
  // No edge of the subtree is nearer than its box. The margin keeps the skip exact against the
  // rounding of the segment distance (a point on an edge may round an ulp outside the box).
  const Bounds& b = n.bounds;
  if (dist_sq_point_box(position.x(), position.y(), b.min_x, b.min_y, b.max_x, b.max_y) >
      range_sq * (1.0 + kBoxSkipMargin)) {
    return;
  }
  const Vertex& v1 = vertices_[static_cast<std::size_t>(n.vertex)];
  const Vertex& v2 = vertices_[static_cast<std::size_t>(v1.next)];
  const double agent_left_of_line = left_of(v1.point, v2.point, position);

  query_node(agent_left_of_line >= 0.0 ? n.left : n.right, position, range_sq, out);

  const double dist_sq_line = sqr(agent_left_of_line) / abs_sq(v2.point - v1.point);
  if (dist_sq_line < range_sq) {
    if (agent_left_of_line < 0.0) {
      // The agent is on the outer (right) side of this counter-clockwise edge: it can see it.
      const double dist_sq = dist_sq_point_segment(v1.point, v2.point, position);
      if (dist_sq < range_sq) {
        out.emplace_back(dist_sq, n.vertex);
        std::size_t i = out.size() - 1;
        while (i != 0 && dist_sq < out[i - 1].first) {
          out[i] = out[i - 1];
          --i;
        }
        out[i] = {dist_sq, n.vertex};
      }
    }
    query_node(agent_left_of_line >= 0.0 ? n.right : n.left, position, range_sq, out);
  }
}

}  // namespace porca::models
