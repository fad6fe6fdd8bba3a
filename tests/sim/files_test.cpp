// Our file readers on their own: the strict JSON reader (types, ranges, unknown keys, paths in
// messages) and the crowd files of `porca crowd` (agents CSV, obstacles JSON, atomic writes).
#include <filesystem>
#include <functional>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sim/crowd_file.h"
#include "core/input_error.h"
#include "core/json_reader.h"

namespace porca::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(JsonReader, ValuesAreCheckedForTypeAndRangeWithTheirPath) {
  const json j = json::parse(R"({"a": {"n": 5, "s": "x", "p": [1, 2], "b": true}, "list": [1, 2.5]})");
  JsonValue root(j, "f.json", "");
  JsonValue a = root.at("a");
  EXPECT_EQ(a.integer_or("n", 0, 0, 10), 5);
  EXPECT_EQ(a.at("s").string(), "x");
  EXPECT_EQ(a.at("p").point(), models::Vec2(1, 2));
  EXPECT_TRUE(a.at("b").boolean());
  EXPECT_EQ(a.number_or("missing", 7.5, 0.0, 10.0), 7.5);
  a.finish();
  EXPECT_EQ(root.at("list")[1].number(0.0, 3.0), 2.5);
  root.finish();

  JsonValue r2(j, "f.json", "");
  const auto out_of_range = message_of([&] { r2.at("a").at("n").integer(0, 4); });
  EXPECT_NE(out_of_range.find("f.json"), std::string::npos) << out_of_range;
  EXPECT_NE(out_of_range.find("/a/n"), std::string::npos) << out_of_range;
  EXPECT_NE(out_of_range.find("5"), std::string::npos) << out_of_range;
  EXPECT_NE(out_of_range.find("[0, 4]"), std::string::npos) << out_of_range;
  EXPECT_NE(message_of([&] { r2.at("list")[1].integer(0, 9); }).find("/list/1"), std::string::npos);
  EXPECT_NE(message_of([&] { r2.at("a").at("s").number(); }).find("/a/s"), std::string::npos);
  EXPECT_NE(message_of([&] { r2.at("nope"); }).find("nope"), std::string::npos);
}

TEST(JsonReader, UnknownKeysAreErrorsNotIgnored) {
  const json j = json::parse(R"({"known": 1, "knwon": 2})");
  JsonValue root(j, "f.json", "");
  (void)root.at("known").number();
  const auto m = message_of([&] { root.finish(); });
  EXPECT_NE(m.find("knwon"), std::string::npos) << m;
}

TEST(JsonReader, TextThatIsNotJsonNamesLineAndColumn) {
  const auto m = message_of([] { parse_json_text("{\n  \"a\": [1,\n  2,, 3]\n}", "t.json"); });
  EXPECT_EQ(m.rfind("t.json:3:5:", 0), 0u) << m;  // FILE:LINE:COLUMN of the second comma
  EXPECT_EQ(parse_json_text("[1, 2]", "t.json"), json::parse("[1, 2]"));
}

struct TempFiles {
  // One directory per test and process: ctest runs tests in parallel, and two builds may run too.
  fs::path dir = fs::temp_directory_path() /
                 ("porca_files_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                  "_" + std::to_string(::getpid()));
  TempFiles() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TempFiles() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

TEST(CrowdFile, AgentsCsvInAnyColumnOrderWithOptionalPreferredVelocity) {
  const TempFiles t;
  const auto f = t.write("a.csv",
                         "goal_x,goal_y,id,x,y,vx,vy,radius,max_speed,pref_speed,pvx,pvy\n"
                         "5,0,7,1,2,0.5,0,0.3,1.5,1.2,0.4,-0.1\n");
  const auto agents = read_agents_csv(f);
  ASSERT_EQ(agents.size(), 1u);
  EXPECT_EQ(agents[0].id, 7);
  EXPECT_EQ(agents[0].agent.position, models::Vec2(1, 2));
  EXPECT_EQ(agents[0].goal, models::Vec2(5, 0));
  ASSERT_TRUE(agents[0].fixed_pref_velocity);
  EXPECT_EQ(*agents[0].fixed_pref_velocity, models::Vec2(0.4, -0.1));
}

TEST(CrowdFile, BadAgentsAndObstaclesNameFileLineAndField) {
  const TempFiles t;
  const std::string header = "id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed\n";
  const auto bad_number = t.write("b.csv", header + "1,0,0,0,0,0.3,1.5,5,0,1.2\n2,0,x,0,0,0.3,1.5,5,0,1.2\n");
  const auto m = message_of([&] { read_agents_csv(bad_number); });
  EXPECT_NE(m.find("b.csv:3"), std::string::npos) << m;
  EXPECT_NE(m.find("y"), std::string::npos) << m;
  const auto missing = t.write("c.csv", "id,x,y\n1,0,0\n");
  EXPECT_NE(message_of([&] { read_agents_csv(missing); }).find("c.csv"), std::string::npos);
  const auto clockwise = t.write("o.json", R"({"obstacles": [[[0,0],[0,1],[1,1],[1,0]]]})");
  const auto mo = message_of([&] { read_obstacles_json(clockwise); });
  EXPECT_NE(mo.find("o.json"), std::string::npos) << mo;
  EXPECT_NE(mo.find("/obstacles/0"), std::string::npos) << mo;
  const auto ok = t.write("p.json", R"({"obstacles": [[[0,0],[1,0],[1,1],[0,1]]]})");
  EXPECT_EQ(read_obstacles_json(ok).size(), 1u);
}

TEST(CrowdFile, OutputsAreAtomicAndNeverOverwrittenUnasked) {
  const TempFiles t;
  const std::string out = (t.dir / "sub" / "r.csv").string();
  prepare_output_file(out, false, "--out");  // creates the directory
  write_file_atomically(out, "one\n");
  EXPECT_THROW(prepare_output_file(out, false, "--out"), InputError);
  prepare_output_file(out, true, "--out");
  write_file_atomically(out, "two\n");
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "two\n");
  for (const auto& e : fs::directory_iterator(t.dir / "sub")) EXPECT_EQ(e.path().filename(), "r.csv");  // no temp left
  const std::string under_a_file = (fs::path(out) / "x.csv").string();
  EXPECT_THROW(prepare_output_file(under_a_file, false, "--out"), InputError);
}

}  // namespace
}  // namespace porca::testing
