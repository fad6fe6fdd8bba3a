// porca crowd: simulate a crowd from an agents file. porca crowd-bench: the reference library's
// Circle benchmark at constant density, timed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/planner_bench.h"
#include "commands.h"
#include "core/output_file.h"
#include "sim/model_spec.h"
#include "models/preferred_velocity.h"
#include "sim/crowd_file.h"
#include "sim/crowd_sim.h"
#include "core/input_error.h"
#include "core/text_format.h"

namespace porca::cli {

namespace {

struct CrowdOptions {
  std::string agents;
  std::string obstacles;
  std::string model = "orca";
  double dt = 0.1;
  double time_horizon = 3.0;
  double time_horizon_obst = 3.0;
  double neighbor_dist = 10.0;
  int max_neighbors = 10;
  int steps = 100;
  std::string out;
  bool force = false;
};

void run_crowd(const CrowdOptions& o) {
  const nlohmann::json params = {{"time_horizon", o.time_horizon}, {"time_horizon_obst", o.time_horizon_obst},
                                 {"neighbor_dist", o.neighbor_dist}, {"max_neighbors", o.max_neighbors}};
  const auto model = sim::make_model(o.model, params, "porca crowd --model " + o.model);

  // Read and validate everything before the output file is touched.
  prepare_output_file(o.out, o.force, "--out");
  std::vector<CrowdAgentSpec> specs = read_agents_csv(o.agents);
  // The trajectory is built in memory and written at once (about 64 bytes a row): bounded.
  constexpr double kMaxRows = 16e6;
  const double rows = (static_cast<double>(o.steps) + 1.0) * static_cast<double>(specs.size());
  if (rows > kMaxRows) {
    throw InputError("--steps " + std::to_string(o.steps) + " with " + std::to_string(specs.size()) +
                     " agents: " + format_double(rows) + " rows of output; at most 16000000 (about 1 GB): fewer steps or agents");
  }
  std::vector<models::Polygon> polygons;
  if (!o.obstacles.empty()) polygons = read_obstacles_json(o.obstacles);

  CrowdSimulation sim(std::move(specs), std::move(polygons), *model, o.dt);
  std::string csv = "step,id,x,y,vx,vy\n";
  csv.reserve(csv.size() + static_cast<std::size_t>(o.steps + 1) * sim.agents().size() * 64);
  sim.append_rows(0, csv);
  for (int k = 1; k <= o.steps; ++k) {
    sim.step();
    sim.append_rows(k, csv);
  }
  write_file_atomically(o.out, csv, o.force ? Replace::kAllowed : Replace::kNever);
}

struct BenchOptions {
  std::string model = "orca";
  int n = 1000;
  int steps = 200;
  int threads = 1;
  int repeats = 3;
};

/// The Circle example of the reference library with the circle's radius growing with N so that
/// the density (and so the work per agent) stays the same: 0.8 N m.
double time_circle(const models::MotionModel& model, const BenchOptions& o) {
  const double dt = 0.25;
  std::vector<models::Agent> agents(static_cast<std::size_t>(o.n));
  std::vector<models::Vec2> goals(agents.size());
  const double ring = 0.8 * o.n;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const double angle = static_cast<double>(i) * 2.0 * std::numbers::pi / o.n;
    agents[i].position = ring * models::Vec2(std::cos(angle), std::sin(angle));
    agents[i].radius = 1.5;
    agents[i].max_speed = 2.0;
    goals[i] = -agents[i].position;
  }
  models::ModelWorkspace ws;
  ws.threads = o.threads;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < o.steps; ++k) {
    for (std::size_t i = 0; i < agents.size(); ++i) {
      agents[i].pref_velocity =
          models::preferred_velocity_toward(agents[i].position, goals[i], 1.0, dt);
    }
    models::step_crowd(model, agents, nullptr, {}, dt, ws);
  }
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  return wall.count();
}

void run_crowd_bench(const BenchOptions& o) {
  // The reference library's Circle example's values (its neighbour distance 15 m, horizons 10 s).
  const nlohmann::json params = {{"time_horizon", 10.0}, {"time_horizon_obst", 10.0}, {"neighbor_dist", 15.0},
                                 {"max_neighbors", 10}};
  const auto model = sim::make_model(o.model, params, "porca crowd-bench --model " + o.model);
  std::vector<double> walls;
  for (int r = 0; r < o.repeats; ++r) walls.push_back(time_circle(*model, o));
  std::vector<double> sorted = walls;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double agent_steps = static_cast<double>(o.n) * o.steps;
  // The same fixed workload planner-bench divides by: CI compares the ratio, not the time.
  const double reference_ms = bench::reference_workload_ms();
  nlohmann::json line = {{"bench", "crowd-circle"},
                         {"model", o.model},
                         {"agents", o.n},
                         {"steps", o.steps},
                         {"threads", o.threads},
                         {"repeats", o.repeats},
                         {"wall_s", median},
                         {"ns_per_agent_step", median / agent_steps * 1e9},
                         {"ns_per_agent_step_min", sorted.front() / agent_steps * 1e9},
                         {"ns_per_agent_step_max", sorted.back() / agent_steps * 1e9},
                         {"reference_ms", reference_ms},
                         {"ratio_to_reference", median * 1e3 / reference_ms}};
  std::cout << line.dump() << std::endl;
}

}  // namespace

void add_crowd_commands(CLI::App& app) {
  auto crowd_opts = std::make_shared<CrowdOptions>();
  CLI::App* crowd = app.add_subcommand("crowd", "Simulate a crowd from an agents CSV");
  crowd->add_option("--agents", crowd_opts->agents,
                    "Agents CSV: id,x,y,vx,vy,radius,max_speed,goal_x,goal_y,pref_speed[,pvx,pvy]")
      ->required();
  crowd->add_option("--obstacles", crowd_opts->obstacles,
                    "Obstacles JSON: {\"obstacles\": [[[x,y],...],...]}, counter-clockwise");
  crowd->add_option("--model", crowd_opts->model, "a motion model (porca list)")
      ->capture_default_str();
  crowd->add_option("--dt", crowd_opts->dt, "Time step (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  crowd->add_option("--time-horizon", crowd_opts->time_horizon, "ORCA horizon for agents (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  crowd->add_option("--time-horizon-obst", crowd_opts->time_horizon_obst,
                    "ORCA horizon for obstacles (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  crowd->add_option("--neighbor-dist", crowd_opts->neighbor_dist,
                    "Neighbours strictly closer than this count (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  crowd->add_option("--max-neighbors", crowd_opts->max_neighbors, "Nearest neighbours used")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  crowd->add_option("--steps", crowd_opts->steps, "Steps to simulate")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  crowd->add_option("--out", crowd_opts->out, "Trajectory CSV: step,id,x,y,vx,vy")->required();
  crowd->add_flag("--force", crowd_opts->force, "Overwrite --out if it exists");
  crowd->callback([crowd_opts] { run_crowd(*crowd_opts); });

  auto bench_opts = std::make_shared<BenchOptions>();
  CLI::App* bench = app.add_subcommand(
      "crowd-bench", "Time the Circle benchmark (N agents to their antipodes) and print JSON");
  bench->add_option("--model", bench_opts->model, "a motion model (porca list)")->capture_default_str();
  bench->add_option("--n", bench_opts->n, "Agents")->check(CLI::Range(1, 100000))->required();
  bench->add_option("--steps", bench_opts->steps, "Steps per repeat")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  bench->add_option("--threads", bench_opts->threads, "Threads inside one step")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  bench->add_option("--repeats", bench_opts->repeats, "Repeats; the median is reported")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  bench->callback([bench_opts] { run_crowd_bench(*bench_opts); });
}

}  // namespace porca::cli
