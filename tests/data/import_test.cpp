// porca import on a synthetic recorded clip: replayed people are exactly where the recording puts
// them at every step, the scenario runs with every planner and renders with the human's drive, and
// clips that cannot be a scenario are refused naming the file, the row or the flag.
#include "data/import.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "viz/render.h"
#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "core/input_error.h"
#include "sim/recorded_track.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "json_schema_check.h"

namespace porca::testing {
namespace {

namespace fs = std::filesystem;
constexpr double kFps = 29.97;  // CITR's frame rate (the file name has no "dut" in it)

struct Row {
  long long frame;
  double x, y;
};

/// A clip directory: pedestrians (id -> rows) and, unless empty, vehicles.
struct ClipFiles {
  fs::path dir;
  std::map<long long, std::vector<Row>> people;
  explicit ClipFiles(const std::string& name)
      : dir(fs::temp_directory_path() / ("porca_import_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~ClipFiles() { fs::remove_all(dir); }
  std::string ped_file() const { return (dir / "clip_traj_ped_filtered.csv").string(); }
  std::string veh_file() const { return (dir / "clip_traj_veh_filtered.csv").string(); }

  void write_people(const std::string& extra_row = "") {
    std::ofstream out(ped_file());
    out.precision(17);
    out << "id,frame,label,x_est,y_est,vx_est,vy_est\n";
    for (const auto& [id, rows] : people) {
      for (const auto& r : rows) out << id << "," << r.frame << ",ped," << r.x << "," << r.y << ",0.1,0.2\n";
    }
    out << extra_row;
  }
  /// Vehicle 1 drives +x at `speed` for 10 s; vehicle 2 stands at (5, 8).
  void write_vehicles(double speed) {
    std::ofstream out(veh_file());
    out.precision(17);
    out << "id,frame,label,x_est,y_est,psi_est,vel_est\n";
    for (long long f = 0; f <= 300; ++f) out << "1," << f << ",veh," << speed * f / kFps << ",0,0," << speed << "\n";
    for (long long f = 0; f <= 300; ++f) out << "2," << f << ",veh,5,8,0,0\n";
  }
};

ClipFiles standard_clip(const std::string& name) {
  ClipFiles c(name);
  for (long long f = 30; f <= 240; ++f) c.people[1].push_back({f, 8.0 + 0.3 * std::sin(f / 20.0), -6.0 + 12.0 * (f - 30) / 210.0});
  for (long long f = 0; f <= 300; ++f) c.people[2].push_back({f, 15.0 - 0.05 * f, 4.0 + 0.2 * std::cos(f / 7.0)});
  for (long long f = 100; f <= 120; ++f) c.people[3].push_back({f, 9.0, 4.0 + 0.04 * (f - 100)});
  c.write_people();
  c.write_vehicles(1.5);
  return c;
}

data::ImportConfig config(const ClipFiles& c, const std::string& crowd) {
  data::ImportConfig cfg;
  cfg.data = c.ped_file();
  cfg.format = "vci";
  cfg.crowd = crowd;
  return cfg;
}

/// The recording at time t (s since the clip's first frame), linear between rows.
std::optional<models::Vec2> recorded(const std::vector<Row>& rows, double t) {
  const auto time = [](const Row& r) { return static_cast<double>(r.frame) / kFps; };
  if (t < time(rows.front()) - 1e-9 || t > time(rows.back()) + 1e-9) return std::nullopt;
  std::size_t k = 0;
  while (k + 2 < rows.size() && time(rows[k + 1]) <= t) ++k;
  const double s = std::clamp((t - time(rows[k])) / (time(rows[k + 1]) - time(rows[k])), 0.0, 1.0);
  return models::Vec2(rows[k].x + s * (rows[k + 1].x - rows[k].x), rows[k].y + s * (rows[k + 1].y - rows[k].y));
}

TEST(Import, ReplayedPeopleAreWhereTheRecordingSaysAtEveryStep) {
  const ClipFiles c = standard_clip("replay");
  const auto imported = data::import_scenario(config(c, "replay"));
  const sim::Scenario s = sim::parse_scenario(imported, "imported", "clip");
  ASSERT_EQ(s.crowd.pedestrians.size(), 3u);
  ASSERT_TRUE(s.recording);
  const planners::ScenarioContext context(sim::compile(s));
  auto planner = planners::make_planner("const-speed", context, {});
  long long checked = 0, absent = 0;
  sim::TrialOptions options;
  options.on_step = [&](const sim::World& w) {
    for (const auto& p : w.pedestrians()) {
      const auto& rows = c.people.at(p.id + 1);  // people in id order, none dropped
      const auto expected = recorded(rows, w.time());
      ASSERT_EQ(p.present, expected.has_value()) << "person " << p.id << " at " << w.time();
      if (!expected) {
        ++absent;
        continue;
      }
      ASSERT_LE((p.agent.position - *expected).norm(), 1e-9) << "person " << p.id << " at " << w.time();
      ++checked;
    }
  };
  const auto r = sim::run_trial(sim::compile(s), *planner, context.initial_path(), 3, options);
  EXPECT_GT(checked, 100);
  EXPECT_GT(absent, 10);  // person 1 enters at 1 s, person 3 only lives 0.7 s
  ASSERT_TRUE(r.human_travel_time_s);
  // The human drove 15 m at 1.5 m/s and arrived within the 1 m tolerance of the end at 9.33 s.
  EXPECT_NEAR(*r.human_travel_time_s, 9.0 + 1.0 / 3.0, 0.05);
}

TEST(Import, ImportedScenariosMatchTheScenarioSchema) {
  auto c = standard_clip("schema");
  for (const std::string crowd : {"replay", "reactive"}) {
    SCOPED_TRACE(crowd);
    const auto errors = schema_errors(data::import_scenario(config(c, crowd)));
    EXPECT_TRUE(errors.empty()) << errors.front();
  }
}

TEST(Import, AClipRunsWithEveryPlannerAndRendersTheHumanDrive) {
  const ClipFiles c = standard_clip("planners");
  for (const std::string crowd : {"replay", "reactive"}) {
    const auto imported = data::import_scenario(config(c, crowd));
    const sim::Scenario s = sim::parse_scenario(imported, "imported", "clip");
    EXPECT_EQ(s.obstacles.size(), 1u);  // the parked vehicle
    for (const auto& name : planners::planner_names()) {
      std::string trace;
      const auto r = planners::run_named_trial(sim::compile(s), name, {}, 5, &trace);
      EXPECT_GT(r.decisions, 0) << crowd << " " << name;
      EXPECT_TRUE(r.reached_goal) << crowd << " " << name;
      const auto svg = viz::render_trace_svg(nlohmann::json::parse(trace), {}, nullptr, "trace");
      EXPECT_NE(svg.find("#2ca02c"), std::string::npos) << "the recorded drive is drawn";
    }
  }
}

TEST(Import, ReactivePeopleStartFromTheirRecordedStatesAndWalkToTheirRecordedEnds) {
  const ClipFiles c = standard_clip("reactive");
  auto cfg = config(c, "reactive");
  cfg.model = "social-force";
  const sim::Scenario s = sim::parse_scenario(data::import_scenario(cfg), "imported", "clip");
  EXPECT_EQ(s.crowd.model, "social-force");
  ASSERT_EQ(s.crowd.pedestrians.size(), 3u);
  const auto& p1 = s.crowd.pedestrians[0];
  EXPECT_NEAR(p1.appear_s, 30.0 / kFps, 1e-9);
  EXPECT_NEAR(p1.position.y(), -6.0, 1e-12);
  ASSERT_TRUE(p1.goal);
  EXPECT_NEAR(p1.goal->y(), 6.0, 1e-12);
  // The belief's goals are the exits, not anyone's own end point: people 1 and 3 end 1.7 m apart
  // and share one exit.
  EXPECT_EQ(s.goals.size(), 2u);
}

void expect_refused(const data::ImportConfig& cfg, const std::string& needle) {
  try {
    (void)data::import_scenario(cfg);
    ADD_FAILURE() << "accepted; expected an error naming " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Import, TheHumanDriversComfortIsMeasuredFromTheRecordedDrive) {
  // The recorded drive holds 1.5 m/s throughout: no acceleration, no jerk.
  const ClipFiles c = standard_clip("human");
  const sim::Scenario s = sim::parse_scenario(data::import_scenario(config(c, "replay")), "imported", "clip");
  const planners::ScenarioContext context(sim::compile(s));
  auto planner = planners::make_planner("const-speed", context, {});
  const auto r = sim::run_trial(sim::compile(s), *planner, context.initial_path(), 3);
  std::optional<double> accel, jerk;
  for (const auto& [name, value] : r.measures) {
    if (name == "human_accel_rms") accel = value;
    if (name == "human_jerk_rms") jerk = value;
  }
  ASSERT_TRUE(accel && jerk);
  EXPECT_NEAR(*accel, 0.0, 1e-9);
  EXPECT_NEAR(*jerk, 0.0, 1e-9);
  const auto j = r.to_json();
  ASSERT_TRUE(r.reached_goal);
  EXPECT_NEAR(j.at("time_vs_human").get<double>(), r.travel_time_s / *r.human_travel_time_s, 1e-12);
}

TEST(Import, TheDataSetIsChosenByFlagOrByPathAndSaidInTheScenario) {
  // The clip's directory says neither "dut" nor "citr": by default CITR, the golf cart at 29.97 fps.
  const ClipFiles c = standard_clip("dataset");
  const auto citr = data::import_scenario(config(c, "replay"));
  EXPECT_EQ(citr["recording"]["source"]["dataset"], "citr");
  EXPECT_EQ(citr["recording"]["source"]["dataset_from"], "the path");
  EXPECT_DOUBLE_EQ(citr["vehicle"]["length"].get<double>(), 2.2);
  // --dataset dut: the DUT car, and DUT's frame rate stretches the same frames' clock.
  auto cfg = config(c, "replay");
  cfg.vci.dataset = "dut";
  const auto dut = data::import_scenario(cfg);
  EXPECT_EQ(dut["recording"]["source"]["dataset"], "dut");
  EXPECT_EQ(dut["recording"]["source"]["dataset_from"], "--dataset");
  EXPECT_DOUBLE_EQ(dut["vehicle"]["length"].get<double>(), 4.5);
  EXPECT_DOUBLE_EQ(dut["vehicle"]["width"].get<double>(), 1.8);
  const double t_citr = citr["recording"]["human_travel_time_s"].get<double>();
  const double t_dut = dut["recording"]["human_travel_time_s"].get<double>();
  EXPECT_GT(t_dut, t_citr * 1.1);  // 29.97 / 23.976 = 1.25 times the seconds per frame
  // --fps overrides the set's frame rate: half the rate, twice the time.
  cfg = config(c, "replay");
  cfg.vci.fps = kFps / 2;
  const auto slow = data::import_scenario(cfg);
  EXPECT_NEAR(slow["recording"]["human_travel_time_s"].get<double>(), 2 * t_citr, 0.7);
  cfg.vci.fps = -1;
  expect_refused(cfg, "--fps");
  cfg = config(c, "replay");
  cfg.vci.dataset = "eth";
  expect_refused(cfg, "--dataset eth");
}

TEST(Import, VciColumnsAreReadByTheirHeaderNames) {
  ClipFiles c = standard_clip("columns");
  const auto before = data::import_scenario(config(c, "replay"));
  {  // the same rows with the columns in another order and one more column
    std::ofstream out(c.ped_file());
    out.precision(17);
    out << "frame,x_est,id,note,vy_est,vx_est,y_est,label\n";
    for (const auto& [id, rows] : c.people) {
      for (const auto& r : rows) out << r.frame << "," << r.x << "," << id << ",hi,0.2,0.1," << r.y << ",ped\n";
    }
  }
  const auto after = data::import_scenario(config(c, "replay"));
  EXPECT_EQ(before["crowd"], after["crowd"]);
  {
    std::ofstream out(c.ped_file());
    out << "id,frame,label,x_est,y_est,vx_est\n1,0,ped,0,0,0\n";
  }
  expect_refused(config(c, "replay"), "no column 'vy_est'");
}

TEST(Import, RefusesClipsThatCannotBeAScenario) {
  {
    ClipFiles c = standard_clip("novehicle");
    fs::remove(c.veh_file());
    expect_refused(config(c, "replay"), c.ped_file() + ": the clip has no recorded vehicle");
  }
  {
    ClipFiles c = standard_clip("parked");
    c.write_vehicles(0.0);
    expect_refused(config(c, "replay"), "never moves");
  }
  {
    const ClipFiles c = standard_clip("short");
    auto cfg = config(c, "replay");
    cfg.duration = 0.2;
    expect_refused(cfg, "--duration 0.2: shorter than one planner period");
  }
  {
    ClipFiles c = standard_clip("nan");
    c.write_people("4,10,ped,nan,1,0,0\n");
    const std::size_t row = 2 + c.people[1].size() + c.people[2].size() + c.people[3].size();
    expect_refused(config(c, "replay"), c.ped_file() + ":" + std::to_string(row));
  }
  {
    const ClipFiles c = standard_clip("id");
    auto cfg = config(c, "replay");
    cfg.vehicle = 9;
    expect_refused(cfg, "--vehicle 9: no such vehicle");
  }
  {
    const ClipFiles c("ethucy");
    {
      std::ofstream out(c.dir / "walk.txt");
      for (int f = 0; f < 20; ++f) out << 10 * f << "\t1\t" << 0.5 * f << "\t0\n";
    }
    auto cfg = config(c, "replay");
    cfg.data = (c.dir / "walk.txt").string();
    cfg.format = "ethucy";
    expect_refused(cfg, "walk.txt: the clip has no recorded vehicle");
  }
}

}  // namespace
}  // namespace porca::testing
