#include "bench/planner_bench.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "core/input_error.h"
#include "sim/scenario_settings.h"
#include "core/stats.h"
#include "core/rng.h"
#include "core/text_format.h"
#include "sim/trial.h"

namespace porca::bench {

namespace {

/// The recording planner, keeping what it was shown.
class Recorder final : public sim::Planner {
 public:
  explicit Recorder(std::unique_ptr<sim::Planner> driver) : drive_(std::move(driver)) {}
  std::string_view name() const override { return "recorder"; }
  sim::Command decide(const sim::Observation& obs, Rng& rng) override {
    sim::Observation copy = obs;
    if (paths_.empty() || paths_.back()->points() != obs.path->points()) {
      paths_.push_back(std::make_shared<const sim::Path>(*obs.path));  // own what obs points to
    }
    copy.path = paths_.back().get();
    observations_.push_back(std::move(copy));
    return drive_->decide(obs, rng);
  }
  std::vector<sim::Observation> observations_;
  std::vector<std::shared_ptr<const sim::Path>> paths_;

 private:
  std::unique_ptr<sim::Planner> drive_;
};

}  // namespace

std::vector<std::uint64_t> parse_seed_list(const std::string& text, const std::string& flag) {
  std::vector<std::uint64_t> seeds;
  std::size_t pos = 0;
  const auto bad = [&](const std::string& why) {
    return InputError(flag + " " + text + ": " + why + "; expected seeds or ranges like 1-5,8");
  };
  const auto number = [&](const std::string& s) {
    std::uint64_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
      throw bad("'" + s + "' is not a seed in [0, 2^64)");
    }
    return v;
  };
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string item = text.substr(pos, comma - pos);
    const std::size_t dash = item.find('-');
    if (dash == std::string::npos) {
      seeds.push_back(number(item));
    } else {
      const std::uint64_t lo = number(item.substr(0, dash)), hi = number(item.substr(dash + 1));
      if (hi < lo || hi - lo >= 100000) throw bad("range '" + item + "' is empty or longer than 100000");
      for (std::uint64_t s = lo; s <= hi; ++s) seeds.push_back(s);
    }
    if (seeds.size() > 100000) throw bad("more than 100000 seeds");
    pos = comma + 1;
  }
  return seeds;
}

double reference_workload_ms() {
  // Frozen: changing this code changes every stored ratio (results/perf_baseline.json).
  std::vector<double> times;
  for (int repeat = 0; repeat < 5; ++repeat) {
    const auto t0 = std::chrono::steady_clock::now();
    Rng rng(12345);
    double sink = 0.0;
    for (int round = 0; round < 40; ++round) {
      std::vector<double> v(20000);
      for (auto& x : v) x = rng.uniform();
      std::sort(v.begin(), v.end());
      for (const double x : v) sink += std::sqrt(x) * std::sin(x);
      // A small dense solve (Gaussian elimination on 24 x 24).
      constexpr int n = 24;
      double a[n][n + 1];
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j <= n; ++j) a[i][j] = rng.uniform() + (i == j ? n : 0.0);
      }
      for (int k = 0; k < n; ++k) {
        for (int i = k + 1; i < n; ++i) {
          const double f = a[i][k] / a[k][k];
          for (int j = k; j <= n; ++j) a[i][j] -= f * a[k][j];
        }
      }
      sink += a[n - 1][n];
    }
    const auto t1 = std::chrono::steady_clock::now();
    if (sink == 42.0) times.push_back(0.0);  // keeps the work observable
    times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return core::nearest_rank(times, 0.5);
}

nlohmann::json bench_planner(const PlannerBenchConfig& c) {
  if (c.seeds.empty()) throw InputError("--seeds: no seed given");
  if (c.decisions < 0 || c.decisions > 1000000) {
    throw InputError("--decisions " + std::to_string(c.decisions) + ": expected an integer in [0, 1000000]");
  }
  if (c.repeats < 1 || c.repeats > 1000) {
    throw InputError("--repeats " + std::to_string(c.repeats) + ": expected an integer in [1, 1000]");
  }
  const sim::ScenarioPtr compiled =
      sim::load_scenario(sim::resolve_scenario_path(c.scenario), sim::parse_settings(c.set, "--set"));
  const sim::Scenario& scenario = *compiled;
  planners::PlannerParams params;
  for (const auto& item : c.params) params.add(item);
  planners::validate_params(params);
  const planners::ScenarioContext context(compiled);
  // Bad names and values fail before recording; each planner's parameters are read once.
  const planners::ConfiguredPlanner tested = planners::configure_planner(c.planner, context, params);
  const planners::ConfiguredPlanner driver = planners::configure_planner(c.driver, context, params);

  std::vector<double> ms;
  sim::PlannerStatSums stat_sums;
  for (const std::uint64_t seed : c.seeds) {
    // The situations: a trial driven by the recording planner (Const-Speed by default, so that
    // they do not change when the planner under test does).
    Recorder recorder(driver.make());
    sim::run_trial(compiled, recorder, context.initial_path(), seed);
    auto& obs = recorder.observations_;
    if (c.decisions > 0 && obs.size() > static_cast<std::size_t>(c.decisions)) {
      obs.resize(static_cast<std::size_t>(c.decisions));
    }
    for (int r = 0; r < c.repeats; ++r) {
      auto planner = tested.make();
      Rng rng(derive_seed(seed, "planner"));
      for (const auto& o : obs) {
        const auto t0 = std::chrono::steady_clock::now();
        planner->decide(o, rng);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        stat_sums.add(planner->last_stats());
      }
    }
  }
  double sum = 0.0;
  for (const double x : ms) sum += x;
  const double reference = reference_workload_ms();
  const double median = core::nearest_rank(ms, 0.5);
  nlohmann::json out;
  out["scenario"] = scenario.name;
  out["planner"] = c.planner;
  out["recorded_with"] = c.driver;
  out["seeds"] = c.seeds;
  out["params"] = params.values();
  out["set"] = c.set;
  out["crowd_model"] = scenario.crowd.model;
  out["decisions"] = ms.size();
  out["ms"] = {{"median", median}, {"p95", core::nearest_rank(ms, 0.95)}, {"p99", core::nearest_rank(ms, 0.99)},
               {"max", core::nearest_rank(ms, 1.0)}, {"mean", ms.empty() ? 0.0 : sum / static_cast<double>(ms.size())}};
  const double count = ms.empty() ? 1.0 : static_cast<double>(ms.size());
  // The planner's own statistics, each as NAME_per_decision (trials, nodes, ... for DESPOT).
  for (const auto& [name, mean] : stat_sums.means(count)) out[name + "_per_decision"] = mean;
  out["reference_ms"] = reference;
  out["ratio_to_reference"] = reference > 0 ? median / reference : 0.0;
  return out;
}

}  // namespace porca::bench
