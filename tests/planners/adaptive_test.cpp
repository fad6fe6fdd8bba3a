// The adaptive POMDP's parts: a belief over behaviours as well as intentions, and a crowd in which
// each person moves by their own behaviour.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "models/preferred_velocity.h"
#include "planners/pomdp/behaviours.h"
#include "planners/pomdp/belief.h"
#include "planners/pomdp/driving_pomdp.h"
#include "sim/model_spec.h"
#include "sim/vehicle.h"
#include "sim_test_util.h"

namespace porca::testing {
namespace {

using nlohmann::json;

/// A person 4 m ahead of the vehicle walking across its path toward goal 1 (4, 7) while the
/// vehicle drives at 1 m/s: they would meet, so PORCA makes them give way; an oblivious walker
/// walks on.
sim::Scenario crossing_scene() {
  json j = corridor_json(json::parse(R"({"pedestrians": [{"position": [10, 5], "intention": "stop"}]})"));
  j["goals"] = json::parse("[[-3, 0], [4, 7]]");
  return scenario_from(j);
}

struct Crossing {
  sim::Scenario scenario = crossing_scene();
  sim::Vec2 person{4.0, -3.0};
  sim::Vec2 velocity{0.0, 0.0};
  double vehicle_x = 0.0;
};

/// Observations of the crossing at 3 Hz for `seconds`, the person moved by `model` (null:
/// Pref-Vel) toward goal 1, reacting to the vehicle as the POMDP's pedestrians do.
std::vector<sim::Observation> crossing_observations(const models::MotionModel* model, double seconds) {
  Crossing c;
  const double dt = c.scenario.simulation.planner_period;
  models::ModelWorkspace ws;
  std::vector<sim::Observation> out;
  for (int k = 0; k * dt <= seconds; ++k) {
    sim::Observation obs;
    obs.time = k * dt;
    obs.vehicle = {{c.vehicle_x, 0.0}, 0.0};
    obs.speed = 1.0;
    obs.pedestrians = {{1, c.person, c.velocity, 0.3}};
    out.push_back(obs);
    models::Agent a;
    a.position = c.person;
    a.velocity = c.velocity;
    a.radius = 0.3;
    a.pref_velocity = models::preferred_velocity_toward(c.person, c.scenario.goals[1], 1.2, dt);
    sim::Vec2 v = models::preferred_velocity_within_max(a);
    if (model != nullptr) {
      const models::VehicleAgent va = sim::vehicle_agent(c.scenario.vehicle, obs.vehicle, 1.0);
      std::vector<models::Agent> agents = {a};
      std::vector<models::AgentUpdate> updates(1);
      model->compute(models::CrowdView{agents, nullptr, {&va, 1}}, dt, updates, ws);
      v = updates[0].velocity;
    }
    c.velocity = v;
    c.person += v * dt;
    c.vehicle_x += dt;
  }
  return out;
}

TEST(BehaviourBelief, HowAPersonMovesNearTheVehicleTellsWhichBehaviourTheyHave) {
  const Crossing c;
  const auto porca = sim::make_model("porca", c.scenario.crowd.params);
  for (const bool truth_porca : {true, false}) {
    planners::IntentionBelief belief(c.scenario, {{porca.get(), 0.5}, {nullptr, 0.5}}, {});
    ASSERT_EQ(belief.behaviour_count(), 2);
    EXPECT_DOUBLE_EQ(belief.behaviours(1)[0], 0.5);  // unknown: the prior
    for (const auto& obs : crossing_observations(truth_porca ? porca.get() : nullptr, 4.0)) belief.update(obs);
    const auto b = belief.behaviours(1);
    EXPECT_GT(b[truth_porca ? 0 : 1], 0.9) << (truth_porca ? "porca" : "oblivious") << " " << b[0] << " " << b[1];
    // The marginals are the joint's, and the joint is a distribution.
    const auto joint = belief.joint(1);
    ASSERT_EQ(joint.size(), 2u * static_cast<std::size_t>(belief.intentions()));
    double total = 0.0;
    for (const double p : joint) total += p;
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_GT(belief.distribution(1)[1], 0.5);  // walking to goal 1 either way
  }
}

/// A person standing 0.2 m off the path 3 m ahead of a vehicle that creeps at 0.4 m/s, moved by
/// PORCA with the "stop" intention: they step aside, slowly. Observations at 3 Hz for `seconds`;
/// `fastest` gets the person's highest speed.
std::vector<sim::Observation> step_aside_observations(const models::MotionModel& porca, const sim::Scenario& s,
                                                      double seconds, double& fastest) {
  const double dt = s.simulation.planner_period;
  const double creep = 0.4;
  sim::Vec2 person{3.0, 0.2};
  sim::Vec2 velocity = sim::Vec2::Zero();
  double vehicle_x = 0.0;
  models::ModelWorkspace ws;
  std::vector<sim::Observation> out;
  fastest = 0.0;
  for (int k = 0; k * dt <= seconds; ++k) {
    sim::Observation obs;
    obs.time = k * dt;
    obs.vehicle = {{vehicle_x, 0.0}, 0.0};
    obs.speed = creep;
    obs.pedestrians = {{1, person, velocity, 0.3}};
    out.push_back(obs);
    models::Agent a;
    a.position = person;
    a.velocity = velocity;
    a.radius = 0.3;
    const models::VehicleAgent va = sim::vehicle_agent(s.vehicle, obs.vehicle, creep);
    std::vector<models::Agent> agents = {a};
    std::vector<models::AgentUpdate> updates(1);
    porca.compute(models::CrowdView{agents, nullptr, {&va, 1}}, dt, updates, ws);
    velocity = updates[0].velocity;
    fastest = std::max(fastest, velocity.norm());
    person += velocity * dt;
    vehicle_x += creep * dt;
  }
  return out;
}

TEST(BehaviourBelief, ASlowStepAsideTellsAYieldingPersonWhenTheSpreadShrinksForSlowMotion) {
  // Against a spread fit for walkers (0.5 m/s), stepping aside at a fraction of walking speed is
  // hardly evidence; with the spread scaled by the observed speed (floor 0.2, pomdp-adaptive's)
  // it is: the person who yields is told from the one who stands whatever comes.
  const Crossing c;
  const auto porca = sim::make_model("porca", c.scenario.crowd.params);
  double fastest = 0.0;
  const auto observations = step_aside_observations(*porca, c.scenario, 4.0, fastest);
  ASSERT_GT(fastest, 0.05) << fastest;  // they do step aside ...
  ASSERT_LT(fastest, 0.6) << fastest;   // ... slowly
  double p_yield[2] = {};
  for (const double floor : {1.0, 0.2}) {
    planners::BeliefParams params;
    params.sigma_floor = floor;
    planners::IntentionBelief belief(c.scenario, {{porca.get(), 0.5}, {nullptr, 0.5}}, params);
    for (const auto& obs : observations) belief.update(obs);
    p_yield[floor < 1.0] = belief.behaviours(1)[0];
  }
  EXPECT_LT(p_yield[0], 0.75) << "one spread for all: " << p_yield[0] << ", fastest " << fastest;
  EXPECT_GT(p_yield[1], 0.95) << "spread floor 0.2: " << p_yield[1];
  // A person who stands whatever comes keeps the oblivious hypothesis in both.
  for (const double floor : {1.0, 0.2}) {
    planners::BeliefParams params;
    params.sigma_floor = floor;
    planners::IntentionBelief belief(c.scenario, {{porca.get(), 0.5}, {nullptr, 0.5}}, params);
    for (auto obs : observations) {
      obs.pedestrians[0].position = {3.0, 0.2};
      obs.pedestrians[0].velocity = sim::Vec2::Zero();
      belief.update(obs);
    }
    EXPECT_GT(belief.behaviours(1)[1], 0.5) << "floor " << floor;
  }
}

TEST(VehicleBlind, APersonAvoidsThePeopleButNotTheVehicle) {
  // PORCA with our vehicle taken out of the view, bit for bit; and the vehicle matters here.
  const Crossing c;
  const auto porca = sim::make_model("porca", c.scenario.crowd.params);
  const planners::VehicleBlind blind(sim::make_model("porca", c.scenario.crowd.params));
  std::vector<models::Agent> agents(2);
  agents[0].position = c.person;
  agents[0].pref_velocity = {0.0, 1.2};
  agents[1].position = c.person + sim::Vec2(0.8, 0.6);
  agents[1].pref_velocity = {-1.2, 0.0};
  for (auto& a : agents) a.radius = 0.3;
  // The vehicle standing 1.5 m ahead of the person, across their way.
  const models::VehicleAgent va = sim::vehicle_agent(c.scenario.vehicle, {c.person + sim::Vec2(0.0, 1.5), 0.0}, 0.0);
  const double dt = c.scenario.simulation.planner_period;
  models::ModelWorkspace ws;
  std::vector<models::AgentUpdate> seen(2), unseen(2), by_blind(2);
  porca->compute(models::CrowdView{agents, nullptr, {&va, 1}}, dt, seen, ws);
  porca->compute(models::CrowdView{agents, nullptr, {}}, dt, unseen, ws);
  blind.compute(models::CrowdView{agents, nullptr, {&va, 1}}, dt, by_blind, ws);
  for (std::size_t i = 0; i < agents.size(); ++i) EXPECT_EQ(by_blind[i].velocity, unseen[i].velocity) << i;
  EXPECT_NE(seen[0].velocity, unseen[0].velocity);  // the vehicle is in their way
  EXPECT_NE(unseen[0].velocity, agents[0].pref_velocity);  // and so is the other person
  EXPECT_EQ(blind.name(), "vehicle-blind");
}

TEST(BehaviourBelief, TheShippedBehavioursAreInTheirFixedOrderAndAPriorOfZeroLeavesOneOut) {
  const Crossing c;
  planners::BehaviourPriors priors;
  EXPECT_EQ(planners::make_behaviours(priors, c.scenario).names,
            (std::vector<std::string>{"porca", "social-force", "oblivious"}));  // the default leaves one out
  priors.vehicle_blind = 0.125;
  auto set = planners::make_behaviours(priors, c.scenario);
  EXPECT_EQ(set.names, planners::behaviour_names());
  ASSERT_EQ(set.models.size(), 4u);
  EXPECT_EQ(set.models[0]->name(), "porca");
  EXPECT_EQ(set.models[1]->name(), "social-force");
  EXPECT_EQ(set.models[2], nullptr);  // oblivious
  EXPECT_EQ(set.models[3]->name(), "vehicle-blind");
  priors.social_force = 0.0;
  set = planners::make_behaviours(priors, c.scenario);
  EXPECT_EQ(set.names, (std::vector<std::string>{"porca", "oblivious", "vehicle-blind"}));
  EXPECT_EQ(set.priors, (std::vector<double>{0.5, 0.25, 0.125}));
}

TEST(BehaviourBelief, APersonWhoSteppedAsideIsRememberedWhileTheyStand) {
  // After the step aside, 100 s of standing beside a vehicle that stands: no evidence either way.
  // Behaviours mix toward the prior by behaviour_mix (0.001), not by the intentions' 0.01, which
  // would forget in half a minute what the person showed.
  const Crossing c;
  const auto porca = sim::make_model("porca", c.scenario.crowd.params);
  double fastest = 0.0;
  auto observations = step_aside_observations(*porca, c.scenario, 4.0, fastest);
  sim::Observation last = observations.back();
  last.speed = 0.0;
  last.pedestrians[0].velocity = sim::Vec2::Zero();
  for (int k = 1; k <= 300; ++k) {
    sim::Observation o = last;
    o.time = last.time + k / 3.0;
    observations.push_back(o);
  }
  double remembered[2] = {};
  for (const double mix : {0.001, 0.01}) {
    planners::BeliefParams params;
    params.sigma_floor = 0.2;
    params.behaviour_mix = mix;
    planners::IntentionBelief belief(c.scenario, {{porca.get(), 0.5}, {nullptr, 0.5}}, params);
    for (const auto& obs : observations) belief.update(obs);
    remembered[mix > 0.005] = belief.behaviours(1)[0];
  }
  EXPECT_GT(remembered[0], 0.9) << "behaviour_mix 0.001";
  EXPECT_LT(remembered[1], 0.7) << "behaviour_mix 0.01";
}

TEST(BehaviourBelief, WithoutEvidenceTheBehavioursStayAtThePrior) {
  // Someone standing far from the vehicle moves the same under every behaviour: however long
  // they stand, the mix that keeps hypotheses alive pulls toward the prior, not toward uniform.
  const Crossing c;
  const auto porca = sim::make_model("porca", c.scenario.crowd.params);
  planners::IntentionBelief belief(c.scenario, {{porca.get(), 0.7}, {nullptr, 0.3}}, {});
  sim::Observation obs;
  for (int k = 0; k < 300; ++k) {
    obs.time = k / 3.0;
    obs.vehicle = {{0.0, 0.0}, 0.0};
    obs.pedestrians = {{1, {12.0, 6.0}, {0.0, 0.0}, 0.3}};
    belief.update(obs);
  }
  EXPECT_NEAR(belief.behaviours(1)[0], 0.7, 1e-9);
  EXPECT_GT(belief.distribution(1)[static_cast<std::size_t>(belief.stop_index())], 0.9);
}

TEST(BehaviourBelief, PriorsAreNormalisedAndMustBePositive) {
  const Crossing c;
  const auto porca = sim::make_model("porca", c.scenario.crowd.params);
  const planners::IntentionBelief belief(c.scenario, {{porca.get(), 3.0}, {nullptr, 1.0}}, {});
  EXPECT_DOUBLE_EQ(belief.behaviours(42)[0], 0.75);
  EXPECT_THROW(planners::IntentionBelief(c.scenario, {{porca.get(), 0.0}}, {}), InputError);
  EXPECT_THROW(planners::IntentionBelief(c.scenario, std::vector<planners::Behaviour>{}, {}), InputError);
}

TEST(MixedCrowd, EachPersonMovesByTheirOwnBehaviour) {
  const Crossing c;
  const auto porca = sim::make_model("porca", c.scenario.crowd.params);
  const auto pref = sim::make_model("pref-vel", c.scenario.crowd.params);
  const sim::Path path({{0, 0}, {16, 0}});
  planners::DrivingPomdpParams params;
  params.pedestrian_noise = 0.0;
  const planners::DrivingPomdp mixed(c.scenario, {porca.get(), nullptr}, path, params);
  const planners::DrivingPomdp all_porca(c.scenario, *porca, path, params);
  const planners::DrivingPomdp all_pref(c.scenario, *pref, path, params);
  planners::DrivingPomdp::State st;
  st.arc = 3.0;
  st.speed = 1.0;
  // Four people close to the vehicle and to each other, so that PORCA's answer differs from
  // Pref-Vel's; behaviours alternate.
  st.pedestrians = {{{5.2, 0.8}, {0.0, -1.0}, 1.0, 0.3, 1, 0}, {{5.6, -0.7}, {0.0, 1.0}, 1.0, 0.3, 1, 1},
                    {{4.4, 1.1}, {0.5, -0.8}, 1.0, 0.3, 0, 0}, {{6.2, 0.2}, {-0.9, 0.0}, 1.0, 0.3, 0, 1}};
  planners::DrivingPomdp::Scratch scratch;
  auto a = st, b = st, m = st;
  all_porca.step(a, 5, 1, scratch);
  all_pref.step(b, 5, 1, scratch);
  mixed.step(m, 5, 1, scratch);
  bool porca_differs = false;
  for (std::size_t i = 0; i < st.pedestrians.size(); ++i) {
    const auto& want = st.pedestrians[i].behaviour == 0 ? a.pedestrians[i] : b.pedestrians[i];
    EXPECT_EQ(m.pedestrians[i].position, want.position) << i;
    EXPECT_EQ(m.pedestrians[i].velocity, want.velocity) << i;
    porca_differs = porca_differs || a.pedestrians[i].velocity != b.pedestrians[i].velocity;
  }
  EXPECT_TRUE(porca_differs);  // the scene tells the behaviours apart
  EXPECT_EQ(m.arc, a.arc);
}

}  // namespace
}  // namespace porca::testing
