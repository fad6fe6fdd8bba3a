// The intention belief (the paper's §V-A, the belief tracker; ALGORITHMS.md §3): for each tracked
// pedestrian, a distribution over the scenario's goals plus "stop".
//
// Each new observation multiplies it by the likelihood of the observed motion under each
// intention: a Gaussian on the difference between the observed velocity (displacement over the
// elapsed time) and the velocity that intention predicts (pref_speed toward the goal, or zero for
// "stop"), then mixes in a small uniform term so that no intention dies, and normalises.
// Pedestrians seen for the first time start uniform; those unseen for `forget_after` are dropped.
#pragma once

#include <unordered_map>
#include <vector>

#include "sim/planner_interface.h"

namespace porca::planners {

struct BeliefParams {
  double pref_speed = 1.2;     ///< m/s: the walking speed an intention predicts (the paper's).
  double sigma = 0.5;          ///< m/s, > 0: spread of observed velocities around the prediction.
  double uniform_mix = 0.01;   ///< [0, 1): weight of the uniform term after each update.
  double forget_after = 2.0;   ///< s: tracks unseen this long are dropped.
};

class IntentionBelief {
 public:
  /// `goals`: the intentions' goal points; the last intention index (goals.size()) is "stop".
  IntentionBelief(std::vector<sim::Vec2> goals, const BeliefParams& params = {});

  void update(const sim::Observation& obs);

  int intentions() const { return static_cast<int>(goals_.size()) + 1; }
  int stop_index() const { return static_cast<int>(goals_.size()); }
  /// The distribution of pedestrian `id` (uniform when unknown).
  std::vector<double> distribution(int id) const;
  bool tracked(int id) const { return tracks_.count(id) > 0; }
  std::size_t size() const { return tracks_.size(); }

 private:
  struct Track {
    sim::Vec2 position;
    double time;
    std::vector<double> p;
  };
  std::vector<sim::Vec2> goals_;
  BeliefParams params_;
  std::unordered_map<int, Track> tracks_;
};

}  // namespace porca::planners
