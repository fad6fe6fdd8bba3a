// porca run (one trial), porca validate (scenario files), porca list (what there is).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "core/output_file.h"
#include "sim/model_spec.h"
#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "sim/crowd_file.h"
#include "core/input_error.h"
#include "core/text_format.h"
#include "core/rng.h"
#include "sim/scenario.h"
#include "sim/scenario_settings.h"
#include "sim/world.h"

namespace porca::cli {

namespace {

struct RunOptions {
  std::string scenario;
  std::string planner;
  std::uint64_t seed = 1;
  std::int64_t bench_trial = -1;   ///< >= 0: the seed of this trial of a `porca bench` run.
  std::uint64_t base_seed = 1;     ///< That run's --seed.
  std::string trace;
  double speed = 0.0;
  std::vector<std::string> params;
  std::vector<std::string> set;    ///< Scenario fields FIELD=VALUE, as `porca bench --set`.
  bool force = false;
};

planners::PlannerParams collect_params(const std::vector<std::string>& items) {
  planners::PlannerParams p;
  for (const auto& i : items) p.add(i);
  planners::validate_params(p);
  return p;
}

void run_one(const RunOptions& o) {
  const auto scenario = sim::load_scenario(sim::resolve_scenario_path(o.scenario), sim::parse_settings(o.set, "--set"));
  auto params = collect_params(o.params);
  for (const auto& [key, value] : params.values()) {
    if (key.substr(0, key.find('.')) != o.planner) {
      throw InputError("--param " + key + "=" + value + ": a parameter of another planner than --planner " + o.planner);
    }
  }
  if (o.speed > 0) {
    // Shorthand for --param PLANNER.speed=V, for the planners that have a speed parameter.
    std::string with_speed;
    bool has_speed = false;
    for (const planners::PlannerSpec* spec : planners::planner_specs()) {
      for (const auto& param : spec->params) {
        if (param.name != "speed") continue;
        with_speed += (with_speed.empty() ? "" : ", ") + spec->name;
        has_speed = has_speed || spec->name == o.planner;
      }
    }
    if (!has_speed) throw InputError("--speed: only for a planner with a speed parameter (" + with_speed + ")");
    params.set(o.planner + ".speed", format_double(o.speed));
  }
  const std::uint64_t seed =
      o.bench_trial >= 0 ? trial_seed(o.base_seed, scenario->name, static_cast<std::uint64_t>(o.bench_trial)) : o.seed;
  if (!o.trace.empty()) prepare_output_file(o.trace, o.force, "--trace");
  std::string trace;
  const auto result =
      planners::run_named_trial(scenario, o.planner, params, seed, o.trace.empty() ? nullptr : &trace);
  if (!o.trace.empty()) write_file_atomically(o.trace, trace, o.force ? Replace::kAllowed : Replace::kNever);
  std::cout << result.to_json().dump() << "\n";
}

/// One file's verdict: its pedestrians, goals and obstacles, or every error found in it (each
/// field's own; what only follows from another's is not repeated, InputErrorCollector).
std::vector<std::string> validate_one(const std::string& f, std::string& summary) {
  InputErrorCollector errors;
  std::vector<std::string> all;
  try {
    const auto s = sim::load_scenario(sim::resolve_scenario_path(f));
    if (errors.errors().empty()) {
      // What a run would reject too: no path to the goal (a planned route), a crowd the
      // generators cannot place (seed 0's draw).
      const planners::ScenarioContext context(s);
      Rng rng(derive_seed(0, "crowd"));
      const auto crowd = sim::generate_crowd(*s, rng);
      summary = "(" + std::to_string(crowd.size()) + " pedestrians, " + std::to_string(s->goals.size()) + " goals, " +
                std::to_string(s->obstacles.size()) + " obstacles)";
    }
    all = errors.errors();
  } catch (const InputError& e) {
    all = errors.errors();
    if (std::find(all.begin(), all.end(), std::string(e.what())) == all.end()) all.push_back(e.what());
  }
  return all;
}

void validate(const std::vector<std::string>& files) {
  int bad = 0;
  for (const auto& f : files) {
    std::string summary;
    const auto errors = validate_one(f, summary);
    for (const auto& message : errors) std::cerr << "porca: error: " << message << "\n";
    if (errors.empty()) {
      std::cout << "ok " << f << " " << summary << "\n";
    } else {
      ++bad;
    }
  }
  if (bad) throw ExitCode{2};
}

void list() {
  for (const auto& f : sim::shipped_scenarios()) {
    std::string desc;
    try {
      desc = sim::load_scenario(f)->description;
    } catch (const InputError& e) {
      desc = std::string("(invalid: ") + e.what() + ")";
    }
    std::cout << "scenario  " << std::filesystem::path(f).stem().string() << "  " << desc << "\n";
  }
  for (const planners::PlannerSpec* p : planners::planner_specs()) {
    std::cout << "planner   " << p->name << "  " << p->summary << "\n";
    for (const auto& param : p->params) {
      std::cout << "            --param " << p->name << "." << param.name << "  " << core::describe_field(param) << "\n";
    }
  }
  for (const sim::ModelSpec* m : sim::model_specs()) {
    std::cout << "model     " << m->name << "  " << m->summary << "\n";
    for (const auto& param : m->params) {
      std::cout << "            crowd.params." << param.name << "  " << core::describe_field(param) << "\n";
    }
  }
}

}  // namespace

void add_run_commands(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run one trial and print its metrics as one JSON line");
  run->add_option("--scenario", o->scenario, "Scenario name (scenarios/NAME.json) or file")->required();
  run->add_option("--planner", o->planner, "Planner name (see `porca list`)")->required();
  auto* seed = run->add_option("--seed", o->seed,
                               "Trial seed (the crowd and all noise derive from it); default 1 when neither --seed nor --bench-trial is given");
  run->add_option("--bench-trial", o->bench_trial,
                  "Use the seed of trial K of a `porca bench` run (its seed: --base-seed) instead of --seed")
      ->check(CLI::Range(static_cast<std::int64_t>(0), static_cast<std::int64_t>(100000)))
      ->excludes(seed);
  run->add_option("--base-seed", o->base_seed, "The --seed of the bench run that --bench-trial refers to (default 1)");
  run->add_option("--trace", o->trace, "Write every step of the trial to this JSON file");
  run->add_option("--speed", o->speed, "the planner's speed, m/s, for planners with a speed parameter (same as --param PLANNER.speed=V)")
      ->check(CLI::PositiveNumber);
  run->add_option("--param", o->params, "Planner parameter PLANNER.NAME=VALUE (repeatable)");
  run->add_option("--set", o->set,
                  "Scenario field FIELD=VALUE before validation, as porca bench --set (e.g. crowd.model=social-force)");
  run->add_flag("--force", o->force, "Overwrite the --trace file if it exists");
  run->callback([o] { run_one(*o); });

  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* val = app.add_subcommand("validate", "Check scenario files (exit 2 if any is bad)");
  val->add_option("files", *files, "Scenario files or names")->required();
  val->callback([files] { validate(*files); });

  CLI::App* ls = app.add_subcommand("list", "Name the scenarios, planners and motion models");
  ls->callback([] { list(); });
}

}  // namespace porca::cli
