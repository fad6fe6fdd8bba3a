#include "models/orca.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "models/rounding.h"
#include "models/velocity_obstacle.h"
#include "models/vehicle_footprint.h"

namespace porca::models {

namespace {
/// m: the neighbour grid's cell. About the spacing of a walking crowd (0.1-1 people per m^2), so
/// that a query's square meets a few cells of a few people each; any value gives the same answers.
constexpr double kGridCell = 2.5;
/// The at-rest test (Orca::stays_at_rest) scans the whole crowd for each standing agent: worth it
/// against a neighbour search in crowds of up to this many, not in the thousands.
constexpr std::size_t kRestScanMaxAgents = 256;
/// Relative margin on (r_a + r_b)^2 above which two agents at rest are apart for that test; far
/// above rounding (1e-16), far below any real gap.
constexpr double kRestContactMargin = 1e-9;
}  // namespace

std::size_t Orca::fixed_constraints(const CrowdView& crowd, std::span<const VehicleShape> shapes,
                                    std::size_t i, double dt, ThreadScratch& scratch) const {
  const Agent& a = crowd.agents[i];
  std::vector<Line>& lines = scratch.lines;
  lines.clear();

  if (crowd.obstacles != nullptr && !crowd.obstacles->empty()) {
    scratch.obstacle_neighbors.clear();
    const double range = params_.time_horizon_obst * a.max_speed + a.radius;
    crowd.obstacles->query(a.position, sqr(range), scratch.obstacle_neighbors);
    append_obstacle_lines(*crowd.obstacles, scratch.obstacle_neighbors, a.position, a.velocity,
                          a.radius, params_.time_horizon_obst, lines);
  }
  const std::size_t num_hard = lines.size();

  const double range_sq = sqr(params_.neighbor_dist);
  for (std::size_t v = 0; v < crowd.vehicles.size(); ++v) {
    const VehicleAgent& vehicle = crowd.vehicles[v];
    const VehicleShape& shape = shapes[v];
    const double gap = shape.footprint.distance(a.position) - a.radius;
    const double responsibility = vehicle_responsibility(gap);
    for (int k = 0; k < shape.disc_count; ++k) {
      const FootprintDisc& disc = shape.discs[static_cast<std::size_t>(k)];
      if (!(abs_sq(disc.center - a.position) < range_sq)) continue;
      const AgentConstraint c =
          agent_constraint(a.position, a.velocity, a.radius, disc.center, vehicle.velocity,
                           disc.radius + params_.vehicle_margin, params_.time_horizon, dt,
                           responsibility);
      if (c.region != VoRegion::kUndefined) lines.push_back(c.line);
    }
  }
  return num_hard;
}

void Orca::neighbor_constraints(const CrowdView& crowd, std::size_t i, double dt,
                                const NeighborIndex& index, std::span<int> previous_neighbors,
                                ThreadScratch& scratch) const {
  const Agent& a = crowd.agents[i];
  std::vector<Line>& lines = scratch.lines;
  const double range_sq = sqr(params_.neighbor_dist);
  // Last step's neighbours are still max_neighbors agents; the farthest of them now bounds the
  // distance of the max_neighbors-th nearest, so the search can start with that range.
  double hint_sq = 0.0;
  const std::size_t n = crowd.agents.size();
  for (const int j : previous_neighbors) {
    if (j < 0 || static_cast<std::size_t>(j) >= n || static_cast<std::size_t>(j) == i) {
      hint_sq = 0.0;
      break;
    }
    hint_sq = std::max(hint_sq, abs_sq(a.position - crowd.agents[static_cast<std::size_t>(j)].position));
  }
  if (hint_sq > 0.0) hint_sq = next_up_below(hint_sq, range_sq);  // the search range is strict
  const bool unique = index.grid != nullptr && hint_sq > 0.0 && hint_sq < range_sq &&
                      index.grid->query_unique(a.position, static_cast<int>(i), hint_sq,
                                               params_.max_neighbors, scratch.neighbors);
  if (!unique) {
    index.tree.query(a.position, static_cast<int>(i), range_sq, params_.max_neighbors,
                     scratch.neighbors, hint_sq);
  }
  const auto& found = scratch.neighbors.entries;
  for (std::size_t k = 0; k < previous_neighbors.size(); ++k) {
    previous_neighbors[k] = found.size() == previous_neighbors.size() ? found[k].index : -1;
  }
  for (const NeighborList::Entry& e : scratch.neighbors.entries) {
    const Agent& b = crowd.agents[static_cast<std::size_t>(e.index)];
    const AgentConstraint c = agent_constraint(a.position, a.velocity, a.radius, b.position,
                                               b.velocity, b.radius, params_.time_horizon, dt, 0.5);
    if (c.region != VoRegion::kUndefined) lines.push_back(c.line);
  }
}

std::size_t Orca::build_constraints(const CrowdView& crowd, std::span<const VehicleShape> shapes,
                                    std::size_t i, double dt, const NeighborIndex& index,
                                    std::span<int> previous_neighbors,
                                    ThreadScratch& scratch) const {
  const std::size_t num_hard = fixed_constraints(crowd, shapes, i, dt, scratch);
  neighbor_constraints(crowd, i, dt, index, previous_neighbors, scratch);
  return num_hard;
}

bool Orca::stays_at_rest(const CrowdView& crowd, std::size_t i, double dt,
                         std::span<const Line> fixed_lines) const {
  const Agent& a = crowd.agents[i];
  if (a.velocity.x() != 0.0 || a.velocity.y() != 0.0 || a.pref_velocity.x() != 0.0 ||
      a.pref_velocity.y() != 0.0 || crowd.agents.size() > kRestScanMaxAgents) {
    return false;
  }
  // The LP's test of a line against its starting point, v_pref (solve_lp2).
  const auto permits_rest = [&a](const Line& l) { return !(det(l.direction, l.point - a.pref_velocity) > 0.0); };
  for (const Line& l : fixed_lines) {
    if (!permits_rest(l)) return false;
  }
  // Every agent the neighbour search could pick (a superset does no harm: it can only say no).
  const double range_sq = sqr(params_.neighbor_dist);
  for (std::size_t j = 0; j < crowd.agents.size(); ++j) {
    const Agent& b = crowd.agents[j];
    const double dist_sq = abs_sq(b.position - a.position);
    if (j == i || !(dist_sq <= range_sq)) continue;
    if (b.velocity.x() == 0.0 && b.velocity.y() == 0.0) {
      // Relative velocity 0: a leg's line passes through 0, the cut-off circle's has 0 on its
      // permitted side, each of the two products of det() keeping the sign of (r - |p|) <= 0
      // through rounding. The margin keeps the branch test and that sign consistent near contact.
      if (dist_sq > sqr(a.radius + b.radius) * (1.0 + kRestContactMargin)) continue;
      return false;  // touching: it may be pushed
    }
    const AgentConstraint c = agent_constraint(a.position, a.velocity, a.radius, b.position, b.velocity,
                                               b.radius, params_.time_horizon, dt, 0.5);
    if (c.region != VoRegion::kUndefined && !permits_rest(c.line)) return false;
  }
  return true;
}

AgentUpdate Orca::update_agent(const CrowdView& crowd, std::span<const VehicleShape> shapes,
                               std::size_t i, double dt, const NeighborIndex& index,
                               std::span<int> previous_neighbors, ThreadScratch& scratch) const {
  const Agent& a = crowd.agents[i];
  if (!crowd.simulated.empty() && !crowd.simulated[i]) {
    return {preferred_velocity_within_max(a), a.patience, true};
  }
  const std::size_t num_hard = fixed_constraints(crowd, shapes, i, dt, scratch);
  if (stays_at_rest(crowd, i, dt, scratch.lines)) {
    // The LP starts at v_pref = 0 and moves only at a line that excludes it: no line does, so
    // the answer is the same for any choice of neighbours, none included.
    return choose_velocity(a, {}, 0, dt, scratch);
  }
  neighbor_constraints(crowd, i, dt, index, previous_neighbors, scratch);
  return choose_velocity(a, scratch.lines, num_hard, dt, scratch);
}

AgentUpdate Orca::choose_velocity(const Agent& agent, std::span<const Line> lines,
                                  std::size_t num_hard, double /*dt*/,
                                  ThreadScratch& scratch) const {
  AgentUpdate u;
  u.feasible = solve_orca_velocity(lines, num_hard, agent.max_speed, agent.pref_velocity,
                                   u.velocity, scratch.lp);
  u.patience = agent.patience;
  return u;
}

void Orca::compute(const CrowdView& crowd, double dt, std::span<AgentUpdate> out,
                   ModelWorkspace& ws) const {
  const std::size_t n = crowd.agents.size();
  if (!crowd.simulated.empty() &&
      std::none_of(crowd.simulated.begin(), crowd.simulated.end(), [](unsigned char s) { return s != 0; })) {
    // Nobody to simulate (most rollout steps under the POMDP's model range): no index either.
    // The tree's permutation then skips this step, which can only reorder neighbours at exactly
    // equal distances in later steps, as the history of a workspace already does across threads.
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = {preferred_velocity_within_max(crowd.agents[i]), crowd.agents[i].patience, true};
    }
    return;
  }
  OrcaScratch& sc = ws.scratch<OrcaScratch>();
  sc.positions.resize(n);
  for (std::size_t i = 0; i < n; ++i) sc.positions[i] = crowd.agents[i].position;
  sc.tree.build(sc.positions, std::max(1, ws.threads));

  const int threads = std::max(1, ws.threads);
  if (sc.per_thread.size() < static_cast<std::size_t>(threads)) {
    sc.per_thread.resize(static_cast<std::size_t>(threads));
  }
  const auto slots = static_cast<std::size_t>(std::max(0, params_.max_neighbors));
  if (sc.previous_neighbors.size() != n * slots) sc.previous_neighbors.assign(n * slots, -1);
  // The grid serves agents that had max_neighbors neighbours last step (they bring a range).
  // Small crowds (a POMDP's) are one scan of the tree's items, and in sparse ones few agents
  // have a full list: build it only where most will use it.
  NeighborIndex index{sc.tree};
  if (n > 2 * static_cast<std::size_t>(AgentKdTree::kMaxLeafSize) && slots > 0) {
    std::size_t with_range = 0;
    for (std::size_t i = 0; i < n; ++i) with_range += sc.previous_neighbors[i * slots] >= 0;
    if (2 * with_range >= n) {
      sc.grid.build(sc.positions, kGridCell);
      index.grid = &sc.grid;
    }
  }
  sc.vehicle_shapes.clear();
  for (const VehicleAgent& v : crowd.vehicles) sc.vehicle_shapes.emplace_back(v);
  const std::span<const VehicleShape> shapes = sc.vehicle_shapes;
  const auto previous = [&sc, slots](std::size_t i) {
    return std::span<int>(sc.previous_neighbors).subspan(i * slots, slots);
  };
  if (threads == 1) {
    for (std::size_t i = 0; i < n; ++i) out[i] = update_agent(crowd, shapes, i, dt, index, previous(i), sc.per_thread[0]);
    return;
  }
  // Each agent's result depends only on the snapshot, so any split over threads gives the same
  // numbers.
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    ThreadScratch& scratch = sc.per_thread[static_cast<std::size_t>(omp_get_thread_num())];
    const auto k = static_cast<std::size_t>(i);
    out[k] = update_agent(crowd, shapes, k, dt, index, previous(k), scratch);
  }
}

}  // namespace porca::models
