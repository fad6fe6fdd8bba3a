// `porca crowd`: the file interface, the reference agreement through it, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace porca::testing {
namespace {

const char* kHeader = "id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed\n";

TEST(CrowdCli, ReproducesTheReferenceSampleThroughTheFiles) {
  const TempDir dir;
  const std::string agents = dir.write("a.csv", std::string(kHeader) +
                                                    "0,-5,0,0,0,0.3,1.2,5,0,1.2\n"
                                                    "1,5,0.1,0,0,0.3,1.2,-5,0.1,1.2\n");
  const CommandResult r = run_porca("crowd --agents " + agents +
                                    " --model orca --dt 0.1 --time-horizon 3 "
                                    "--time-horizon-obst 3 --neighbor-dist 10 --max-neighbors 10 "
                                    "--steps 200 --out " + dir.file("t.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  // The reference's columns are step,agent,x,y,vx,vy and ours step,id,x,y,vx,vy; the numbers
  // must be the same, row for row.
  std::istringstream ours(read_text(dir.file("t.csv")));
  std::istringstream ref(read_text(std::string(PORCA_TEST_DATA) +
                                   "/orca-reference/headon2_offset_double.csv"));
  std::string a, b;
  std::getline(ours, a);
  std::getline(ref, b);
  EXPECT_EQ(a, "step,id,x,y,vx,vy");
  int rows = 0;
  while (std::getline(ref, b)) {
    ASSERT_TRUE(std::getline(ours, a));
    std::replace(a.begin(), a.end(), ',', ' ');
    std::replace(b.begin(), b.end(), ',', ' ');
    std::istringstream sa(a), sb(b);
    for (int field = 0; field < 6; ++field) {
      double x = 0, y = 0;
      sa >> x;
      sb >> y;
      ASSERT_NEAR(x, y, 1e-12) << "row " << rows << " field " << field;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 402);
}

TEST(CrowdCli, FixedPreferredVelocityAndColumnOrder) {
  const TempDir dir;
  const std::string agents =
      dir.write("a.csv", "pvy,pvx,id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed\n"
                         "0.5,0,7,0,0,0,0,0.3,2,100,0,1.2\n");
  const CommandResult r = run_porca("crowd --agents " + agents +
                                    " --model pref-vel --steps 2 --out " + dir.file("t.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(dir.file("t.csv")),
            "step,id,x,y,vx,vy\n0,7,0,0,0,0\n1,7,0,0.05,0,0.5\n2,7,0,0.1,0,0.5\n");
}

TEST(CrowdCli, EveryModelRuns) {
  const TempDir dir;
  const std::string agents = dir.write("a.csv", std::string(kHeader) +
                                                    "0,-5,0,1,0,0.3,1.5,5,0,1.2\n"
                                                    "1,5,0.2,-1,0,0.3,1.5,-5,0,1.2\n");
  const std::string obstacles =
      dir.write("o.json", R"({"obstacles": [[[0,3],[1,3],[1,4],[0,4]]]})");
  for (const char* model : {"orca", "porca", "const-vel", "pref-vel"}) {
    const CommandResult r = run_porca("crowd --agents " + agents + " --obstacles " + obstacles +
                                      " --model " + model + " --steps 5 --out " +
                                      dir.file(std::string(model) + ".csv"));
    EXPECT_EQ(r.status, 0) << model << ": " << r.err;
  }
}

struct BadInput {
  const char* name;
  std::string agents;     // The agents file's content.
  std::string obstacles;  // The obstacles file's content, or empty for none.
  std::string expect;     // A piece of the one-line message.
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class CrowdCliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CrowdCliBadInput, OneLineExitTwoNoOutput) {
  const BadInput& c = GetParam();
  const TempDir dir;
  const std::string agents = dir.write("a.csv", c.agents);
  std::string args = "crowd --agents " + agents + " --out " + dir.file("t.csv");
  if (!c.obstacles.empty()) args += " --obstacles " + dir.write("o.json", c.obstacles);
  const CommandResult r = run_porca(args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("t.csv")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("t.csv.tmp")));
}

const std::string kGood = "1,0,0,0,0,0.3,1.5,5,0,1.2\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, CrowdCliBadInput,
    ::testing::Values(
        BadInput{"MissingColumn", "id,x,y,vx,vy,radius,max_speed,goal_x,goal_y\n1,0,0,0,0,0.3,1.5,5,0\n", "", "missing column 'pref_speed'"},
        BadInput{"NotANumber", std::string(kHeader) + "1,0,abc,0,0,0.3,1.5,5,0,1.2\n", "", ":2: field 'y': 'abc'"},
        BadInput{"NaN", std::string(kHeader) + "1,0,0,nan,0,0.3,1.5,5,0,1.2\n", "", "field 'vx'"},
        BadInput{"Inf", std::string(kHeader) + kGood + "2,0,0,0,inf,0.3,1.5,5,0,1.2\n", "", ":3: field 'vy'"},
        BadInput{"NegativeRadius", std::string(kHeader) + "1,0,0,0,0,-0.3,1.5,5,0,1.2\n", "", "field 'radius'"},
        BadInput{"NegativeSpeed", std::string(kHeader) + "1,0,0,0,0,0.3,-1.5,5,0,1.2\n", "", "field 'max_speed'"},
        BadInput{"NegativePrefSpeed", std::string(kHeader) + "1,0,0,0,0,0.3,1.5,5,0,-1\n", "", "field 'pref_speed'"},
        BadInput{"EmptyFile", "", "", "empty file"},
        BadInput{"HeaderOnly", kHeader, "", "no agents"},
        BadInput{"DuplicateId", std::string(kHeader) + kGood + kGood, "", "duplicate id"},
        BadInput{"ShortRow", std::string(kHeader) + "1,0,0,0,0,0.3,1.5,5,0\n", "", ":2: expected 10 fields"},
        BadInput{"UnknownColumn", "id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed,foo\n", "", "unknown column 'foo'"},
        BadInput{"PvxWithoutPvy", "id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed,pvx\n", "", "pvy"},
        BadInput{"PolygonTwoVertices", std::string(kHeader) + kGood, R"({"obstacles": [[[0,0],[1,0]]]})", "/obstacles/0: polygon has 2 vertices"},
        BadInput{"PolygonClockwise", std::string(kHeader) + kGood, R"({"obstacles": [[[0,0],[0,1],[1,1],[1,0]]]})", "clockwise"},
        BadInput{"ObstaclesNotJson", std::string(kHeader) + kGood, "{oops", "1:2: not valid JSON"},
        BadInput{"ObstacleVertexNotPair", std::string(kHeader) + kGood, R"({"obstacles": [[[0,0],[1,0],[1]]]})", "/obstacles/0/2"}),
    [](const ::testing::TestParamInfo<BadInput>& p) { return std::string(p.param.name); });

TEST(CrowdCli, MissingAgentsFile) {
  const TempDir dir;
  const CommandResult r =
      run_porca("crowd --agents " + dir.file("nope.csv") + " --out " + dir.file("t.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nope.csv"), std::string::npos);
}

TEST(CrowdCli, BadFlags) {
  const TempDir dir;
  const std::string agents = dir.write("a.csv", std::string(kHeader) + kGood);
  for (const std::string flags : {"--dt -1", "--dt abc", "--model rvo", "--max-neighbors -2",
                                  "--steps 1 --bogus"}) {
    const CommandResult r =
        run_porca("crowd --agents " + agents + " " + flags + " --out " + dir.file("t.csv"));
    EXPECT_EQ(r.status, 2) << flags << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("t.csv"))) << flags;
  }
}

TEST(CrowdBench, PrintsOneJsonLine) {
  const CommandResult r = run_porca("crowd-bench --model porca --n 50 --steps 5 --repeats 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["agents"], 50);
  EXPECT_EQ(j["steps"], 5);
  EXPECT_EQ(j["model"], "porca");
  EXPECT_GE(j["threads"].get<int>(), 1);
  EXPECT_GT(j["ns_per_agent_step"].get<double>(), 0.0);
  EXPECT_GT(j["wall_s"].get<double>(), 0.0);
}

}  // namespace
}  // namespace porca::testing
