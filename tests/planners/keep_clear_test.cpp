// The keep-clear rule (pomdp-adaptive): no entering a narrow passage that is not clear.
#include <functional>

#include <gtest/gtest.h>

#include "planners/pomdp/keep_clear.h"
#include "sim_test_util.h"

namespace porca::testing {
namespace {

using nlohmann::json;

/// The corridor with a wall block beside the path: its lower face is at y = 0.9, so the
/// footprint (0.87 m wide) passes it 0.465 m off, narrower than the rule's 0.8 m. The stretch is
/// narrow for footprint centres from x = 6 - 0.77 - sqrt(0.8^2 - 0.465^2) = 4.58 to 9 + 0.77 +
/// 0.65 = 10.42.
sim::Scenario passage_scene(bool wall = true) {
  // (The scenario needs a crowd; the rule reads only the observation's people.)
  json j = corridor_json(json::parse(R"({"pedestrians": [{"position": [15, -6], "intention": "stop"}]})"));
  if (wall) j["world"]["obstacles"] = json::parse("[[[6, 0.9], [9, 0.9], [9, 3], [6, 3]]]");
  return scenario_from(j);
}

struct Scene {
  sim::Scenario scenario;
  sim::Path path{{{0, 0}, {16, 0}}};
  sim::Observation obs;

  explicit Scene(bool wall = true) : scenario(passage_scene(wall)) {
    obs.path = &path;
    obs.speed = 1.0;
  }
  void person_at(double x, double y, double vx = 0.0, double vy = 0.0) {
    sim::ObservedPedestrian p;
    p.id = static_cast<int>(obs.pedestrians.size());
    p.position = sim::Vec2(x, y);
    p.velocity = sim::Vec2(vx, vy);
    obs.pedestrians.push_back(p);
  }
  bool holds(int action, double arc, planners::KeepClearParams params = on(),
             const std::function<bool(std::size_t)>& trusted = nullptr) {
    obs.path_arc = arc;
    obs.vehicle.position = path.point_at(arc);
    return planners::KeepClear(scenario, params).holds(obs, action, trusted);
  }
  static planners::KeepClearParams on(double horizon) {
    planners::KeepClearParams p;
    p.on = true;
    p.horizon = horizon;
    return p;
  }
  static planners::KeepClearParams on() { return on(0.0); }
};

TEST(KeepClear, HoldsTheVehicleOutOfAnOccupiedPassageOnlyOnceItWouldEnter) {
  Scene s;
  s.person_at(7.5, 0.6);  // in the gap beside the wall
  // At 1 m/s from x = 3.5, a period on and braking after it stop the centre at 4.17, short of the
  // stretch (4.58): not yet committed. From 4.0 they reach 4.67: ACCELERATE and MAINTAIN hold.
  EXPECT_FALSE(s.holds(0, 3.5));
  EXPECT_FALSE(s.holds(1, 3.5));
  EXPECT_TRUE(s.holds(0, 4.0));
  EXPECT_TRUE(s.holds(1, 4.0));
  EXPECT_FALSE(s.holds(2, 4.0));
  // Standing just short of the entry: MAINTAIN stays out, ACCELERATE would go in.
  s.obs.speed = 0.0;
  EXPECT_FALSE(s.holds(1, 4.5));
  EXPECT_TRUE(s.holds(0, 4.5));
  // Inside the stretch the search decides.
  s.obs.speed = 1.0;
  EXPECT_FALSE(s.holds(0, 6.0));
}

TEST(KeepClear, AClearPassageOrAnOpenMapHoldsNothing) {
  {
    Scene s;  // nobody
    EXPECT_FALSE(s.holds(0, 4.0));
  }
  {
    Scene s;
    s.person_at(7.5, -2.5);  // 1.77 m from the footprint at x = 7.5: beyond the 1 m margin
    EXPECT_FALSE(s.holds(0, 4.0));
    s.person_at(11.5, 0.0);  // 0.43 m past the stretch's last footprint (centre 10.42): near it
    EXPECT_TRUE(s.holds(0, 4.0));
  }
  {
    Scene s(false);  // no wall, the same person
    s.person_at(7.5, 0.6);
    EXPECT_FALSE(s.holds(0, 4.0));
  }
  {
    Scene s;
    s.person_at(7.5, 0.6);
    EXPECT_FALSE(s.holds(0, 4.0, {}));  // the rule off
  }
}

TEST(KeepClear, PeopleTrustedToMakeWayDoNotOccupyThePassage) {
  Scene s;
  s.person_at(7.5, 0.6);
  s.person_at(8.5, -0.8);
  const auto only = [](std::size_t k) { return [k](std::size_t i) { return i == k; }; };
  EXPECT_TRUE(s.holds(0, 4.0, Scene::on(), only(0)));  // the other still occupies it
  EXPECT_FALSE(s.holds(0, 4.0, Scene::on(), [](std::size_t) { return true; }));
  EXPECT_TRUE(s.holds(0, 4.0, Scene::on(), [](std::size_t) { return false; }));
}

TEST(KeepClear, SomeoneAboutToWalkIntoThePassageOccupiesIt) {
  // With a 1 s horizon: a walker 1.5 m off the footprint's side (1.2 m edge to edge) heading
  // for it at 1 m/s is within the 1 m margin after 0.2 s; one walking away never is; one 2.5 m
  // off gets there only after 1.2 s. Without a horizon (the default) only where they are counts.
  Scene toward;
  toward.person_at(7.5, -1.935, 0.0, 1.0);
  EXPECT_TRUE(toward.holds(0, 4.0, Scene::on(1.0)));
  EXPECT_FALSE(toward.holds(0, 4.0));
  Scene away;
  away.person_at(7.5, -1.935, 0.0, -1.0);
  EXPECT_FALSE(away.holds(0, 4.0, Scene::on(1.0)));
  Scene later;
  later.person_at(7.5, -2.935, 0.0, 1.0);
  EXPECT_FALSE(later.holds(0, 4.0, Scene::on(1.0)));
}

}  // namespace
}  // namespace porca::testing
