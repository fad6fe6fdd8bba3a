#include "bench/sweep.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <map>
#include <set>

#include "bench/bench.h"
#include "bench/directory_lock.h"
#include "viz/plot.h"
#include "bench/summary.h"
#include "planners/registry.h"
#include "planners/trial_setup.h"
#include "sim/crowd_file.h"
#include "core/input_error.h"
#include "core/json_reader.h"
#include "sim/scenario_settings.h"

namespace porca::bench {

namespace fs = std::filesystem;

namespace {

struct Axis {
  std::string name;  ///< PLANNER.NAME, or the scenario field.
  bool scenario_field = false;
  std::vector<std::string> values;
};

Axis parse_axis(const std::string& item, bool scenario_field, const std::vector<std::string>& planners) {
  const std::string flag = scenario_field ? "--set" : "--param";
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 >= item.size()) {
    throw InputError(flag + " '" + item + "': expected NAME=V1,V2,...");
  }
  Axis a;
  a.scenario_field = scenario_field;
  a.name = item.substr(0, eq);
  if (!scenario_field && a.name.find('.') == std::string::npos) {
    if (planners.size() != 1) {
      throw InputError("--param '" + item + "': with several planners, name it PLANNER.NAME");
    }
    a.name = planners[0] + "." + a.name;
  }
  for (const auto& v : sim::split_values(item.substr(eq + 1))) {
    if (v.empty()) throw InputError(flag + " '" + item + "': an empty value");
    a.values.push_back(v);
  }
  std::set<std::string> seen;
  for (const auto& v : a.values) {
    if (!seen.insert(v).second) throw InputError(flag + " '" + item + "': value '" + v + "' given twice");
  }
  return a;
}

struct Combination {
  std::vector<std::string> params;  ///< fixed + this combination's PLANNER.NAME=VALUE
  std::vector<std::string> set;     ///< FIELD=VALUE
  nlohmann::json axes = nlohmann::json::object();
};

std::vector<Combination> combinations(const std::vector<Axis>& axes, const std::vector<std::string>& fixed) {
  std::vector<Combination> out;
  std::vector<std::size_t> idx(axes.size(), 0);
  while (true) {
    Combination c;
    c.params = fixed;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const std::string item = axes[a].name + "=" + axes[a].values[idx[a]];
      (axes[a].scenario_field ? c.set : c.params).push_back(item);
      c.axes[axes[a].name] = axes[a].values[idx[a]];
    }
    out.push_back(std::move(c));
    // The last axis fastest.
    std::size_t a = axes.size();
    while (a > 0 && ++idx[a - 1] == axes[a - 1].values.size()) idx[--a] = 0;
    if (a == 0) return out;
  }
}

/// What `planner`'s trials in `combo` depend on: the values of the axes that name it, of every
/// scenario field swept, and, for a planner matched to another in the run (Const-Speed to
/// POMDP-PORCA's speed), that planner's too. Combinations with the same key give the same trials,
/// so each key runs once.
std::string planner_key(const std::string& planner, const Combination& combo, const std::vector<Axis>& axes,
                        const SweepConfig& c) {
  std::string key;
  for (const auto& a : axes) {
    if (a.scenario_field || a.name.substr(0, a.name.find('.')) == planner) {
      key += a.name + "=" + combo.axes[a.name].get<std::string>() + ";";
    }
  }
  const auto& m = planners::planner_spec(planner).matched;
  if (m && std::find(c.planners.begin(), c.planners.end(), m->to) != c.planners.end()) {
    const std::string own = planner + "." + m->param;
    const auto named = [&](const std::string& item) { return item.substr(0, item.find('=')) == own; };
    const bool given = std::any_of(c.fixed.begin(), c.fixed.end(), named) ||
                       std::any_of(axes.begin(), axes.end(), [&](const Axis& a) { return a.name == own; });
    if (!given) key += "matched:" + planner_key(m->to, combo, axes, c);
  }
  return key;
}

}  // namespace

nlohmann::json run_sweep(const SweepConfig& c) {
  if (c.planners.empty()) throw InputError("--planner: give at least one planner");
  if (c.trials < 1 || c.trials > kMaxTrials) {
    throw InputError("--trials " + std::to_string(c.trials) + ": expected an integer in [1, " + std::to_string(kMaxTrials) + "]");
  }
  if (c.param_axes.empty() && c.set_axes.empty()) {
    throw InputError("give at least one --param NAME=V1,V2,... or --set FIELD=V1,V2,...");
  }
  std::vector<Axis> axes;
  std::set<std::string> names;
  for (const auto& item : c.param_axes) axes.push_back(parse_axis(item, false, c.planners));
  for (const auto& item : c.set_axes) axes.push_back(parse_axis(item, true, c.planners));
  for (const auto& f : c.fixed) names.insert(f.substr(0, f.find('=')));
  for (const auto& a : axes) {
    if (!names.insert(a.name).second) {
      throw InputError("'" + a.name + "' is swept twice (or swept and fixed): give each name once");
    }
  }
  std::size_t total = 1;
  for (const auto& a : axes) {
    total *= a.values.size();
    if (total > 10000) throw InputError("the sweep has more than 10000 combinations");
  }
  const auto combos = combinations(axes, c.fixed);

  // Validate every combination (scenario fields, planner parameters) before the first trial.
  const std::string file = sim::resolve_scenario_path(c.scenario);
  for (const auto& combo : combos) {
    const sim::ScenarioPtr s = sim::load_scenario(file, sim::parse_settings(combo.set, "--set"));
    planners::PlannerParams params;
    for (const auto& item : combo.params) params.add(item);
    planners::validate_params(params);
    const planners::ScenarioContext context(s);
    for (const auto& p : c.planners) (void)planners::configure_planner(p, context, params);
  }

  std::error_code ec;
  if (fs::exists(c.out, ec) && !fs::is_directory(c.out, ec)) {
    throw InputError("--out " + c.out + ": exists and is not a directory");
  }
  if (!c.resume && fs::is_directory(c.out, ec) && !directory_is_empty(c.out)) {
    throw InputError("--out " + c.out + ": directory is not empty (use --resume to continue the sweep in it)");
  }
  fs::create_directories(c.out, ec);
  if (ec) throw InputError("--out " + c.out + ": cannot create the directory (" + ec.message() + ")");
  const DirectoryLock lock(c.out, "--out");
  nlohmann::json sweep;
  sweep["scenario"] = c.scenario;
  sweep["planners"] = c.planners;
  sweep["trials"] = c.trials;
  sweep["seed"] = c.seed;
  sweep["fixed"] = c.fixed;
  sweep["axes"] = nlohmann::json::array();
  for (const auto& a : axes) {
    sweep["axes"].push_back({{"name", a.name}, {"kind", a.scenario_field ? "set" : "param"}, {"values", a.values}});
  }
  // The grid is the sweep's identity: a resume with other values, axes, planners or trials would
  // drop or mix rows, so it is refused, as bench refuses a resume of another plan.
  const fs::path request_file = fs::path(c.out) / "sweep_request.json";
  if (c.resume && fs::exists(request_file, ec)) {
    const nlohmann::json old = read_json_file(request_file.string());
    if (old != sweep) {
      throw InputError("--resume: " + request_file.string() +
                       " was written for another sweep (scenario, planners, trials, seed, fixed values or axes "
                       "differ); use a new --out");
    }
  } else if (c.resume && !directory_is_empty(c.out)) {
    throw InputError("--resume: " + c.out + " holds no sweep_request.json (not a sweep directory of this porca)");
  } else {
    write_file_atomically(request_file.string(), sweep.dump(2) + "\n");
  }
  sweep["rows"] = nlohmann::json::array();
  // Each planner's rows by its key (planner_key): a planner no swept value touches runs once.
  std::map<std::pair<std::string, std::string>, std::pair<nlohmann::json, std::size_t>> done;
  for (std::size_t k = 0; k < combos.size(); ++k) {
    std::map<std::string, std::string> key;  // planner -> what its trials here depend on
    std::vector<std::string> to_run;
    for (const auto& p : c.planners) {
      key[p] = planner_key(p, combos[k], axes, c);
      if (!done.count({p, key[p]})) to_run.push_back(p);
    }
    if (c.progress) {
      std::cerr << "porca sweep: combination " << k + 1 << "/" << combos.size() << " " << combos[k].axes.dump()
                << (to_run.empty() ? " (every planner's trials as before)" : "") << "\n";
    }
    if (!to_run.empty()) {
      BenchConfig b;
      b.scenarios = {file};
      b.planners = to_run;
      b.trials = c.trials;
      b.threads = c.threads;
      b.seed = c.seed;
      for (const auto& item : combos[k].params) {  // only the parameters of the planners run
        if (std::find(to_run.begin(), to_run.end(), item.substr(0, item.find('.'))) != to_run.end()) b.params.push_back(item);
      }
      b.set = combos[k].set;
      b.progress = c.progress;
      b.extra = {{"sweep", combos[k].axes}};
      b.out = (fs::path(c.out) / ("combo-" + std::to_string(k))).string();
      b.resume = c.resume && fs::exists(fs::path(b.out) / "manifest.json", ec);
      const auto summary = run_bench(b);
      for (const auto& row : summary["rows"]) {
        const std::string p = row.at("planner").get<std::string>();
        done[{p, key.at(p)}] = {row, k};
      }
    }
    for (const auto& p : c.planners) {
      const auto& [summary_row, ran_in] = done.at({p, key.at(p)});
      nlohmann::json row = summary_row;
      row["axes"] = combos[k].axes;
      nlohmann::json params = nlohmann::json::object(), set = nlohmann::json::object();
      for (const auto& a : axes) (a.scenario_field ? set : params)[a.name] = combos[k].axes[a.name];
      row["params"] = params;
      row["set"] = set;
      row["run_in"] = "combo-" + std::to_string(ran_in);  // where its trials are (shared when untouched)
      sweep["rows"].push_back(row);
    }
  }
  write_file_atomically((fs::path(c.out) / "sweep.json").string(), sweep.dump(2) + "\n");
  write_file_atomically((fs::path(c.out) / "sweep.csv").string(), sweep_csv(sweep));
  viz::plot_sweep(sweep, (fs::path(c.out) / "plots").string());
  return sweep;
}

std::string sweep_csv(const nlohmann::json& sweep) {
  std::vector<std::string> columns;
  for (const auto& a : sweep.at("axes")) columns.push_back(a.at("name").get<std::string>());
  return summary_csv(sweep, columns);
}

}  // namespace porca::bench
