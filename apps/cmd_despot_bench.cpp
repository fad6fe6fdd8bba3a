// porca despot-bench: our DESPOT on RockSample, to compare with the published values and the
// reference implementation.
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "examples/rocksample/rocksample.h"
#include "core/input_error.h"

namespace porca::cli {

namespace {

struct DespotBenchOptions {
  std::string problem = "rocksample";
  examples::RockSampleEvaluation evaluation;
};

void run_bench(const DespotBenchOptions& o) {
  if (o.problem != "rocksample") {
    throw InputError("--problem " + o.problem + ": unknown problem (problems: rocksample)");
  }
  const auto line = examples::evaluate_rocksample(o.evaluation, [&](int run, double ret) {
    std::cerr << "despot-bench: run " << run + 1 << "/" << o.evaluation.runs << " return " << ret << "\n";
  });
  std::cout << line.dump() << "\n";
}

}  // namespace

void add_despot_bench_commands(CLI::App& app) {
  auto o = std::make_shared<DespotBenchOptions>();
  CLI::App* b = app.add_subcommand("despot-bench", "Run our DESPOT on RockSample; print one JSON line");
  b->add_option("--problem", o->problem, "rocksample");
  b->add_option("--size", o->evaluation.size, "Grid size n")->check(CLI::Range(2, 30));
  b->add_option("--rocks", o->evaluation.rocks, "Number of rocks k")->check(CLI::Range(1, 30));
  b->add_option("--runs", o->evaluation.runs, "Episodes")->check(CLI::Range(1, 100000));
  b->add_option("--scenarios", o->evaluation.scenarios, "K, scenarios per search")->check(CLI::Range(1, 100000));
  b->add_option("--time-per-move", o->evaluation.time_per_move, "Seconds per move (when --trials is 0)")
      ->check(CLI::Range(0.0, 3600.0));
  b->add_option("--trials", o->evaluation.trials, "Fixed trials per move (deterministic); 0: use time")
      ->check(CLI::Range(0LL, 100000000LL));
  b->add_option("--threads", o->evaluation.threads, "OpenMP threads inside a search")->check(CLI::Range(1, 256));
  b->add_option("--seed", o->evaluation.seed, "Base seed");
  b->callback([o] { run_bench(*o); });
}

}  // namespace porca::cli
