#include "planners/path/hybrid_astar.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "planners/path/dubins.h"
#include "sim/vehicle.h"

namespace porca::planners {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// The largest ratio of an 8-connected grid distance to the straight-line distance.
constexpr double kOctileExcess = 1.0823922002923940;  // sqrt(4 - 2 sqrt 2)
constexpr double kGoalReach = 0.3;  // m: a node this close to the goal ends the search
}  // namespace

HybridAStar::HybridAStar(sim::ScenarioPtr scenario, const HybridAStarParams& params)
    : scenario_(scenario), params_(params), grid_(*scenario, 0.1),
      radius_(scenario->vehicle.wheelbase / std::tan(scenario->vehicle.max_steer)),
      goal_(scenario->vehicle.goal) {
  // 2-D Dijkstra from the goal over cells a feasible footprint centre can occupy.
  const Vec2 size = scenario->bounds.max - scenario->bounds.min;
  hcols_ = static_cast<int>(std::ceil(size.x() / params_.cell));
  hrows_ = static_cast<int>(std::ceil(size.y() / params_.cell));
  hdist_.assign(static_cast<std::size_t>(hcols_ * hrows_), kInf);
  const double half_diag = params_.cell * M_SQRT1_2;
  // A feasible centre is at least width/2 + margin from the static map (its covering discs are
  // clear); a cell is open when its centre could be within half a diagonal of such a point.
  const double need = 0.5 * scenario->vehicle.width + params_.margin - half_diag;
  std::vector<char> open(hdist_.size(), 0);
  for (int r = 0; r < hrows_; ++r) {
    for (int q = 0; q < hcols_; ++q) {
      const Vec2 c = scenario->bounds.min + params_.cell * Vec2(q + 0.5, r + 0.5);
      open[static_cast<std::size_t>(r * hcols_ + q)] = grid_.clearance(c) + 0.1 * M_SQRT1_2 >= need;
    }
  }
  const auto cell_of = [&](const Vec2& p) {
    const Vec2 g = (p - scenario->bounds.min) / params_.cell;
    const int q = std::clamp(static_cast<int>(std::floor(g.x())), 0, hcols_ - 1);
    const int r = std::clamp(static_cast<int>(std::floor(g.y())), 0, hrows_ - 1);
    return r * hcols_ + q;
  };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  const int goal_cell = cell_of(goal_);
  hdist_[static_cast<std::size_t>(goal_cell)] = 0.0;
  queue.emplace(0.0, goal_cell);
  while (!queue.empty()) {
    const auto [d, c] = queue.top();
    queue.pop();
    if (d > hdist_[static_cast<std::size_t>(c)]) continue;
    const int q = c % hcols_, r = c / hcols_;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dq = -1; dq <= 1; ++dq) {
        if (!dr && !dq) continue;
        const int nq = q + dq, nr = r + dr;
        if (nq < 0 || nr < 0 || nq >= hcols_ || nr >= hrows_) continue;
        const int n = nr * hcols_ + nq;
        if (!open[static_cast<std::size_t>(n)]) continue;
        const double nd = d + params_.cell * ((dq && dr) ? M_SQRT2 : 1.0);
        if (nd < hdist_[static_cast<std::size_t>(n)]) {
          hdist_[static_cast<std::size_t>(n)] = nd;
          queue.emplace(nd, n);
        }
      }
    }
  }
}

double HybridAStar::grid_heuristic(const Vec2& p) const {
  const Vec2 g = (p - scenario_->bounds.min) / params_.cell;
  const int q = static_cast<int>(std::floor(g.x()));
  const int r = static_cast<int>(std::floor(g.y()));
  if (q < 0 || r < 0 || q >= hcols_ || r >= hrows_) return kInf;
  const double d = hdist_[static_cast<std::size_t>(r * hcols_ + q)];
  if (!std::isfinite(d)) return kInf;
  // Cell centres differ from the true points by up to a diagonal in all; an 8-connected
  // distance exceeds the straight one by up to kOctileExcess.
  return std::max(0.0, d / kOctileExcess - params_.cell * M_SQRT2);
}

double HybridAStar::heuristic(const sim::Pose& pose) const {
  // The search ends anywhere within kGoalReach of the goal, so each term bounds the length to
  // that disc, not to its centre.
  const double dist = (goal_ - pose.position).norm();
  const double reach = std::max(0.0, dist - kGoalReach);
  // Far from the goal, moving the end point by r changes the turn-then-straight length by at
  // most about 2r (tangent length by r, arc by at most r): keep 3r of slack. Near the goal
  // (within two turning radii) the non-holonomic term is not a safe bound for a disc: skip it.
  const double dubins = dist > 2.0 * radius_ + 1.0
                            ? std::max(0.0, dubins_point_lower_bound(pose, goal_, radius_) - 3.0 * kGoalReach)
                            : 0.0;
  return std::max({reach, dubins, grid_heuristic(pose.position)});
}

long long HybridAStar::cell_of(const sim::Pose& p) const {
  const int bins = params_.heading_bins;
  const Vec2 g = (p.position - scenario_->bounds.min) / params_.cell;
  const int q = static_cast<int>(std::floor(g.x()));
  const int r = static_cast<int>(std::floor(g.y()));
  if (q < 0 || r < 0 || q >= hcols_ || r >= hrows_) return -1;
  double h = std::fmod(p.heading, 2.0 * M_PI);
  if (h < 0) h += 2.0 * M_PI;
  const int b = std::min(bins - 1, static_cast<int>(h / (2.0 * M_PI) * bins));
  return (static_cast<long long>(r) * hcols_ + q) * bins + b;
}

HybridAStar::Shot HybridAStar::analytic_shot(const sim::Pose& from) const {
  Shot best;
  double best_len = kInf;
  for (const int turn : {+1, -1}) {
    const auto shot = turn_then_straight_side(from, goal_, radius_, turn);
    if (!shot || shot->length() >= best_len) continue;
    auto poses = sample(from, *shot, radius_, params_.check_spacing);
    if (std::all_of(poses.begin(), poses.end(), [&](const sim::Pose& p) { return pose_free(p); })) {
      best_len = shot->length();
      best = {std::move(poses), best_len};
    }
  }
  return best;
}

std::vector<double> HybridAStar::steering_angles() const {
  const int n = params_.steer_samples;
  std::vector<double> steers(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    steers[static_cast<std::size_t>(k)] = scenario_->vehicle.max_steer * (2.0 * k / (n - 1) - 1.0);
  }
  return steers;
}

int HybridAStar::checks_per_step() const {
  return std::max(1, static_cast<int>(std::ceil(params_.step / params_.check_spacing)));
}

std::optional<sim::Pose> HybridAStar::drive_step(const sim::Pose& from, double steer) const {
  const int checks = checks_per_step();
  sim::Pose p = from;
  for (int s = 1; s <= checks; ++s) {
    p = sim::step_pose(scenario_->vehicle, from, 1.0, steer, params_.step * s / checks);
    if (!pose_free(p)) return std::nullopt;
  }
  return p;
}

void HybridAStar::walk_back(const std::vector<SearchNode>& nodes, int goal_node, const std::vector<sim::Pose>& tail,
                            const std::vector<double>& steers, PathPlan& result) const {
  std::vector<int> chain;
  for (int i = goal_node; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  const int checks = checks_per_step();
  std::vector<sim::Pose> poses{nodes.front().pose};
  for (std::size_t j = 1; j < chain.size(); ++j) {
    const SearchNode& from = nodes[static_cast<std::size_t>(chain[j - 1])];
    const SearchNode& to = nodes[static_cast<std::size_t>(chain[j])];
    const double steer = steers[static_cast<std::size_t>(to.steer)];
    for (int s = 1; s <= checks; ++s) {
      poses.push_back(sim::step_pose(scenario_->vehicle, from.pose, 1.0, steer, params_.step * s / checks));
    }
  }
  poses.insert(poses.end(), tail.begin(), tail.end());
  if (tail.empty()) {
    if (result.cost == 0.0) result.cost = nodes[static_cast<std::size_t>(goal_node)].g;
    sim::Pose g;
    g.position = goal_;
    g.heading = poses.back().heading;
    if ((g.position - poses.back().position).norm() > 1e-9) poses.push_back(g);
  }
  std::vector<Vec2> points;
  for (const auto& p : poses) points.push_back(p.position);
  result.path = std::make_shared<const sim::Path>(points);
  result.poses = std::move(poses);
  result.length_m = result.path->length();
  result.found = true;
}

PathPlan HybridAStar::plan(const sim::Pose& start) const {
  const auto t0 = std::chrono::steady_clock::now();
  PathPlan result;
  const auto& veh = scenario_->vehicle;
  const std::vector<double> steers = steering_angles();
  const int nsteer = static_cast<int>(steers.size());

  std::vector<SearchNode> nodes;
  nodes.reserve(4096);
  const std::size_t cells = static_cast<std::size_t>(hcols_) * static_cast<std::size_t>(hrows_) *
                            static_cast<std::size_t>(params_.heading_bins);
  std::vector<float> best_g(cells, std::numeric_limits<float>::infinity());
  std::vector<char> closed(cells, 0);

  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  nodes.push_back({start, 0.0, -1, nsteer / 2});
  open.emplace(heuristic(start), 0);
  const long long start_cell = cell_of(start);
  if (start_cell >= 0) best_g[static_cast<std::size_t>(start_cell)] = 0.0f;

  int goal_node = -1;
  std::vector<sim::Pose> tail;  // analytic shot after goal_node
  while (!open.empty() && result.nodes < params_.max_expansions) {
    const int idx = open.top().second;
    open.pop();
    const SearchNode node = nodes[static_cast<std::size_t>(idx)];
    const long long c = cell_of(node.pose);
    if (c >= 0) {
      if (closed[static_cast<std::size_t>(c)] && idx != 0) continue;
      closed[static_cast<std::size_t>(c)] = 1;
    }
    ++result.nodes;
    const double to_goal = (goal_ - node.pose.position).norm();
    if (to_goal <= kGoalReach) {
      goal_node = idx;
      break;
    }
    if (to_goal <= params_.analytic_range) {
      Shot shot = analytic_shot(node.pose);
      if (!shot.poses.empty()) {
        goal_node = idx;
        tail = std::move(shot.poses);
        result.cost = node.g + shot.length;
        break;
      }
    }
    for (int k = 0; k < nsteer; ++k) {
      const double steer = steers[static_cast<std::size_t>(k)];
      const auto p = drive_step(node.pose, steer);
      if (!p) continue;
      const long long nc = cell_of(*p);
      if (nc < 0 || closed[static_cast<std::size_t>(nc)]) continue;
      const double g = node.g + params_.step * (1.0 + params_.steer_penalty * std::fabs(steer) / veh.max_steer) +
                       (k != node.steer ? params_.steer_change_penalty : 0.0);
      if (g >= best_g[static_cast<std::size_t>(nc)]) continue;
      const double h = heuristic(*p);
      if (!std::isfinite(h)) continue;
      best_g[static_cast<std::size_t>(nc)] = static_cast<float>(g);
      nodes.push_back({*p, g, idx, k});
      open.emplace(g + h, static_cast<int>(nodes.size() - 1));
    }
  }
  if (goal_node >= 0) walk_back(nodes, goal_node, tail, steers, result);
  result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace porca::planners
