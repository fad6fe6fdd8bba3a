// The prediction benchmark (the paper's Table I, with the protocol of docs/TABLE1.md): how well each motion
// model predicts real pedestrians' next seconds.
//
// For every track, subsampled from its own first frame at the data set's sample step, and every
// sample k with h past and H future samples, all contiguous: one window. The goal is the track's
// last position; predictions stop there.
//  - Const-Vel: the last displacement per sample, kept.
//  - Pref-Vel: straight to the goal at the speed of the last displacement.
//  - ORCA, PORCA: the target and everyone present at the start frame (position and velocity from
//    the data there, each with its own last position as goal and its observed speed as preferred
//    speed) simulated together at the sample interval; moving vehicles replay their recorded
//    track as non-reactive vehicle agents with their footprint, parked ones are obstacles.
// Success: the mean distance between predicted and true positions over the H future samples is
// below the threshold (0.4 m).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "data/trajectories.h"

namespace porca::data {

struct PredictParams {
  std::vector<std::string> models = {"const-vel", "pref-vel", "orca", "porca"};
  double threshold = 0.4;      ///< m: success when the mean error is below this.
  double moving_speed = 0.2;   ///< m/s: the "moving" split's target speed.
  double near_vehicle = 5.0;   ///< m: the "near_vehicle" split's distance to a moving vehicle.
  /// m: pedestrians' radius in ORCA/PORCA. 0.2 was the best of {0.2, 0.25} x horizon {1.5, 2, 3} s
  /// on the pooled ETH/UCY sets (fitted there only; CITR and DUT are held out).
  double radius = 0.2;
  double max_speed_factor = 1.5;  ///< ORCA/PORCA max speed = factor x observed speed ...
  double min_max_speed = 0.5;     ///< ... but at least this (m/s), so that standing people can step aside.
  double time_horizon = 3.0;   ///< s: ORCA/PORCA's agent horizon (the paper's crowd value).
  int threads = 0;             ///< 0: every core.
};

/// Evaluates every model on every window of `data`; one entry of the "datasets" array.
nlohmann::json evaluate_dataset(const Dataset& data, const PredictParams& params);

/// The windows of one clip as (track index, sample index k) pairs, for tests.
std::vector<std::pair<std::size_t, std::size_t>> clip_windows(const Clip& clip);

/// CSV rows "dataset,split,model,windows,success_rate,success_lo,success_hi,ade,fde".
std::string predict_csv(const nlohmann::json& result);

}  // namespace porca::data
