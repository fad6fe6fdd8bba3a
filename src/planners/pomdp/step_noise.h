// The unit normals of one driving-POMDP step, drawn once per stream value and kept.
//
// A step's noise is a function of its stream value alone, whatever the state it moves: two unit
// normals per pedestrian from Rng(derive_seed(random, 2)), in pedestrian order, and one for the
// vehicle from Rng(derive_seed(random, 1)). DESPOT gives every step of scenario k at depth d the
// same value, stream(k, d), and replays it for every state that reaches (k, d): the three
// children of an expansion, and the rollouts behind each of them. In plaza_150's decisions a value
// is used about ten times (planner-bench: 3.0 M steps, 0.32 M distinct values), and the polar
// method's logarithm, division and square root were a tenth of a decision's time. A lookup returns
// the numbers the draw would, so nothing depends on what the cache holds or evicts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/rng.h"

namespace porca::planners {

class StepNoise {
 public:
  /// Slots of the direct-mapped table (a power of two). A decision uses about 900 values; at 20
  /// pedestrians a slot is 41 doubles, so the table is 330 KB per thread. Fewer slots: more
  /// values drawn again after an eviction; more: more memory touched.
  static constexpr std::size_t kSlots = 1024;

  struct Normals {
    std::span<const double> pedestrians;  ///< 2 per pedestrian, in draw order.
    double vehicle = 0.0;
  };

  /// The normals of stream value `random` for a step of `pedestrians` pedestrians.
  Normals get(std::uint64_t random, std::size_t pedestrians) {
    if (pedestrians != pedestrians_ || used_.empty()) {
      pedestrians_ = pedestrians;
      stride_ = 2 * pedestrians + 1;
      values_.assign(kSlots * stride_, 0.0);
      keys_.assign(kSlots, 0);
      used_.assign(kSlots, 0);
    }
    // Stream values come out of derive_seed's mixer: their low bits are as good as any.
    const std::size_t slot = static_cast<std::size_t>(random) & (kSlots - 1);
    double* v = values_.data() + slot * stride_;
    if (!used_[slot] || keys_[slot] != random) {
      Rng crowd(derive_seed(random, 2));
      for (std::size_t i = 0; i < 2 * pedestrians; ++i) v[i] = crowd.normal();
      Rng vehicle(derive_seed(random, 1));
      v[2 * pedestrians] = vehicle.normal();
      keys_[slot] = random;
      used_[slot] = 1;
    }
    return {std::span<const double>(v, 2 * pedestrians), v[2 * pedestrians]};
  }

 private:
  std::size_t pedestrians_ = 0;
  std::size_t stride_ = 1;
  std::vector<double> values_;
  std::vector<std::uint64_t> keys_;
  std::vector<unsigned char> used_;
};

}  // namespace porca::planners
