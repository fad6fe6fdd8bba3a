// RockSample(n, k) (Smith and Simmons, UAI 2004): the standard POMDP on which DESPOT's published
// results are reported; `porca despot-bench` runs it to validate our solver through the same
// generic Model interface as the driving POMDP. An example of a DESPOT model outside the driving
// problem, not part of the planners.
//
// An n x n grid, k rocks at fixed places, each good or bad (hidden, 1/2 each). Actions: N, E, S,
// W, SAMPLE, CHECK_1..CHECK_k. Rewards: +10 for moving east off the grid (terminal), +10 for
// sampling a good rock (it turns bad), -10 for a bad one, -100 for sampling where there is no
// rock or moving off the grid elsewhere. CHECK_i observes rock i's quality correctly with
// probability (1 + 2^(-d/d0)) / 2, d its distance, d0 = 20. Discount 0.95.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "planners/pomdp/despot.h"
#include "core/rng.h"

namespace porca::examples {

class RockSample {
 public:
  struct State {
    int x = 0, y = 0;
    std::uint32_t good = 0;  ///< Bit i: rock i is good.
  };
  struct Scratch {};

  RockSample(int size, int rocks);

  int size() const { return size_; }
  int rocks() const { return static_cast<int>(rocks_.size()); }
  int num_actions() const { return 5 + rocks(); }
  double discount() const { return 0.95; }
  State start() const { return {0, size_ / 2, 0}; }
  double check_efficiency(const State& s, int rock) const {
    const double d = std::hypot(s.x - rocks_[static_cast<std::size_t>(rock)][0],
                                s.y - rocks_[static_cast<std::size_t>(rock)][1]);
    return 0.5 * (1.0 + std::pow(2.0, -d / 20.0));
  }
  int rock_at(int x, int y) const {
    for (std::size_t i = 0; i < rocks_.size(); ++i) {
      if (rocks_[i][0] == x && rocks_[i][1] == y) return static_cast<int>(i);
    }
    return -1;
  }

  planners::StepOutcome step(State& s, std::uint64_t random, int action, Scratch&) const;
  /// The fully observable (MDP) value of the state, by value iteration once at construction:
  /// knowing the rocks can only help, so it bounds the POMDP value from above.
  double upper_bound(const State& s) const;
  double leaf_value(const State&) const { return 0.0; }
  /// Moves east (the blind policy), which always reaches the exit.
  int default_action(const State&) const { return 1; }

 private:
  void solve_mdp();
  std::size_t index(int x, int y, std::uint32_t good) const {
    return (static_cast<std::size_t>(good) * static_cast<std::size_t>(size_) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(size_) + static_cast<std::size_t>(x);
  }
  int size_;
  std::vector<std::array<int, 2>> rocks_;
  std::vector<double> mdp_value_;  ///< Empty when the state space is too large (then a sum bound).
};

/// An evaluation of DESPOT on RockSample as its papers report it: `runs` episodes from the start,
/// the rocks drawn from each run's seed, the belief updated exactly, at most `max_steps` moves.
struct RockSampleEvaluation {
  int size = 7;
  int rocks = 8;
  int runs = 50;
  int scenarios = 500;        ///< K.
  double time_per_move = 1.0; ///< s, when trials == 0.
  long long trials = 0;       ///< Fixed DESPOT trials per move (deterministic); 0: search for time.
  int threads = 1;
  std::uint64_t seed = 1;
  int max_steps = 150;
};

/// Runs the evaluation: {"problem", "size", "rocks", "runs", "scenarios", "threads",
/// "mean_discounted_return", "stderr", "ms_per_move", "trials_per_move", "reference_trials_per_move"}.
/// `on_run` (optional) is told each run's return. Throws InputError for rocks beyond 30 or the cells.
nlohmann::json evaluate_rocksample(const RockSampleEvaluation& e,
                                   const std::function<void(int run, double discounted_return)>& on_run = {});

}  // namespace porca::examples
