// The pedestrians' half of a driving-POMDP step, remembered by stream value, for crowd models
// whose agents move independently of everything else (Pref-Vel, Const-Vel:
// models::MotionModel::agents_independent()).
//
// Under such a model a step's pedestrians end where their own start and the step's noise put
// them: neither the vehicle, nor the action, nor whether the step is a rollout's changes it. DESPOT
// gives every step of scenario k at depth d the same stream value, so every node and every rollout
// that holds particle k at depth d starts its pedestrians from the same states and moves them the
// same way: in POMDP-Pref-Vel's searches before a standing crowd (planner-bench, 100 trials, K =
// 100) about four in five pedestrian moves repeat one already made in the same search. The memo
// keeps the last move per slot with the states it started from, and answers only when those are
// the same to the bit, so an answer is the move itself whatever the table holds or evicts.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace porca::planners {

/// `Pedestrian` needs `bool same_bits(const Pedestrian&) const`: equal in every field's bits.
template <class Pedestrian>
class CrowdMemo {
 public:
  /// Slots of the direct-mapped table (a power of two). A slot holds 2 x max pedestrians states
  /// (56 bytes each): 1.1 MB per thread at 20 pedestrians. Fewer slots: more moves made again
  /// after an eviction; more: fewer, but each answer is read from farther away, and larger
  /// tables were no faster (docs/performance-history.md).
  static constexpr std::size_t kSlots = 512;

  struct Move {
    std::span<const Pedestrian> after;
    double vehicle_normal;  ///< The step's other noise, stored with it.
  };

  /// The move stored for stream value `random` from exactly `before`, or none (after is empty
  /// and before non-empty; a crowd of none is never stored and always misses).
  Move find(std::uint64_t random, std::span<const Pedestrian> before) const {
    if (before.empty() || keys_.empty()) return {{}, 0.0};
    const std::size_t slot = slot_of(random);
    if (generations_[slot] != generation_ || keys_[slot] != random || counts_[slot] != before.size()) {
      return {{}, 0.0};
    }
    const Pedestrian* in = inputs_.data() + slot * capacity_;
    for (std::size_t i = 0; i < before.size(); ++i) {
      if (!in[i].same_bits(before[i])) return {{}, 0.0};
    }
    return {std::span<const Pedestrian>(outputs_.data() + slot * capacity_, before.size()), normals_[slot]};
  }

  /// Storing a move, in two halves around it, so that the caller can move the states in place:
  /// begin() takes the starting states (after a miss of find() for the same value), finish() the
  /// end and the vehicle's normal. The slot answers only once finished.
  void begin(std::uint64_t random, std::span<const Pedestrian> before) {
    if (before.empty()) return;
    if (before.size() > capacity_ || keys_.empty()) {
      capacity_ = std::max(capacity_, before.size());
      inputs_.assign(kSlots * capacity_, Pedestrian{});
      outputs_.assign(kSlots * capacity_, Pedestrian{});
      keys_.assign(kSlots, 0);
      counts_.assign(kSlots, 0);
      normals_.assign(kSlots, 0.0);
      generations_.assign(kSlots, 0);
      generation_ = 1;
    }
    const std::size_t slot = slot_of(random);
    std::copy(before.begin(), before.end(), inputs_.begin() + static_cast<std::ptrdiff_t>(slot * capacity_));
    keys_[slot] = random;
    counts_[slot] = before.size();
    generations_[slot] = 0;  // not yet an answer
  }

  void finish(std::uint64_t random, std::span<const Pedestrian> after, double vehicle_normal) {
    if (after.empty()) return;
    const std::size_t slot = slot_of(random);
    if (keys_[slot] != random || counts_[slot] != after.size()) return;  // begin() was not called
    std::copy(after.begin(), after.end(), outputs_.begin() + static_cast<std::ptrdiff_t>(slot * capacity_));
    normals_[slot] = vehicle_normal;
    generations_[slot] = generation_;
  }

  /// Forgets every move (a new search may have another model: other goals, another period).
  void clear() { ++generation_; }

 private:
  // Stream values come out of derive_seed's mixer: their low bits are as good as any.
  static std::size_t slot_of(std::uint64_t random) { return static_cast<std::size_t>(random) & (kSlots - 1); }

  std::size_t capacity_ = 0;  ///< Pedestrians a slot has room for.
  std::uint64_t generation_ = 1;
  std::vector<Pedestrian> inputs_, outputs_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::size_t> counts_;
  std::vector<double> normals_;
  /// An entry answers only in the generation it was finished in (0: begun, not finished).
  std::vector<std::uint64_t> generations_;
};

}  // namespace porca::planners
