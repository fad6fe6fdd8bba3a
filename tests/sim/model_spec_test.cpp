// What the MotionModel interface promises of every registered model, and what the registry
// (sim/model_spec.h) promises of their parameters.
#include <bit>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "models/obstacle_set.h"
#include "models/social_force.h"
#include "core/input_error.h"
#include "core/json_reader.h"
#include "sim/model_spec.h"

namespace porca::models {
using sim::make_model;
using sim::model_names;
namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same_update(const AgentUpdate& a, const AgentUpdate& b) {
  return same_bits(a.velocity.x(), b.velocity.x()) && same_bits(a.velocity.y(), b.velocity.y()) &&
         same_bits(a.patience, b.patience) && a.feasible == b.feasible;
}

/// A packed crowd walking into itself beside two obstacles and a vehicle: every interacting
/// model changes somebody's velocity here.
std::vector<Agent> packed_crowd() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-2.0, 2.0), vel(-1.2, 1.2);
  std::vector<Agent> agents(24);
  for (Agent& a : agents) {
    a.position = Vec2(coord(rng), coord(rng));
    a.velocity = Vec2(vel(rng), vel(rng));
    a.pref_velocity = -a.position.normalized() * 1.2;
    a.patience = 0.4 + 0.025 * (&a - agents.data());
  }
  return agents;
}

class EveryModel : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryModel, ClaimsIndependentAgentsOnlyIfEachMovesAsIfAlone) {
  // agents_independent() lets callers reuse an agent's move wherever its state repeats
  // (planners/pomdp/crowd_memo.h); a wrong claim would change the POMDP's search silently. A
  // model that claims it must give every agent of a crowd, with obstacles, a vehicle, a mask and
  // a workspace in use, the update it gives that agent alone with none of them and another dt.
  // A model that does not claim it must differ here somewhere, which shows the scene can tell.
  const auto model = make_model(std::string(GetParam()));
  ASSERT_NE(model, nullptr);
  const std::vector<Agent> agents = packed_crowd();
  const std::vector<Polygon> polygons = {{Vec2(-3, -1), Vec2(-2.5, -1), Vec2(-2.5, 1), Vec2(-3, 1)}};
  const ObstacleSet obstacles(polygons);
  VehicleAgent vehicle;
  vehicle.position = Vec2(0.5, -1.0);
  vehicle.velocity = Vec2(1.0, 0.0);
  std::vector<unsigned char> mask(agents.size(), 1);
  for (std::size_t i = 0; i < mask.size(); i += 3) mask[i] = 0;

  ModelWorkspace ws;
  std::vector<AgentUpdate> together(agents.size());
  model->compute({agents, &obstacles, {&vehicle, 1}, mask}, 0.1, together, ws);

  bool all_alone = true;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    ModelWorkspace fresh;
    std::vector<AgentUpdate> alone(1);
    model->compute({{&agents[i], 1}, nullptr, {}, {}}, 0.25, alone, fresh);
    const bool same = same_update(together[i], alone[0]);
    all_alone = all_alone && same;
    if (model->agents_independent()) {
      EXPECT_TRUE(same) << GetParam() << " agent " << i;
    }
  }
  if (!model->agents_independent()) {
    EXPECT_FALSE(all_alone) << GetParam() << ": the scene shows no interaction";
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryModel, ::testing::ValuesIn(model_names()),
                         [](const auto& param_info) {
                           std::string name(param_info.param);
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

TEST(ModelSpecs, SocialForceParametersComeFromCrowdParams) {
  const auto model = make_model("social-force", nlohmann::json{{"relaxation_time", 0.25}, {"interaction_cutoff", 3.0}});
  const auto* sf = dynamic_cast<const SocialForce*>(model.get());
  ASSERT_NE(sf, nullptr);
  EXPECT_EQ(sf->params().relaxation_time, 0.25);
  EXPECT_EQ(sf->params().neighbor_dist, 3.0);
  EXPECT_EQ(sf->params().interaction_strength, SocialForceParams{}.interaction_strength);  // default
}

TEST(ModelSpecs, EachModelReadsItsOwnKeysOfOneObject) {
  // ORCA's key leaves the social force crowd as it is, and the other way round.
  const nlohmann::json params = {{"time_horizon", 7.0}, {"relaxation_time", 0.25}};
  const auto sf = make_model("social-force", params);
  EXPECT_EQ(dynamic_cast<const SocialForce&>(*sf).params().neighbor_dist, SocialForceParams{}.neighbor_dist);
  EXPECT_NE(make_model("porca", params), nullptr);
}

TEST(ModelSpecs, BadKeysAndValuesAreInputErrorsNamingThem) {
  try {
    make_model("social-force", nlohmann::json{{"relaxation_time", -1.0}}, "s.json", "/crowd/params");
    ADD_FAILURE() << "accepted a negative relaxation time";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.json: /crowd/params/relaxation_time: value -1.0 is not allowed; expected a number in (0, 10]");
  }
  EXPECT_THROW(make_model("porca", nlohmann::json{{"relaxation_tme", 0.5}}), InputError);  // no model reads it
  EXPECT_THROW(make_model("walker"), InputError);
}

TEST(ModelSpecs, ParameterNamesAreOnceInCrowdParams) {
  std::set<std::string> names;
  for (const auto& f : sim::crowd_param_specs()) EXPECT_TRUE(names.insert(f.name).second) << f.name;
  EXPECT_TRUE(names.count("relaxation_time"));
  EXPECT_TRUE(names.count("patience_min"));
}

}  // namespace
}  // namespace porca::models
