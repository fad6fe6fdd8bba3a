// The docs' field tables and the scenario schema agree with the parameter tables, and the schema
// describes the files we ship (json_schema_check.h; imported scenarios: import_test.cpp).
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "bench/field_docs.h"
#include "core/input_error.h"
#include "sim/scenario.h"
#include "sim/scenario_fields.h"
#include "json_schema_check.h"

namespace porca::testing {
namespace {

using nlohmann::json;

std::string read_doc(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FieldDocs, TheCommittedDocsAreWhatTheTablesMake) {
  for (const auto& [doc, content] : bench::generated_docs(".")) {
    SCOPED_TRACE(doc);
    EXPECT_EQ(read_doc(doc), content) << "stale: run `porca docs` in the source tree";
  }
}

TEST(FieldDocs, EveryTableStandsInTheDocs) {
  const std::string docs = read_doc("docs/SCENARIOS.md") + read_doc("docs/PLANNERS.md") + read_doc("docs/MODELS.md") +
                           read_doc("docs/METRICS.md");
  for (const auto& [name, table] : bench::field_tables()) {
    EXPECT_NE(docs.find("<!-- fields: " + name + " -->\n"), std::string::npos) << name;
  }
}

TEST(FieldDocs, RefreshingReplacesWhatStandsBetweenTheMarks) {
  const std::string stale = "intro\n<!-- fields: simulation -->\n| old |\n<!-- end fields -->\nafter\n";
  const std::string fresh = bench::refresh_field_tables(stale, "x.md");
  EXPECT_EQ(fresh.find("| old |"), std::string::npos);
  EXPECT_NE(fresh.find("| `planner_period` | s | [0.01, 10] | 0.3333333333333333 |"), std::string::npos) << fresh;
  EXPECT_EQ(fresh.substr(0, 6), "intro\n");
  EXPECT_EQ(fresh.substr(fresh.size() - 6), "after\n");
  EXPECT_EQ(bench::refresh_field_tables(fresh, "x.md"), fresh);
  EXPECT_THROW(bench::refresh_field_tables("<!-- fields: nonsense -->\n<!-- end fields -->\n", "x.md"), InputError);
  EXPECT_THROW(bench::refresh_field_tables("<!-- fields: vehicle -->\n| no end |\n", "x.md"), InputError);
}

TEST(FieldDocs, TheSchemaAcceptsEveryShippedScenario) {
  for (const auto& f : sim::shipped_scenarios()) {
    SCOPED_TRACE(f);
    const json j = json::parse(read_doc(f));
    ASSERT_NO_THROW(sim::parse_scenario(j, f, "x"));
    const auto errors = schema_errors(j);
    EXPECT_TRUE(errors.empty()) << errors.front();
  }
}

TEST(FieldDocs, TheSchemaRejectsWhatTheReaderRejects) {
  const json good = json::parse(read_doc(sim::shipped_scenarios().front()));
  ASSERT_TRUE(schema_errors(good).empty());
  for (const auto& [pointer, value] : std::vector<std::pair<std::string, json>>{
           {"/vehicle/length", 25.0},
           {"/vehicle/colour", "red"},
           {"/crowd/model", "magnets"},
           {"/crowd/params/max_neighbors", 2.5},
           {"/simulation/substeps", 0},
           {"/world/bounds", json::array({1, 2})},
           {"/path", "drive"},
       }) {
    SCOPED_TRACE(pointer);
    json bad = good;
    bad[json::json_pointer(pointer)] = value;
    EXPECT_THROW(sim::parse_scenario(bad, "bad.json", "bad"), InputError);
    EXPECT_FALSE(schema_errors(bad).empty());
  }
}

}  // namespace
}  // namespace porca::testing
