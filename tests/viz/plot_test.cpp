// porca plot's charts: one SVG per metric, a bar per row, and errors for summaries of the wrong shape.
#include "viz/plot.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace porca::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json metric(double v, double lo, double hi) { return {{"value", v}, {"ci95", {lo, hi}}}; }

json summary() {
  json rows = json::array();
  double success = 0.2;
  for (const char* planner : {"a", "b", "c"}) {
    rows.push_back({{"scenario", "s"},
                    {"planner", planner},
                    {"success_rate", metric(success, success - 0.1, success + 0.1)},
                    {"collision_rate", metric(0.1, 0.05, 0.2)},
                    {"travel_time_s", metric(20, 18, 22)},
                    {"accel_decel", metric(30, 25, 35)}});
    success *= 2;  // 0.2, 0.4, 0.8: bars of heights 1 : 2 : 4
  }
  return {{"rows", rows}};
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct PlotOut {
  fs::path dir = fs::temp_directory_path() / ("porca_plot_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                               "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  ~PlotOut() { fs::remove_all(dir); }
};

TEST(Plot, OneChartPerMetricWithABarPerRow) {
  PlotOut out;
  viz::plot_summary(summary(), out.dir.string(), "summary.json");
  for (const char* m : {"success_rate", "collision_rate", "travel_time_s", "accel_decel"}) {
    const auto svg = read(out.dir / (std::string(m) + ".svg"));
    ASSERT_FALSE(svg.empty()) << m;
    EXPECT_EQ(svg.rfind("<svg", 0), 0u) << m;
    for (const char* planner : {">a<", ">b<", ">c<"}) EXPECT_NE(svg.find(planner), std::string::npos) << m;
  }
  // The success bars: heights in proportion to the values.
  const auto svg = read(out.dir / "success_rate.svg");
  // (No std::regex: GCC 12 under ASan warns inside <regex> with -Wmaybe-uninitialized.)
  std::vector<double> heights;
  for (std::size_t at = svg.find("<rect x="); at != std::string::npos; at = svg.find("<rect x=", at + 1)) {
    const std::size_t end = svg.find("/>", at);
    const std::string rect = svg.substr(at, end - at);
    const std::size_t h = rect.find(" height=\"");
    if (h == std::string::npos || rect.find(" fill=\"#") == std::string::npos) continue;
    heights.push_back(std::stod(rect.substr(h + 9)));
  }
  ASSERT_GE(heights.size(), 3u);
  EXPECT_NEAR(heights[1] / heights[0], 2.0, 0.01);
  EXPECT_NEAR(heights[2] / heights[0], 4.0, 0.01);
}

TEST(Plot, SummariesOfTheWrongShapeAreInputErrors) {
  PlotOut out;
  EXPECT_THROW(viz::plot_summary(json{{"rows", 3}}, out.dir.string(), "summary.json"), InputError);
  EXPECT_THROW(viz::plot_summary(json::array({1, 2}), out.dir.string(), "summary.json"), InputError);
  auto bad = summary();
  bad["rows"][1]["success_rate"]["value"] = "x";
  EXPECT_THROW(viz::plot_summary(bad, out.dir.string(), "summary.json"), InputError);
}

}  // namespace
}  // namespace porca::testing
