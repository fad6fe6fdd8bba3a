#include "rocksample.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/input_error.h"

namespace porca::examples {


RockSample::RockSample(int size, int rocks) : size_(size) {
  if (size == 7 && rocks == 8) {
    // The standard instance (Smith and Simmons 2004), as DESPOT's papers use it.
    rocks_ = {{2, 0}, {0, 1}, {3, 1}, {6, 3}, {2, 4}, {3, 4}, {5, 5}, {1, 6}};
  } else if (size == 11 && rocks == 11) {
    rocks_ = {{0, 3}, {0, 7}, {1, 8}, {2, 4}, {3, 3}, {3, 8}, {4, 3}, {5, 8}, {6, 1}, {9, 3}, {9, 9}};
  } else {
    // Other sizes: distinct cells from a fixed stream.
    Rng rng(static_cast<std::uint64_t>(size * 1000 + rocks));
    while (static_cast<int>(rocks_.size()) < rocks) {
      const int x = static_cast<int>(rng.below(static_cast<std::uint64_t>(size)));
      const int y = static_cast<int>(rng.below(static_cast<std::uint64_t>(size)));
      if (rock_at(x, y) < 0 && !(x == 0 && y == size / 2)) rocks_.push_back({x, y});
    }
  }
  solve_mdp();
}

void RockSample::solve_mdp() {
  const std::size_t masks = std::size_t{1} << rocks_.size();
  if (masks * static_cast<std::size_t>(size_ * size_) > (std::size_t{1} << 24)) return;
  mdp_value_.assign(masks * static_cast<std::size_t>(size_ * size_), 0.0);
  const double g = discount();
  for (int iter = 0; iter < 1000; ++iter) {
    double change = 0.0;
    for (std::uint32_t m = 0; m < masks; ++m) {
      for (int y = 0; y < size_; ++y) {
        for (int x = 0; x < size_; ++x) {
          double best = 10.0;  // east from the last column exits; elsewhere bounded below
          if (x + 1 < size_) best = g * mdp_value_[index(x + 1, y, m)];
          if (y + 1 < size_) best = std::max(best, g * mdp_value_[index(x, y + 1, m)]);
          if (y > 0) best = std::max(best, g * mdp_value_[index(x, y - 1, m)]);
          if (x > 0) best = std::max(best, g * mdp_value_[index(x - 1, y, m)]);
          const int r = rock_at(x, y);
          if (r >= 0 && (m & (1u << r))) best = std::max(best, 10.0 + g * mdp_value_[index(x, y, m & ~(1u << r))]);
          double& v = mdp_value_[index(x, y, m)];
          change = std::max(change, std::fabs(best - v));
          v = best;
        }
      }
    }
    if (change < 1e-10) break;
  }
}

planners::StepOutcome RockSample::step(State& s, std::uint64_t random, int action, Scratch&) const {
  planners::StepOutcome o;
  switch (action) {
    case 0:  // north
      if (s.y + 1 < size_) ++s.y; else o.reward = -100;
      break;
    case 1:  // east
      if (s.x + 1 < size_) {
        ++s.x;
      } else {
        o.reward = 10;
        o.terminal = true;
      }
      break;
    case 2:  // south
      if (s.y > 0) --s.y; else o.reward = -100;
      break;
    case 3:  // west
      if (s.x > 0) --s.x; else o.reward = -100;
      break;
    case 4: {  // sample
      const int r = rock_at(s.x, s.y);
      if (r < 0) {
        o.reward = -100;
      } else if (s.good & (1u << r)) {
        o.reward = 10;
        s.good &= ~(1u << r);
      } else {
        o.reward = -10;
      }
      break;
    }
    default: {  // check rock action - 5
      const int r = action - 5;
      const bool good = (s.good >> r) & 1u;
      Rng rng(random);
      const bool correct = rng.uniform() < check_efficiency(s, r);
      o.observation = (good == correct) ? 1 : 2;  // 1: "good", 2: "bad"
      break;
    }
  }
  return o;
}

double RockSample::upper_bound(const State& s) const {
  if (!mdp_value_.empty()) return mdp_value_[index(s.x, s.y, s.good)];
  const double g = discount();
  double u = 10.0 * std::pow(g, size_ - 1 - s.x);
  for (std::size_t i = 0; i < rocks_.size(); ++i) {
    if (s.good & (1u << i)) {
      const int d = std::abs(s.x - rocks_[i][0]) + std::abs(s.y - rocks_[i][1]);
      u += 10.0 * std::pow(g, d);
    }
  }
  return u;
}

nlohmann::json evaluate_rocksample(const RockSampleEvaluation& o, const std::function<void(int, double)>& on_run) {
  if (o.rocks > 30) throw InputError("--rocks " + std::to_string(o.rocks) + ": at most 30");
  if (o.rocks > o.size * o.size - 1) {
    throw InputError("--rocks " + std::to_string(o.rocks) + ": more rocks than cells");
  }
  const RockSample model(o.size, o.rocks);
  planners::DespotParams params;
  params.scenarios = o.scenarios;
  params.time_per_move = o.time_per_move;
  params.max_trials = o.trials;
  params.threads = o.threads;
  planners::Despot<RockSample> despot(model, params);

  double sum = 0.0, sum_sq = 0.0, total_ms = 0.0, total_trials = 0.0;
  long long moves = 0;
  for (int run = 0; run < o.runs; ++run) {
    Rng rng(derive_seed(o.seed, static_cast<std::uint64_t>(run)));
    RockSample::State truth = model.start();
    for (int r = 0; r < model.rocks(); ++r) {
      if (rng.uniform() < 0.5) truth.good |= 1u << r;
    }
    std::vector<double> p_good(static_cast<std::size_t>(model.rocks()), 0.5);
    double ret = 0.0, discount = 1.0;
    RockSample::Scratch scratch;
    for (int t = 0; t < o.max_steps; ++t) {
      std::vector<RockSample::State> particles(static_cast<std::size_t>(o.scenarios));
      for (auto& p : particles) {
        p.x = truth.x;
        p.y = truth.y;
        p.good = 0;
        for (int r = 0; r < model.rocks(); ++r) {
          if (rng.uniform() < p_good[static_cast<std::size_t>(r)]) p.good |= 1u << r;
        }
      }
      planners::DespotStats stats;
      const int a = despot.search(particles, rng.next(), &stats);
      total_ms += stats.ms;
      total_trials += static_cast<double>(stats.trials);
      ++moves;
      const double eff = a >= 5 ? model.check_efficiency(truth, a - 5) : 0.0;
      const auto out = model.step(truth, rng.next(), a, scratch);
      ret += discount * out.reward;
      discount *= model.discount();
      // Exact belief update: rocks are independent; position is known.
      if (a == 4) {
        const int r = model.rock_at(truth.x, truth.y);
        if (r >= 0) p_good[static_cast<std::size_t>(r)] = 0.0;
      } else if (a >= 5) {
        const auto r = static_cast<std::size_t>(a - 5);
        const double like_good = out.observation == 1 ? eff : 1.0 - eff;
        const double like_bad = out.observation == 1 ? 1.0 - eff : eff;
        const double pg = p_good[r] * like_good;
        p_good[r] = pg / (pg + (1.0 - p_good[r]) * like_bad);
      }
      if (out.terminal) break;
    }
    sum += ret;
    sum_sq += ret * ret;
    if (on_run) on_run(run, ret);
  }
  const double n = o.runs;
  const double mean = sum / n;
  const double var = o.runs > 1 ? (sum_sq - n * mean * mean) / (n - 1) : 0.0;
  nlohmann::json line = {{"problem", "rocksample"},
                         {"size", o.size},
                         {"rocks", o.rocks},
                         {"runs", o.runs},
                         {"scenarios", o.scenarios},
                         {"threads", o.threads},
                         {"mean_discounted_return", mean},
                         {"stderr", std::sqrt(std::max(0.0, var) / n)},
                         {"ms_per_move", total_ms / static_cast<double>(moves)},
                         {"trials_per_move", total_trials / static_cast<double>(moves)},
                         {"reference_trials_per_move", 145}};
  return line;
}


}  // namespace porca::examples
