// The scenario field tables: sound on their own (defaults inside ranges, bounds that name real
// fields), and the reader they drive rejects every out-of-range value of every numeric field with
// the table's own range, at the field's JSON path.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "sim/scenario_fields.h"
#include "core/text_format.h"
#include "sim_test_util.h"

namespace porca::testing {
namespace {

using nlohmann::json;

bool numeric(const core::FieldSpec& f) {
  return f.kind == core::FieldKind::kNumber || f.kind == core::FieldKind::kInteger;
}

TEST(FieldTable, EveryDefaultLiesInItsRangeAndEveryBoundNamesAnEarlierField) {
  for (const auto& [table, specs] : sim::scenario_field_specs()) {
    std::set<std::string> before;
    for (const auto& f : specs) {
      SCOPED_TRACE(table + "." + f.name);
      EXPECT_FALSE(f.meaning.empty() && f.kind == core::FieldKind::kValue) << "a structured field says what it is";
      for (const auto* b : {&f.range.lo, &f.range.hi}) {
        if (!b->field.empty()) {
          EXPECT_TRUE(before.count(b->field)) << "names '" << b->field << "'";
        }
      }
      if (f.kind == core::FieldKind::kInteger) {
        EXPECT_TRUE(std::isfinite(f.range.lo.value) && std::isfinite(f.range.hi.value));
      }
      if (numeric(f) && !f.required && f.default_from.empty()) {
        const auto x = parse_double(f.default_text);
        ASSERT_TRUE(x.has_value()) << f.default_text;
        if (f.range.lo.field.empty()) {
          EXPECT_TRUE(f.range.lo_open ? *x > f.range.lo.value : *x >= f.range.lo.value);
        }
        if (f.range.hi.field.empty()) {
          EXPECT_LE(*x, f.range.hi.value);
        }
      }
      if (f.kind == core::FieldKind::kChoice) {
        EXPECT_NE(std::find(f.choices.begin(), f.choices.end(), f.default_text), f.choices.end());
      }
      before.insert(f.name);
    }
  }
}

/// The JSON object of a table in the corridor scenario, created when absent.
json& object_at(json& j, const std::string& table) {
  if (table == "vehicle") return j["vehicle"];
  if (table == "simulation") return j["simulation"];
  if (table == "crowd") return j["crowd"];
  if (table == "crowd.params") return j["crowd"]["params"];
  if (table == "crowd.generators[]") return j["crowd"]["generators"][0];
  if (table == "crowd.pedestrians[]") return j["crowd"]["pedestrians"][0];
  throw std::logic_error(table);
}

std::string pointer(const std::string& table, const std::string& field) {
  std::string p = "/" + table;
  for (std::size_t i = p.find('.'); i != std::string::npos; i = p.find('.')) p[i] = '/';
  const auto brackets = p.find("[]");
  if (brackets != std::string::npos) p.replace(brackets, 2, "/0");
  return p + "/" + field;
}

TEST(FieldTable, EveryNumericFieldRejectsValuesBeyondItsRangeAtItsPath) {
  const json base = corridor_json(json::parse(R"({"pedestrians": [{"position": [8, 2], "intention": 1}],
    "generators": [{"region": [[3, -3], [12, 3]], "count": 5}]})"));
  ASSERT_NO_THROW(scenario_from(base));
  int checked = 0;
  for (const auto& [table, specs] : sim::scenario_field_specs()) {
    if (table == "scenario" || table == "world" || table == "vehicle.start" || table.rfind("recording", 0) == 0) continue;
    for (const auto& f : specs) {
      if (!numeric(f)) continue;
      const std::string where = pointer(table, f.name);
      SCOPED_TRACE(where);
      std::vector<double> bad;
      if (f.range.hi.field.empty()) bad.push_back(f.range.hi.value * 2 + 1);
      if (f.range.lo.field.empty()) bad.push_back(f.range.lo_open ? f.range.lo.value : f.range.lo.value - 1);
      if (f.kind == core::FieldKind::kInteger) bad.push_back(f.range.lo.value + 0.5);
      for (const double x : bad) {
        json j = base;
        object_at(j, table)[f.name] = x;
        try {
          scenario_from(j);
          ADD_FAILURE() << "accepted " << x;
        } catch (const InputError& e) {
          const std::string m = e.what();
          EXPECT_NE(m.find(where + ": value"), std::string::npos) << m;
          if (f.range.lo.field.empty() && f.range.hi.field.empty()) {  // else the message shows the bound's value
            EXPECT_NE(m.find(f.range_text()), std::string::npos) << m;
          }
        }
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 60);
}

TEST(FieldTable, AnAbsentFieldTakesItsDefaultClampedIntoItsRange) {
  json j = corridor_json(json::parse(R"({"pedestrians": [{"position": [8, 2], "intention": 1, "max_speed": 0.9}]})"));
  j["vehicle"]["length"] = 0.8;
  j["vehicle"]["max_speed"] = 0.5;
  const auto s = scenario_from(j);
  EXPECT_DOUBLE_EQ(s.vehicle.wheelbase, 0.8);        // default 1.0, at most length
  EXPECT_DOUBLE_EQ(s.vehicle.default_speed, 0.5);    // default 0.6, at most max_speed
  EXPECT_DOUBLE_EQ(s.crowd.pedestrians[0].pref_speed, 0.9);  // default 1.2, at most max_speed
  EXPECT_DOUBLE_EQ(s.vehicle.width, sim::VehicleSpec{}.width);
}

TEST(FieldTable, ARangeEndNamingAnotherFieldIsThatFieldsValue) {
  json j = corridor_json(json::parse(R"({"pedestrians": [{"position": [8, 2], "intention": 1}]})"));
  j["vehicle"]["length"] = 1.2;
  j["vehicle"]["wheelbase"] = 1.2;
  EXPECT_DOUBLE_EQ(scenario_from(j).vehicle.wheelbase, 1.2);
  j["vehicle"]["wheelbase"] = 1.21;
  try {
    scenario_from(j);
    FAIL() << "a wheelbase longer than the vehicle was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/vehicle/wheelbase: value 1.21 is not allowed; expected a number in (0, 1.2]"),
              std::string::npos)
        << e.what();
  }
}

TEST(FieldTable, UnknownKeysAreRejectedInEveryObjectTheTablesRead) {
  const json base = corridor_json(json::parse(R"({"pedestrians": [{"position": [8, 2], "intention": 1}],
    "generators": [{"region": [[3, -3], [12, 3]], "count": 5}]})"));
  for (const std::string table : {"vehicle", "simulation", "crowd", "crowd.params", "crowd.generators[]",
                                  "crowd.pedestrians[]"}) {
    SCOPED_TRACE(table);
    json j = base;
    object_at(j, table)["no_such_key"] = 1;
    try {
      scenario_from(j);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(pointer(table, "no_such_key") + ": unknown key"), std::string::npos)
          << e.what();
    }
  }
}

TEST(FieldTable, AShortTimeStepWithoutATimeLimitNamesTheSimulation) {
  json j = corridor_json(json::parse(R"({"pedestrians": [{"position": [8, 2], "intention": 1}]})"));
  j["simulation"] = json::parse(R"({"planner_period": 0.01, "substeps": 100})");
  try {
    scenario_from(j);
    FAIL() << "3.6 million steps were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/simulation: value"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the default time_limit"), std::string::npos) << e.what();
  }
}

TEST(FieldTable, ScenarioValueReadsVehicleAndSimulationFields) {
  const auto s = scenario_from(corridor_json(json::parse(R"({"pedestrians": [{"position": [8, 2], "intention": 1}]})")));
  EXPECT_DOUBLE_EQ(sim::scenario_value(s, "vehicle.max_speed"), s.vehicle.max_speed);
  EXPECT_DOUBLE_EQ(sim::scenario_value(s, "simulation.planner_period"), s.simulation.planner_period);
  EXPECT_THROW(sim::scenario_value(s, "vehicle.colour"), std::logic_error);
}

}  // namespace
}  // namespace porca::testing
