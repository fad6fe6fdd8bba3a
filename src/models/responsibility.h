// PORCA's changing responsibility (paper §IV-C2): near the vehicle, which cannot side-step, the
// pedestrian takes more of the avoidance.
#pragma once

#include <algorithm>

namespace porca::models {

struct ResponsibilityParams {
  /// m, > 0. The pedestrian's share starts to grow when the gap between its body and the
  /// vehicle's footprint falls below this (the paper's d = 1.5 m). The PORCA authors' code used
  /// a 10 m ramp; 1.5 m keeps ordinary reciprocity until contact is near.
  double ramp_distance = 1.5;
  /// In [0.5, 1). The share at zero gap (the paper's R = 0.95): 1 would leave the vehicle no
  /// part at all, and the half-plane would then ignore that the vehicle brakes.
  double max_share = 0.95;
  /// In (0, 1). The share far from the vehicle: 0.5, plain reciprocity.
  double base_share = 0.5;

  /// The pedestrian's share at gap `gap` (m): base_share for gap >= ramp_distance, rising
  /// linearly to max_share at gap 0 (and staying there when overlapping).
  double share(double gap) const {
    const double x = std::clamp(gap / ramp_distance, 0.0, 1.0);
    return max_share + (base_share - max_share) * x;
  }
};

}  // namespace porca::models
