// The prediction benchmark: loaders, the ETH time base, windows, the success criterion, and the
// simple models on hand-made tracks.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "data/predict.h"
#include "data/trajectories.h"
#include "core/input_error.h"

namespace porca::testing {
namespace {

namespace fs = std::filesystem;

class Fixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("porca-predict-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

/// A straight walker: `n` samples every `step` frames at `speed` m per sample along x.
std::string ethucy_track(int id, int n, int step, double speed, double y = 0.0) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    s += std::to_string(i * step) + "\t" + std::to_string(id) + "\t" + std::to_string(i * speed) + "\t" +
         std::to_string(y) + "\n";
  }
  return s;
}

TEST_F(Fixture, EthUcyWindowsNeedSevenPastAndEightFutureContiguousSamples) {
  // 20 samples: windows at k = 7..11 (k + 8 <= 19): five.
  const auto c = data::read_ethucy(write("a.txt", ethucy_track(1, 20, 10, 0.5)));
  EXPECT_EQ(c.sample_step, 10);
  EXPECT_DOUBLE_EQ(c.sample_dt, 0.4);
  EXPECT_EQ(data::clip_windows(c).size(), 5u);
  // A gap splits the track: 10 + 10 samples, neither long enough for h + H + 1 = 16.
  std::string gap = ethucy_track(1, 10, 10, 0.5);
  for (int i = 11; i < 21; ++i) gap += std::to_string(i * 10) + "\t1\t" + std::to_string(i * 0.5) + "\t0\n";
  EXPECT_EQ(data::clip_windows(data::read_ethucy(write("b.txt", gap))).size(), 0u);
}

TEST_F(Fixture, ObsmatTakesColumnsThreeAndFiveAndSixFramesPerSample) {
  std::string s;
  for (int i = 0; i < 16; ++i) {
    s += std::to_string(780 + 6 * i) + " 1 " + std::to_string(0.6 * i) + " 0 " + std::to_string(2.0) + " 1.5 0 0\n";
  }
  write("eth/original/obsmat.txt", s);
  write("eth/biwi_eth.txt", ethucy_track(1, 30, 10, 1.0));  // the interpolated copy: skipped
  const auto d = data::load_dataset((dir_ / "eth").string());
  ASSERT_EQ(d.clips.size(), 1u);
  const auto& c = d.clips[0];
  EXPECT_EQ(c.format, "obsmat");
  EXPECT_EQ(c.sample_step, 6);  // 6 frames = 0.4 s in seq_eth
  EXPECT_DOUBLE_EQ(c.sample_dt, 0.4);
  EXPECT_DOUBLE_EQ(c.pedestrians[0].position[3].x(), 1.8);
  EXPECT_DOUBLE_EQ(c.pedestrians[0].position[3].y(), 2.0);
  EXPECT_EQ(data::clip_windows(c).size(), 1u);
  // 0.6 m per 0.4 s: 1.5 m/s, a walking speed (at 0.4 s per biwi step it would look like 2.5).
  EXPECT_NEAR((c.pedestrians[0].position[1] - c.pedestrians[0].position[0]).norm() / c.sample_dt, 1.5, 1e-12);
}

TEST_F(Fixture, VciSubsamplesEachTrackFromItsOwnFirstFrame) {
  std::string ped = "id,frame,label,x_est,y_est,vx_est,vy_est\n";
  for (int f = 5; f <= 5 + 10 * 12; ++f) ped += "1," + std::to_string(f) + ",ped," + std::to_string(0.04 * (f - 5)) + ",0,1.2,0\n";
  for (int f = 9; f <= 9 + 10 * 13; ++f) ped += "2," + std::to_string(f) + ",ped,0," + std::to_string(0.04 * (f - 9)) + ",0,1.2\n";
  const auto p = write("citr/x_traj_ped_filtered.csv", ped);
  write("citr/x_traj_veh_filtered.csv", "id,frame,label,x_est,y_est,psi_est,vel_est\n1,5,veh,20,20,0,0\n1,6,veh,20,20,0,0\n");
  const auto c = data::read_vci(p, false);
  EXPECT_EQ(c.sample_step, 10);
  EXPECT_NEAR(c.sample_dt, 10 / 29.97, 1e-12);
  EXPECT_EQ(c.past, 3);
  EXPECT_EQ(c.future, 9);
  ASSERT_EQ(c.vehicles.size(), 1u);
  EXPECT_TRUE(c.vehicles[0].parked);
  // Track 1: 13 samples -> k = 3 only; track 2: 14 samples -> k = 3, 4.
  EXPECT_EQ(data::clip_windows(c).size(), 3u);
  EXPECT_EQ(data::read_vci(p, true).sample_step, 8);
}

TEST_F(Fixture, ConstVelAndPrefVelOnHandMadeTracks) {
  // A straight walker: both predict it exactly (goal straight ahead).
  write("s/a.txt", ethucy_track(1, 16, 10, 0.5));
  data::PredictParams p;
  p.models = {"const-vel", "pref-vel"};
  auto r = data::evaluate_dataset(data::load_dataset((dir_ / "s").string()), p);
  EXPECT_EQ(r["windows"], 1);
  EXPECT_DOUBLE_EQ(r["models"]["const-vel"]["success_rate"].get<double>(), 1.0);
  EXPECT_NEAR(r["models"]["const-vel"]["ade"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(r["models"]["pref-vel"]["ade"].get<double>(), 0.0, 1e-9);
  // A walker who turns 90 degrees at k: Const-Vel keeps going along x; Pref-Vel heads for the
  // goal (the last position) at the same speed.
  std::string turn;
  for (int i = 0; i <= 7; ++i) turn += std::to_string(10 * i) + "\t1\t" + std::to_string(0.5 * i) + "\t0\n";
  for (int j = 1; j <= 8; ++j) turn += std::to_string(10 * (7 + j)) + "\t1\t3.5\t" + std::to_string(0.5 * j) + "\n";
  write("t/a.txt", turn);
  r = data::evaluate_dataset(data::load_dataset((dir_ / "t").string()), p);
  // Const-Vel's error at future sample j: |(3.5 + 0.5j, 0) - (3.5, 0.5j)| = 0.5 sqrt(2) j.
  double cv = 0.0;
  for (int j = 1; j <= 8; ++j) cv += 0.5 * std::sqrt(2.0) * j;
  EXPECT_NEAR(r["models"]["const-vel"]["ade"].get<double>(), cv / 8, 1e-9);
  EXPECT_NEAR(r["models"]["const-vel"]["fde"].get<double>(), 0.5 * std::sqrt(2.0) * 8, 1e-9);
  EXPECT_DOUBLE_EQ(r["models"]["const-vel"]["success_rate"].get<double>(), 0.0);
  // Pref-Vel goes straight to (3.5, 4) at 0.5 per sample: exactly the truth here.
  EXPECT_NEAR(r["models"]["pref-vel"]["ade"].get<double>(), 0.0, 1e-9);
}

TEST_F(Fixture, SuccessIsAMeanErrorBelowTheThreshold) {
  // A walker whose future is offset sideways by 0.39 m then 0.41 m from Const-Vel's line.
  for (const double off : {0.39, 0.41}) {
    std::string s;
    for (int i = 0; i <= 7; ++i) s += std::to_string(10 * i) + "\t1\t" + std::to_string(0.5 * i) + "\t0\n";
    for (int j = 1; j <= 8; ++j) s += std::to_string(10 * (7 + j)) + "\t1\t" + std::to_string(3.5 + 0.5 * j) + "\t" + std::to_string(off) + "\n";
    const std::string dir = "o" + std::to_string(static_cast<int>(off * 100));
    write(dir + "/a.txt", s);
    data::PredictParams p;
    p.models = {"const-vel"};
    const auto r = data::evaluate_dataset(data::load_dataset((dir_ / dir).string()), p);
    EXPECT_DOUBLE_EQ(r["models"]["const-vel"]["success_rate"].get<double>(), off < 0.4 ? 1.0 : 0.0) << off;
  }
}

TEST_F(Fixture, BadDataNamesFileAndLine) {
  const auto malformed = write("m/a.txt", "0\t1\t0\t0\n10\t1\tx\t0\n");
  try {
    data::read_ethucy(malformed);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.txt:2"), std::string::npos) << e.what();
  }
  const auto backwards = write("n/a.txt", "10\t1\t0\t0\n0\t1\t1\t0\n");
  try {
    data::read_ethucy(backwards);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.txt:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("increase"), std::string::npos) << e.what();
  }
  EXPECT_THROW(data::load_dataset((dir_ / "missing").string()), InputError);
  EXPECT_THROW(data::load_dataset((dir_ / "m").string(), "parquet"), InputError);
  write("e/readme.md", "nothing here");
  EXPECT_THROW(data::load_dataset((dir_ / "e").string()), InputError);
  const auto bad_header = write("v/x_traj_ped_filtered.csv", "id,frame,x,y\n1,1,0,0\n");
  EXPECT_THROW(data::read_vci(bad_header, false), InputError);
}

}  // namespace
}  // namespace porca::testing
