// DESPOT on small problems with known answers, the intention belief, the driving POMDP's rewards.
#include <omp.h>

#include <cmath>
#include <tuple>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "sim/model_spec.h"
#include "planners/pomdp/belief.h"
#include "planners/pomdp/despot.h"
#include "planners/pomdp/driving_pomdp.h"
#include "core/input_error.h"
#include "sim_test_util.h"

namespace porca::testing {
namespace {

using planners::Despot;
using planners::DespotParams;
using planners::StepOutcome;

/// A chain: in state i, TAKE (0) pays 1 and ends; WALK (1) pays 0 and moves on; WALK from the
/// last state pays 10 and ends. Optimal with gamma 0.95 and 5 states: walk all the way (10 x
/// 0.95^4 = 8.1 > 1). The default policy (TAKE) is myopic.
struct Chain {
  struct State {
    int i = 0;
  };
  struct Scratch {};
  int length = 5;
  int num_actions() const { return 2; }
  double discount() const { return 0.95; }
  StepOutcome step(State& s, std::uint64_t, int a, Scratch&) const {
    StepOutcome o;
    if (a == 0) {
      o.reward = 1.0;
      o.terminal = true;
    } else if (s.i == length - 1) {
      o.reward = 10.0;
      o.terminal = true;
    } else {
      ++s.i;
    }
    o.observation = static_cast<std::uint64_t>(s.i);
    return o;
  }
  double upper_bound(const State&) const { return 10.0; }
  double leaf_value(const State&) const { return 0.0; }
  int default_action(const State&) const { return 0; }
};

TEST(Despot, FindsTheOptimalSequenceOfADeterministicChainWithOneScenario) {
  const Chain chain;
  DespotParams p;
  p.scenarios = 1;
  p.max_trials = 100;
  Despot<Chain> despot(chain, p);
  Chain::State s;
  Chain::Scratch scratch;
  double ret = 0.0, discount = 1.0;
  for (int t = 0; t < 10; ++t) {
    planners::DespotStats stats;
    const int a = despot.search({s}, 7, &stats);
    EXPECT_EQ(a, 1) << "step " << t;
    if (t == 0) {
      EXPECT_NEAR(stats.lower, 10.0 * std::pow(0.95, 4), 1e-9);
      EXPECT_NEAR(stats.upper, stats.lower, 1e-9);  // closed: the tree is exact
    }
    const auto o = chain.step(s, 0, a, scratch);
    ret += discount * o.reward;
    discount *= 0.95;
    if (o.terminal) break;
  }
  EXPECT_NEAR(ret, 10.0 * std::pow(0.95, 4), 1e-12);
}

/// A noisy problem: guess a hidden coin after peeking (each peek is right with p = 0.75).
struct Coin {
  struct State {
    int coin = 0;
    int peeks = 0;
  };
  struct Scratch {};
  int num_actions() const { return 3; }  // 0: say heads, 1: say tails, 2: peek
  double discount() const { return 0.95; }
  StepOutcome step(State& s, std::uint64_t random, int a, Scratch&) const {
    StepOutcome o;
    if (a < 2) {
      o.reward = a == s.coin ? 10.0 : -20.0;
      o.terminal = true;
      return o;
    }
    Rng rng(random);
    const bool right = rng.uniform() < 0.75;
    o.observation = static_cast<std::uint64_t>(right ? s.coin : 1 - s.coin) + 1;
    o.reward = -1.0;
    ++s.peeks;
    o.terminal = s.peeks >= 6;
    return o;
  }
  double upper_bound(const State&) const { return 10.0; }
  double leaf_value(const State&) const { return 0.0; }
  int default_action(const State&) const { return 0; }
};

std::vector<Coin::State> coin_particles(int k) {
  std::vector<Coin::State> v(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) v[static_cast<std::size_t>(i)].coin = i % 2;
  return v;
}

TEST(Despot, BoundsStayOrderedThroughEveryBackup) {
  const Coin coin;
  DespotParams p;
  p.scenarios = 64;
  p.max_trials = 300;
  p.lambda = 0.01;
  Despot<Coin> despot(coin, p);
  int backups = 0;
  bool ordered = true;
  despot.on_backup = [&](double lower, double upper) {
    ++backups;
    ordered = ordered && lower <= upper + 1e-9;
  };
  planners::DespotStats stats;
  const int a = despot.search(coin_particles(64), 3, &stats);
  EXPECT_GT(backups, 10);  // the search closes the root gap after a few dozen trials
  EXPECT_TRUE(ordered);
  EXPECT_TRUE(despot.bounds_ordered(1e-9));
  EXPECT_EQ(a, 2);  // with a fair coin, peek first
  EXPECT_LE(stats.lower, stats.upper + 1e-9);
}

TEST(Despot, ATrialBudgetedSearchIsRepeatableAtAnyThreadCount) {
  const Coin coin;
  const auto run = [&](int threads, std::uint64_t seed) {
    DespotParams p;
    p.scenarios = 100;
    p.max_trials = 200;
    p.threads = threads;
    Despot<Coin> despot(coin, p);
    planners::DespotStats stats;
    const int a = despot.search(coin_particles(100), seed, &stats);
    return std::make_tuple(a, stats.nodes, stats.lower, stats.upper, stats.max_depth);
  };
  EXPECT_EQ(run(1, 5), run(1, 5));
  EXPECT_EQ(run(1, 5), run(2, 5));
  EXPECT_NE(std::get<1>(run(1, 5)), 0);
}

TEST(Despot, AMemoryBoundStopsTheSearchWithAnAnswer) {
  // A trial budget far beyond what memory holds: the search stops at its memory bound, says so,
  // and still answers from the tree it grew; without the bound it would grow for 1e7 trials.
  const Coin coin;
  DespotParams p;
  p.scenarios = 100;
  p.max_trials = 10000000;
  p.memory_mb = 0.01;  // 10 KB: a few expansions
  Despot<Coin> despot(coin, p);
  planners::DespotStats stats;
  const int a = despot.search(coin_particles(100), 5, &stats);
  EXPECT_TRUE(stats.memory_bound_reached);
  EXPECT_LT(stats.trials, 10000000);
  EXPECT_GT(stats.nodes, 1);
  EXPECT_GE(a, 0);
  // The same search with room to spare: the bound does not bind, nothing changes.
  DespotParams q = p;
  q.max_trials = 200;
  q.memory_mb = 4096.0;
  DespotParams r = q;
  r.memory_mb = 1e6;
  Despot<Coin> d1(coin, q), d2(coin, r);
  planners::DespotStats s1, s2;
  EXPECT_EQ(d1.search(coin_particles(100), 5, &s1), d2.search(coin_particles(100), 5, &s2));
  EXPECT_FALSE(s1.memory_bound_reached);
  EXPECT_EQ(s1.nodes, s2.nodes);
  EXPECT_EQ(s1.lower, s2.lower);
}

TEST(Despot, ASearchOnAnotherParallelRegionsThreadIsTheSame) {
  // porca bench runs trials on OpenMP threads, each search with threads = 1: a search on the
  // bench's thread 1 must use its own thread 0's memory and counters, not index them by the
  // caller's thread number (which ran past them, and lost the rollout steps it counted).
  const Coin coin;
  for (const bool continued : {false, true}) {
    DespotParams p;
    p.scenarios = 60;
    p.max_trials = 100;
    p.continue_rollouts = continued;
    const auto stats_of = [&] {
      Despot<Coin> d(coin, p);
      planners::DespotStats st;
      const int a = d.search(coin_particles(60), 5, &st);
      return std::make_tuple(a, st.nodes, st.lower, st.upper, st.particle_steps, st.rollout_steps);
    };
    const auto alone = stats_of();
    std::vector<std::remove_const_t<decltype(alone)>> inside(2);
#pragma omp parallel num_threads(2)
    inside[static_cast<std::size_t>(omp_get_thread_num())] = stats_of();
    EXPECT_GT(std::get<5>(alone), 0);
    EXPECT_EQ(inside[0], alone) << continued;
    EXPECT_EQ(inside[1], alone) << continued;
  }
}

TEST(Despot, AReusedSearchObjectSearchesAsAFreshOne) {
  // The planner keeps one Despot for all decisions: a search must not depend on the ones
  // before it (other particles, another model, another seed, a larger tree).
  const Coin coin, other;
  DespotParams p;
  p.scenarios = 80;
  p.max_trials = 150;
  p.continue_rollouts = true;  // the kept rollouts are slots too
  const auto stats_of = [](Despot<Coin>& d, int k, std::uint64_t seed) {
    planners::DespotStats st;
    const int a = d.search(coin_particles(k), seed, &st);
    return std::make_tuple(a, st.nodes, st.lower, st.upper, st.max_depth, st.particle_steps, st.rollout_steps);
  };
  Despot<Coin> reused(coin, p);
  stats_of(reused, 80, 11);  // a first decision fills the slots
  reused.set_model(other);
  for (const std::uint64_t seed : {3u, 4u, 5u}) {
    Despot<Coin> fresh(other, p);
    EXPECT_EQ(stats_of(reused, 80, seed), stats_of(fresh, 80, seed)) << seed;
  }
  Despot<Coin> fresh(other, p);
  EXPECT_EQ(stats_of(reused, 20, 9), stats_of(fresh, 20, 9));  // fewer particles than before
}

TEST(Belief, ASteadyWalkerToGoalThreeIsRecognisedWithinTwoSeconds) {
  const std::vector<sim::Vec2> goals = {{20, 0}, {0, 20}, {-20, 0}, {14, 14}, {0, -20}};
  planners::IntentionBelief belief(goals);
  sim::Observation obs;
  sim::Vec2 p(0, 0);
  const sim::Vec2 v = 1.2 * (goals[3] - p).normalized();
  for (int k = 0; k <= 6; ++k) {  // 3 Hz for 2 s
    obs.time = k / 3.0;
    obs.pedestrians = {{7, p + obs.time * v, v, 0.3}};
    belief.update(obs);
  }
  const auto d = belief.distribution(7);
  EXPECT_GT(d[3], 0.9);
  double total = 0.0;
  for (const double x : d) {
    EXPECT_GT(x, 0.0);  // no intention dies
    total += x;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
}

TEST(Belief, TheModelLikelihoodWithPrefVelInsideIsThePrefVelLikelihood) {
  // Far from the goals, Pref-Vel predicts what the model-free likelihood assumes, so the two
  // beliefs agree; under PORCA a pedestrian boxed in by others is predicted to stand whatever
  // its goal, so its belief moves less.
  const auto s = scenario_from(corridor_json(nlohmann::json::parse(
      R"({"pedestrians": [{"position": [10, 5], "intention": "stop"}]})")));
  const auto pref = sim::make_model("pref-vel", s.crowd.params);
  planners::BeliefParams with_model;
  with_model.likelihood = planners::Likelihood::kModel;
  planners::IntentionBelief free_belief(s.goals), model_belief(s, *pref, with_model);
  sim::Observation obs;
  const sim::Vec2 v(-0.9, 0.4);
  for (int k = 0; k <= 6; ++k) {
    obs.time = k / 3.0;
    obs.vehicle = s.vehicle.start;
    obs.pedestrians = {{1, sim::Vec2(8, 2) + obs.time * v, v, 0.3}, {2, {12, -3}, {0, 0}, 0.3}};
    free_belief.update(obs);
    model_belief.update(obs);
  }
  for (const int id : {1, 2}) {
    const auto a = free_belief.distribution(id), b = model_belief.distribution(id);
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << id << " " << i;
  }
  EXPECT_THROW(planners::IntentionBelief(s.goals, with_model), InputError);
}

TEST(Belief, StandingStillMeansStopAndTracksComeAndGo) {
  planners::IntentionBelief belief({{10, 0}, {-10, 0}});
  sim::Observation obs;
  for (int k = 0; k <= 6; ++k) {
    obs.time = k / 3.0;
    obs.pedestrians = {{1, {0, 0}, {0, 0}, 0.3}};
    belief.update(obs);
  }
  EXPECT_GT(belief.distribution(1)[belief.stop_index()], 0.9);
  // A new pedestrian starts uniform; one unseen for more than two seconds is forgotten.
  obs.time = 5.0;
  obs.pedestrians = {{2, {3, 3}, {0, 0}, 0.3}};
  belief.update(obs);
  EXPECT_FALSE(belief.tracked(1));
  EXPECT_TRUE(belief.tracked(2));
  for (const double x : belief.distribution(2)) EXPECT_NEAR(x, 1.0 / 3.0, 1e-12);
}

TEST(DrivingPomdp, RewardsAreThePapers) {
  const auto s = scenario_from(corridor_json(nlohmann::json::parse(
      R"({"pedestrians": [{"position": [10, 3], "intention": "stop"}]})")));
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  const planners::DrivingPomdp pomdp(s, *model, path, {});
  EXPECT_DOUBLE_EQ(pomdp.reward(0.5, 1, true, false), -1000.0 * (0.25 + 0.5));
  EXPECT_DOUBLE_EQ(pomdp.reward(1.0, 1, false, true), 0.0);
  EXPECT_DOUBLE_EQ(pomdp.reward(0.5, 1, false, false), (0.5 - 1.0) / 1.0);
  EXPECT_DOUBLE_EQ(pomdp.reward(0.5, 0, false, false), -0.5 - 0.1);
  EXPECT_DOUBLE_EQ(pomdp.reward(0.5, 2, false, false), -0.5 - 0.1);
  EXPECT_DOUBLE_EQ(pomdp.discount(), 0.95);
  // A step into a pedestrian standing on the path is a terminal collision.
  planners::DrivingPomdp::State st;
  st.arc = 5.0;
  st.speed = 1.0;
  st.pedestrians = {{{5.8, 0}, {0, 0}, 1.0, 0.3, static_cast<int>(s.goals.size())}};
  planners::DrivingPomdp::Scratch scratch;
  const auto out = pomdp.step(st, 1, 1, scratch);
  EXPECT_TRUE(out.terminal);
  EXPECT_LT(out.reward, -500.0);
  // The upper bound is never below what a collision-free run at v_max earns.
  planners::DrivingPomdp::State free;
  free.arc = 0.0;
  free.speed = 1.0;
  EXPECT_NEAR(pomdp.upper_bound(free), 0.0, 1e-12);
  free.speed = 0.0;
  EXPECT_LT(pomdp.upper_bound(free), 0.0);
}

TEST(DrivingPomdp, CollisionMarginWidensTheFootprint) {
  const auto s = scenario_from(corridor_json(nlohmann::json::parse(
      R"({"pedestrians": [{"position": [10, 3], "intention": "stop"}]})")));
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  // A pedestrian 0.03 m beside the footprint's flank (half width + radius + 0.03).
  planners::DrivingPomdp::State st;
  st.arc = 5.0;
  st.pedestrians = {{{5.0, 0.5 * s.vehicle.width + 0.3 + 0.03}, {0, 0}, 1.0, 0.3, 0}};
  planners::DrivingPomdpParams params;
  EXPECT_FALSE(planners::DrivingPomdp(s, *model, path, params).collides(st));
  params.collision_margin = 0.02;
  EXPECT_FALSE(planners::DrivingPomdp(s, *model, path, params).collides(st));
  params.collision_margin = 0.05;
  EXPECT_TRUE(planners::DrivingPomdp(s, *model, path, params).collides(st));
}

}  // namespace
}  // namespace porca::testing
