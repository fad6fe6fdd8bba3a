// The static map as a grid of distances to the nearest obstacle edge or wall, built once per
// scenario; answers "is this footprint clear of the static map?" in O(discs) lookups.
#pragma once

#include <vector>

#include "sim/scenario.h"

namespace porca::planners {

using sim::Vec2;

/// Cells a grid may have (4 bytes each: 64 MiB): a world larger than its resolution allows is
/// refused up front (InputError) instead of exhausting memory.
inline constexpr long long kMaxDistanceGridCells = 16LL << 20;

class DistanceGrid {
 public:
  /// resolution: m per cell, (0, 1]. Cells outside the bounds or inside an obstacle hold <= 0.
  DistanceGrid(const sim::Scenario& scenario, double resolution = 0.1);

  double resolution() const { return resolution_; }
  /// A lower bound on the distance (m) from p to the nearest obstacle or wall: the value at
  /// p's cell centre less half a cell diagonal (distances are 1-Lipschitz). <= 0 off the map.
  double clearance(const Vec2& p) const;
  /// Is the vehicle footprint centred at `pose` clear of the static map by `margin` (m)?
  bool footprint_free(const sim::Pose& pose, double margin) const;

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  Vec2 origin() const { return origin_; }

 private:
  double resolution_;
  Vec2 origin_;
  int cols_ = 0, rows_ = 0;
  std::vector<float> dist_;
  double length_, width_;
};

}  // namespace porca::planners
