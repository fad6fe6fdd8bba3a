// The RockSample example (examples/rocksample/): the model's rules, and DESPOT on it doing better
// than the blind policy, reproducibly.
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "examples/rocksample/rocksample.h"

namespace porca::testing {
namespace {

using examples::RockSample;

TEST(RockSample, SamplingAGoodRockPaysAndTurnsItBad) {
  const RockSample m(7, 8);
  RockSample::State s{2, 0, 1u};  // rock 0 is at (2, 0) and good
  RockSample::Scratch scratch;
  const auto good = m.step(s, 0, 4, scratch);
  EXPECT_EQ(good.reward, 10.0);
  EXPECT_EQ(s.good & 1u, 0u);
  const auto bad = m.step(s, 0, 4, scratch);
  EXPECT_EQ(bad.reward, -10.0);
  RockSample::State exit{6, 3, 0};
  const auto out = m.step(exit, 0, 1, scratch);  // east off the grid
  EXPECT_EQ(out.reward, 10.0);
  EXPECT_TRUE(out.terminal);
  // The MDP bound knows the rocks, so it is at least the exit's value.
  EXPECT_GE(m.upper_bound(m.start()), 10.0 * std::pow(0.95, 6));
}

TEST(RockSample, DespotBeatsTheBlindPolicyReproducibly) {
  examples::RockSampleEvaluation e;
  e.size = 5;
  e.rocks = 5;
  e.runs = 6;
  e.scenarios = 100;
  e.trials = 100;  // fixed: the same result at any machine speed
  const auto a = examples::evaluate_rocksample(e);
  const auto b = examples::evaluate_rocksample(e);
  EXPECT_EQ(a["mean_discounted_return"], b["mean_discounted_return"]);
  // Driving east blind from (0, 2) earns 10 after 5 moves and nothing else.
  const double blind = 10.0 * std::pow(0.95, 4);
  EXPECT_GT(a["mean_discounted_return"].get<double>(), blind + 2.0) << a.dump();
}

TEST(RockSample, MoreRocksThanCellsIsAnInputError) {
  examples::RockSampleEvaluation e;
  e.size = 2;
  e.rocks = 4;
  EXPECT_THROW(examples::evaluate_rocksample(e), InputError);
}

}  // namespace
}  // namespace porca::testing
