#include "planners/dynamic_hybrid_astar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <unordered_set>

#include "models/vehicle_footprint.h"
#include "core/input_error.h"
#include "sim/vehicle.h"

namespace porca::planners {

namespace {

/// Something the search must not touch, predicted at constant velocity: p + t v, radius r.
struct MovingDisc {
  Vec2 p, v;
  double r;
};

/// The pedestrians within `range` and the other vehicles' covering discs, widened by `margin`.
std::vector<MovingDisc> moving_discs(const sim::Observation& obs, double range, double margin) {
  std::vector<MovingDisc> out;
  for (const auto& p : obs.pedestrians) {
    if ((p.position - obs.vehicle.position).norm() <= range) out.push_back({p.position, p.velocity, p.radius + margin});
  }
  for (const auto& v : obs.vehicles) {
    std::array<models::FootprintDisc, models::kMaxFootprintDiscs> discs;
    const int n = models::vehicle_discs(v, discs);
    for (int k = 0; k < n; ++k) {
      const auto& d = discs[static_cast<std::size_t>(k)];
      if ((d.center - obs.vehicle.position).norm() <= range + d.radius) out.push_back({d.center, v.velocity, d.radius + margin});
    }
  }
  return out;
}

/// `n` steering angles evenly from -max_steer to max_steer (0 alone when n == 1).
std::vector<double> steering_samples(double max_steer, int n) {
  std::vector<double> out(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) out[static_cast<std::size_t>(k)] = n == 1 ? 0.0 : max_steer * (2.0 * k / (n - 1) - 1.0);
  return out;
}

constexpr sim::SpeedAction kActions[3] = {sim::SpeedAction::kAccelerate, sim::SpeedAction::kMaintain,
                                          sim::SpeedAction::kDecelerate};

/// A state of the search: (x, y, heading, speed, time) and how it was reached.
struct Node {
  sim::Pose pose;
  double speed;
  int step;    ///< Periods from now.
  double arc;  ///< Path arc length of the pose.
  double g;
  int first;   ///< Index of the first move (action * steering samples + steering) from the root, -1 at the root.
};

/// One decision's search problem: the map, the predicted discs, the path and the costs.
class Search {
 public:
  Search(const sim::VehicleSpec& veh, double period, const sim::Path& path, std::vector<MovingDisc> discs,
         const DynamicHybridAStarParams& params, const DistanceGrid& grid)
      : veh_(veh), period_(period), path_(path), discs_(std::move(discs)), params_(params), grid_(grid) {}

  /// Time to the goal at full speed, along the rest of the path or straight, whichever is shorter.
  double heuristic(const Node& n) const {
    const double to_goal = (veh_.goal - n.pose.position).norm();
    return std::min(std::max(0.0, path_.length() - n.arc), to_goal) / veh_.max_speed;
  }

  /// The closed-set cell: x-y cell, heading bin, speed level, step.
  long long key(const Node& n) const {
    const long long q = static_cast<long long>(std::floor(n.pose.position.x() / params_.cell)) & 0xffff;
    const long long r = static_cast<long long>(std::floor(n.pose.position.y() / params_.cell)) & 0xffff;
    double hd = std::fmod(n.pose.heading, 2 * M_PI);
    if (hd < 0) hd += 2 * M_PI;
    const long long b = static_cast<long long>(hd / (2 * M_PI) * params_.heading_bins) & 0xff;
    const long long v = static_cast<long long>(std::lround(n.speed / (veh_.acceleration * period_))) & 0xff;
    return (((((q << 16) | r) << 8) | b) << 8 | v) << 8 | (n.step & 0xff);
  }

  /// The node one period after `n` under action `a` and steering angle `steer` (move index
  /// `move`), its footprint checked params.checks times against the map and the discs; nothing
  /// when it hits.
  std::optional<Node> successor(const Node& n, int a, double steer, int move) const {
    const double dv = static_cast<int>(kActions[a]) * veh_.acceleration * period_;
    const double v = std::clamp(n.speed + dv, 0.0, veh_.max_speed);
    sim::Pose p = n.pose;
    for (int c = 1; c <= params_.checks; ++c) {
      const double t = period_ * c / params_.checks;
      p = sim::step_pose(veh_, n.pose, v, steer, t);
      if (collides(p, n.step * period_ + t)) return std::nullopt;
    }
    Node m;
    m.pose = p;
    m.speed = v;
    m.step = n.step + 1;
    m.arc = path_.project(p.position, n.arc, 2.0);
    const double offset = (path_.point_at(m.arc) - p.position).norm();
    m.g = n.g + period_ * (1.0 + params_.steer_penalty * std::fabs(steer) / veh_.max_steer +
                           params_.lateral_penalty * offset) +
          (kActions[a] != sim::SpeedAction::kMaintain && v != n.speed ? params_.speed_change_penalty : 0.0);
    m.first = n.first >= 0 ? n.first : move;
    return m;
  }

 private:
  bool collides(const sim::Pose& pose, double t) const {
    if (!grid_.footprint_free(pose, params_.static_margin)) return true;
    const models::VehicleAgent va = sim::vehicle_agent(veh_, pose);
    for (const auto& d : discs_) {
      if (models::distance_to_footprint(va, d.p + t * d.v) < d.r) return true;
    }
    return false;
  }

  const sim::VehicleSpec& veh_;
  double period_;
  const sim::Path& path_;
  std::vector<MovingDisc> discs_;
  const DynamicHybridAStarParams& params_;
  const DistanceGrid& grid_;
};

}  // namespace

DynamicHybridAStar::DynamicHybridAStar(sim::ScenarioPtr scenario,
                                       const DynamicHybridAStarParams& params)
    : scenario_(scenario), params_(params), grid_(*scenario, 0.1) {}

sim::Command DynamicHybridAStar::decide(const sim::Observation& obs, Rng&) {
  const auto& veh = scenario_->vehicle;
  const double period = scenario_->simulation.planner_period;
  long long expansions = 0;
  int depth = 0;
  stats_.timeout = false;
  const Search search(veh, period, *obs.path, moving_discs(obs, params_.range, params_.safety_margin), params_,
                      grid_);
  const int ns = params_.steering_samples;
  const std::vector<double> steers = steering_samples(veh.max_steer, ns);
  const int horizon_steps = std::max(1, static_cast<int>(std::lround(params_.horizon / period)));

  std::vector<Node> nodes;
  nodes.push_back({obs.vehicle, obs.speed, 0, obs.path_arc, 0.0, -1});
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  open.emplace(search.heuristic(nodes[0]), 0);
  std::unordered_set<long long> closed;
  int best = -1;
  while (!open.empty() && expansions < params_.max_expansions) {
    const auto [f, idx] = open.top();
    open.pop();
    const Node n = nodes[static_cast<std::size_t>(idx)];
    if (!closed.insert(search.key(n)).second && idx != 0) continue;
    ++expansions;
    depth = std::max(depth, n.step);
    const bool at_goal = (veh.goal - n.pose.position).norm() <= veh.goal_tolerance;
    if (n.step >= horizon_steps || at_goal) {
      if (idx != 0) best = idx;
      break;  // A* order: the first terminal node popped is the cheapest.
    }
    for (int a = 0; a < 3; ++a) {
      for (int k = 0; k < ns; ++k) {
        const auto m = search.successor(n, a, steers[static_cast<std::size_t>(k)], a * ns + k);
        if (!m) continue;
        nodes.push_back(*m);
        open.emplace(m->g + search.heuristic(*m), static_cast<int>(nodes.size() - 1));
      }
    }
  }
  stats_.values = {{"nodes", static_cast<double>(expansions)}, {"depth", static_cast<double>(depth)}};
  sim::Command cmd;
  if (best < 0) {
    stats_.timeout = !open.empty();
    cmd.action = sim::SpeedAction::kDecelerate;  // no safe plan: brake, keep to the path
    return cmd;
  }
  const int first = nodes[static_cast<std::size_t>(best)].first;
  cmd.action = kActions[first / ns];
  cmd.steering = steers[static_cast<std::size_t>(first % ns)];
  return cmd;
}

const core::FieldTable<DynamicHybridAStarParams>& dynamic_hybrid_astar_fields() {
  using F = core::Fields<DynamicHybridAStarParams>;
  using core::above;
  using core::in;
  static const core::FieldTable<DynamicHybridAStarParams> table(DynamicHybridAStarParams{}, {
      F::number("horizon", "s", above(0.0, 20.0), &DynamicHybridAStarParams::horizon, "how far ahead each plan looks"),
      F::integer("steering_samples", in(1.0, 9.0), &DynamicHybridAStarParams::steering_samples,
                 "steering angles per expansion, odd (straight ahead is one)"),
      F::number("safety_margin", "m", in(0.0, 2.0), &DynamicHybridAStarParams::safety_margin,
                "clearance kept from predicted pedestrians"),
      F::integer("max_expansions", in(1.0, 1e7), &DynamicHybridAStarParams::max_expansions, "search budget per decision"),
      F::number("speed_change_penalty", "s", in(0.0, 10.0), &DynamicHybridAStarParams::speed_change_penalty,
                "cost per ACCELERATE or DECELERATE"),
      F::number("lateral_penalty", "s/(s m)", in(0.0, 10.0), &DynamicHybridAStarParams::lateral_penalty,
                "cost per second per metre off the path"),
  });
  return table;
}

const PlannerSpec& dynamic_hybrid_astar_spec() {
  static const PlannerSpec spec = make_planner_spec<DynamicHybridAStarParams>(
      "dynamic-hybrid-astar", "hybrid A* over (x, y, heading, speed, time) against constant-velocity pedestrians; steers",
      dynamic_hybrid_astar_fields(),
      [](const DynamicHybridAStarParams& p, const ScenarioContext& context) {
        return std::make_unique<DynamicHybridAStar>(context.shared_scenario(), p);
      },
      [](const DynamicHybridAStarParams& p, const std::string& name) {
        if (p.steering_samples % 2 == 0) {
          throw InputError("--param " + name + ".steering_samples=" + std::to_string(p.steering_samples) +
                           ": expected an odd number");
        }
      });
  return spec;
}

}  // namespace porca::planners
