// The disk, the file system and inputs that are not files (docs/RELIABILITY.md): a full disk
// loses no trial, an output is never written through a link or over a file that appeared, a run
// keeps no record of another run, and an input is read only if it is a bounded regular file.
// Every case: exit 2 and one line naming the file, never a hang, a crash or a clobbered file.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace porca::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void expect_refused(const CommandResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
}

std::vector<json> trial_records(const std::string& path) {
  std::vector<json> out;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);) {
    try {
      out.push_back(json::parse(line));
    } catch (const std::exception&) {
    }
  }
  return out;
}

json without_timing(json t) {
  for (const char* k : {"planning_ms", "wall_time_s", "realtime_factor", "planner_stats"}) t.erase(k);
  return t;
}

const std::string kSmallBench = "bench --scenarios " + kScenarios + "oncoming_crowd.json --planners const-speed,reactive" +
                                " --trials 12 --threads 2";

TEST(StorageInput, AFullDiskLosesNoTrialAndResumeCompletesTheRunExactly) {
  TempDir dir;
  // A file size limit makes every write past it fail as a full disk does (EFBIG instead of
  // ENOSPC; SIGXFSZ ignored so that the write returns the error): 8 blocks hold a few trials.
  const std::string out = dir.file("b");
  const auto full = run_porca_shell("trap '' XFSZ; ulimit -f 8; exec ", kSmallBench + " --out " + out);
  expect_refused(full, "trials.jsonl");
  EXPECT_NE(full.err.find("File too large"), std::string::npos) << full.err;
  const json manifest = json::parse(read_text(out + "/manifest.json"));
  EXPECT_NE(manifest["status"], "complete");
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
  const auto kept = trial_records(out + "/trials.jsonl");
  EXPECT_LT(kept.size(), 24u);

  // Room again: --resume completes the run, and it equals an uninterrupted one.
  const auto resumed = run_porca(kSmallBench + " --out " + out + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const auto all = trial_records(out + "/trials.jsonl");
  EXPECT_EQ(all.size(), 24u);
  const json summary = json::parse(read_text(out + "/summary.json"));
  long long counted = 0;
  for (const auto& row : summary["rows"]) counted += row["trials"].get<long long>();
  EXPECT_EQ(counted, 24);
  const std::string clean = dir.file("c");
  ASSERT_EQ(run_porca(kSmallBench + " --out " + clean).status, 0);
  const auto reference = trial_records(clean + "/trials.jsonl");
  for (const auto& r : reference) {
    bool found = false;
    for (const auto& a : all) {
      if (a["planner"] == r["planner"] && a["trial"] == r["trial"]) found = without_timing(a) == without_timing(r);
      if (found) break;
    }
    EXPECT_TRUE(found) << r.dump();
  }
}

TEST(StorageInput, AnOutputIsNeverWrittenThroughALink) {
  TempDir dir;
  const std::string victim = dir.write("victim.txt", "precious\n");
  // The old fixed temporary name, planted as a link: nothing may follow it.
  fs::create_symlink(victim, dir.file("t.json.tmp"));
  const auto r = run_porca("run --scenario " + kScenarios + "oncoming_crowd.json --planner const-speed --seed 1 --trace " +
                           dir.file("t.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(victim), "precious\n");
  EXPECT_FALSE(fs::is_symlink(dir.file("t.json")));
  // The output path itself a link: refused, the target untouched.
  fs::create_symlink(victim, dir.file("u.json"));
  expect_refused(run_porca("run --scenario " + kScenarios + "oncoming_crowd.json --planner const-speed --seed 1 --trace " +
                       dir.file("u.json") + " --force"),
             "symbolic link");
  EXPECT_EQ(read_text(victim), "precious\n");
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".XXXXXX"), std::string::npos);
    EXPECT_EQ(e.path().filename().string().rfind(".t.json.", 0), std::string::npos) << e.path();  // no temporary left
  }
}

TEST(StorageInput, PlotNeedsForceToReplaceItsCharts) {
  TempDir dir;
  const std::string out = dir.file("b");
  ASSERT_EQ(run_porca("bench --scenarios " + kScenarios + "oncoming_crowd.json --planners const-speed --trials 2 --out " + out)
                .status,
            0);
  ASSERT_EQ(run_porca("plot " + out).status, 0);
  std::ofstream(out + "/plots/success_rate.svg") << "mine";
  expect_refused(run_porca("plot " + out), "success_rate.svg: exists (use --force");
  EXPECT_EQ(read_text(out + "/plots/success_rate.svg"), "mine");
  ASSERT_EQ(run_porca("plot " + out + " --force").status, 0);
  EXPECT_NE(read_text(out + "/plots/success_rate.svg"), "mine");
}

TEST(StorageInput, ASweepResumedWithAnotherGridIsRefused) {
  TempDir dir;
  const std::string out = dir.file("s");
  const std::string sweep = "sweep --scenario " + kScenarios + "oncoming_crowd.json --planner reactive --trials 1 --out " + out;
  ASSERT_EQ(run_porca(sweep + " --param reactive.d_near=1,2").status, 0);
  expect_refused(run_porca(sweep + " --param reactive.d_near=1 --resume"), "another sweep");
  EXPECT_EQ(json::parse(read_text(out + "/sweep.json"))["rows"].size(), 2u);
  ASSERT_EQ(run_porca(sweep + " --param reactive.d_near=1,2 --resume").status, 0);
}

TEST(StorageInput, RecordsOfAnotherRunAreRefusedByResumeAndMerge) {
  TempDir dir;
  const std::string base = "bench --scenarios " + kScenarios + "oncoming_crowd.json --planners const-speed,reactive --trials 3";
  const std::string a = dir.file("a"), b = dir.file("b");
  ASSERT_EQ(run_porca(base + " --out " + a).status, 0);
  ASSERT_EQ(run_porca(base + " --seed 9 --out " + b).status, 0);
  const auto lines_of = [&](const std::string& d) {
    std::vector<std::string> out;
    std::istringstream in(read_text(d + "/trials.jsonl"));
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  };
  const auto write_lines = [](const std::string& path, const std::vector<std::string>& lines) {
    std::ofstream f(path, std::ios::trunc);
    for (const auto& l : lines) f << l << "\n";
  };
  // The same trial from the --seed 9 run in place of this run's.
  auto mine = lines_of(a);
  const auto foreign = lines_of(b);
  const json first = json::parse(mine[0]);
  for (const auto& l : foreign) {
    const json f = json::parse(l);
    if (f["planner"] == first["planner"] && f["trial"] == first["trial"]) mine[0] = l;
  }
  write_lines(a + "/trials.jsonl", mine);
  expect_refused(run_porca(base + " --out " + a + " --resume"), "trials.jsonl:1: seed");
  // A trial beyond the plan, and a planner not in the run.
  json beyond = first;
  beyond["trial"] = 99;
  mine[0] = beyond.dump();
  write_lines(a + "/trials.jsonl", mine);
  expect_refused(run_porca(base + " --out " + a + " --resume"), "trial 99 is not in this run");
  json other = first;
  other["planner"] = "dynamic-hybrid-astar";
  mine[0] = other.dump();
  write_lines(a + "/trials.jsonl", mine);
  expect_refused(run_porca(base + " --out " + a + " --resume"), "planner 'dynamic-hybrid-astar' is not in this run");
}

TEST(StorageInput, AnInterruptedMergeResumes) {
  TempDir dir;
  const std::string base = "bench --scenarios " + kScenarios + "oncoming_crowd.json --planners const-speed,reactive --trials 4";
  ASSERT_EQ(run_porca(base + " --shard 1/2 --out " + dir.file("s1")).status, 0);
  ASSERT_EQ(run_porca(base + " --shard 2/2 --out " + dir.file("s2")).status, 0);
  const std::string merge = "merge --quiet " + dir.file("s1") + " " + dir.file("s2") + " --out " + dir.file("m");
  ASSERT_EQ(run_porca(merge).status, 0);
  const std::string full = read_text(dir.file("m") + "/summary.json");
  // As an interruption leaves it: half the lines, no summary, the manifest running.
  std::vector<std::string> lines;
  {
    std::istringstream in(read_text(dir.file("m") + "/trials.jsonl"));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  {
    std::ofstream f(dir.file("m") + "/trials.jsonl", std::ios::trunc);
    for (std::size_t i = 0; i < lines.size() / 2; ++i) f << lines[i] << "\n";
  }
  fs::remove(dir.file("m") + "/summary.json");
  expect_refused(run_porca(merge), "use --resume");
  const auto resumed = run_porca(merge + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(trial_records(dir.file("m") + "/trials.jsonl").size(), lines.size());
  json a = json::parse(full), b = json::parse(read_text(dir.file("m") + "/summary.json"));
  for (auto* s : {&a, &b}) {
    for (auto& row : (*s)["rows"]) {
      row.erase("planning_ms");
      row.erase("realtime_factor");
    }
  }
  EXPECT_EQ(a, b);
}

TEST(StorageInput, InputsThatAreNotBoundedRegularFilesAreRefusedAtOnce) {
  TempDir dir;
  // A FIFO with no writer: refused without opening it (no hang).
  const std::string fifo = dir.file("fifo.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(run_porca("crowd --agents " + fifo + " --out " + dir.file("t.csv")), "is a FIFO");
  expect_refused(run_porca("render " + fifo + " -o " + dir.file("t.svg")), "is a FIFO");
  // Devices and directories: named as such.
  expect_refused(run_porca("check-regression /dev/zero " + dir.write("r.json", "{}")), "/dev/zero: is a device");
  expect_refused(run_porca("replay /dev/urandom -o " + dir.file("r.html")), "is a device");
  expect_refused(run_porca("validate " + dir.path().string()), "is a directory");
  // A 2 GiB sparse file: refused by its size before a byte is read.
  const std::string big = dir.file("big.json");
  {
    std::ofstream f(big);
  }
  fs::resize_file(big, std::uintmax_t{2} << 30);
  expect_refused(run_porca("render " + big + " -o " + dir.file("b.svg")), "bytes; a JSON file may have at most");
  fs::remove(big);
}

TEST(StorageInput, DuplicateKeysAndTrailingBytesAreRefused) {
  TempDir dir;
  json s = json::parse(read_text(kScenarios + "oncoming_crowd.json"));
  std::string text = s.dump();
  const std::string key = "\"default_speed\":";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"default_speed\":0.9,");
  expect_refused(run_porca("validate " + dir.write("dup.json", text)), "\"default_speed\" appears twice");
  std::string nul = s.dump();
  nul += std::string(1, '\0') + "garbage";
  expect_refused(run_porca("validate " + dir.write("nul.json", nul)), "NUL byte");
}

TEST(StorageInput, PathsThatAreNotUtf8AreRefusedBeforeAnyOutput) {
  TempDir dir;
  const std::string bad = dir.file("s\xFF.json");
  fs::copy_file(kScenarios + "oncoming_crowd.json", bad);
  expect_refused(run_porca("run --scenario '" + bad + "' --planner const-speed --seed 1"), "not valid UTF-8");
  expect_refused(run_porca("bench --scenarios '" + bad + "' --planners const-speed --trials 1 --out " + dir.file("b")),
                 "not valid UTF-8");
  EXPECT_FALSE(fs::exists(dir.file("b")));
  expect_refused(run_porca("merge '" + dir.file("m\xFF") + "' --out " + dir.file("m")), "not valid UTF-8");
  EXPECT_FALSE(fs::exists(dir.file("m")));
  // Flags whose values go into the manifest (a case found by fuzz_flags): printf makes the byte.
  expect_refused(run_porca("bench --scenarios " + kScenarios + "oncoming_crowd.json --planners const-speed --trials 1" +
                           " --set \"$(printf 'crowd.generators.0.count=\\3370')\" --out " + dir.file("c")),
                 "not valid UTF-8");
  expect_refused(run_porca("bench --scenarios " + kScenarios + "oncoming_crowd.json --planners reactive --trials 1" +
                           " --param \"$(printf 'reactive.d_near=\\377')\" --out " + dir.file("d")),
                 "not valid UTF-8");
  EXPECT_FALSE(fs::exists(dir.file("c")));
}

TEST(StorageInput, WorkThatCannotFitInMemoryIsRefusedUpFront) {
  TempDir dir;
  // A 20 km world is inside the coordinate bounds, but not inside the planners' map grid.
  json big = json::parse(read_text(kScenarios + "oncoming_crowd.json"));
  big["world"]["bounds"] = json::parse("[[-10000, -10000], [10000, 10000]]");
  const std::string file = dir.write("big.json", big.dump());
  expect_refused(run_porca("run --scenario " + file + " --planner dynamic-hybrid-astar --seed 1"), "distance grid");
  expect_refused(run_porca("bench --scenarios " + file + " --planners const-speed,dynamic-hybrid-astar --trials 1 --out " +
                           dir.file("b")),
                 "distance grid");
  EXPECT_FALSE(fs::exists(dir.file("b") + "/trials.jsonl"));
  // 5,000 people for 333,333 s: a trial of hours, refused by its size.
  json endless = json::parse(read_text(kScenarios + "plaza_150.json"));
  endless["crowd"]["generators"][0]["count"] = 5000;
  endless["simulation"]["time_limit"] = 333333;
  expect_refused(run_porca("validate " + dir.write("endless.json", endless.dump())), "pedestrian-steps");
  // porca crowd's trajectory is built in memory: a million steps of 1000 agents is refused.
  std::string agents = "id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed\n";
  for (int i = 0; i < 1000; ++i) agents += std::to_string(i) + "," + std::to_string(i) + ",0,0,0,0.3,1.5,0,5,1.2\n";
  expect_refused(run_porca("crowd --agents " + dir.write("a.csv", agents) + " --steps 1000000 --out " + dir.file("t.csv")),
                 "rows of output");
  EXPECT_FALSE(fs::exists(dir.file("t.csv")));
}

TEST(StorageInput, ACsvHeaderAfterAByteOrderMarkIsRead) {
  TempDir dir;
  const std::string agents = dir.write(
      "a.csv", "\xEF\xBB\xBFid,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed\n1,0,0,0,0,0.3,1.5,5,0,1.2\n");
  const auto r = run_porca("crowd --agents " + agents + " --steps 3 --out " + dir.file("t.csv"));
  EXPECT_EQ(r.status, 0) << r.err;
}

}  // namespace
}  // namespace porca::testing
