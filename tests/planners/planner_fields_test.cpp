// The planner parameter tables: every parameter of every planner is read through its entry, its
// range is the one `--param` enforces, its default is what the planner runs with, and the
// bounds that name scenario fields follow the scenario.
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "planners/const_speed.h"
#include "planners/pomdp/pomdp_planner.h"
#include "planners/reactive.h"
#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "core/input_error.h"
#include "sim/scenario.h"
#include "core/text_format.h"

namespace porca::testing {
namespace {

sim::Scenario corridor() {
  return sim::parse_scenario(nlohmann::json::parse(R"({
    "world": {"bounds": [[-4, -8], [21, 8]]}, "goals": [[-3, 0], [20, 5]],
    "vehicle": {"start": {"position": [0, 0]}, "goal": [16, 0], "max_speed": 0.8, "default_speed": 0.5},
    "path": {"waypoints": [[0, 0], [16, 0]]},
    "crowd": {"pedestrians": [{"position": [8, 2], "intention": 1}]}})"),
                             "corridor.json", "corridor");
}

bool numeric(const core::FieldSpec& f) {
  return f.kind == core::FieldKind::kNumber || f.kind == core::FieldKind::kInteger;
}

std::string error_of(const planners::ScenarioContext& context, const std::string& planner, const std::string& item) {
  planners::PlannerParams p;
  p.add(item);
  try {
    planners::make_planner(planner, context, p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerFields, EveryNumericParameterRejectsValuesBeyondItsRange) {
  const auto sc = corridor();
  const planners::ScenarioContext context(sim::compile(sc));
  int checked = 0;
  for (const planners::PlannerSpec* spec : planners::planner_specs()) {
    const auto& info = *spec;
    for (const auto& f : info.params) {
      if (!numeric(f)) continue;
      const std::string key = info.name + "." + f.name;
      SCOPED_TRACE(key);
      std::vector<double> bad;
      if (f.range.hi.field.empty()) bad.push_back(f.range.hi.value * 2 + 1);
      if (f.range.lo.field.empty()) bad.push_back(f.range.lo_open ? f.range.lo.value : f.range.lo.value - 1);
      for (const double x : bad) {
        const std::string item = key + "=" + format_double(x);
        const std::string m = error_of(context, info.name, item);
        EXPECT_EQ(m.rfind("--param " + item + ": expected a", 0), 0u) << m;
        ++checked;
      }
      // The default itself is accepted when given explicitly (it lies in the range).
      if (f.default_from.empty() && f.default_text != "inf") {
        EXPECT_EQ(error_of(context, info.name, key + "=" + f.default_text), "");
      }
    }
  }
  EXPECT_GE(checked, 50);
}

TEST(PlannerFields, BoundsAndDefaultsNamingScenarioFieldsFollowTheScenario) {
  const auto sc = corridor();
  const auto speed = planners::read_planner_params(planners::const_speed_fields(), "const-speed", {}, planners::resolver(sc));
  EXPECT_DOUBLE_EQ(speed.speed, 0.5);  // vehicle.default_speed
  const planners::ScenarioContext context(sim::compile(sc));
  EXPECT_EQ(error_of(context, "const-speed", "const-speed.speed=0.8"), "");
  EXPECT_EQ(error_of(context, "const-speed", "const-speed.speed=0.81"),
            "--param const-speed.speed=0.81: expected a number in (0, 0.8]");
}

TEST(PlannerFields, AFieldBoundedByAnEarlierOneIsCheckedAndClampedAgainstIt) {
  planners::PlannerParams p;
  p.add("reactive.d_near=5");
  const auto r = planners::read_planner_params(planners::reactive_fields(), "reactive", p, {});
  EXPECT_DOUBLE_EQ(r.d_far, 5.0);  // default 4, at least d_near
  p.add("reactive.d_far=4.5");
  EXPECT_THROW(planners::read_planner_params(planners::reactive_fields(), "reactive", p, {}), InputError);
}

TEST(PlannerFields, ThePomdpPlannersDifferOnlyInTheirModel) {
  const auto& porca = planners::pomdp_fields("pomdp-porca");
  const auto& pref_vel = planners::pomdp_fields("pomdp-pref-vel");
  EXPECT_EQ(porca.defaults().motion_model, "porca");
  EXPECT_EQ(pref_vel.defaults().motion_model, "pref-vel");
  ASSERT_EQ(porca.fields().size(), pref_vel.fields().size());
  for (std::size_t i = 0; i < porca.fields().size(); ++i) {
    const auto& a = porca.fields()[i].spec;
    const auto& b = pref_vel.fields()[i].spec;
    EXPECT_EQ(a.name, b.name);
    if (a.name != "motion_model") {
      EXPECT_EQ(a.default_text, b.default_text) << a.name;
    }
  }
}

TEST(PlannerFields, InfinityIsAllowedWhereTheTableSaysSo) {
  planners::PlannerParams p;
  p.add("pomdp-porca.rollout_model_range=inf");
  const auto c = planners::read_planner_params(planners::pomdp_fields("pomdp-porca"), "pomdp-porca", p, {});
  EXPECT_TRUE(std::isinf(c.pomdp.rollout_model_range));
  EXPECT_TRUE(std::isinf(planners::pomdp_fields("pomdp-porca").defaults().pomdp.rollout_model_range));
  planners::PlannerParams zero, negative;
  zero.add("pomdp-porca.rollout_model_range=0");
  EXPECT_EQ(planners::read_planner_params(planners::pomdp_fields("pomdp-porca"), "pomdp-porca", zero, {}).pomdp.rollout_model_range,
            0.0);
  negative.add("pomdp-porca.rollout_model_range=-0.1");
  EXPECT_THROW(planners::read_planner_params(planners::pomdp_fields("pomdp-porca"), "pomdp-porca", negative, {}), InputError);
  planners::PlannerParams q;
  q.add("reactive.d_near=inf");
  EXPECT_THROW(planners::read_planner_params(planners::reactive_fields(), "reactive", q, {}), InputError);
}

TEST(PlannerFields, TheOrderOfTheFlagsNeverChangesTheVerdict) {
  // One reader, in table order: d_far's bound is d_near whichever flag came first.
  const auto sc = corridor();
  const planners::ScenarioContext context(sim::compile(sc));
  for (const auto& [first, second] : {std::pair{"reactive.d_near=5", "reactive.d_far=4.5"},
                                      std::pair{"reactive.d_far=4.5", "reactive.d_near=5"}}) {
    planners::PlannerParams p;
    p.add(first);
    p.add(second);
    try {
      planners::configure_planner("reactive", context, p);
      ADD_FAILURE() << "accepted d_far < d_near";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "--param reactive.d_far=4.5: expected a number in [5, 50]");
    }
  }
  planners::PlannerParams ok;
  ok.add("reactive.d_far=6");
  ok.add("reactive.d_near=5");
  EXPECT_EQ(planners::configure_planner("reactive", context, ok).number("d_far"), 6.0);
}

TEST(PlannerFields, ChoicesAreCheckedAgainstTheirList) {
  const auto sc = corridor();
  const planners::ScenarioContext context(sim::compile(sc));
  EXPECT_EQ(error_of(context, "pomdp-porca", "pomdp-porca.belief_likelihood=exact"),
            "--param pomdp-porca.belief_likelihood=exact: expected one of pref-vel | model");
  planners::PlannerParams p;
  p.add("pomdp-porca.rollout_policy=stop-short");
  EXPECT_EQ(planners::read_planner_params(planners::pomdp_fields("pomdp-porca"), "pomdp-porca", p, {}).pomdp.rollout_policy,
            planners::DrivingPomdpParams::RolloutPolicy::kStopShort);
}

}  // namespace
}  // namespace porca::testing
