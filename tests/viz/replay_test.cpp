// The replay page's data: positions survive the integer encoding, events follow the trace, a
// pedestrian who leaves and returns gets two tracks, and nothing in a name can end the script.
#include "viz/replay.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace porca::testing {
namespace {

using nlohmann::json;

json step(double t, double vx, const json& pedestrians, const json& contacts = json::array(),
          const json& collisions = json::array()) {
  return {{"t", t},
          {"vehicle", {{"x", vx}, {"y", 0.0}, {"heading", 0.0}, {"speed", 1.0}, {"steering", 0.0}, {"action", "MAINTAIN"}}},
          {"pedestrians", pedestrians},
          {"collisions", collisions},
          {"contacts", contacts},
          {"clearance", 1.25}};
}

json small_trace(const std::string& scenario = "corridor") {
  json steps = json::array();
  steps.push_back(step(0.0, 0.0, json::array({json::array({0, 1.234, -2.0, 0.5, 0.0, 0, 1}),
                                              json::array({1, 5.0, 1.0, -1.0, 0.0, "stop", 1})})));
  steps.push_back(step(1.0 / 3, 0.333, json::array({json::array({0, 1.4013, -2.0, 0.5, 0.0, 1, 1})}), json::array({0}),
                       json::array({0})));
  steps.push_back(step(2.0 / 3, 0.667, json::array({json::array({0, 1.5679, -2.0, 0.5, 0.0, 1, 1}),
                                                    json::array({1, 4.6, 1.0, -1.0, 0.0, "stop", 1})}),
                       json::array({1})));
  steps[2]["decision"] = {{"bounds", json::array({json::array({0, -3.0, -1.0}), json::array({1, -2.0, -0.5}),
                                                  json::array({2, -4.0, -2.0})})},
                          {"beliefs", json::array({json::array({0, json::array({0.7, 0.2, 0.1})})})}};
  return {{"format", "porca-trace/1"},
          {"scenario", scenario},
          {"planner", "pomdp-porca"},
          {"seed", 3},
          {"dt", 1.0 / 3},
          {"map", {{"bounds", {{-5, -5}, {10, 5}}},
                   {"obstacles", json::array({json::array({{1, 1}, {2, 1}, {2, 2}})})},
                   {"goals", {{-5, 0}, {10, 0}}},
                   {"vehicle", {{"length", 1.54}, {"width", 0.87}, {"wheelbase", 1.0}, {"max_speed", 1.0},
                                {"goal", {8, 0}}, {"goal_tolerance", 0.5}}}}},
          {"collision_speed", 0.05},
          {"pedestrian_radii", {{0, 0.3}, {1, 0.25}}},
          {"path", {{0, 0}, {8, 0}}},
          {"steps", steps},
          {"result", {{"reached_goal", false}, {"collided", true}}}};
}

json page_data(const std::string& page) {
  const std::string marker = "const DATA = ";
  const auto at = page.find(marker);
  EXPECT_NE(at, std::string::npos);
  const auto end = page.find(";\n", at);
  return json::parse(page.substr(at + marker.size(), end - at - marker.size()));
}

TEST(Replay, PositionsSurviveTheEncodingToHalfACentimetre) {
  const auto data = page_data(viz::replay_html({{small_trace(), "t.json"}}));
  const auto& run = data.at("runs").at(0);
  ASSERT_EQ(run["t"], json({0, 333, 667}));
  EXPECT_EQ(run["vehicle"]["x"], json({0, 333, 667}));
  const auto& tracks = run["tracks"];
  const json* zero = nullptr;
  int ones = 0;
  for (const auto& tr : tracks) {
    if (tr["id"] == 0) zero = &tr;
    if (tr["id"] == 1) ++ones;
  }
  ASSERT_NE(zero, nullptr);
  const double want[] = {1.234, 1.4013, 1.5679};
  double x = 0;
  for (int k = 0; k < 3; ++k) {
    x += (*zero)["x"][k].get<double>() / 100.0;
    EXPECT_NEAR(x, want[k], 0.005) << k;
  }
  EXPECT_EQ((*zero)["r"], 300);
  EXPECT_EQ((*zero)["intention"], json({{0, 0}, {1, 1}}));  // goal 0, then goal 1 from step 1
  EXPECT_EQ(ones, 2);  // pedestrian 1 is missing at step 1: two tracks
}

TEST(Replay, EventsAndDecisionsFollowTheTrace) {
  const auto run = page_data(viz::replay_html({{small_trace(), "t.json"}}))["runs"][0];
  EXPECT_EQ(run["events"], json({{{"step", 1}, {"kind", "collision"}, {"id", 0}},
                                 {{"step", 2}, {"kind", "contact"}, {"id", 1}}}));
  ASSERT_EQ(run["decisions"].size(), 1u);
  EXPECT_EQ(run["decisions"][0][0], 2);
  EXPECT_EQ(run["decisions"][0][2][0][1], json({0.7, 0.2, 0.1}));
  EXPECT_EQ(run["clearance"], json({1250, 1250, 1250}));
  EXPECT_EQ(run["outcome"], "collided");
}

TEST(Replay, TwoTracesAndNoMarkupFromNames) {
  const std::string page =
      viz::replay_html({{small_trace("</script><script>alert(1)</script>"), "a.json"}, {small_trace(), "b.json"}});
  EXPECT_EQ(page.find("<script>alert"), std::string::npos);
  EXPECT_EQ(page.find("/*PORCA_REPLAY_DATA*/"), std::string::npos);
  const auto data = page_data(page);
  EXPECT_EQ(data["runs"].size(), 2u);
  EXPECT_NE(data["runs"][0]["title"].get<std::string>().find("</script>"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);  // nothing fetched from elsewhere
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

TEST(Replay, ATraceOfTheWrongShapeNamesTheStepAndField) {
  auto t = small_trace();
  t["steps"][1]["pedestrians"][0][1] = "x";
  try {
    (void)viz::replay_html({{t, "bad.json"}});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.json: steps[1].pedestrians[].x: expected a number, got string");
  }
  EXPECT_THROW(viz::replay_html({}), InputError);
  EXPECT_THROW(viz::replay_html({{small_trace(), "a"}, {small_trace(), "b"}, {small_trace(), "c"}}), InputError);
}

}  // namespace
}  // namespace porca::testing
