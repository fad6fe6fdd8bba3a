// porca bench (Table II), porca sweep (grids of parameters and scenario fields), porca plot (SVG
// of a summary), porca check-regression (CI's comparison against committed thresholds). Flags
// only: the work is in src/bench.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench.h"
#include "viz/plot.h"
#include "bench/regression.h"
#include "bench/sweep.h"
#include "planners/registry.h"
#include "commands.h"
#include "core/input_error.h"
#include "core/json_reader.h"

namespace porca::cli {

namespace {

/// Comma-separated items; an empty list (`--planners ,`) is an error naming the flag.
std::vector<std::string> split_list(const std::vector<std::string>& items, const std::string& flag) {
  std::vector<std::string> out;
  for (const auto& item : items) {
    std::stringstream s(item);
    std::string part;
    while (std::getline(s, part, ',')) {
      if (!part.empty()) out.push_back(part);
    }
  }
  if (out.empty()) throw InputError(flag + ": no name given");
  return out;
}

/// One cell: the value with `decimals`, or "-" when no trial counted (no success to time).
std::string cell(const nlohmann::json& x, int width, int decimals, bool& blank) {
  char buf[64];
  if (x.is_null()) {
    blank = true;
    std::snprintf(buf, sizeof buf, "%*s", width, "-");
  } else {
    std::snprintf(buf, sizeof buf, "%*.*f", width, decimals, x.get<double>());
  }
  return buf;
}

void print_table(const nlohmann::json& summary) {
  std::cout << "scenario            planner               trials  success  collision  travel_s  accel/decel\n";
  bool blank = false;
  for (const auto& r : summary["rows"]) {
    char head[128];
    std::snprintf(head, sizeof head, "%-19s %-21s %6lld", r["scenario"].get<std::string>().c_str(),
                  r["planner"].get<std::string>().c_str(), r["trials"].get<long long>());
    std::cout << head << "  " << cell(r["success_rate"]["value"], 7, 3, blank) << "  "
              << cell(r["collision_rate"]["value"], 9, 3, blank) << "  " << cell(r["travel_time_s"]["value"], 8, 2, blank)
              << "  " << cell(r["accel_decel"]["value"], 11, 1, blank) << "\n";
  }
  if (blank) std::cout << "-: no successful trial (collision rate, travel time and accel/decel count successes only)\n";
}

}  // namespace

void add_bench_commands(CLI::App& app) {
  auto c = std::make_shared<bench::BenchConfig>();
  auto scen = std::make_shared<std::vector<std::string>>();
  auto plan = std::make_shared<std::vector<std::string>>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* b = app.add_subcommand("bench", "Run scenarios x planners x trials; write Table II (the paper's full run by default)");
  b->add_option("--scenarios", *scen, "Comma-separated scenario names or files, or all (default)");
  b->add_option("--planners", *plan,
                "Comma-separated planner names, or paper (the paper's five, the default), or all (every planner)");
  b->add_option("--trials", c->trials, "Trials per scenario and planner (default 300)");
  b->add_option("--threads", c->threads, "OpenMP threads across trials (default: every core)");
  b->add_option("--seed", c->seed, "Base seed (default 1)");
  b->add_option("--out", c->out, "Output directory (default runs/bench)");
  b->add_flag("--resume", c->resume, "Continue the run in --out (same configuration)");
  b->add_option("--param", c->params, "Planner parameter PLANNER.NAME=VALUE (repeatable)");
  b->add_option("--set", c->set, "Scenario field FIELD=VALUE, e.g. crowd.generators.0.count=20 (repeatable)");
  b->add_flag("--quiet", *quiet, "No progress on stderr");
  b->add_option("--shard", c->shard, "Run only shard K/N of the jobs into --out (join shards with porca merge)");
  b->add_flag("--mpi", c->mpi, "Run under mpirun: rank 0 hands out the jobs to the other ranks");
  b->callback([c, scen, plan, quiet] {
    bench::BenchConfig cfg = *c;
    if (!scen->empty()) cfg.scenarios = split_list(*scen, "--scenarios");
    if (!plan->empty()) cfg.planners = split_list(*plan, "--planners");
    cfg.progress = !*quiet;
    const auto summary = bench::run_bench(cfg);
    if (summary.is_null()) return;  // an MPI worker rank
    if (summary.contains("shard")) {
      std::cout << summary.dump() << "\n";
      return;
    }
    print_table(summary);
  });

  auto merge_dirs = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>();
  auto merge_quiet = std::make_shared<bool>(false);
  auto merge_resume = std::make_shared<bool>(false);
  CLI::App* mg = app.add_subcommand("merge", "Join the shard directories of one porca bench --shard plan into one run");
  mg->add_option("dirs", *merge_dirs, "Shard directories (every K of N)")->required();
  mg->add_option("--out", *merge_out, "The joined run's directory (new)")->required();
  mg->add_flag("--quiet", *merge_quiet, "No progress on stderr");
  mg->add_flag("--resume", *merge_resume, "Continue an interrupted merge into --out");
  mg->callback([merge_dirs, merge_out, merge_quiet, merge_resume] {
    print_table(bench::merge_shards(*merge_dirs, *merge_out, !*merge_quiet, *merge_resume));
  });

  auto s = std::make_shared<bench::SweepConfig>();
  auto one = std::make_shared<std::string>();
  auto many = std::make_shared<std::vector<std::string>>();
  auto sweep_quiet = std::make_shared<bool>(false);
  CLI::App* sw = app.add_subcommand(
      "sweep", "Run a grid of planner parameters and scenario fields; one summary row per combination and planner");
  sw->add_option("--scenario", s->scenario, "Scenario name or file")->required();
  sw->add_option("--planner", *one, "Planner name");
  sw->add_option("--planners", *many, "Comma-separated planner names, or paper (the paper's five), or all");
  sw->add_option("--param", s->param_axes, "NAME=V1,V2,... (PLANNER.NAME; repeatable; the Cartesian product is run)");
  sw->add_option("--set", s->set_axes, "Scenario field FIELD=V1,V2,... (e.g. crowd.generators.0.count=10,20,30,40)");
  sw->add_option("--fixed", s->fixed, "A fixed parameter PLANNER.NAME=VALUE (repeatable)");
  sw->add_option("--trials", s->trials, "Trials per combination (default 30)");
  sw->add_option("--threads", s->threads, "OpenMP threads across trials");
  sw->add_option("--seed", s->seed, "Base seed");
  sw->add_option("--out", s->out, "Output directory (default runs/sweep)");
  sw->add_flag("--resume", s->resume, "Continue the sweep in --out");
  sw->add_flag("--quiet", *sweep_quiet, "No progress on stderr");
  sw->callback([s, one, many, sweep_quiet] {
    bench::SweepConfig cfg = *s;
    if (!one->empty()) cfg.planners.push_back(*one);
    if (!many->empty()) {
      for (const auto& p : split_list(*many, "--planners")) {
        if (p == "all" || p == "paper") {
          for (const auto& k : p == "all" ? planners::planner_names() : planners::paper_planner_names()) {
            cfg.planners.push_back(k);
          }
        } else {
          cfg.planners.push_back(p);
        }
      }
    }
    cfg.progress = !*sweep_quiet;
    const auto sweep = bench::run_sweep(cfg);
    for (const auto& row : sweep["rows"]) {
      std::cout << nlohmann::json{{"axes", row["axes"]}, {"planner", row["planner"]},
                                  {"success_rate", row["success_rate"]["value"]},
                                  {"collision_rate", row["collision_rate"]["value"]},
                                  {"travel_time_s", row["travel_time_s"]["value"]}}.dump()
                << "\n";
    }
  });

  struct PlotOptions {
    std::string dir, out;
    bool force = false;
  };
  auto pd = std::make_shared<PlotOptions>();
  CLI::App* pl = app.add_subcommand("plot", "Draw a bench or sweep directory's results as SVG, one file per metric");
  pl->add_option("dir", pd->dir, "A porca bench or porca sweep output directory")->required();
  pl->add_option("--out", pd->out, "Where to write the SVGs (default DIR/plots)");
  pl->add_flag("--force", pd->force, "Overwrite SVGs that exist");
  pl->callback([pd] {
    const std::filesystem::path dir(pd->dir);
    const std::string out = pd->out.empty() ? pd->dir + "/plots" : pd->out;
    std::error_code ec;
    if (!std::filesystem::exists(dir / "summary.json", ec) && std::filesystem::exists(dir / "sweep.json", ec)) {
      viz::plot_sweep(read_json_file((dir / "sweep.json").string()), out, pd->force);
      return;
    }
    const std::string file = (dir / "summary.json").string();
    viz::plot_summary(read_json_file(file), out, file, pd->force);
  });

  auto cr = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* ch = app.add_subcommand(
      "check-regression", "Compare a summary.json with thresholds; exit 3 naming failing rows (2: bad input)");
  ch->add_option("summary", cr->first, "summary.json")->required();
  ch->add_option("thresholds", cr->second, "results/regression.json")->required();
  auto only_present = std::make_shared<bool>(false);
  ch->add_flag("--only-present", *only_present,
               "Check only the threshold rows the summary has (a run of a subset); at least one must match");
  ch->callback([cr, only_present] {
    const auto result = bench::check_regression(read_json_file(cr->first), cr->first,
                                                read_json_file(cr->second), cr->second, *only_present);
    if (!result.failures.empty()) {
      for (const auto& f : result.failures) std::cerr << "porca: regression: " << f << "\n";
      throw ExitCode{3};
    }
    std::cout << "check-regression: " << result.checked << " rows within thresholds";
    if (*only_present) std::cout << " (" << result.absent << " absent from the summary, not checked)";
    std::cout << "\n";
  });
}

}  // namespace porca::cli
