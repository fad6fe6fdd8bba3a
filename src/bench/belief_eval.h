// How well the intention belief infers the crowd's hidden goals (`porca belief-eval`): trials of
// a scenario with the vehicle at its default speed (Const-Speed), the belief tracker of the POMDP
// planners riding along with each likelihood (planners/pomdp/belief.h), and at each horizon the
// probability it gives every pedestrian's true intention, against the world's ground truth.
// docs/PLANNERS.md reports the figures.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace porca::bench {

struct BeliefEvalConfig {
  std::string scenario;                      ///< Name or file.
  long long trials = 300;                    ///< >= 1.
  std::uint64_t seed = 1;                    ///< Base seed (trial seeds as in porca bench).
  std::vector<double> horizons = {1, 2, 4};  ///< s since the trial's start, each > 0.
  std::string model = "porca";               ///< The planner's motion model (for "model").
  double sigma = 0.5;                        ///< m/s: the likelihood's spread.
  /// (0, 1]: the adaptive belief's spread floor for slow motion (BeliefParams::sigma_floor);
  /// the intention beliefs keep one spread, as their planners do. Default: pomdp-adaptive's.
  std::optional<double> sigma_floor;
  int threads = 0;                           ///< 0: every core.
  std::vector<std::string> set;              ///< Scenario fields FIELD=VALUE, as `porca bench --set`.
};

/// {"scenario", "trials", "model", "sigma", "sigma_floor" (the adaptive belief's), "likelihoods": [{"likelihood", "horizons": [{"t", "p_true":
/// {value, ci95, n}, "top1": {value, ci95, count, of}}]}], "behaviours": {...}}. Pedestrians count
/// at a horizon when their intention then is still the one they started with.
/// "behaviours": the adaptive POMDP's belief (pomdp-adaptive's behaviours and default priors)
/// riding along: "truth" (the world's crowd model as a behaviour: porca, social-force, oblivious
/// for pref-vel and const-vel; null for other models and for replayed people, who are only
/// classified), per horizon the mean probability of the true behaviour and the share of people
/// classified as each (the most probable behaviour), and "reach_p90": how many of the people
/// seen reach P(true behaviour) > 0.9 and after how many seconds of being seen, for everybody
/// and for those who came within 3 m of the vehicle. Throws InputError for bad input.
nlohmann::json evaluate_belief(const BeliefEvalConfig& config);

}  // namespace porca::bench
