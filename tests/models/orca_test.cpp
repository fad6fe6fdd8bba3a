#include "models/orca.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "models/porca.h"
#include "models/preferred_velocity.h"

namespace porca::models {
namespace {

struct RefRow {
  double x, y, vx, vy;
};

// The reference library's double build on the shared two-agent sample, keyed by (step, agent).
std::map<std::pair<int, int>, RefRow> read_reference(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::map<std::pair<int, int>, RefRow> rows;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    int step = 0, agent = 0;
    RefRow r{};
    ss >> step >> agent >> r.x >> r.y >> r.vx >> r.vy;
    rows[{step, agent}] = r;
  }
  return rows;
}

std::vector<Agent> head_on(double offset) {
  std::vector<Agent> agents(2);
  agents[0].position = Vec2(-5.0, 0.0);
  agents[1].position = Vec2(5.0, offset);
  for (Agent& a : agents) {
    a.radius = 0.3;
    a.max_speed = 1.2;
  }
  return agents;
}

void set_pref(std::vector<Agent>& agents, const std::vector<Vec2>& goals, double speed,
              double dt) {
  for (std::size_t i = 0; i < agents.size(); ++i) {
    agents[i].pref_velocity = preferred_velocity_toward(agents[i].position, goals[i], speed, dt);
  }
}

TEST(Orca, ReproducesTheReferenceSample) {
  const auto ref = read_reference(std::string(PORCA_TEST_DATA) +
                                  "/orca-reference/headon2_offset_double.csv");
  ASSERT_EQ(ref.size(), 402u);
  const Orca orca(OrcaParams{3.0, 3.0, 10.0, 10});
  std::vector<Agent> agents = head_on(0.1);
  const std::vector<Vec2> goals = {Vec2(5.0, 0.0), Vec2(-5.0, 0.1)};
  ModelWorkspace ws;
  double worst = 0.0;
  for (int k = 1; k <= 200; ++k) {
    set_pref(agents, goals, 1.2, 0.1);
    step_crowd(orca, agents, nullptr, {}, 0.1, ws);
    for (int i = 0; i < 2; ++i) {
      const RefRow& r = ref.at({k, i});
      const Agent& a = agents[static_cast<std::size_t>(i)];
      worst = std::max({worst, std::fabs(a.velocity.x() - r.vx), std::fabs(a.velocity.y() - r.vy),
                        std::fabs(a.position.x() - r.x), std::fabs(a.position.y() - r.y)});
    }
  }
  // The double build runs the same operations in the same order: agreement is to rounding.
  EXPECT_LE(worst, 1e-12);
}

TEST(Orca, ExactHeadOnDeadlocks) {
  // The known symmetric deadlock: both agents stay on the axis, slow down and never pass.
  const Orca orca(OrcaParams{3.0, 3.0, 10.0, 10});
  std::vector<Agent> agents = head_on(0.0);
  const std::vector<Vec2> goals = {Vec2(5.0, 0.0), Vec2(-5.0, 0.0)};
  ModelWorkspace ws;
  for (int k = 0; k < 1200; ++k) {  // Two minutes.
    set_pref(agents, goals, 1.2, 0.1);
    step_crowd(orca, agents, nullptr, {}, 0.1, ws);
    ASSERT_LT(agents[0].position.x(), agents[1].position.x()) << "passed at step " << k;
    ASSERT_EQ(agents[0].position.y(), 0.0);
  }
  EXPECT_GT((agents[0].position - goals[0]).norm(), 4.0);
  EXPECT_LT(agents[0].velocity.norm(), 0.05);  // Frozen.
}

std::vector<Agent> random_crowd(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> coord(-8.0, 8.0);
  std::uniform_real_distribution<double> vel(-1.0, 1.0);
  std::vector<Agent> agents(static_cast<std::size_t>(n));
  for (Agent& a : agents) {
    a.position = Vec2(coord(rng), coord(rng));
    a.velocity = Vec2(vel(rng), vel(rng));
    a.pref_velocity = Vec2(vel(rng), vel(rng));
    a.radius = 0.3;
    a.max_speed = 1.5;
  }
  return agents;
}

const std::vector<Polygon>& two_boxes() {
  static const std::vector<Polygon> polygons = {
      {Vec2(-2, -1), Vec2(0, -1), Vec2(0, 1), Vec2(-2, 1)},
      {Vec2(3, 2), Vec2(5, 2), Vec2(4, 4)}};
  return polygons;
}

TEST(Orca, AgentOrderDoesNotMatter) {
  std::mt19937_64 rng(11);
  const ObstacleSet obstacles(two_boxes());
  const Orca orca;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Agent> agents = random_crowd(rng, 120);
    std::vector<std::size_t> order(agents.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<Agent> shuffled;
    for (const std::size_t i : order) shuffled.push_back(agents[i]);

    ModelWorkspace ws1, ws2;
    std::vector<AgentUpdate> a(agents.size()), b(agents.size());
    orca.compute(CrowdView{agents, &obstacles, {}}, 0.1, a, ws1);
    orca.compute(CrowdView{shuffled, &obstacles, {}}, 0.1, b, ws2);
    for (std::size_t k = 0; k < order.size(); ++k) {
      EXPECT_NEAR(a[order[k]].velocity.x(), b[k].velocity.x(), 1e-12);
      EXPECT_NEAR(a[order[k]].velocity.y(), b[k].velocity.y(), 1e-12);
    }
  }
}

TEST(Orca, UnmarkedAgentsWalkByPrefVelAndTheMarkedAsWithoutMarks) {
  // CrowdView::simulated: an agent marked 0 takes its preferred velocity within max_speed; one
  // marked 1 the model's answer with everybody as neighbours; with nobody marked the step
  // builds no index (the rollouts' common case) and still gives every agent its Pref-Vel.
  std::mt19937_64 rng(23);
  const ObstacleSet obstacles(two_boxes());
  const Orca orca;
  const Porca porca;
  for (const Orca* model : {&orca, static_cast<const Orca*>(&porca)}) {
    for (int trial = 0; trial < 10; ++trial) {
      const std::vector<Agent> agents = random_crowd(rng, 20);
      std::vector<unsigned char> some(agents.size()), none(agents.size(), 0);
      for (std::size_t i = 0; i < some.size(); ++i) some[i] = (i + static_cast<std::size_t>(trial)) % 3 == 0;
      ModelWorkspace ws_all, ws_marks;
      std::vector<AgentUpdate> all(agents.size()), marked(agents.size()), unmarked(agents.size());
      model->compute(CrowdView{agents, &obstacles, {}}, 0.1, all, ws_all);
      model->compute(CrowdView{agents, &obstacles, {}, none}, 0.1, unmarked, ws_marks);
      model->compute(CrowdView{agents, &obstacles, {}, some}, 0.1, marked, ws_marks);
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const Vec2 pref = preferred_velocity_within_max(agents[i]);
        EXPECT_EQ(unmarked[i].velocity, pref) << model->name() << " " << i;
        EXPECT_EQ(unmarked[i].patience, agents[i].patience);
        EXPECT_EQ(marked[i].velocity, some[i] ? all[i].velocity : pref) << model->name() << " " << i;
      }
    }
  }
}

TEST(Orca, DeterministicAndThreadCountIndependent) {
  std::mt19937_64 rng(5);
  const std::vector<Agent> start = random_crowd(rng, 600);
  const ObstacleSet obstacles(two_boxes());
  const Orca orca;
  std::vector<std::vector<Agent>> runs;
  for (const int threads : {1, 1, 2}) {
    std::vector<Agent> agents = start;
    ModelWorkspace ws;
    ws.threads = threads;
    for (int k = 0; k < 30; ++k) step_crowd(orca, agents, &obstacles, {}, 0.1, ws);
    runs.push_back(agents);
  }
  for (std::size_t i = 0; i < start.size(); ++i) {
    EXPECT_EQ(runs[0][i].position, runs[1][i].position);
    EXPECT_EQ(runs[0][i].position, runs[2][i].position);
  }
}

TEST(Orca, NeighbourAtExactlyTheNeighbourDistanceIsIgnored) {
  const Orca orca(OrcaParams{3.0, 3.0, 2.0, 10});
  std::vector<Agent> agents = head_on(0.0);
  agents[0].position = Vec2(-1.0, 0.0);
  agents[1].position = Vec2(1.0, 0.0);
  agents[0].velocity = agents[0].pref_velocity = Vec2(1.0, 0.0);
  agents[1].velocity = agents[1].pref_velocity = Vec2(-1.0, 0.0);
  ModelWorkspace ws;
  std::vector<AgentUpdate> out(2);
  orca.compute(CrowdView{agents, nullptr, {}}, 0.1, out, ws);
  EXPECT_EQ(out[0].velocity, Vec2(1.0, 0.0));
  agents[1].position = Vec2(0.999, 0.0);
  orca.compute(CrowdView{agents, nullptr, {}}, 0.1, out, ws);
  EXPECT_LT(out[0].velocity.x(), 1.0);
}

TEST(Orca, AgentsDoNotEnterObstacles) {
  // Agents aimed straight through a box stop at or slide along it, never inside.
  const std::vector<Polygon> polygons = {{Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)}};
  const ObstacleSet obstacles(polygons);
  const Orca orca;
  std::vector<Agent> agents;
  std::vector<Vec2> goals;
  for (int i = 0; i < 8; ++i) {
    Agent a;
    a.position = Vec2(-5.0, -0.9 + 0.25 * i);
    agents.push_back(a);
    goals.emplace_back(5.0, -0.9 + 0.25 * i);
  }
  ModelWorkspace ws;
  for (int k = 0; k < 300; ++k) {
    set_pref(agents, goals, 1.2, 0.1);
    step_crowd(orca, agents, &obstacles, {}, 0.1, ws);
    for (const Agent& a : agents) {
      const double dx = std::max(0.0, std::fabs(a.position.x()) - 1.0);
      const double dy = std::max(0.0, std::fabs(a.position.y()) - 1.0);
      ASSERT_GE(std::sqrt(dx * dx + dy * dy), a.radius - 0.02) << "step " << k;
    }
  }
}

}  // namespace
// The at-rest shortcut (Orca::stays_at_rest) is exact: wherever it fires, every line the full
// step would build permits 0, so the full LP returns 0 too, and the step's answer is the full
// solve's to the bit. Crowds of standing people (some touching, to the last ulp), walkers, a
// vehicle at rest, creeping or driving, and an obstacle.
TEST(Orca, StandingAgentsShortcutEqualsTheFullSolve) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(0.0, 8.0), y(0.0, 6.0), unit(0.0, 1.0);
  const std::vector<Polygon> polygons = {{Vec2(3.0, 7.0), Vec2(5.0, 7.0), Vec2(5.0, 7.5), Vec2(3.0, 7.5)}};
  const ObstacleSet obstacles(polygons);
  const Orca orca;
  const Porca porca;
  int fired = 0, touching = 0, standing = 0;
  for (int crowd_no = 0; crowd_no < 300; ++crowd_no) {
    std::vector<Agent> agents(20);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      Agent& a = agents[i];
      a.position = Vec2(x(rng), y(rng));
      const double kind = unit(rng);
      if (kind > 0.7) a.velocity = Vec2(unit(rng) - 0.5, unit(rng) - 0.5);
      if (kind > 0.6) a.pref_velocity = Vec2(1.2 * (unit(rng) - 0.5), 1.2 * (unit(rng) - 0.5));
      if (i % 5 == 1) {  // touching the previous agent: exactly, or a few ulp / 1e-9 either way
        const double r = agents[i - 1].radius + a.radius;
        const double scale[] = {1.0, 1.0 + 1e-15, 1.0 - 1e-15, 1.0 + 1e-9, 1.0 + 2e-9, 1.0 - 1e-9};
        const double angle = 6.283 * unit(rng);
        a.position = agents[i - 1].position + r * scale[crowd_no % 6] * Vec2(std::cos(angle), std::sin(angle));
      }
    }
    VehicleAgent vehicle;
    vehicle.position = Vec2(x(rng), y(rng));
    const double speeds[] = {0.0, 0.02, 1.0};
    vehicle.velocity = speeds[crowd_no % 3] * Vec2(1.0, 0.0);
    const std::vector<VehicleAgent> vehicles = {vehicle};
    const CrowdView view{agents, crowd_no % 2 ? &obstacles : nullptr, vehicles};
    for (const Orca* model : {&orca, static_cast<const Orca*>(&porca)}) {
      ModelWorkspace ws;
      std::vector<AgentUpdate> out(agents.size());
      model->compute(view, 0.1, out, ws);
      // The full lines of every agent, from the same tree.
      std::vector<Vec2> positions;
      for (const Agent& a : agents) positions.push_back(a.position);
      AgentKdTree tree;
      tree.build(positions);
      std::vector<VehicleShape> shapes;
      shapes.emplace_back(vehicle);
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const Agent& a = agents[i];
        ThreadScratch scratch;
        std::vector<int> previous(10, -1);
        const std::size_t num_hard = model->build_constraints(view, shapes, i, 0.1, NeighborIndex{tree}, previous, scratch);
        const bool at_rest = a.velocity == Vec2::Zero() && a.pref_velocity == Vec2::Zero();
        standing += at_rest;
        // Its obstacle and vehicle lines alone: the same step for a crowd of one.
        ThreadScratch alone_scratch;
        AgentKdTree alone_tree;
        alone_tree.build(std::span<const Vec2>(&a.position, 1));
        model->build_constraints(CrowdView{std::span<const Agent>(&a, 1), view.obstacles, vehicles}, shapes, 0,
                                 0.1, NeighborIndex{alone_tree}, previous, alone_scratch);
        if (!model->stays_at_rest(view, i, 0.1, alone_scratch.lines)) {
          if (at_rest && (i % 5 == 1)) ++touching;
          continue;
        }
        ++fired;
        for (const Line& l : scratch.lines) {
          ASSERT_FALSE(det(l.direction, l.point) > 0.0) << "crowd " << crowd_no << " agent " << i;
        }
        Vec2 full;
        if (model == &orca) {
          ASSERT_TRUE(solve_orca_velocity(scratch.lines, num_hard, a.max_speed, a.pref_velocity, full, scratch.lp));
        } else {
          ASSERT_TRUE(solve_patience_objective(scratch.lines, a.max_speed, a.pref_velocity, a.patience, full));
        }
        EXPECT_EQ(full, Vec2::Zero());
        EXPECT_EQ(out[i].velocity, full) << "crowd " << crowd_no << " agent " << i;
        EXPECT_EQ(out[i].patience, model == &orca ? a.patience : 1.0);
      }
    }
  }
  // The test means something only if the shortcut fired often and touching pairs were refused.
  EXPECT_GT(fired, 1000);
  EXPECT_GT(touching, 20);
  EXPECT_GT(standing, fired);
}

TEST(Orca, StandingAgentInAWalkersWayStepsAside) {
  std::vector<Agent> agents(2);
  agents[0].position = Vec2(0.0, 0.0);
  agents[1].position = Vec2(-1.0, 0.05);
  agents[1].velocity = agents[1].pref_velocity = Vec2(1.0, 0.0);
  const Porca porca;
  const CrowdView view{agents, nullptr, {}};
  EXPECT_FALSE(porca.stays_at_rest(view, 0, 0.1, {}));
  ModelWorkspace ws;
  std::vector<AgentUpdate> out(2);
  porca.compute(view, 0.1, out, ws);
  EXPECT_GT(out[0].velocity.norm(), 0.05);
}

}  // namespace porca::models
