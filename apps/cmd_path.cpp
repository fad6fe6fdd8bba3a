// porca path: hybrid A* from the scenario's vehicle start to its goal.
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "core/output_file.h"
#include "planners/path/hybrid_astar.h"
#include "sim/crowd_file.h"
#include "core/input_error.h"
#include "sim/scenario.h"
#include "core/text_format.h"

namespace porca::cli {

namespace {

struct PathOptions {
  std::string scenario;
  std::string out;
  bool force = false;
  int repeats = 1;
};

void run_path(const PathOptions& o) {
  if (!o.out.empty()) prepare_output_file(o.out, o.force, "--out");
  const auto scenario = sim::load_scenario(sim::resolve_scenario_path(o.scenario));
  const planners::HybridAStar planner(scenario);
  planners::PathPlan plan;
  std::vector<double> ms;
  for (int i = 0; i < o.repeats; ++i) {
    plan = planner.plan(scenario->vehicle.start);
    ms.push_back(plan.ms);
  }
  if (!plan.found) {
    throw InputError(scenario->file + ": /vehicle/goal: no path from /vehicle/start to the goal (" +
                     std::to_string(plan.nodes) +
                     " nodes expanded): it is enclosed or too narrow for the footprint");
  }
  std::sort(ms.begin(), ms.end());
  nlohmann::json line = {{"length_m", plan.length_m},
                         {"nodes", plan.nodes},
                         {"ms", ms[ms.size() / 2]},
                         {"repeats", o.repeats}};
  if (!o.out.empty()) {
    nlohmann::json file;
    file["scenario"] = scenario->name;
    file["length_m"] = plan.length_m;
    file["points"] = nlohmann::json::array();
    file["headings"] = nlohmann::json::array();
    for (const auto& p : plan.poses) {
      file["points"].push_back({p.position.x(), p.position.y()});
      file["headings"].push_back(p.heading);
    }
    write_file_atomically(o.out, file.dump() + "\n", o.force ? Replace::kAllowed : Replace::kNever);
  }
  std::cout << line.dump() << "\n";
}

}  // namespace

void add_path_commands(CLI::App& app) {
  auto o = std::make_shared<PathOptions>();
  CLI::App* p = app.add_subcommand("path", "Plan the vehicle's path with hybrid A*; print {length_m, nodes, ms}");
  p->add_option("--scenario", o->scenario, "Scenario name or file")->required();
  p->add_option("--out", o->out, "Write the path as JSON {points: [[x, y], ...], headings}");
  p->add_flag("--force", o->force, "Overwrite --out if it exists");
  p->add_option("--repeats", o->repeats, "Plan this many times and report the median ms")
      ->check(CLI::Range(1, 1000));
  p->callback([o] { run_path(*o); });
}

}  // namespace porca::cli
