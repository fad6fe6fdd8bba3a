#include "sim/trial.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "core/json_reader.h"
#include "core/stats.h"
#include "core/text_format.h"
#include "sim/metric_spec.h"
#include "sim/trace.h"
#include "sim/vehicle.h"
#include "sim/world.h"

namespace porca::sim {

namespace {

/// What the vehicle's sensors give at this moment (a planner never sees more): its own pose, speed
/// and place on the path, the people present and the other vehicles.
void sense(const World& world, const Path& path, bool replanned, Observation& obs) {
  obs.time = world.time();
  obs.vehicle = world.vehicle().pose;
  obs.speed = world.vehicle().speed;
  obs.path = &path;
  obs.path_arc = replanned ? path.project(obs.vehicle.position) : world.vehicle().path_arc;
  obs.pedestrians.clear();
  for (const auto& p : world.pedestrians()) {
    if (p.present) obs.pedestrians.push_back({p.id, p.agent.position, p.agent.velocity, p.agent.radius});
  }
  obs.vehicles = world.other_vehicles();
}

/// The decision-time statistics of a trial (ms per decision).
void summarize_planning(const std::vector<double>& planning_ms, TrialResult& r) {
  if (planning_ms.empty()) return;
  double sum = 0.0;
  for (const double x : planning_ms) sum += x;
  r.planning_ms_mean = sum / static_cast<double>(planning_ms.size());
  r.planning_ms_p50 = core::nearest_rank(planning_ms, 0.50);
  r.planning_ms_p95 = core::nearest_rank(planning_ms, 0.95);
  r.planning_ms_p99 = core::nearest_rank(planning_ms, 0.99);
  r.planning_ms_max = core::nearest_rank(planning_ms, 1.0);
}

}  // namespace

std::shared_ptr<const Path> waypoint_path(const Scenario& scenario) {
  if (scenario.path.plan) {
    throw InputError(scenario.file + ": /path: \"plan\" needs the path planner");
  }
  return std::make_shared<const Path>(scenario.path.waypoints);
}

struct TrialRun::Meters {
  std::vector<std::pair<const MetricSpec*, std::unique_ptr<TrialMeter>>> list;
};

namespace {

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

TrialRun::TrialRun(const ScenarioPtr& compiled, std::string planner, std::shared_ptr<const Path> path,
                   std::uint64_t seed, TrialOptions options)
    : scenario_(compiled),
      seed_(seed),
      options_(std::move(options)),
      world_rng_(derive_seed(seed, "world")),
      vehicle_rng_(derive_seed(seed, "vehicle")),
      planner_rng_(derive_seed(seed, "planner")),
      path_(std::move(path)),
      meters_(std::make_unique<Meters>()),
      wall_start_s_(seconds_now()) {
  const Scenario& scenario = *scenario_;
  Rng crowd_rng(derive_seed(seed, "crowd"));
  const auto& spec = scenario.vehicle;
  VehicleState start;
  start.pose = spec.start;
  start.speed = spec.start_speed;
  start.path_arc = path_->project(start.pose.position);
  world_ = std::make_unique<World>(scenario_, generate_crowd(scenario, crowd_rng), start);

  TrialResult& r = record_;
  r.scenario = scenario.name;
  r.planner = std::move(planner);
  r.seed = seed;
  r.pedestrians = static_cast<int>(world_->pedestrians().size());
  if (scenario.recording) r.human_travel_time_s = scenario.recording->human_travel_time_s;
  r.min_clearance_m = world_->clearance();

  if (options_.trace) start_trace(*options_.trace, scenario, r.planner, seed, *path_, *world_);
  if (options_.on_step) options_.on_step(*world_);
  for (const MetricSpec* m : metric_specs()) {
    if (m->meter) meters_->list.emplace_back(m, m->meter(scenario));
  }
}

TrialRun::~TrialRun() = default;

double TrialRun::time_limit() const { return scenario_->simulation.time_limit; }

bool TrialRun::done() const {
  constexpr double eps = 1e-9;
  return reached_ || world_->time() >= time_limit() - eps;
}

const Observation& TrialRun::observe() {
  if (observed_) return obs_;
  replanned_ = nullptr;
  if (options_.replan && !done()) {
    if (auto p = options_.replan(world_->vehicle().pose, *path_)) {
      path_ = std::move(p);
      replanned_ = path_.get();
    }
  }
  sense(*world_, *path_, replanned_ != nullptr, obs_);
  observed_ = true;
  return obs_;
}

void TrialRun::step(const Command& cmd, double ms, const DecisionStats& stats, const nlohmann::json& decision_info) {
  if (done()) throw std::logic_error("TrialRun::step: the trial is over");
  observe();  // a caller that decided without looking still re-plans as the loop does
  observed_ = false;
  TrialResult& r = record_;
  const auto& spec = scenario_->vehicle;
  const auto& simspec = scenario_->simulation;
  World& world = *world_;
  planning_ms_.push_back(ms);
  stat_sums_.add(stats);
  if (stats.timeout) ++r.timeouts;
  ++r.decisions;
  const Path* replanned = replanned_;
  if (cmd.path && !cmd.path->empty()) {
    path_ = cmd.path;
    replanned = path_.get();
  }
  if (!cmd.target_speed) {
    if (cmd.action == SpeedAction::kAccelerate) ++r.accelerations;
    if (cmd.action == SpeedAction::kDecelerate) ++r.decelerations;
  }
  const double speed = next_speed(spec, simspec.planner_period, world.vehicle().speed, cmd, vehicle_rng_);
  const double dt = simspec.physics_dt();
  for (int sub = 0; sub < simspec.substeps; ++sub) {
    const double steering = cmd.steering ? std::clamp(*cmd.steering, -spec.max_steer, spec.max_steer)
                                         : pure_pursuit_steering(spec, world.vehicle(), *path_);
    const auto& hits = world.step(speed, steering, *path_, world_rng_);
    if (options_.on_step) options_.on_step(world);
    for (auto& [metric, meter] : meters_->list) meter->step(world, cmd, dt);
    r.collisions += static_cast<int>(hits.size());
    r.contacts += static_cast<int>(world.last_contacts().size());
    r.vehicle_contacts += static_cast<int>(world.last_vehicle_contacts().size());
    r.min_clearance_m = std::min(r.min_clearance_m, world.last_min_clearance());
    r.distance_m += speed * dt;
    if (options_.trace) {
      append_step(*options_.trace, false, world, sub == 0 ? cmd.action : SpeedAction::kMaintain, hits,
                  world.last_contacts(), sub == 0 ? replanned : nullptr,
                  sub == 0 ? decision_info : nlohmann::json(nullptr));
    }
    if ((world.vehicle().pose.position - spec.goal).norm() <= spec.goal_tolerance) {
      reached_ = true;
      break;
    }
  }
}

TrialResult TrialRun::result() {
  if (finished_) return record_;
  TrialResult r = record_;
  r.reached_goal = reached_;
  r.sim_time_s = world_->time();
  r.travel_time_s = world_->time();
  r.collided = r.collisions > 0;
  r.mean_speed = r.sim_time_s > 0 ? r.distance_m / r.sim_time_s : 0.0;
  for (const auto& [metric, meter] : meters_->list) r.measures.emplace_back(metric->name, meter->value(r));
  summarize_planning(planning_ms_, r);
  if (r.decisions > 0) r.planner_stats = stat_sums_.means(static_cast<double>(r.decisions));
  r.wall_time_s = seconds_now() - wall_start_s_;
  r.realtime_factor = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  if (done()) {
    if (options_.trace) finish_trace(*options_.trace, r.to_json(false));
    record_ = r;
    finished_ = true;
  }
  return r;
}

TrialResult run_trial(const ScenarioPtr& scenario, Planner& planner, std::shared_ptr<const Path> path,
                      std::uint64_t seed, const TrialOptions& options) {
  TrialRun run(scenario, std::string(planner.name()), std::move(path), seed, options);
  while (!run.done()) {
    const Observation& obs = run.observe();
    const auto t0 = std::chrono::steady_clock::now();
    Command cmd = planner.decide(obs, run.planner_rng());
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    run.step(cmd, ms, planner.last_stats(), options.trace ? planner.decision_info() : nlohmann::json(nullptr));
  }
  return run.result();
}

void PlannerStatSums::add(const DecisionStats& stats) {
  for (const auto& v : stats.values) {
    auto it = std::find_if(sums_.begin(), sums_.end(), [&](const auto& s) { return s.first == v.name; });
    if (it == sums_.end()) it = sums_.insert(sums_.end(), {v.name, 0.0});
    it->second += v.value;
  }
}

std::vector<std::pair<std::string, double>> PlannerStatSums::means(double decisions) const {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [name, sum] : sums_) out.emplace_back(name, sum / decisions);
  return out;
}

double TrialResult::planner_stat(std::string_view name) const {
  for (const auto& [n, v] : planner_stats) {
    if (n == name) return v;
  }
  return 0.0;
}

nlohmann::json TrialResult::to_json(bool with_timing) const {
  nlohmann::json j;
  j["scenario"] = scenario;
  j["planner"] = planner;
  j["seed"] = seed;
  j["reached_goal"] = reached_goal;
  j["travel_time_s"] = travel_time_s;
  j["collisions"] = collisions;
  j["collided"] = collided;
  j["contacts"] = contacts;
  j["accelerations"] = accelerations;
  j["decelerations"] = decelerations;
  j["min_clearance_m"] = std::isfinite(min_clearance_m) ? nlohmann::json(min_clearance_m)
                                                        : nlohmann::json(nullptr);
  j["distance_m"] = distance_m;
  j["mean_speed"] = mean_speed;
  j["decisions"] = decisions;
  // Under its first name, for every planner: trials.jsonl files from before planner_stats have it.
  j["despot_trials_per_decision"] = planner_stat("trials");
  j["pedestrians"] = pedestrians;
  j["sim_time_s"] = sim_time_s;
  for (const auto& [name, value] : measures) j[name] = value ? nlohmann::json(*value) : nlohmann::json(nullptr);
  if (human_travel_time_s) {
    j["vehicle_contacts"] = vehicle_contacts;
    j["human_travel_time_s"] = *human_travel_time_s;
    // Our travel time over the human driver's on the same clip (null when we did not arrive).
    j["time_vs_human"] = reached_goal ? nlohmann::json(travel_time_s / *human_travel_time_s) : nlohmann::json(nullptr);
  }
  if (!with_timing) return j;
  j["planning_ms"] = {{"mean", planning_ms_mean}, {"p50", planning_ms_p50},
                      {"p95", planning_ms_p95},   {"p99", planning_ms_p99},
                      {"max", planning_ms_max}};
  j["timeouts"] = timeouts;
  // With the timing: a search budgeted by wall clock (trials = 0) reports different counts
  // in identical runs.
  if (!planner_stats.empty()) {
    nlohmann::json stats = nlohmann::json::object();
    for (const auto& [name, value] : planner_stats) stats[name] = value;
    j["planner_stats"] = std::move(stats);
  }
  j["wall_time_s"] = wall_time_s;
  j["realtime_factor"] = realtime_factor;
  return j;
}

namespace {

/// A record's seed: an unsigned 64-bit integer (JsonValue::integer stops at 2^63 - 1).
std::uint64_t record_seed(JsonValue& record) {
  JsonValue v = record.at("seed");
  if (!v.raw().is_number_unsigned() && !(v.raw().is_number_integer() && v.raw().get<long long>() >= 0)) {
    v.fail("an unsigned integer");
  }
  return v.raw().get<std::uint64_t>();
}

}  // namespace

TrialResult TrialResult::from_json(const nlohmann::json& j) {
  // Every field checked before it is converted (JsonValue): nlohmann's get<int>() of 1e300 is
  // undefined behaviour, not an exception (found by fuzz_trials_record).
  JsonValue rec(j, "trial record", "");
  constexpr long long lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
  const auto count = [&](const char* key) { return static_cast<int>(rec.at(key).integer(lo, hi)); };
  const auto number = [&](const char* key) { return rec.at(key).number(); };
  TrialResult r;
  r.scenario = rec.at("scenario").string();
  r.planner = rec.at("planner").string();
  r.seed = record_seed(rec);
  r.reached_goal = rec.at("reached_goal").boolean();
  r.travel_time_s = number("travel_time_s");
  r.collisions = count("collisions");
  r.collided = rec.at("collided").boolean();
  r.contacts = count("contacts");
  r.accelerations = count("accelerations");
  r.decelerations = count("decelerations");
  r.min_clearance_m =
      rec.at("min_clearance_m").raw().is_null() ? std::numeric_limits<double>::infinity() : number("min_clearance_m");
  r.distance_m = number("distance_m");
  r.mean_speed = number("mean_speed");
  r.decisions = count("decisions");
  JsonValue pm = rec.at("planning_ms");
  r.planning_ms_mean = pm.at("mean").number();
  r.planning_ms_p50 = pm.at("p50").number();
  r.planning_ms_p95 = pm.at("p95").number();
  r.planning_ms_p99 = pm.at("p99").number();
  r.planning_ms_max = pm.at("max").number();
  r.timeouts = count("timeouts");
  if (rec.has("planner_stats")) {
    JsonValue stats = rec.at("planner_stats");
    if (!stats.is_object()) stats.fail("an object");
    for (const auto& [name, value] : stats.raw().items()) r.planner_stats.emplace_back(name, stats.at(name).number());
  } else if (const double trials = number("despot_trials_per_decision"); trials != 0.0) {
    r.planner_stats.emplace_back("trials", trials);  // a record from before planner_stats
  }
  r.pedestrians = count("pedestrians");
  r.sim_time_s = number("sim_time_s");
  for (const MetricSpec* m : metric_specs()) {
    if (!m->meter || !rec.has(m->name)) continue;
    JsonValue v = rec.at(m->name);
    r.measures.emplace_back(m->name, v.raw().is_null() ? std::nullopt : std::optional<double>(v.number()));
  }
  if (rec.has("human_travel_time_s")) {
    r.human_travel_time_s = number("human_travel_time_s");
    r.vehicle_contacts = count("vehicle_contacts");
  }
  r.wall_time_s = number("wall_time_s");
  r.realtime_factor = number("realtime_factor");
  return r;
}

}  // namespace porca::sim
