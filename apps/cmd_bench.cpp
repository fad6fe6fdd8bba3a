// porca bench (Table II), porca sweep (parameter grids), porca plot (SVG of a summary),
// porca check-regression (CI's comparison against committed thresholds).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench.h"
#include "bench/summary.h"
#include "commands.h"
#include "sim/crowd_file.h"
#include "sim/input_error.h"
#include "sim/json_reader.h"

namespace porca::cli {

namespace {

std::vector<std::string> split_list(const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const auto& item : items) {
    std::stringstream s(item);
    std::string part;
    while (std::getline(s, part, ',')) {
      if (!part.empty()) out.push_back(part);
    }
  }
  return out;
}

void print_table(const nlohmann::json& summary) {
  std::cout << "scenario            planner               trials  success  collision  travel_s  accel/decel\n";
  for (const auto& r : summary["rows"]) {
    char line[256];
    const auto v = [](const nlohmann::json& x) { return x.is_null() ? NAN : x.get<double>(); };
    std::snprintf(line, sizeof line, "%-19s %-21s %6lld  %7.3f  %9.3f  %8.2f  %11.1f\n",
                  r["scenario"].get<std::string>().c_str(), r["planner"].get<std::string>().c_str(),
                  r["trials"].get<long long>(), v(r["success_rate"]["value"]),
                  v(r["collision_rate"]["value"]), v(r["travel_time_s"]["value"]),
                  v(r["accel_decel"]["value"]));
    std::cout << line;
  }
}

struct SweepOptions {
  std::string scenario;
  std::string planner;
  std::vector<std::string> grid;  // NAME=V1,V2,...
  long long trials = 30;
  int threads = 0;
  std::uint64_t seed = 1;
  std::string out = "runs/sweep";
  std::vector<std::string> params;
};

void run_sweep(const SweepOptions& o) {
  if (o.trials <= 0) throw InputError("--trials " + std::to_string(o.trials) + ": must be >= 1");
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
  for (const auto& g : o.grid) {
    const auto eq = g.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 >= g.size()) {
      throw InputError("--param '" + g + "': expected NAME=V1,V2,... (NAME as PLANNER.NAME or NAME)");
    }
    std::string name = g.substr(0, eq);
    if (name.find('.') == std::string::npos) name = o.planner + "." + name;
    std::vector<std::string> values = split_list({g.substr(eq + 1)});
    if (values.empty()) throw InputError("--param '" + g + "': no values");
    axes.emplace_back(name, values);
  }
  if (axes.empty()) throw InputError("--param: give at least one NAME=V1,V2,...");
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(o.out, ec) && !fs::is_empty(o.out, ec)) {
    throw InputError("--out " + o.out + ": directory is not empty");
  }
  // The Cartesian product, last axis fastest.
  std::vector<std::size_t> idx(axes.size(), 0);
  nlohmann::json rows = nlohmann::json::array();
  int combo = 0;
  while (true) {
    bench::BenchConfig c;
    c.scenarios = {o.scenario};
    c.planners = {o.planner};
    c.trials = o.trials;
    c.threads = o.threads;
    c.seed = o.seed;
    c.params = o.params;
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t a = 0; a < axes.size(); ++a) {
      c.params.push_back(axes[a].first + "=" + axes[a].second[idx[a]]);
      values[axes[a].first] = axes[a].second[idx[a]];
    }
    c.extra = {{"sweep", values}};
    c.out = (fs::path(o.out) / ("combo-" + std::to_string(combo))).string();
    const auto summary = bench::run_bench(c);
    auto row = summary["rows"][0];
    row["params"] = values;
    rows.push_back(row);
    std::cout << row.dump() << "\n" << std::flush;
    ++combo;
    std::size_t a = axes.size();
    while (a > 0) {
      --a;
      if (++idx[a] < axes[a].second.size()) break;
      idx[a] = 0;
      if (a == 0) {
        a = axes.size() + 1;
        break;
      }
    }
    if (a == axes.size() + 1) break;
  }
  nlohmann::json out = {{"rows", rows}};
  write_file_atomically((fs::path(o.out) / "sweep.json").string(), out.dump(2) + "\n");
  std::string csv = bench::summary_csv(out);
  // Prefix the parameter columns.
  std::stringstream in(csv);
  std::string line, result;
  std::getline(in, line);
  std::string head;
  for (const auto& [name, v] : axes) head += name + ",";
  result = head + line + "\n";
  std::size_t r = 0;
  while (std::getline(in, line)) {
    std::string prefix;
    for (const auto& [name, v] : axes) prefix += rows[r]["params"][name].get<std::string>() + ",";
    result += prefix + line + "\n";
    ++r;
  }
  write_file_atomically((fs::path(o.out) / "sweep.csv").string(), result);
}

/// One SVG per metric: a bar per (scenario, planner) with its 95% interval.
void plot(const std::string& dir, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const auto summary = read_json_file((fs::path(dir) / "summary.json").string());
  if (!summary.contains("rows")) throw InputError(dir + "/summary.json: no rows");
  const std::vector<std::pair<std::string, std::string>> metrics = {
      {"success_rate", "Success rate"}, {"collision_rate", "Collision rate (successful trials)"},
      {"travel_time_s", "Travel time, s (successful trials)"},
      {"accel_decel", "ACCELERATE + DECELERATE actions (successful trials)"}};
  const char* colors[] = {"#7f7f7f", "#ff7f0e", "#9467bd", "#2ca02c", "#d62728", "#1f77b4"};
  std::vector<std::string> planners;
  std::vector<std::string> scen;
  for (const auto& r : summary["rows"]) {
    const std::string p = r["planner"], s = r["scenario"];
    if (std::find(planners.begin(), planners.end(), p) == planners.end()) planners.push_back(p);
    if (std::find(scen.begin(), scen.end(), s) == scen.end()) scen.push_back(s);
  }
  fs::create_directories(out_dir);
  for (const auto& [key, title] : metrics) {
    double ymax = 0.0;
    for (const auto& r : summary["rows"]) {
      const auto& m = r[key];
      if (!m["ci95"][1].is_null()) ymax = std::max(ymax, m["ci95"][1].get<double>());
      if (!m["value"].is_null()) ymax = std::max(ymax, m["value"].get<double>());
    }
    if (key.find("rate") != std::string::npos) ymax = 1.0;
    if (ymax <= 0) ymax = 1.0;
    const double W = 760, H = 380, left = 60, bottom = 60, top = 40;
    const double group = (W - left - 20) / static_cast<double>(scen.size());
    const double bar = group / (static_cast<double>(planners.size()) + 1.5);
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
        << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg << "<text x=\"" << left << "\" y=\"22\" font-size=\"14\">" << title << "</text>\n";
    const auto y = [&](double v) { return H - bottom - (H - bottom - top) * v / ymax; };
    for (int t = 0; t <= 4; ++t) {
      const double v = ymax * t / 4;
      svg << "<line x1=\"" << left << "\" x2=\"" << W - 20 << "\" y1=\"" << y(v) << "\" y2=\"" << y(v)
          << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y(v) + 4
          << "\" text-anchor=\"end\">" << (std::round(v * 100) / 100) << "</text>\n";
    }
    for (std::size_t si = 0; si < scen.size(); ++si) {
      const double gx = left + group * static_cast<double>(si);
      svg << "<text x=\"" << gx + group / 2 << "\" y=\"" << H - bottom + 18 << "\" text-anchor=\"middle\">"
          << scen[si] << "</text>\n";
      for (std::size_t pi = 0; pi < planners.size(); ++pi) {
        for (const auto& r : summary["rows"]) {
          if (r["scenario"] != scen[si] || r["planner"] != planners[pi]) continue;
          const auto& m = r[key];
          const double x = gx + bar * (0.75 + static_cast<double>(pi));
          if (m["value"].is_null()) {
            svg << "<text x=\"" << x + bar / 2 << "\" y=\"" << y(0) - 4 << "\" text-anchor=\"middle\">-</text>\n";
            continue;
          }
          const double v = m["value"];
          svg << "<rect x=\"" << x << "\" y=\"" << y(v) << "\" width=\"" << bar * 0.9 << "\" height=\""
              << y(0) - y(v) << "\" fill=\"" << colors[pi % 6] << "\"/>\n";
          if (!m["ci95"][0].is_null()) {
            const double lo = m["ci95"][0], hi = m["ci95"][1];
            const double cx = x + bar * 0.45;
            svg << "<line x1=\"" << cx << "\" x2=\"" << cx << "\" y1=\"" << y(lo) << "\" y2=\"" << y(hi)
                << "\" stroke=\"black\"/><line x1=\"" << cx - 3 << "\" x2=\"" << cx + 3 << "\" y1=\"" << y(hi)
                << "\" y2=\"" << y(hi) << "\" stroke=\"black\"/><line x1=\"" << cx - 3 << "\" x2=\"" << cx + 3
                << "\" y1=\"" << y(lo) << "\" y2=\"" << y(lo) << "\" stroke=\"black\"/>\n";
          }
        }
      }
    }
    for (std::size_t pi = 0; pi < planners.size(); ++pi) {
      const double lx = left + 130.0 * static_cast<double>(pi);
      svg << "<rect x=\"" << lx << "\" y=\"" << H - 22 << "\" width=\"10\" height=\"10\" fill=\"" << colors[pi % 6]
          << "\"/><text x=\"" << lx + 14 << "\" y=\"" << H - 13 << "\">" << planners[pi] << "</text>\n";
    }
    svg << "</svg>\n";
    write_file_atomically((fs::path(out_dir) / (key + ".svg")).string(), svg.str());
  }
}

/// Compares a summary with committed thresholds; throws InputError naming the failing rows.
void check_regression(const std::string& summary_file, const std::string& thresholds_file) {
  const auto summary = read_json_file(summary_file);
  const auto th = read_json_file(thresholds_file);
  if (!th.contains("rows")) throw InputError(thresholds_file + ": expected {\"rows\": [...]}");
  std::string failures;
  int checked = 0;
  for (const auto& t : th["rows"]) {
    const nlohmann::json* row = nullptr;
    for (const auto& r : summary["rows"]) {
      if (r["scenario"] == t["scenario"] && r["planner"] == t["planner"]) row = &r;
    }
    const std::string name = t["scenario"].get<std::string>() + "/" + t["planner"].get<std::string>();
    if (!row) {
      failures += name + ": missing from the summary; ";
      continue;
    }
    ++checked;
    const auto value = [](const nlohmann::json& m) { return m["value"].is_null() ? 0.0 : m["value"].get<double>(); };
    const double sr = value((*row)["success_rate"]);
    const double cr = value((*row)["collision_rate"]);
    if (t.contains("min_success_rate") && sr < t["min_success_rate"].get<double>()) {
      failures += name + ": success rate " + std::to_string(sr) + " < " +
                  std::to_string(t["min_success_rate"].get<double>()) + "; ";
    }
    if (t.contains("max_success_rate") && sr > t["max_success_rate"].get<double>()) {
      failures += name + ": success rate " + std::to_string(sr) + " > " +
                  std::to_string(t["max_success_rate"].get<double>()) + "; ";
    }
    if (t.contains("max_collision_rate") && cr > t["max_collision_rate"].get<double>()) {
      failures += name + ": collision rate " + std::to_string(cr) + " > " +
                  std::to_string(t["max_collision_rate"].get<double>()) + "; ";
    }
  }
  if (!failures.empty()) throw InputError("regression: " + failures);
  std::cout << "check-regression: " << checked << " rows within thresholds\n";
}

}  // namespace

void add_bench_commands(CLI::App& app) {
  auto c = std::make_shared<bench::BenchConfig>();
  auto scen = std::make_shared<std::vector<std::string>>();
  auto plan = std::make_shared<std::vector<std::string>>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* b = app.add_subcommand("bench", "Run scenarios x planners x trials; write Table II (the paper's full run by default)");
  b->add_option("--scenarios", *scen, "Comma-separated scenario names or files, or all (default)");
  b->add_option("--planners", *plan, "Comma-separated planner names, or all (default)");
  b->add_option("--trials", c->trials, "Trials per scenario and planner (default 300)");
  b->add_option("--threads", c->threads, "OpenMP threads across trials (default: every core)");
  b->add_option("--seed", c->seed, "Base seed (default 1)");
  b->add_option("--out", c->out, "Output directory (default runs/bench)");
  b->add_flag("--resume", c->resume, "Continue the run in --out (same configuration)");
  b->add_option("--param", c->params, "Planner parameter PLANNER.NAME=VALUE (repeatable)");
  b->add_flag("--quiet", *quiet, "No progress on stderr");
  b->callback([c, scen, plan, quiet] {
    bench::BenchConfig cfg = *c;
    if (!scen->empty()) cfg.scenarios = split_list(*scen);
    if (!plan->empty()) cfg.planners = split_list(*plan);
    cfg.progress = !*quiet;
    const auto summary = bench::run_bench(cfg);
    print_table(summary);
  });

  auto s = std::make_shared<SweepOptions>();
  CLI::App* sw = app.add_subcommand("sweep", "Run a grid of planner parameter values; one summary row per combination");
  sw->add_option("--scenario", s->scenario, "Scenario name or file")->required();
  sw->add_option("--planner", s->planner, "Planner name")->required();
  sw->add_option("--param", s->grid, "NAME=V1,V2,... (repeatable; the Cartesian product is run)")->required();
  sw->add_option("--fixed", s->params, "A fixed parameter PLANNER.NAME=VALUE (repeatable)");
  sw->add_option("--trials", s->trials, "Trials per combination (default 30)");
  sw->add_option("--threads", s->threads, "OpenMP threads across trials");
  sw->add_option("--seed", s->seed, "Base seed");
  sw->add_option("--out", s->out, "Output directory (default runs/sweep)");
  sw->callback([s] { run_sweep(*s); });

  auto pd = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* pl = app.add_subcommand("plot", "Draw a bench directory's summary as SVG, one file per metric");
  pl->add_option("dir", pd->first, "A porca bench output directory")->required();
  pl->add_option("--out", pd->second, "Where to write the SVGs (default DIR/plots)");
  pl->callback([pd] { plot(pd->first, pd->second.empty() ? pd->first + "/plots" : pd->second); });

  auto cr = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* ch = app.add_subcommand("check-regression", "Compare a summary.json with thresholds; exit 2 naming failing rows");
  ch->add_option("summary", cr->first, "summary.json")->required();
  ch->add_option("thresholds", cr->second, "results/regression.json")->required();
  ch->callback([cr] { check_regression(cr->first, cr->second); });
}

}  // namespace porca::cli
