#include "models/agent_grid.h"

#include <algorithm>
#include <cmath>

namespace porca::models {

void AgentGrid::build(std::span<const Vec2> positions, double cell_size) {
  const std::size_t n = positions.size();
  items_.resize(n);
  if (n == 0) {
    nx_ = ny_ = 0;
    cell_start_.assign(1, 0);
    return;
  }
  double max_x = positions[0].x();
  double max_y = positions[0].y();
  min_x_ = max_x;
  min_y_ = max_y;
  bool finite = true;
  for (const Vec2& p : positions) {
    finite = finite && std::isfinite(p.x()) && std::isfinite(p.y());
    min_x_ = std::min(min_x_, p.x());
    min_y_ = std::min(min_y_, p.y());
    max_x = std::max(max_x, p.x());
    max_y = std::max(max_y, p.y());
  }
  const double width = max_x - min_x_;
  const double height = max_y - min_y_;
  if (!finite || !std::isfinite(width) || !std::isfinite(height) || !(cell_size > 0.0)) {
    nx_ = ny_ = 0;  // Agents at NaN or infinity: leave every query to the tree.
    cell_start_.assign(1, 0);
    return;
  }
  const double max_cells = 4.0 * static_cast<double>(n) + 16.0;
  double cell = cell_size;
  if ((width / cell + 1.0) * (height / cell + 1.0) > max_cells) {
    cell = std::max(cell, std::sqrt(width * height / max_cells) + (width + height) / max_cells);
  }
  inv_cell_ = 1.0 / cell;
  nx_ = static_cast<int>(width * inv_cell_) + 1;
  ny_ = static_cast<int>(height * inv_cell_) + 1;

  // Counting sort of the agents by cell.
  const auto cell_of = [this](const Vec2& p) {
    const int cx = std::min(nx_ - 1, static_cast<int>((p.x() - min_x_) * inv_cell_));
    const int cy = std::min(ny_ - 1, static_cast<int>((p.y() - min_y_) * inv_cell_));
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cx);
  };
  cell_start_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1, 0);
  for (const Vec2& p : positions) ++cell_start_[cell_of(p) + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<int>& fill = cell_start_;  // Advanced while filling, then shifted back.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = positions[i];
    const auto slot = static_cast<std::size_t>(fill[cell_of(p)]++);
    items_[slot] = Item{p.x(), p.y(), static_cast<int>(i)};
  }
  for (std::size_t c = cell_start_.size() - 1; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
}

bool AgentGrid::query_unique(const Vec2& position, int self, double range_sq, int max_neighbors,
                             NeighborList& out) const {
  auto& found = out.entries;
  found.clear();
  if (nx_ == 0 || max_neighbors <= 0) return false;
  const double px = position.x();
  const double py = position.y();
  const double r = std::sqrt(range_sq);
  if (!std::isfinite(px) || !std::isfinite(py) || !std::isfinite(r)) return false;
  const auto clamp_cell = [](double v, int cells) {
    return static_cast<int>(std::clamp(std::floor(v), 0.0, static_cast<double>(cells - 1)));
  };
  const int x0 = clamp_cell((px - r - min_x_) * inv_cell_, nx_);
  const int x1 = clamp_cell((px + r - min_x_) * inv_cell_, nx_);
  const int y0 = clamp_cell((py - r - min_y_) * inv_cell_, ny_);
  const int y1 = clamp_cell((py + r - min_y_) * inv_cell_, ny_);
  // Keep the k + 1 nearest, sorted: the (k+1)-th tells whether the k-th is tied at the boundary.
  const auto k = static_cast<std::size_t>(max_neighbors);
  const std::size_t keep = k + 1;
  double range = range_sq;
  for (int cy = y0; cy <= y1; ++cy) {
    const std::size_t row = static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_);
    const int begin = cell_start_[row + static_cast<std::size_t>(x0)];
    const int end = cell_start_[row + static_cast<std::size_t>(x1) + 1];
    for (int j = begin; j < end; ++j) {  // Cells x0..x1 of a row are contiguous.
      const Item& item = items_[static_cast<std::size_t>(j)];
      // The same arithmetic as the tree's, so the distances are the same numbers.
      const double dx = px - item.x;
      const double dy = py - item.y;
      const double dist_sq = dx * dx + dy * dy;
      if (dist_sq < range && item.index != self) out.insert(dist_sq, item.index, keep, range);
    }
  }
  if (found.size() < k) return false;
  for (std::size_t i = 1; i < found.size(); ++i) {
    if (found[i].dist_sq == found[i - 1].dist_sq) return false;
  }
  found.resize(k);
  return true;
}

}  // namespace porca::models
