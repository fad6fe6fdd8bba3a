#include "models/agent_kd_tree.h"

#include <algorithm>
#include <utility>

namespace porca::models {

void AgentKdTree::build(std::span<const Vec2> positions) {
  const std::size_t n = positions.size();
  if (n < items_.size()) items_.clear();
  for (std::size_t i = items_.size(); i < n; ++i) {
    items_.push_back(Item{0.0, 0.0, static_cast<int>(i)});
  }
  for (Item& item : items_) {
    const Vec2& p = positions[static_cast<std::size_t>(item.index)];
    item.x = p.x();
    item.y = p.y();
  }
  if (n == 0) {
    nodes_.clear();
    return;
  }
  nodes_.resize(2 * n - 1);
  build_node(0, static_cast<std::int32_t>(n), 0);
}

void AgentKdTree::build_node(std::int32_t begin, std::int32_t end, std::int32_t node) {
  Node& nd = nodes_[static_cast<std::size_t>(node)];
  nd.begin = begin;
  nd.end = end;
  const Item* items = items_.data();
  nd.min_x = nd.max_x = items[begin].x;
  nd.min_y = nd.max_y = items[begin].y;
  for (std::int32_t i = begin + 1; i < end; ++i) {
    nd.max_x = std::max(nd.max_x, items[i].x);
    nd.min_x = std::min(nd.min_x, items[i].x);
    nd.max_y = std::max(nd.max_y, items[i].y);
    nd.min_y = std::min(nd.min_y, items[i].y);
  }
  if (end - begin <= kMaxLeafSize) return;

  const bool vertical = nd.max_x - nd.min_x > nd.max_y - nd.min_y;
  const double split = vertical ? 0.5 * (nd.max_x + nd.min_x) : 0.5 * (nd.max_y + nd.min_y);
  const auto coord = [vertical](const Item& it) { return vertical ? it.x : it.y; };
  std::int32_t left = begin;
  std::int32_t right = end;
  while (left < right) {
    while (left < right && coord(items_[static_cast<std::size_t>(left)]) < split) ++left;
    while (right > left && coord(items_[static_cast<std::size_t>(right - 1)]) >= split) --right;
    if (left < right) {
      std::swap(items_[static_cast<std::size_t>(left)], items_[static_cast<std::size_t>(right - 1)]);
      ++left;
      --right;
    }
  }
  if (left == begin) {  // All on one side (coincident agents): split off one to make progress.
    ++left;
    ++right;
  }
  const std::int32_t left_child = node + 1;
  const std::int32_t right_child = node + 2 * (left - begin);
  nd.left = left_child;
  nd.right = right_child;
  build_node(begin, left, left_child);
  build_node(left, end, right_child);
}

void AgentKdTree::query(const Vec2& position, int self, double range_sq, int max_neighbors,
                        NeighborList& out, double hint_range_sq) const {
  out.entries.clear();
  if (max_neighbors <= 0 || items_.empty()) return;
  const auto k = static_cast<std::size_t>(max_neighbors);
  const double px = position.x();
  const double py = position.y();
  if (items_.size() <= 2 * static_cast<std::size_t>(kMaxLeafSize)) {
    // A small crowd (a POMDP's twenty pedestrians): one scan in leaf order beats the descent.
    // Only exact distance ties could be ordered differently from the descent.
    scan(px, py, self, range_sq, k, 0, static_cast<std::int32_t>(items_.size()), out);
    return;
  }
  if (hint_range_sq > 0.0 && hint_range_sq < range_sq) {
    double hinted = hint_range_sq;
    query_node(px, py, self, hinted, k, 0, out);
    if (out.entries.size() == k) return;
    out.entries.clear();
  }
  query_node(px, py, self, range_sq, k, 0, out);
}

void AgentKdTree::scan(double px, double py, int self, double& range_sq, std::size_t max_neighbors,
                       std::int32_t begin, std::int32_t end, NeighborList& out) const {
  const Item* items = items_.data();
  for (std::int32_t i = begin; i < end; ++i) {
    const Item& item = items[i];
    const double dx = px - item.x;
    const double dy = py - item.y;
    const double dist_sq = dx * dx + dy * dy;
    if (dist_sq < range_sq && item.index != self) {
      out.insert(dist_sq, item.index, max_neighbors, range_sq);
    }
  }
}

void AgentKdTree::query_node(double px, double py, int self, double& range_sq,
                             std::size_t max_neighbors, std::int32_t node,
                             NeighborList& out) const {
  const Node& nd = nodes_[static_cast<std::size_t>(node)];
  if (nd.end - nd.begin <= kMaxLeafSize) {
    scan(px, py, self, range_sq, max_neighbors, nd.begin, nd.end, out);
    return;
  }
  const auto box_dist_sq = [px, py](const Node& b) {
    return sqr(std::max(0.0, b.min_x - px)) + sqr(std::max(0.0, px - b.max_x)) +
           sqr(std::max(0.0, b.min_y - py)) + sqr(std::max(0.0, py - b.max_y));
  };
  const double dist_left = box_dist_sq(nodes_[static_cast<std::size_t>(nd.left)]);
  const double dist_right = box_dist_sq(nodes_[static_cast<std::size_t>(nd.right)]);
  if (dist_left < dist_right) {
    if (dist_left < range_sq) {
      query_node(px, py, self, range_sq, max_neighbors, nd.left, out);
      if (dist_right < range_sq) query_node(px, py, self, range_sq, max_neighbors, nd.right, out);
    }
  } else if (dist_right < range_sq) {
    query_node(px, py, self, range_sq, max_neighbors, nd.right, out);
    if (dist_left < range_sq) query_node(px, py, self, range_sq, max_neighbors, nd.left, out);
  }
}

}  // namespace porca::models
