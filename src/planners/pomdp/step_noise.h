// The unit normals of one driving-POMDP step, drawn once per stream value and kept.
//
// A step's noise is a function of its stream value alone, whatever the state it moves: two unit
// normals per pedestrian from Rng(derive_seed(random, 2)), in pedestrian order, and one for the
// vehicle from Rng(derive_seed(random, 1)). DESPOT gives every step of scenario k at depth d the
// same value, stream(k, d), and replays it for every state that reaches (k, d): the three
// children of an expansion, and the rollouts behind each of them. In plaza_150's decisions a value
// is used about ten times (planner-bench: 3.0 M steps, 0.32 M distinct values), and the polar
// method's logarithm, division and square root were a tenth of a decision's time. A lookup returns
// the numbers the draw would, so nothing depends on what the table holds or evicts: it may live
// as long as its owner (DrivingPomdp::reset_scratch keeps it from one search to the next).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/rng.h"

namespace porca::planners {

class StepNoise {
 public:
  /// Slots of the direct-mapped table (a power of two). A plaza decision uses about 900 values,
  /// one before a standing crowd (many particles per node, for many levels) several thousand; a
  /// slot holds 2 x max pedestrians + 1 doubles, so at 20 pedestrians the table is 2.7 MB per
  /// thread. Fewer slots: more values drawn again after an eviction; more: more memory. 8192
  /// misses about as often as first uses do (docs/performance-history.md has the measurement).
  static constexpr std::size_t kSlots = 8192;

  struct Normals {
    std::span<const double> pedestrians;  ///< 2 per pedestrian, in draw order.
    double vehicle = 0.0;
  };

  /// The normals of stream value `random` for a step of `pedestrians` pedestrians.
  Normals get(std::uint64_t random, std::size_t pedestrians) {
    if (pedestrians > capacity_ || keys_.empty()) {
      capacity_ = std::max(capacity_, pedestrians);
      values_.assign(kSlots * stride(), 0.0);
      keys_.assign(kSlots, 0);
      counts_.assign(kSlots, kEmpty);
    }
    // Stream values come out of derive_seed's mixer: their low bits are as good as any.
    const std::size_t slot = static_cast<std::size_t>(random) & (kSlots - 1);
    double* v = values_.data() + slot * stride();
    if (counts_[slot] != pedestrians || keys_[slot] != random) {
      Rng crowd(derive_seed(random, 2));
      for (std::size_t i = 0; i < 2 * pedestrians; ++i) v[i] = crowd.normal();
      Rng vehicle(derive_seed(random, 1));
      v[2 * pedestrians] = vehicle.normal();
      keys_[slot] = random;
      counts_[slot] = pedestrians;
    }
    return {std::span<const double>(v, 2 * pedestrians), v[2 * pedestrians]};
  }

 private:
  static constexpr std::size_t kEmpty = static_cast<std::size_t>(-1);
  std::size_t stride() const { return 2 * capacity_ + 1; }

  std::size_t capacity_ = 0;  ///< Pedestrians a slot has room for.
  std::vector<double> values_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::size_t> counts_;  ///< The pedestrians of each slot's entry; kEmpty: none.
};

}  // namespace porca::planners
