#include "bench/bench.h"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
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

#include "bench/absent_planner.h"
#include "bench/mpi_runner.h"
#include "bench/plan.h"
#include "bench/store.h"
#include "bench/summary.h"
#include "core/version.h"
#include "core/json_reader.h"
#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "sim/crowd_file.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "core/rng.h"
#include "core/text_format.h"
#include "sim/scenario.h"
#include "sim/scenario_settings.h"

#ifndef PORCA_SOURCE_DIR
#define PORCA_SOURCE_DIR "."
#endif

namespace porca::bench {

namespace fs = std::filesystem;

namespace {

std::string command_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

std::string source_version() {
  // "-dirty" means changed source, not changed results: results/ and runs/ are what a bench
  // writes, so a run into results/table2 does not call its own code dirty.
  const std::string git = std::string("git -C '") + PORCA_SOURCE_DIR + "' ";
  const std::string commit = command_output(git + "describe --always --tags 2>/dev/null");
  if (commit.empty()) return "unknown";
  const std::string changed =
      command_output(git + "status --porcelain --untracked-files=no -- . ':!results' ':!runs' 2>/dev/null");
  return changed.empty() ? commit : commit + "-dirty";
}

namespace {

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long long t = std::llround(s);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lldh%02lldm%02llds", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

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

namespace {

nlohmann::json base_manifest(const BenchPlan& plan, const nlohmann::json& config, int threads, int ranks) {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  nlohmann::json m;
  m["config"] = config;
  m["request_hash"] = plan.request_hash();
  m["version"] = core::build_version();  // the binary's code
  m["source_version"] = source_version();  // the tree it ran from, now
  m["protocol"] = {{"file", "docs/PROTOCOL.md"}, {"commit", core::protocol_version()}};
  m["compiler"] = std::string("g++ ") + __VERSION__;
  m["threads"] = threads;
  if (ranks > 0) m["mpi_ranks"] = ranks;
  m["host"] = host;
  m["trial_seed"] = "trial_seed(seed, scenario name, trial) in src/core/rng.h";
  m["status"] = "running";
  m["started"] = static_cast<long long>(std::time(nullptr));
  return m;
}

/// The jobs of `phase` that the store does not hold yet (and, for a shard, that it owns).
std::vector<Job> pending(const BenchPlan& plan, const TrialStore& store, int phase, const Shard& shard) {
  std::vector<Job> out;
  const auto all = plan.jobs(phase);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (phase == 0 && shard.active() && !shard.owns(i)) continue;
    const Job& j = all[i];
    if (!store.find(plan.scenarios()[j.scenario]->name, j.planner, j.trial)) out.push_back(j);
  }
  return out;
}

/// The local runner: jobs across threads (OpenMP, dynamic: trials differ 1000x in cost).
void run_local(const BenchPlan& plan, const std::vector<Job>& jobs, const MatchedValues& matched, int threads,
               TrialStore& store, Progress& progress) {
  std::string error;
  std::atomic<bool> failed{false};  // after a failure, no new trial starts (a full disk would waste them all)
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (failed.load(std::memory_order_relaxed)) continue;
    const Job& job = jobs[k];
    const std::string& name = plan.scenarios()[job.scenario]->name;
    try {
      const auto [line, r] = plan.run_job(job, plan.matched_value(job, matched));
      store.add(line, name, job.planner, job.trial, r);
#pragma omp critical(porca_bench_progress)
      progress.tick();
    } catch (const std::exception& e) {
      failed.store(true, std::memory_order_relaxed);
#pragma omp critical(porca_bench_progress)
      if (error.empty()) error = name + "/" + job.planner + " trial " + std::to_string(job.trial) + ": " + e.what();
    }
  }
  if (!error.empty()) throw InputError(error);
}

/// Runs the jobs with the chosen runner; on failure the manifest says so (finished trials stay:
/// --resume continues once the cause is fixed).
void execute(const BenchPlan& plan, const std::vector<Job>& jobs, const MatchedValues& matched, int threads,
             MpiMaster* mpi, TrialStore& store, Progress& progress, nlohmann::json& manifest) {
  try {
    if (mpi) {
      mpi->run(jobs, matched, [&](const Job& j, const std::string& line, const sim::TrialResult& r) {
        store.add(line, plan.scenarios()[j.scenario]->name, j.planner, j.trial, r);
        progress.tick();
      });
    } else {
      run_local(plan, jobs, matched, threads, store, progress);
    }
  } catch (const InputError& e) {
    manifest["status"] = "failed";
    manifest["error"] = e.what();
    try {
      store.write_manifest(manifest);
    } catch (const InputError&) {
      // The disk that failed the trials may fail this too: the first error is the one to report,
      // and the manifest left says "running", never "complete".
    }
    throw;
  }
}

/// Table II from the store, in plan order: summary.json, summary.csv, the manifest completed.
nlohmann::json finish(const BenchPlan& plan, TrialStore& store, const MatchedValues& matched, nlohmann::json& manifest,
                      std::chrono::steady_clock::time_point wall_start, bool resumed) {
  std::vector<sim::TrialResult> results;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& s : plan.scenarios()) {
    for (const auto& p : plan.planners()) {
      order.emplace_back(s->name, p);
      for (long long i = 0; i < plan.trials(); ++i) results.push_back(*store.find(s->name, p, i));
    }
  }
  nlohmann::json summary = summarize(results, order);
  for (auto& row : summary["rows"]) {
    const auto& m = planners::planner_spec(row["planner"].get<std::string>()).matched;
    if (!m) continue;
    const auto values = matched.find(row["planner"].get<std::string>());
    const std::string sn = row["scenario"];
    row[m->key] = values != matched.end() && values->second.count(sn) ? nlohmann::json(values->second.at(sn))
                                                                      : nlohmann::json(nullptr);
  }
  if (plan.config().contains("extra")) summary["extra"] = plan.config()["extra"];
  store.write("summary.json", summary.dump(2) + "\n");
  store.write("summary.csv", summary_csv(summary));
  manifest["status"] = "complete";
  for (const planners::PlannerSpec* p : planners::planner_specs()) {
    // Recorded for every planner with a matched parameter (empty when not matched in this run).
    if (!p->matched) continue;
    const auto values = matched.find(p->name);
    manifest[matched_values_key(*p->matched)] =
        values != matched.end() ? nlohmann::json(values->second) : nlohmann::json::object();
  }
  manifest["finished"] = static_cast<long long>(std::time(nullptr));
  manifest["wall_time_s_this_invocation"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  double cpu_sum = 0.0;
  for (const auto& r : results) cpu_sum += r.wall_time_s;
  manifest["trial_wall_time_s_sum"] = cpu_sum;
  manifest["resumed"] = resumed;
  store.write_manifest(manifest);
  return summary;
}

}  // namespace

nlohmann::json run_bench(const BenchConfig& c) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Shard shard = c.shard.empty() ? Shard{} : parse_shard(c.shard, "--shard");
  if (c.mpi && shard.active()) throw InputError("--mpi with --shard: use one or the other");
  MpiSession session(c.mpi);  // throws InputError when this porca has no MPI
  const BenchPlan plan(c);
  if (session.rank() > 0) {
    run_mpi_worker(plan);
    return nullptr;
  }
  nlohmann::json config = plan.config();
  if (shard.active()) config["shard"] = shard.text();
  TrialStore store(c.out, config, c.resume, "--out",
                   [&plan](const nlohmann::json& j, const sim::TrialResult& r, const std::string& where) {
                     plan.check_record(j, r, where);
                   });
  const int threads = c.mpi ? 1 : (c.threads > 0 ? c.threads : omp_get_max_threads());
  nlohmann::json manifest = base_manifest(plan, config, threads, c.mpi ? session.size() : 0);
  store.write_manifest(manifest);
  std::unique_ptr<MpiMaster> master = c.mpi ? std::make_unique<MpiMaster>(plan) : nullptr;

  const long long planned = shard.active() ? static_cast<long long>(plan.jobs(0).size() / static_cast<std::size_t>(shard.n)) + 1
                                           : plan.total_jobs();
  Progress progress(planned, static_cast<long long>(store.size()), c.progress);
  execute(plan, pending(plan, store, 0, shard), {}, threads, master.get(), store, progress, manifest);
  if (shard.active()) {  // the matched Const-Speed trials and the summary come with porca merge
    manifest["status"] = "complete";
    manifest["finished"] = static_cast<long long>(std::time(nullptr));
    store.write_manifest(manifest);
    return {{"shard", shard.text()}, {"trials", store.size()}};
  }
  const MatchedValues matched =
      plan.matched_values([&](const std::string& s, const std::string& p, long long i) { return store.find(s, p, i); });
  execute(plan, pending(plan, store, 1, shard), matched, threads, master.get(), store, progress, manifest);
  if (master) master->stop();
  return finish(plan, store, matched, manifest, wall_start, c.resume);
}

nlohmann::json merge_shards(const std::vector<std::string>& dirs, const std::string& out, bool show_progress,
                            bool resume) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (dirs.empty()) throw InputError("porca merge: give the shard directories");
  for (const auto& d : dirs) require_utf8(d, "porca merge: shard directory");
  // Every shard: a complete shard of one plan.
  nlohmann::json config;
  std::string hash;
  long long n = 0;
  std::map<long long, std::string> by_k;
  for (const auto& d : dirs) {
    const std::string mf = (fs::path(d) / "manifest.json").string();
    const auto m = read_json_file(mf);
    if (!m.is_object() || !m.contains("config") || !m["config"].is_object() || !m["config"].contains("shard") ||
        !m.contains("request_hash") || !m["request_hash"].is_string()) {
      throw InputError(mf + ": not the manifest of a porca bench --shard run");
    }
    if (m.value("status", "") != "complete") {
      throw InputError(mf + ": the shard is not complete (status " + m.value("status", "?") + "; finish it with --resume)");
    }
    const Shard s = parse_shard(m["config"]["shard"].get<std::string>(), mf + ": /config/shard");
    nlohmann::json c = m["config"];
    c.erase("shard");
    if (config.is_null()) {
      config = c;
      hash = m["request_hash"].get<std::string>();
      n = s.n;
    } else if (c != config || m["request_hash"] != hash) {
      throw InputError(mf + ": a shard of another plan (its request hash " + m["request_hash"].get<std::string>() +
                       " is not " + hash + ")");
    } else if (s.n != n) {
      throw InputError(mf + ": shard " + s.text() + " of " + std::to_string(s.n) + ", the others of " + std::to_string(n));
    }
    if (!by_k.emplace(s.k, d).second) {
      throw InputError("porca merge: shard " + s.text() + " given twice (" + by_k[s.k] + " and " + d + ")");
    }
  }
  std::string missing;
  for (long long k = 1; k <= n; ++k) {
    if (!by_k.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(n);
  }
  if (!missing.empty()) throw InputError("porca merge: shards missing: " + missing);

  // The plan again, from the shards' configuration (the scenario files must be unchanged).
  BenchConfig bc;
  bc.scenarios.clear();
  for (const auto& s : config.at("scenarios")) bc.scenarios.push_back(s.at("file").get<std::string>());
  bc.planners = config.at("planners").get<std::vector<std::string>>();
  bc.trials = config.at("trials").get<long long>();
  bc.seed = config.at("seed").get<std::uint64_t>();
  for (const auto& [k, v] : config.at("params").items()) bc.params.push_back(k + "=" + v.get<std::string>());
  if (config.contains("set")) bc.set = config["set"].get<std::vector<std::string>>();
  if (config.contains("extra")) bc.extra = config["extra"];
  enter_absent_planners(bc.planners, bc.params);
  const BenchPlan plan(bc);
  if (plan.request_hash() != hash) {
    throw InputError("porca merge: the shards' plan " + hash + " is not this checkout's (" + plan.request_hash() +
                     "): a scenario file changed since they ran");
  }
  // Every trial line in the shard that owns it, once; every phase-0 job present.
  const auto phase0 = plan.jobs(0);
  std::map<std::tuple<std::string, std::string, long long>, std::size_t> index;
  for (std::size_t i = 0; i < phase0.size(); ++i) {
    index[{plan.scenarios()[phase0[i].scenario]->name, phase0[i].planner, phase0[i].trial}] = i;
  }
  std::vector<std::pair<std::string, sim::TrialResult>> lines;
  std::vector<std::tuple<std::string, std::string, long long>> keys;
  std::set<std::size_t> seen;
  for (const auto& [k, d] : by_k) {
    const Shard s{k, n};
    std::istringstream in(read_input_file((fs::path(d) / "trials.jsonl").string(), kMaxTrialsFileBytes,
                                          "a shard's trials.jsonl"));
    std::string line;
    long long number = 0;
    while (std::getline(in, line)) {
      ++number;
      const std::string where = (fs::path(d) / "trials.jsonl").string() + ":" + std::to_string(number);
      auto record = read_trial_record(line);
      if (!record) throw InputError(where + ": not a trial record");
      const auto& [j, r] = *record;
      plan.check_record(j, r, where);
      const auto key = std::make_tuple(r.scenario, r.planner, j.at("trial").get<long long>());
      const auto it = index.find(key);
      if (it == index.end() || !s.owns(it->second)) throw InputError(where + ": a trial this shard does not own");
      if (!seen.insert(it->second).second) throw InputError(where + ": a trial recorded twice (shards overlap)");
      lines.emplace_back(line, r);
      keys.push_back(key);
    }
  }
  if (seen.size() != phase0.size()) {
    throw InputError("porca merge: " + std::to_string(phase0.size() - seen.size()) + " of " +
                     std::to_string(phase0.size()) + " trials are missing from the shards");
  }
  TrialStore store(out, plan.config(), resume, "--out",
                   [&plan](const nlohmann::json& j, const sim::TrialResult& r, const std::string& where) {
                     plan.check_record(j, r, where);
                   });
  for (std::size_t i = 0; i < lines.size(); ++i) {
    store.add(lines[i].first, std::get<0>(keys[i]), std::get<1>(keys[i]), std::get<2>(keys[i]), lines[i].second);
  }
  nlohmann::json manifest = base_manifest(plan, plan.config(), omp_get_max_threads(), 0);
  manifest["merged_from"] = dirs;
  store.write_manifest(manifest);
  Progress progress(plan.total_jobs(), static_cast<long long>(store.size()), show_progress);
  const MatchedValues matched =
      plan.matched_values([&](const std::string& s, const std::string& p, long long i) { return store.find(s, p, i); });
  execute(plan, pending(plan, store, 1, Shard{}), matched, omp_get_max_threads(), nullptr, store, progress, manifest);
  return finish(plan, store, matched, manifest, wall_start, false);
}

}  // namespace porca::bench
