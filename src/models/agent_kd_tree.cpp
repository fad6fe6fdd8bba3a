#include "models/agent_kd_tree.h"

#include <algorithm>
#include <array>
#include <utility>

namespace porca::models {

namespace {
/// Below this many agents a build is too short to pay for a second thread's start.
constexpr std::size_t kParallelBuildMinAgents = 2048;
}  // namespace

void AgentKdTree::build(std::span<const Vec2> positions, int threads) {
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
  if (threads < 2 || n < kParallelBuildMinAgents || !split_node(0, n, 0)) {
    build_node(0, n, 0);
    return;
  }
  // The root split serially, each half on a thread: they touch disjoint items and nodes.
  const Node& root = nodes_[0];
  const std::size_t middle = nodes_[root.right].begin;
#pragma omp parallel sections num_threads(2)
  {
#pragma omp section
    build_node(0, middle, root.left);
#pragma omp section
    build_node(middle, n, root.right);
  }
}

void AgentKdTree::build_node(std::size_t begin, std::size_t end, std::size_t node) {
  if (!split_node(begin, end, node)) return;
  const Node& nd = nodes_[node];
  const std::size_t middle = nodes_[nd.right].begin;
  build_node(begin, middle, nd.left);
  build_node(middle, end, nd.right);
}

bool AgentKdTree::split_node(std::size_t begin, std::size_t end, std::size_t node) {
  Node& nd = nodes_[node];
  nd.begin = begin;
  nd.end = end;
  const bool leaf = end - begin <= static_cast<std::size_t>(kMaxLeafSize);
  // A small crowd is queried by one scan in item order: only the order matters, and the leaves'
  // boxes, which do not change it, are never read.
  if (leaf && scanned_whole()) return false;
  nd.min_x = nd.max_x = items_[begin].x;
  nd.min_y = nd.max_y = items_[begin].y;
  for (std::size_t i = begin + 1; i < end; ++i) {
    nd.max_x = std::max(nd.max_x, items_[i].x);
    nd.min_x = std::min(nd.min_x, items_[i].x);
    nd.max_y = std::max(nd.max_y, items_[i].y);
    nd.min_y = std::min(nd.min_y, items_[i].y);
  }
  if (leaf) return false;

  const bool vertical = nd.max_x - nd.min_x > nd.max_y - nd.min_y;
  const double split = vertical ? 0.5 * (nd.max_x + nd.min_x) : 0.5 * (nd.max_y + nd.min_y);
  const auto coord = [vertical](const Item& it) { return vertical ? it.x : it.y; };
  std::size_t left = begin;
  std::size_t right = end;
  while (left < right) {
    while (left < right && coord(items_[left]) < split) ++left;
    while (right > left && coord(items_[right - 1]) >= split) --right;
    if (left < right) {
      std::swap(items_[left], items_[right - 1]);
      ++left;
      --right;
    }
  }
  if (left == begin) {  // All on one side (coincident agents): split off one to make progress.
    ++left;
    ++right;
  }
  nd.left = node + 1;
  nd.right = node + 2 * (left - begin);
  // The right child's range is known before it is built: its begin tells the caller where the
  // left child's items end.
  nodes_[nd.right].begin = left;
  return true;
}

void AgentKdTree::query(const Vec2& position, int self, double range_sq, int max_neighbors,
                        NeighborList& out, double hint_range_sq) const {
  out.entries.clear();
  if (max_neighbors <= 0 || items_.empty()) return;
  const auto k = static_cast<std::size_t>(max_neighbors);
  // A small crowd (a POMDP's twenty pedestrians): one scan in leaf order beats the descent.
  // Only exact distance ties could be ordered differently from the descent.
  const bool small = scanned_whole();
  const auto search = [&](double& range) {
    if (small) {
      scan(position, self, range, k, 0, items_.size(), out);
    } else {
      query_node(position, self, range, k, 0, out);
    }
  };
  if (hint_range_sq > 0.0 && hint_range_sq < range_sq) {
    // Inside the hinted range fewer agents are inserted (and, in the tree, fewer nodes visited).
    double hinted = hint_range_sq;
    search(hinted);
    if (out.entries.size() == k) return;
    out.entries.clear();
  }
  search(range_sq);
}

void AgentKdTree::scan(const Vec2& position, int self, double& range_sq, std::size_t max_neighbors,
                       std::size_t begin, std::size_t end, NeighborList& out) const {
  // Which items are in range is a coin toss per item, which a branch mispredicts: they are
  // picked without one first (against the range at the start, a superset), then inserted in
  // item order against the range as it shrinks, which decides as the one loop did.
  std::array<NeighborList::Entry, kMaxScan> in_range;
  const double px = position.x();
  const double py = position.y();
  std::size_t m = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const Item& item = items_[i];
    const double dx = px - item.x;
    const double dy = py - item.y;
    const double dist_sq = dx * dx + dy * dy;
    in_range[m] = {dist_sq, item.index};
    m += static_cast<std::size_t>((dist_sq < range_sq) & (item.index != self));
  }
  for (std::size_t k = 0; k < m; ++k) {
    if (in_range[k].dist_sq < range_sq) out.insert(in_range[k].dist_sq, in_range[k].index, max_neighbors, range_sq);
  }
}

void AgentKdTree::query_node(const Vec2& position, int self, double& range_sq,
                             std::size_t max_neighbors, std::size_t node,
                             NeighborList& out) const {
  const Node& nd = nodes_[node];
  if (nd.end - nd.begin <= static_cast<std::size_t>(kMaxLeafSize)) {
    scan(position, self, range_sq, max_neighbors, nd.begin, nd.end, out);
    return;
  }
  const double px = position.x();
  const double py = position.y();
  const auto box_dist_sq = [px, py](const Node& b) {
    return dist_sq_point_box(px, py, b.min_x, b.min_y, b.max_x, b.max_y);
  };
  const double dist_left = box_dist_sq(nodes_[nd.left]);
  const double dist_right = box_dist_sq(nodes_[nd.right]);
  if (dist_left < dist_right) {
    if (dist_left < range_sq) {
      query_node(position, self, range_sq, max_neighbors, nd.left, out);
      if (dist_right < range_sq) query_node(position, self, range_sq, max_neighbors, nd.right, out);
    }
  } else if (dist_right < range_sq) {
    query_node(position, self, range_sq, max_neighbors, nd.right, out);
    if (dist_left < range_sq) query_node(position, self, range_sq, max_neighbors, nd.left, out);
  }
}

}  // namespace porca::models
