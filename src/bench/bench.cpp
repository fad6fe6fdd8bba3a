#include "bench/bench.h"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "bench/directory_lock.h"
#include "bench/summary.h"
#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "sim/crowd_file.h"
#include "sim/input_error.h"
#include "sim/rng.h"
#include "sim/text_format.h"
#include "sim/scenario.h"
#include "sim/scenario_settings.h"

#ifndef PORCA_SOURCE_DIR
#define PORCA_SOURCE_DIR "."
#endif

namespace porca::bench {

namespace fs = std::filesystem;

std::string source_version() {
  const std::string cmd = std::string("git -C '") + PORCA_SOURCE_DIR +
                          "' describe --always --dirty --tags 2>/dev/null";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

namespace {

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash_name(s.str())));
  return buf;
}

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long long t = std::llround(s);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lldh%02lldm%02llds", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

struct Job {
  std::size_t scenario;
  std::string planner;
  long long trial;
};

class Progress {
 public:
  Progress(long long total, long long done, bool enabled)
      : total_(total), done_(done), start_done_(done), enabled_(enabled), tty_(isatty(2)),
        start_(std::chrono::steady_clock::now()), last_(start_) {}
  void tick() {
    ++done_;
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (done_ < total_ && since < (tty_ ? 0.2 : 5.0)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done_ - start_done_) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : -1;
    char line[200];
    if (tty_) {
      const int width = 30;
      const int fill = total_ > 0 ? static_cast<int>(width * done_ / total_) : width;
      std::string bar(static_cast<std::size_t>(fill), '#');
      bar.resize(width, '.');
      std::snprintf(line, sizeof line, "\rporca bench [%s] %lld/%lld trials  %.2f/s  ETA %s   ",
                    bar.c_str(), done_, total_, rate, hms(eta).c_str());
      std::cerr << line << (done_ >= total_ ? "\n" : "") << std::flush;
    } else {
      std::snprintf(line, sizeof line, "porca bench: %lld/%lld trials, %.2f/s, ETA %s", done_, total_,
                    rate, hms(eta).c_str());
      std::cerr << line << "\n" << std::flush;
    }
  }

 private:
  long long total_, done_, start_done_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace

nlohmann::json run_bench(const BenchConfig& c) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (c.trials < 1 || c.trials > kMaxTrials) {
    throw InputError("--trials " + std::to_string(c.trials) + ": expected an integer in [1, " +
                     std::to_string(kMaxTrials) + "]");
  }
  if (c.threads < 0 || c.threads > kMaxThreads) {
    throw InputError("--threads " + std::to_string(c.threads) + ": expected an integer in [0, " +
                     std::to_string(kMaxThreads) + "] (0: every core)");
  }

  // Scenarios.
  std::vector<std::string> files;
  for (const auto& s : c.scenarios) {
    if (s == "all") {
      for (const auto& f : sim::shipped_scenarios()) files.push_back(f);
    } else {
      files.push_back(sim::resolve_scenario_path(s));
    }
  }
  if (files.empty()) throw InputError("--scenarios: no scenario given");
  std::vector<sim::ScenarioSetting> settings;
  for (const auto& item : c.set) settings.push_back(sim::parse_setting(item, "--set"));
  std::vector<std::unique_ptr<sim::Scenario>> scenarios;
  std::set<std::string> names;
  for (const auto& f : files) {
    scenarios.push_back(std::make_unique<sim::Scenario>(sim::load_scenario(f, settings)));
    if (!names.insert(scenarios.back()->name).second) {
      throw InputError("--scenarios: scenario '" + scenarios.back()->name + "' given twice");
    }
  }
  // Planners, POMDP-PORCA first (Const-Speed is matched to it), Const-Speed last.
  std::vector<std::string> planners;
  const auto known = planners::planner_names();
  for (const auto& p : c.planners) {
    if (p == "all") {
      for (const auto& k : known) planners.push_back(k);
      continue;
    }
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--planners: unknown planner '" + p + "' (planners: " + list + ")");
    }
    planners.push_back(p);
  }
  {
    std::vector<std::string> unique;
    for (const auto& p : planners) {
      if (std::find(unique.begin(), unique.end(), p) == unique.end()) unique.push_back(p);
    }
    planners = unique;
  }
  planners::PlannerParams params;
  for (const auto& item : c.params) params.add(item);
  planners::validate_params(params);
  for (const auto& [key, value] : params.values()) {
    const std::string planner = key.substr(0, key.find('.'));
    if (std::find(planners.begin(), planners.end(), planner) == planners.end()) {
      throw InputError("--param " + key + "=" + value + ": planner '" + planner + "' is not in this run (--planners)");
    }
  }
  const bool has_porca = std::find(planners.begin(), planners.end(), "pomdp-porca") != planners.end();
  const bool match_speed = has_porca && !params.has("const-speed.speed");

  // The resolved configuration: what a resume must match.
  nlohmann::json config;
  config["scenarios"] = nlohmann::json::array();
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    config["scenarios"].push_back({{"name", scenarios[i]->name}, {"file", files[i]},
                                   {"sha", file_hash(files[i])}});
  }
  config["planners"] = planners;
  config["trials"] = c.trials;
  config["seed"] = c.seed;
  config["params"] = params.values();
  config["const_speed_matched_to_pomdp_porca"] = match_speed;
  if (!settings.empty()) {
    config["set"] = nlohmann::json::array();
    for (const auto& st : settings) config["set"].push_back(st.text());
  }
  if (!c.extra.empty()) config["extra"] = c.extra;

  // The path planner and initial paths, once per scenario (may throw: no path), before the
  // output directory is touched.
  std::vector<std::unique_ptr<planners::ScenarioContext>> contexts;
  for (const auto& s : scenarios) contexts.push_back(std::make_unique<planners::ScenarioContext>(*s));

  // Output directory, locked for the whole run.
  const fs::path dir(c.out);
  std::error_code ec;
  const fs::path manifest_path = dir / "manifest.json";
  const fs::path trials_path = dir / "trials.jsonl";
  std::map<std::tuple<std::string, std::string, long long>, sim::TrialResult> done;
  std::vector<std::string> kept_lines;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError("--out " + c.out + ": exists and is not a directory");
  }
  if (!c.resume && fs::is_directory(dir, ec) && !directory_is_empty(dir.string())) {
    throw InputError("--out " + c.out + ": directory is not empty (use --resume to continue the run in it, or a new directory)");
  }
  if (c.resume && !fs::is_regular_file(manifest_path, ec)) {
    throw InputError("--resume: " + manifest_path.string() + " not found (nothing to resume)");
  }
  fs::create_directories(dir, ec);
  if (ec) throw InputError("--out " + c.out + ": cannot create the directory (" + ec.message() + ")");
  const DirectoryLock lock(dir.string(), "--out");
  if (c.resume) {
    nlohmann::json old;
    try {
      std::ifstream in(manifest_path);
      old = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      throw InputError("--resume: " + manifest_path.string() + " is not valid JSON");
    }
    if (!old.is_object() || !old.contains("config") || old["config"] != config) {
      throw InputError("--resume: " + manifest_path.string() +
                       " was written for another configuration (scenarios, planners, trials, seed "
                       "or params differ); use a new --out");
    }
    std::ifstream in(trials_path);
    std::string line;
    while (std::getline(in, line)) {
      try {
        const auto j = nlohmann::json::parse(line);
        const auto r = sim::TrialResult::from_json(j);
        done.emplace(std::make_tuple(r.scenario, r.planner, j.at("trial").get<long long>()), r);
        kept_lines.push_back(line);
      } catch (const std::exception&) {
        // A line cut by a kill: that trial runs again.
      }
    }
  } else if (!directory_is_empty(dir.string())) {  // filled between the check and the lock
    throw InputError("--out " + c.out + ": directory is not empty (use --resume to continue the run in it, or a new directory)");
  }
  {
    const fs::path probe = dir / ".write-test";
    std::ofstream t(probe);
    if (!t) throw InputError("--out " + c.out + ": directory is not writable");
    t.close();
    fs::remove(probe, ec);
  }

  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  const int threads = c.threads > 0 ? c.threads : omp_get_max_threads();
  nlohmann::json manifest;
  manifest["config"] = config;
  manifest["version"] = source_version();
  manifest["compiler"] = std::string("g++ ") + __VERSION__;
  manifest["threads"] = threads;
  manifest["host"] = host;
  manifest["trial_seed"] = "trial_seed(seed, scenario name, trial) in src/sim/rng.h";
  manifest["status"] = "running";
  manifest["started"] = static_cast<long long>(std::time(nullptr));
  write_file_atomically(manifest_path.string(), manifest.dump(2) + "\n");
  // Rewrite the kept lines (a cut last line is dropped), then append.
  {
    std::string text;
    for (const auto& l : kept_lines) text += l + "\n";
    write_file_atomically(trials_path.string(), text);
  }
  FILE* out = std::fopen(trials_path.string().c_str(), "a");
  if (!out) throw InputError(trials_path.string() + ": cannot open for appending");

  // Jobs in two phases: everything but matched Const-Speed, then Const-Speed.
  std::vector<Job> phase_a, phase_b;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    for (const auto& p : planners) {
      for (long long i = 0; i < c.trials; ++i) {
        if (done.count({scenarios[s]->name, p, i})) continue;
        (p == "const-speed" && match_speed ? phase_b : phase_a).push_back({s, p, i});
      }
    }
  }
  const long long total = static_cast<long long>(scenarios.size() * planners.size()) * c.trials;
  Progress progress(total, static_cast<long long>(done.size()), c.progress);
  std::map<std::string, double> matched_speed;

  const auto run_jobs = [&](const std::vector<Job>& jobs) {
    std::string error;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      const Job& job = jobs[k];
      const sim::Scenario& sc = *scenarios[job.scenario];
      try {
        planners::PlannerParams p = params;
        if (job.planner == "const-speed" && matched_speed.count(sc.name)) {
          p.set("const-speed.speed", format_double(matched_speed.at(sc.name)));
        }
        const std::uint64_t seed = trial_seed(c.seed, sc.name, static_cast<std::uint64_t>(job.trial));
        const sim::TrialResult r = planners::run_named_trial(*contexts[job.scenario], job.planner, p, seed);
        nlohmann::json j = r.to_json();
        j["trial"] = job.trial;
        if (job.planner == "const-speed") j["const_speed"] = p.number("const-speed", "speed", sc.vehicle.default_speed, 0, 1e9);
        const std::string line = j.dump() + "\n";
#pragma omp critical(porca_bench_out)
        {
          std::fwrite(line.data(), 1, line.size(), out);
          std::fflush(out);
          done.emplace(std::make_tuple(sc.name, job.planner, job.trial), r);
          progress.tick();
        }
      } catch (const std::exception& e) {
#pragma omp critical(porca_bench_out)
        if (error.empty()) error = sc.name + "/" + job.planner + " trial " + std::to_string(job.trial) + ": " + e.what();
      }
    }
    if (!error.empty()) {
      std::fclose(out);
      // Finished trials stay in trials.jsonl: --resume continues once the cause is fixed.
      manifest["status"] = "failed";
      manifest["error"] = error;
      write_file_atomically(manifest_path.string(), manifest.dump(2) + "\n");
      throw InputError(error);
    }
  };
  run_jobs(phase_a);
  if (match_speed) {
    for (const auto& s : scenarios) {
      double sum = 0.0;
      long long n = 0;
      for (long long i = 0; i < c.trials; ++i) {
        const auto it = done.find({s->name, "pomdp-porca", i});
        if (it != done.end() && it->second.reached_goal) {
          sum += it->second.mean_speed;
          ++n;
        }
      }
      matched_speed[s->name] = n > 0 ? std::min(s->vehicle.max_speed, sum / static_cast<double>(n))
                                     : s->vehicle.default_speed;
    }
  }
  run_jobs(phase_b);
  std::fclose(out);

  // Summary in (scenario, planner, trial) order.
  std::vector<sim::TrialResult> results;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& s : scenarios) {
    for (const auto& p : planners) {
      order.emplace_back(s->name, p);
      for (long long i = 0; i < c.trials; ++i) results.push_back(done.at({s->name, p, i}));
    }
  }
  nlohmann::json summary = summarize(results, order);
  for (auto& row : summary["rows"]) {
    if (row["planner"] == "const-speed") {
      const std::string sn = row["scenario"];
      row["const_speed"] = matched_speed.count(sn) ? nlohmann::json(matched_speed[sn]) : nlohmann::json(nullptr);
    }
  }
  if (!c.extra.empty()) summary["extra"] = c.extra;
  write_file_atomically((dir / "summary.json").string(), summary.dump(2) + "\n");
  write_file_atomically((dir / "summary.csv").string(), summary_csv(summary));
  manifest["status"] = "complete";
  manifest["const_speed_speeds"] = matched_speed;
  manifest["finished"] = static_cast<long long>(std::time(nullptr));
  manifest["wall_time_s_this_invocation"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  double cpu_sum = 0.0;
  for (const auto& r : results) cpu_sum += r.wall_time_s;
  manifest["trial_wall_time_s_sum"] = cpu_sum;
  manifest["resumed"] = c.resume;
  write_file_atomically(manifest_path.string(), manifest.dump(2) + "\n");
  return summary;
}

}  // namespace porca::bench
