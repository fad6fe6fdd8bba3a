// The driving POMDP against the world it plans for: one clock (the same order of reactions and
// moves), the same collision test, the same vehicle noise.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "sim/model_spec.h"
#include "planners/pomdp/driving_pomdp.h"
#include "planners/trial_setup.h"
#include "sim/vehicle.h"
#include "sim/world.h"
#include "sim_test_util.h"

namespace porca::testing {
namespace {

using nlohmann::json;

/// A sparse scene: four pedestrians near a vehicle already moving at 0.5 m/s, so that their
/// reaction depends on which of its speeds they see; no noise anywhere.
sim::Scenario sparse_scene(const std::string& model) {
  json crowd = json::parse(R"({"noise": 0, "pedestrians": [
    {"position": [2.6, 0.9], "velocity": [-0.8, 0.0], "intention": 0},
    {"position": [3.2, -1.4], "velocity": [0.0, 0.9], "intention": 1},
    {"position": [1.8, -1.3], "intention": "stop"},
    {"position": [6.0, 2.5], "velocity": [-0.6, -0.6], "intention": 0}]})");
  crowd["model"] = model;
  json j = corridor_json(crowd);
  j["vehicle"]["start_speed"] = 0.5;
  return scenario_from(j);
}

/// The corridor with one person standing 5 m off the path: a scene for the rollout policy's
/// and the leaf value's rules, which read only the states they are given.
sim::Scenario one_standing_scene() {
  return scenario_from(corridor_json(json::parse(R"({"pedestrians": [{"position": [10, 5], "intention": "stop"}]})")));
}

class OneClock : public ::testing::TestWithParam<std::string> {};

TEST_P(OneClock, ThePomdpsNoiseFreeStepIsTheWorldsStep) {
  const sim::Scenario s = sparse_scene(GetParam());
  const auto model = sim::make_model(GetParam(), s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  planners::DrivingPomdpParams params;
  params.pedestrian_noise = 0.0;
  const planners::DrivingPomdp pomdp(s, *model, path, params);

  sim::VehicleState start;
  start.pose = s.vehicle.start;
  start.speed = s.vehicle.start_speed;
  Rng crowd_rng(1);
  sim::World world(sim::compile(s), sim::generate_crowd(s, crowd_rng), start);

  planners::DrivingPomdp::State state;
  state.arc = 0.0;
  state.speed = start.speed;
  for (const auto& p : world.pedestrians()) {
    planners::DrivingPomdp::Pedestrian q;
    q.position = p.agent.position;
    q.velocity = p.agent.velocity;
    q.radius = p.agent.radius;
    q.patience = p.agent.patience;
    q.intention = p.intention == sim::kStopIntention ? static_cast<int>(s.goals.size()) : p.intention;
    state.pedestrians.push_back(q);
  }

  for (const int action : {0, 1, 2}) {
    planners::DrivingPomdp::State predicted = state;
    planners::DrivingPomdp::Scratch scratch;
    const auto outcome = pomdp.step(predicted, 1, action, scratch);
    EXPECT_FALSE(outcome.terminal);

    sim::World w(sim::compile(s), world.pedestrians(), start);
    Rng world_rng(2);
    const double speed = sim::commanded_speed(s.vehicle, s.simulation.planner_period, start.speed,
                                              planners::speed_action(action));
    w.step(speed, 0.0, path, world_rng);
    EXPECT_NEAR(predicted.speed, w.vehicle().speed, 1e-12);
    EXPECT_NEAR(predicted.arc, w.vehicle().pose.position.x(), 1e-12);
    for (std::size_t i = 0; i < state.pedestrians.size(); ++i) {
      const auto& truth = w.pedestrians()[i].agent;
      EXPECT_NEAR((predicted.pedestrians[i].position - truth.position).norm(), 0.0, 1e-5)
          << GetParam() << " action " << action << " pedestrian " << i;
      EXPECT_NEAR((predicted.pedestrians[i].velocity - truth.velocity).norm(), 0.0, 1e-5)
          << GetParam() << " action " << action << " pedestrian " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, OneClock,
                         ::testing::Values("porca", "orca", "pref-vel", "const-vel"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (auto& c : n) if (c == '-') c = '_';
                           return n;
                         });

TEST(DrivingPomdp, ThePedestriansDoNotSeeTheActionTheyReactTo) {
  // Under PORCA a pedestrian beside the path reacts to the vehicle's current speed: its next
  // position is the same whichever action the vehicle takes now.
  const sim::Scenario s = sparse_scene("porca");
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  const planners::DrivingPomdp pomdp(s, *model, path, {});
  planners::DrivingPomdp::State st;
  st.speed = 0.5;
  st.pedestrians = {{{2.0, 0.9}, {-0.5, 0}, 1.0, 0.3, 0}};
  planners::DrivingPomdp::Scratch scratch;
  auto a = st, d = st;
  pomdp.step(a, 9, 0, scratch);
  pomdp.step(d, 9, 2, scratch);
  EXPECT_EQ(a.pedestrians[0].position, d.pedestrians[0].position);
  EXPECT_GT(a.speed, d.speed);
}

TEST(DrivingPomdp, MaintainIsNoisyToo) {
  json j = corridor_json(json::parse(R"({"pedestrians": [{"position": [10, 5], "intention": "stop"}]})"));
  j["vehicle"]["control_noise"] = 0.05;
  j["vehicle"]["start_speed"] = 0.5;
  const auto s = scenario_from(j);
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  const planners::DrivingPomdp pomdp(s, *model, path, {});
  planners::DrivingPomdp::Scratch scratch;
  double sum = 0, sum_sq = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    planners::DrivingPomdp::State st;
    st.speed = 0.5;
    pomdp.step(st, static_cast<std::uint64_t>(k), 1, scratch);
    sum += st.speed - 0.5;
    sum_sq += (st.speed - 0.5) * (st.speed - 0.5);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.05, 0.005);
}

TEST(StepNoise, LookupsAreTheDrawsThemselves) {
  // Three times as many stream values as slots, visited in a scrambled order with repeats, and a
  // change of crowd size in the middle: every lookup must be the stream's own draws.
  planners::StepNoise noise;
  Rng order(7);
  const std::size_t values = 3 * planners::StepNoise::kSlots;
  for (int k = 0; k < 20000; ++k) {
    const std::uint64_t random = derive_seed(11, order.below(values));
    const std::size_t n = k < 10000 ? 20 : 3;
    const planners::StepNoise::Normals z = noise.get(random, n);
    ASSERT_EQ(z.pedestrians.size(), 2 * n);
    Rng crowd(derive_seed(random, 2));
    for (std::size_t i = 0; i < 2 * n; ++i) ASSERT_EQ(z.pedestrians[i], crowd.normal()) << k << " " << i;
    Rng vehicle(derive_seed(random, 1));
    ASSERT_EQ(z.vehicle, vehicle.normal()) << k;
  }
}

/// Every field of a step's result, to the bit (vectors as their components).
auto step_result(const planners::DrivingPomdp::State& st, const planners::StepOutcome& out) {
  std::vector<std::uint64_t> bits = {std::bit_cast<std::uint64_t>(st.arc), std::bit_cast<std::uint64_t>(st.speed),
                                     std::bit_cast<std::uint64_t>(out.reward), out.observation,
                                     static_cast<std::uint64_t>(out.terminal)};
  for (const auto& p : st.pedestrians) {
    for (const double v : {p.position.x(), p.position.y(), p.velocity.x(), p.velocity.y(), p.patience, p.radius}) {
      bits.push_back(std::bit_cast<std::uint64_t>(v));
    }
    bits.push_back(static_cast<std::uint64_t>(p.intention));
  }
  return bits;
}

TEST(DrivingPomdp, AMemoisedPedestrianMoveIsTheMoveItself) {
  // Under Pref-Vel the scratch remembers the pedestrians' moves by stream value (crowd_memo.h).
  // One scratch sees every state below; each step must equal the same step in a fresh scratch:
  // repeats (hits), states one bit away under a remembered stream value (must miss), tree and
  // rollout steps and all three actions on the same move, and more values than the memo has slots.
  const sim::Scenario s = sparse_scene("pref-vel");
  const auto model = sim::make_model("pref-vel", s.crowd.params);
  ASSERT_TRUE(model->agents_independent());
  const sim::Path path({{0, 0}, {16, 0}});
  planners::DrivingPomdpParams params;
  params.rollout_model_range = 1.0;
  const planners::DrivingPomdp pomdp(s, *model, path, params);
  planners::DrivingPomdp::State base;
  base.speed = 0.5;
  base.pedestrians = {{{2.6, 0.9}, {-0.8, 0}, 0.7, 0.3, 0}, {{3.2, -1.4}, {0, 0.9}, 1.0, 0.3, 1},
                      {{1.8, -1.3}, {0, 0}, 1.0, 0.25, 2}};
  std::vector<planners::DrivingPomdp::State> variants = {base};
  for (int field = 0; field < 6; ++field) {
    auto v = base;
    auto& p = v.pedestrians[static_cast<std::size_t>(field % 3)];
    const auto bump = [](double x) { return std::nextafter(x, 10.0); };
    if (field == 0) p.position.x() = bump(p.position.x());
    if (field == 1) p.velocity.y() = bump(p.velocity.y());
    if (field == 2) p.patience = bump(p.patience);
    if (field == 3) p.radius = bump(p.radius);
    if (field == 4) p.intention = (p.intention + 1) % 2;
    if (field == 5) v.pedestrians.pop_back();  // a crowd of another size
    variants.push_back(v);
  }
  planners::DrivingPomdp::Scratch shared;
  Rng order(3);
  for (int k = 0; k < 6000; ++k) {
    const std::uint64_t random = derive_seed(17, order.below(k < 3000 ? 40 : 3 * planners::CrowdMemo<planners::DrivingPomdp::Pedestrian>::kSlots));
    const auto& start = variants[order.below(variants.size())];
    const int action = static_cast<int>(order.below(3));
    planners::DrivingPomdp::Scratch fresh;
    auto a = start, b = start;
    if (k % 3 == 0) {
      ASSERT_EQ(step_result(a, pomdp.rollout_step(a, random, action, shared)),
                step_result(b, pomdp.rollout_step(b, random, action, fresh))) << k;
    } else if (k % 3 == 1) {
      ASSERT_EQ(step_result(a, pomdp.step(a, random, action, shared)),
                step_result(b, pomdp.step(b, random, action, fresh))) << k;
    } else {
      planners::DrivingPomdp::State na[3], nb[3];
      planners::StepOutcome oa[3], ob[3];
      pomdp.step_actions(start, random, na, oa, shared);
      pomdp.step_actions(start, random, nb, ob, fresh);
      for (int act = 0; act < 3; ++act) ASSERT_EQ(step_result(na[act], oa[act]), step_result(nb[act], ob[act])) << k;
    }
  }
}

TEST(DrivingPomdp, AScratchResetForAnotherModelForgetsItsMoves) {
  // The memo holds one model's moves: a scratch reset by a model with other goals must not
  // answer from them.
  const sim::Scenario s = sparse_scene("pref-vel");
  sim::Scenario t = s;
  for (auto& g : t.goals) g += sim::Vec2(0.0, 3.0);
  const auto model = sim::make_model("pref-vel", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  const planners::DrivingPomdp first(s, *model, path, {}), second(t, *model, path, {});
  planners::DrivingPomdp::State st;
  st.speed = 0.5;
  st.pedestrians = {{{2.6, 0.9}, {-0.8, 0}, 1.0, 0.3, 0}, {{3.2, -1.4}, {0, 0.9}, 1.0, 0.3, 1}};
  planners::DrivingPomdp::Scratch used, fresh;
  auto x = st, y = st, z = st;
  const auto by_first = step_result(x, first.step(x, 9, 1, used));
  second.reset_scratch(used);
  const auto after_reset = step_result(y, second.step(y, 9, 1, used));
  EXPECT_EQ(after_reset, step_result(z, second.step(z, 9, 1, fresh)));
  EXPECT_NE(after_reset, by_first);  // the goals matter
}

TEST(DrivingPomdp, PedestrianNoiseIsTheStreamsNormalsYThenX) {
  // The noise is added after the model's move: the noisy and the noise-free step differ by
  // sigma x (second normal, first normal) of each pedestrian's pair, at the preferred speed
  // sigma = pedestrian_noise. (y first: the order of the draws when they were made in place.)
  const sim::Scenario s = sparse_scene("porca");
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  planners::DrivingPomdpParams noisy;
  noisy.pedestrian_noise = 0.1;
  planners::DrivingPomdpParams clean = noisy;
  clean.pedestrian_noise = 0.0;
  const planners::DrivingPomdp a(s, *model, path, noisy), b(s, *model, path, clean);
  planners::DrivingPomdp::State st;
  st.speed = 0.5;
  st.pedestrians = {{{6.0, 3.0}, {-1.2, 0}, 1.0, 0.3, 0}, {{9.0, -3.0}, {0, 1.2}, 1.0, 0.3, 1}};
  for (const std::uint64_t random : {3ULL, 99ULL, 123456789ULL}) {
    planners::DrivingPomdp::Scratch sa, sb;
    auto x = st, y = st;
    a.step(x, random, 1, sa);
    b.step(y, random, 1, sb);
    Rng crowd(derive_seed(random, 2));
    for (std::size_t i = 0; i < st.pedestrians.size(); ++i) {
      const double first = crowd.normal(), second = crowd.normal();
      const double sigma = 0.1 * std::max(0.2, std::min(1.0, y.pedestrians[i].velocity.norm() / 1.2));
      EXPECT_NEAR(x.pedestrians[i].position.x() - y.pedestrians[i].position.x(), sigma * second, 1e-12);
      EXPECT_NEAR(x.pedestrians[i].position.y() - y.pedestrians[i].position.y(), sigma * first, 1e-12);
    }
  }
}

TEST(DrivingPomdp, ThePedestrianNoiseFloorIsWhatAPersonStandingStillDrifts) {
  // A person with the stop intention far from the vehicle stands (Pref-Vel); the noise moves them
  // by pedestrian_noise x pedestrian_noise_floor x the stream's normals, and not at all at 0.
  const sim::Scenario s = one_standing_scene();
  const auto model = sim::make_model("pref-vel", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  for (const double floor : {0.2, 0.05, 0.0}) {
    planners::DrivingPomdpParams params;
    params.pedestrian_noise = 0.1;
    params.pedestrian_noise_floor = floor;
    const planners::DrivingPomdp pomdp(s, *model, path, params);
    planners::DrivingPomdp::State st;
    const sim::Vec2 spot{10.0, 5.0};
    st.pedestrians = {{spot, {0, 0}, 1.0, 0.3, static_cast<int>(s.goals.size())}};
    for (const std::uint64_t random : {5ULL, 77ULL}) {
      planners::DrivingPomdp::Scratch scratch;
      auto next = st;
      pomdp.step(next, random, 1, scratch);
      Rng crowd(derive_seed(random, 2));
      const double first = crowd.normal(), second = crowd.normal();
      EXPECT_NEAR(next.pedestrians[0].position.x() - spot.x(), 0.1 * floor * second, 1e-12) << floor;
      EXPECT_NEAR(next.pedestrians[0].position.y() - spot.y(), 0.1 * floor * first, 1e-12) << floor;
      if (floor == 0.0) {
        EXPECT_EQ(next.pedestrians[0].position, spot);
      }
    }
  }
}

TEST(DrivingPomdp, AVehicleToldToStandStandsUnlessTheNoiseIsAdditive) {
  json j = corridor_json(json::parse(R"({"pedestrians": [{"position": [10, 5], "intention": "stop"}]})"));
  j["vehicle"]["control_noise"] = 0.05;
  for (const std::string noise : {"when-moving", "additive"}) {
    j["vehicle"]["control_noise_model"] = noise;
    const auto s = scenario_from(j);
    const auto model = sim::make_model("porca", s.crowd.params);
    const sim::Path path({{0, 0}, {16, 0}});
    const planners::DrivingPomdp pomdp(s, *model, path, {});
    planners::DrivingPomdp::Scratch scratch;
    int moved = 0, moved_accelerating = 0;
    for (int k = 0; k < 200; ++k) {
      for (const int action : {1, 2}) {  // MAINTAIN and DECELERATE at rest
        planners::DrivingPomdp::State st;
        pomdp.step(st, static_cast<std::uint64_t>(k), action, scratch);
        moved += st.speed > 0.0;
      }
      planners::DrivingPomdp::State st;
      pomdp.step(st, static_cast<std::uint64_t>(k), 0, scratch);
      moved_accelerating += st.speed != s.vehicle.acceleration * s.simulation.planner_period;
    }
    // Additive noise lifts a vehicle at rest half the time under MAINTAIN, never under the
    // clamp of DECELERATE's -0.33 m/s; ACCELERATE is noisy under both.
    if (noise == "additive") {
      EXPECT_GT(moved, 60) << noise;
    } else {
      EXPECT_EQ(moved, 0) << noise;
    }
    EXPECT_EQ(moved_accelerating, 200) << noise;
  }
}

TEST(DrivingPomdp, AContactAtAnySpeedIsACollisionUnlessGated) {
  // A pedestrian overlapping the front of a vehicle that creeps at 0.03 m/s: the paper's R_col
  // applies at any speed; a 0.05 m/s gate (the world metric's) makes the nudge free.
  json j = corridor_json(json::parse(R"({"pedestrians": [{"position": [10, 5], "intention": "stop"}]})"));
  j["vehicle"]["control_noise"] = 0.0;
  const auto s = scenario_from(j);
  const auto model = sim::make_model("const-vel", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  for (const double gate : {0.0, 0.05}) {
    planners::DrivingPomdpParams params;
    params.pedestrian_noise = 0.0;
    params.collision_gate = gate;
    const planners::DrivingPomdp pomdp(s, *model, path, params);
    planners::DrivingPomdp::Scratch scratch;
    for (const double speed : {0.0, 0.03}) {
      planners::DrivingPomdp::State st;
      st.arc = 5.0;
      st.speed = speed;
      st.pedestrians = {{sim::Vec2(5.0 + 0.77 + 0.2, 0.0), sim::Vec2::Zero(), 1.0, 0.3, 0}};
      const auto out = pomdp.step(st, 1, 1, scratch);  // MAINTAIN
      EXPECT_EQ(out.terminal, gate == 0.0) << "gate " << gate << " speed " << speed;
      if (gate == 0.0) {
        EXPECT_DOUBLE_EQ(out.reward, -1000.0 * (speed * speed + 0.5));
      }
    }
  }
}

TEST(DrivingPomdp, ACrossingBetweenStepEndsIsACollision) {
  // Relative to the vehicle (1 m/s), a pedestrian crosses its front-left corner at 2 m/s, 0.28 m
  // from it: clear of the footprint at both ends of the step, 2 cm inside it half-way.
  const auto s = scenario_from(corridor_json(json::parse(
      R"({"pedestrians": [{"position": [10, 5], "intention": "stop"}]})")));
  const auto model = sim::make_model("const-vel", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  planners::DrivingPomdpParams params;
  params.pedestrian_noise = 0.0;
  const planners::DrivingPomdp pomdp(s, *model, path, params);
  const double dt = s.simulation.planner_period;
  const sim::Vec2 diagonal = sim::Vec2(1, 1).normalized(), across = sim::Vec2(-1, 1).normalized();
  const sim::Vec2 velocity = 2.0 * across + sim::Vec2(1.0, 0.0);
  const sim::Vec2 corner_mid(5.0 + 0.77 + 0.5 * dt, 0.435);
  const sim::Vec2 start = corner_mid + 0.28 * diagonal - 0.5 * dt * velocity;
  planners::DrivingPomdp::State st;
  st.arc = 5.0;
  st.speed = 1.0;
  st.pedestrians = {{start, velocity, 1.0, 0.3, 0}};
  EXPECT_FALSE(pomdp.collides(st));
  planners::DrivingPomdp::Scratch scratch;
  const auto out = pomdp.step(st, 1, 1, scratch);
  EXPECT_FALSE(pomdp.collides(st));  // the end state alone shows nothing
  EXPECT_TRUE(out.terminal);
  EXPECT_LT(out.reward, -500.0);
}

}  // namespace
}  // namespace porca::testing

namespace porca::testing {
namespace {

TEST(DrivingPomdp, TheBrakeNearRolloutPolicyBrakesWithinThreeMetres) {
  const auto s = one_standing_scene();
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  const planners::DrivingPomdp pomdp(s, *model, path, {});  // the default policy
  planners::DrivingPomdp::State st;
  st.arc = 2.0;
  EXPECT_EQ(pomdp.default_action(st), 0);
  st.pedestrians = {{{2.0 + 0.77 + 2.9, 0.2}, {0, 0}, 1.0, 0.3, 0}};
  EXPECT_EQ(pomdp.default_action(st), 2);
  st.pedestrians[0].position.x() = 2.0 + 0.77 + 3.1;
  EXPECT_EQ(pomdp.default_action(st), 0);
}

TEST(DrivingPomdp, TheLeafValueKeepsTheSpeedOrResumesFullSpeed) {
  const auto s = one_standing_scene();
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  planners::DrivingPomdpParams resume;
  resume.leaf = planners::DrivingPomdpParams::LeafValue::kResume;
  const planners::DrivingPomdp keep_speed(s, *model, path, {}), resuming(s, *model, path, resume);
  planners::DrivingPomdp::State st;
  st.arc = 4.0;
  for (const double v : {0.0, 0.33, 0.68, 1.0}) {
    st.speed = v;
    EXPECT_EQ(resuming.leaf_value(st), resuming.upper_bound(st)) << v;
    EXPECT_LE(keep_speed.leaf_value(st), resuming.leaf_value(st) + 1e-12) << v;
  }
  st.speed = 0.68;  // braked for someone: keep-speed charges that speed all the way to the goal
  EXPECT_LT(keep_speed.leaf_value(st), -3.0);
  EXPECT_GT(resuming.leaf_value(st), -1.0);
}

TEST(DrivingPomdp, TheStatesPoseFollowsItsArc) {
  const auto s = one_standing_scene();
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {8, 0}, {8, 8}});  // a corner: the heading changes with the arc
  const planners::DrivingPomdp pomdp(s, *model, path, {});
  planners::DrivingPomdp::State st;
  st.speed = 1.0;
  for (const double arc : {2.0, 9.0, 2.0, 12.5}) {  // set by hand: the cache must notice
    st.arc = arc;
    const sim::Pose want = pomdp.vehicle_pose(arc);
    EXPECT_EQ(pomdp.pose_of(st).position, want.position) << arc;
    EXPECT_EQ(pomdp.pose_of(st).heading, want.heading) << arc;
  }
  planners::DrivingPomdp::Scratch scratch;
  for (int k = 0; k < 5; ++k) {  // and after the model's own steps
    pomdp.step(st, 7 + static_cast<std::uint64_t>(k), 0, scratch);
    EXPECT_EQ(pomdp.pose_of(st).position, pomdp.vehicle_pose(st.arc).position);
    EXPECT_EQ(pomdp.pose_of(st).heading, pomdp.vehicle_pose(st.arc).heading);
  }
}

TEST(DrivingPomdp, TheStopShortRolloutPolicyCreepsUpToWhoeverStandsInTheWay) {
  const auto s = one_standing_scene();
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  planners::DrivingPomdpParams params;
  params.rollout_policy = planners::DrivingPomdpParams::RolloutPolicy::kStopShort;
  const planners::DrivingPomdp pomdp(s, *model, path, params);
  planners::DrivingPomdp::State st;
  st.arc = 2.0;
  const double front = 2.0 + 0.77;
  // Nobody ahead: accelerate, and maintain at v_max.
  EXPECT_EQ(pomdp.default_action(st), 0);
  st.speed = 1.0;
  EXPECT_EQ(pomdp.default_action(st), 1);
  // Someone standing in the way 0.9 m ahead of the front: at 1 m/s the next period and the
  // braking after it cover 0.33 + 0.67/3 + 0.33/3 = 0.67 m: maintain is still safe, 0.5 m is not.
  st.pedestrians = {{{front + 0.3 + 0.9, 0.1}, {0, 0}, 1.0, 0.3, static_cast<int>(s.goals.size())}};
  EXPECT_EQ(pomdp.default_action(st), 1);
  st.pedestrians[0].position.x() = front + 0.3 + 0.5;
  EXPECT_EQ(pomdp.default_action(st), 2);
  // From a standstill it creeps on while the stop still fits: one period at 0.33 m/s (0.11 m).
  st.speed = 0.0;
  st.pedestrians[0].position.x() = front + 0.3 + 0.35;
  EXPECT_EQ(pomdp.default_action(st), 0);
  st.pedestrians[0].position.x() = front + 0.3 + 0.25;
  EXPECT_EQ(pomdp.default_action(st), 1);
  // Beside the corridor: ignored.
  st.pedestrians[0].position = {front + 0.5, 0.435 + 0.3 + 0.35};
  EXPECT_EQ(pomdp.default_action(st), 0);
}

TEST(DrivingPomdp, RolloutStepsAreTheStepWithAnInfiniteModelRange) {
  const sim::Scenario s = sparse_scene("porca");
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  planners::DrivingPomdpParams exact;
  exact.rollout_model_range = std::numeric_limits<double>::infinity();
  planners::DrivingPomdpParams near = exact;
  near.rollout_model_range = 2.0;  // pedestrian 0 is 1.5 m from the footprint, pedestrian 1 farther
  const planners::DrivingPomdp a(s, *model, path, exact), b(s, *model, path, near);
  planners::DrivingPomdp::State st;
  st.speed = 0.5;
  st.pedestrians = {{{2.6, 0.9}, {-0.8, 0}, 1.0, 0.3, 0}, {{6.0, 2.5}, {-0.6, -0.6}, 1.0, 0.3, 0}};
  planners::DrivingPomdp::Scratch scratch;
  auto s1 = st, s2 = st, s3 = st;
  a.step(s1, 5, 1, scratch);
  a.rollout_step(s2, 5, 1, scratch);
  b.rollout_step(s3, 5, 1, scratch);
  EXPECT_EQ(s1.pedestrians[0].position, s2.pedestrians[0].position);
  EXPECT_EQ(s1.pedestrians[1].position, s2.pedestrians[1].position);
  // Within 2 m: the model; beyond: straight toward its goal at 1.2 m/s.
  EXPECT_EQ(s1.pedestrians[0].position, s3.pedestrians[0].position);
  const sim::Vec2 goal = s.goals[0];
  const sim::Vec2 expected = (goal - st.pedestrians[1].position).normalized() * 1.2;
  EXPECT_NEAR((s3.pedestrians[1].velocity - expected).norm(), 0.0, 1e-12);
}

TEST(DrivingPomdp, AZeroModelRangeMovesOnlyThoseTouchingTheFootprintByTheModel) {
  const sim::Scenario s = sparse_scene("porca");
  const auto model = sim::make_model("porca", s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  planners::DrivingPomdpParams exact;
  planners::DrivingPomdpParams zero = exact;
  zero.rollout_model_range = 0.0;
  const planners::DrivingPomdp a(s, *model, path, exact), b(s, *model, path, zero);
  planners::DrivingPomdp::State st;
  st.speed = 0.5;
  // The footprint's front is at x = 0.77: pedestrian 0 overlaps it by 0.17 m, pedestrian 1 is
  // 0.05 m clear of it, walking into it.
  st.pedestrians = {{{0.9, 0.0}, {-0.5, 0}, 1.0, 0.3, 0}, {{1.12, 0.6}, {-0.6, -0.3}, 1.0, 0.3, 0}};
  planners::DrivingPomdp::Scratch scratch;
  auto s1 = st, s2 = st;
  a.step(s1, 7, 1, scratch);
  b.rollout_step(s2, 7, 1, scratch);
  EXPECT_EQ(s1.pedestrians[0].velocity, s2.pedestrians[0].velocity);
  const sim::Vec2 expected = (s.goals[0] - st.pedestrians[1].position).normalized() * 1.2;
  EXPECT_NEAR((s2.pedestrians[1].velocity - expected).norm(), 0.0, 1e-12);
  EXPECT_GT((s1.pedestrians[1].velocity - expected).norm(), 1e-3);  // the model would not walk straight
}

class ReusedSearch : public ::testing::TestWithParam<std::string> {};

TEST_P(ReusedSearch, WithItsTablesSearchesAsAFreshOne) {
  // reset_scratch keeps the table of normals (and, under Pref-Vel, the memo's memory) from one
  // search to the next: entries of earlier searches (the same seed again: every lookup a hit;
  // other seeds and crowd sizes: stale slots) must not change a search.
  const sim::Scenario s = sparse_scene(GetParam());
  const auto model = sim::make_model(GetParam(), s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  const planners::DrivingPomdp pomdp(s, *model, path, {});
  const auto particles = [](std::size_t n) {
    std::vector<planners::DrivingPomdp::State> out;
    for (int k = 0; k < 12; ++k) {
      planners::DrivingPomdp::State st;
      st.speed = 0.5;
      for (std::size_t i = 0; i < n; ++i) {
        st.pedestrians.push_back({{2.0 + i, 0.9 - 0.6 * i}, {-0.5, 0.1 * i}, 1.0, 0.3, (k + static_cast<int>(i)) % 3});
      }
      out.push_back(st);
    }
    return out;
  };
  planners::DespotParams p;
  p.scenarios = 12;
  p.max_trials = 40;
  p.rollout_depth = 6;
  p.continue_rollouts = true;
  const auto stats_of = [&](planners::Despot<planners::DrivingPomdp>& d, std::size_t n, std::uint64_t seed) {
    planners::DespotStats st;
    const int a = d.search(particles(n), seed, &st);
    return std::make_tuple(a, st.nodes, st.lower, st.upper, st.particle_steps, st.rollout_steps);
  };
  planners::Despot<planners::DrivingPomdp> reused(pomdp, p);
  for (const auto& [n, seed] : {std::pair<std::size_t, std::uint64_t>{3, 5}, {3, 5}, {4, 6}, {2, 5}, {4, 7}}) {
    planners::Despot<planners::DrivingPomdp> fresh(pomdp, p);
    EXPECT_EQ(stats_of(reused, n, seed), stats_of(fresh, n, seed)) << n << " " << seed;
  }
}

TEST_P(ReusedSearch, ExpandingFromTheRolloutsFirstStepSearchesAsSteppingAgain) {
  // An expansion takes the pedestrians' half of the default action's step from the particle's
  // rollout (same state, same stream value) instead of simulating it: the same tree to the bit.
  // With Pref-Vel for the far pedestrians in rollouts (rollout_model_range 1 m), a rollout's
  // step is not the tree's, and the expansions must simulate.
  const sim::Scenario s = sparse_scene(GetParam());
  const auto model = sim::make_model(GetParam(), s.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  std::vector<planners::DrivingPomdp::State> particles;
  for (int k = 0; k < 12; ++k) {
    planners::DrivingPomdp::State st;
    st.speed = 0.5;
    for (int i = 0; i < 4; ++i) {
      st.pedestrians.push_back({{2.0 + i, 0.9 - 0.6 * i}, {-0.5, 0.1 * i}, 1.0, 0.3, (k + i) % 3});
    }
    particles.push_back(st);
  }
  for (const double range : {std::numeric_limits<double>::infinity(), 1.0}) {
    planners::DrivingPomdpParams pp;
    pp.rollout_model_range = range;
    const planners::DrivingPomdp pomdp(s, *model, path, pp);
    const auto search = [&](bool from_rollouts) {
      planners::DespotParams p;
      p.scenarios = 12;
      p.max_trials = 40;
      p.rollout_depth = 6;
      p.continue_rollouts = true;
      p.expand_from_rollouts = from_rollouts;
      planners::Despot<planners::DrivingPomdp> d(pomdp, p);
      planners::DespotStats st;
      const int a = d.search(particles, 5, &st);
      return std::make_pair(std::make_tuple(a, st.nodes, st.lower, st.upper, st.particle_steps, st.rollout_steps),
                            st.expansions_from_rollouts);
    };
    const auto taken = search(true), simulated = search(false);
    EXPECT_EQ(taken.first, simulated.first) << range;
    EXPECT_EQ(simulated.second, 0);
    const bool moves_as_steps = range == std::numeric_limits<double>::infinity() || GetParam() == "pref-vel";
    if (moves_as_steps) {
      EXPECT_GT(taken.second, 12) << range;  // the root's twelve particles, and further down
    } else {
      EXPECT_EQ(taken.second, 0) << range;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ReusedSearch, ::testing::Values("porca", "pref-vel"),
                         [](const auto& param_info) {
                           return param_info.param == "pref-vel" ? std::string("pref_vel") : param_info.param;
                         });

TEST(PomdpPlanner, TwoThreadsDecideExactlyAsOne) {
  // Threads share an expansion's rollouts (most new nodes hold one particle); every bound is
  // summed in particle order, so a trial's every decision, trace line and result is the same.
  json crowd = json::parse(R"({"noise": 0.05, "pedestrians": [
    {"position": [2.6, 0.9], "velocity": [-0.8, 0.0], "intention": 0},
    {"position": [3.2, -1.4], "velocity": [0.0, 0.9], "intention": 1},
    {"position": [4.8, -0.3], "intention": "stop"},
    {"position": [7.0, 0.6], "velocity": [-0.5, -0.2], "intention": 0},
    {"position": [6.0, 2.5], "velocity": [-0.6, -0.6], "intention": 0}]})");
  crowd["model"] = "porca";
  json spec = corridor_json(crowd);
  spec["simulation"]["time_limit"] = 3.0;  // nine decisions, among the pedestrians
  const sim::ScenarioPtr scenario = sim::compile(scenario_from(spec));
  const auto run = [&](int threads) {
    planners::PlannerParams params;
    params.add("pomdp-porca.scenarios=20");
    params.add("pomdp-porca.trials=20");
    params.add("pomdp-porca.threads=" + std::to_string(threads));
    std::string trace;
    const sim::TrialResult r = planners::run_named_trial(scenario, "pomdp-porca", params, 7, &trace);
    return std::make_pair(r.to_json(false).dump(), trace);
  };
  const auto one = run(1), two = run(2);
  EXPECT_EQ(one.first, two.first);
  EXPECT_EQ(one.second, two.second);
  EXPECT_GT(one.second.size(), 1000u);  // a trace with its decisions was written
}

}  // namespace
}  // namespace porca::testing
