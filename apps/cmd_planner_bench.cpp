// porca planner-bench: decision times alone, on recorded situations.
#include <iostream>
#include <memory>

#include "bench/planner_bench.h"
#include "commands.h"

namespace porca::cli {

void add_planner_bench_commands(CLI::App& app) {
  auto c = std::make_shared<bench::PlannerBenchConfig>();
  auto seeds = std::make_shared<std::string>("1-5");
  auto reference_only = std::make_shared<bool>(false);
  CLI::App* b = app.add_subcommand(
      "planner-bench", "Time a planner's decisions on recorded situations (Const-Speed trials); one JSON line");
  b->add_option("--scenario", c->scenario, "Scenario name or file")->required();
  b->add_option("--planner", c->planner, "Planner name (default pomdp-porca)");
  b->add_option("--seeds", *seeds, "Trial seeds, e.g. 1-5,8 (default 1-5)");
  b->add_option("--decisions", c->decisions, "Decisions per seed, from the start (default: all)");
  b->add_option("--repeats", c->repeats, "Feed each sequence this many times (default 1)");
  b->add_option("--param", c->params, "Planner parameter PLANNER.NAME=VALUE (repeatable)");
  b->add_option("--set", c->set, "Scenario field FIELD=VALUE, as porca bench --set (e.g. crowd.model=social-force)");
  b->add_option("--recorded-with", c->driver, "The planner that drives the recorded trials (default const-speed)");
  b->callback([c, seeds] {
    bench::PlannerBenchConfig cfg = *c;
    cfg.seeds = bench::parse_seed_list(*seeds, "--seeds");
    std::cout << bench::bench_planner(cfg).dump() << "\n";
  });
}

}  // namespace porca::cli
