// porca belief-eval: the intention beliefs' scores and the adaptive belief's behaviour inference.
#include <cmath>

#include <gtest/gtest.h>

#include "bench/belief_eval.h"
#include "core/input_error.h"

namespace porca::testing {
namespace {

bench::BeliefEvalConfig belief_run(const std::string& crowd_model) {
  bench::BeliefEvalConfig c;
  c.scenario = "scenarios/oncoming_crowd.json";  // tests run in the source tree
  c.trials = 3;
  c.threads = 2;
  c.horizons = {1, 4};
  c.set = {"crowd.model=" + crowd_model, "simulation.time_limit=12"};
  return c;
}

TEST(BeliefEval, TheBehaviourOfTheWorldsCrowdIsTheTruthTheAdaptiveBeliefIsScoredOn) {
  for (const auto& [model, truth] : {std::pair{"porca", "porca"}, {"social-force", "social-force"}, {"pref-vel", "oblivious"}}) {
    const auto r = bench::evaluate_belief(belief_run(model));
    const auto& b = r.at("behaviours");
    EXPECT_EQ(b.at("truth"), truth);
    ASSERT_EQ(b.at("horizons").size(), 2u);
    for (const auto& h : b.at("horizons")) {
      double share = 0.0;
      ASSERT_EQ(h.at("classified").size(), 3u);  // the planner's default behaviours
      for (const auto& [k, v] : h.at("classified").items()) share += v.at("value").get<double>();
      EXPECT_NEAR(share, 1.0, 1e-12);  // everyone is classified as exactly one behaviour
      const double p = h.at("p_true").at("value").get<double>();
      EXPECT_GT(p, 0.0);
      EXPECT_LT(p, 1.0);
    }
    const auto& everyone = b.at("reach_p90").at("everyone").at("reached");
    const auto& met = b.at("reach_p90").at("met_vehicle").at("reached");
    EXPECT_GT(everyone.at("of").get<long long>(), 0);
    EXPECT_LE(met.at("of").get<long long>(), everyone.at("of").get<long long>());
  }
  // A crowd model that is none of the behaviours has no truth: people are only classified.
  const auto orca = bench::evaluate_belief(belief_run("orca"));
  EXPECT_TRUE(orca.at("behaviours").at("truth").is_null());
  EXPECT_EQ(orca.at("behaviours").at("reach_p90").at("everyone").at("reached").at("of"), 0);
}

TEST(BeliefEval, ABadSettingIsAnInputError) {
  auto c = belief_run("porca");
  c.set = {"crowd.model=walking"};
  EXPECT_THROW(bench::evaluate_belief(c), InputError);
  for (const double floor : {0.0, -0.1, 1.5, std::nan("")}) {
    auto f = belief_run("porca");
    f.sigma_floor = floor;
    EXPECT_THROW(bench::evaluate_belief(f), InputError) << floor;
  }
}

TEST(BeliefEval, TheAdaptiveBeliefsSpreadFloorIsThePlannersUnlessGiven) {
  auto c = belief_run("porca");
  EXPECT_DOUBLE_EQ(bench::evaluate_belief(c).at("sigma_floor").get<double>(), 0.2);
  c.sigma_floor = 1.0;
  EXPECT_DOUBLE_EQ(bench::evaluate_belief(c).at("sigma_floor").get<double>(), 1.0);
}

TEST(BeliefEval, TheAdaptiveBeliefsIntentionsAreScoredLikeTheOthers) {
  // Every belief, the adaptive one's intention marginal included, is scored on the same people:
  // p_true, top1 and the share of walkers it takes for people about to stop.
  const auto r = bench::evaluate_belief(belief_run("porca"));
  const auto& adaptive = r.at("behaviours").at("intentions");
  ASSERT_EQ(adaptive.size(), 2u);
  for (std::size_t h = 0; h < adaptive.size(); ++h) {
    for (const auto& row : r.at("likelihoods")) {
      // The same people counted (those whose goal did not change), walking or not.
      EXPECT_EQ(row.at("horizons")[h].at("p_true").at("n"), adaptive[h].at("p_true").at("n"));
      EXPECT_EQ(row.at("horizons")[h].at("walking_believed_stopping").at("of"),
                adaptive[h].at("walking_believed_stopping").at("of"));
    }
    EXPECT_GT(adaptive[h].at("walking_believed_stopping").at("of").get<long long>(), 0);
    // Walkers are walkers to the adaptive belief too. With a spread keyed to each prediction's
    // speed it took 14-28 % of them for people about to stop (docs/PLANNERS.md).
    EXPECT_LT(adaptive[h].at("walking_believed_stopping").at("value").get<double>(), 0.05) << adaptive[h].dump();
  }
  // Under Pref-Vel's likelihood "stop" predicts standing still: no walker looks like it.
  const auto& pref_vel = r.at("likelihoods")[0];
  ASSERT_EQ(pref_vel.at("likelihood"), "pref-vel");
  for (const auto& h : pref_vel.at("horizons")) {
    EXPECT_EQ(h.at("walking_believed_stopping").at("count"), 0) << h.dump();
  }
}

}  // namespace
}  // namespace porca::testing
