#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <box2d/box2d.h>

#include "models/preferred_velocity.h"
#include "models/vehicle_footprint.h"
#include "core/input_error.h"
#include "sim/recorded_track.h"

namespace porca::sim {

namespace {

// Fixture tags (b2FixtureUserData::pointer).
constexpr std::uintptr_t kTagStatic = 0;
constexpr std::uintptr_t kTagPedestrianBase = 2;

// Box2D's solver iterations per step: the values its manual recommends (8 velocity, 3 position).
// Pedestrians only touch each other and the walls (the crowd model keeps them apart), so more
// iterations would change nothing that a trial measures.
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

b2Vec2 to_b2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }

bool placeable(const Scenario& s, const std::vector<Pedestrian>& crowd, const Vec2& p,
               double radius, double gap, const models::VehicleAgent& start) {
  if (!s.bounds.contains(p)) return false;
  if (p.x() - radius < s.bounds.min.x() || p.x() + radius > s.bounds.max.x() ||
      p.y() - radius < s.bounds.min.y() || p.y() + radius > s.bounds.max.y()) {
    return false;
  }
  if (inside_any_obstacle(s.obstacles, p) || distance_to_obstacles(s.obstacles, p) < radius + gap) {
    return false;
  }
  if (models::distance_to_footprint(start, p) < radius + s.crowd.vehicle_clearance) return false;
  for (const auto& q : crowd) {
    const double min_d = radius + q.agent.radius + gap;
    if ((q.agent.position - p).squaredNorm() < min_d * min_d) return false;
  }
  return true;
}

}  // namespace

std::vector<Pedestrian> generate_crowd(const Scenario& s, Rng& rng) {
  std::vector<Pedestrian> crowd;
  int next_id = 0;
  for (const auto& spec : s.crowd.pedestrians) {
    Pedestrian p;
    p.id = next_id++;
    p.agent.position = spec.position;
    p.agent.velocity = spec.velocity;
    p.agent.radius = spec.radius;
    p.agent.max_speed = spec.max_speed;
    p.intention = spec.intention;
    p.pref_speed = spec.pref_speed;
    p.goal = spec.goal;
    p.appear_s = spec.appear_s;
    p.entered = p.present = spec.appear_s <= kTrackTimeSlack;
    if (spec.replayed()) p.track = &spec.track;
    crowd.push_back(p);
  }
  const models::VehicleAgent start = vehicle_agent(s.vehicle, s.vehicle.start);
  for (std::size_t g = 0; g < s.crowd.generators.size(); ++g) {
    const auto& gen = s.crowd.generators[g];
    for (int k = 0; k < gen.count; ++k) {
      Pedestrian p;
      p.id = next_id++;
      p.agent.radius = gen.radius;
      p.agent.max_speed = gen.max_speed;
      bool placed = false;
      for (int attempt = 0; attempt < 2000 && !placed; ++attempt) {
        const Vec2 pos(rng.uniform(gen.region.min.x(), gen.region.max.x()),
                       rng.uniform(gen.region.min.y(), gen.region.max.y()));
        if (placeable(s, crowd, pos, gen.radius, gen.min_gap, start)) {
          p.agent.position = pos;
          placed = true;
        }
      }
      if (!placed) {
        throw InputError(s.file + ": /crowd/generators/" + std::to_string(g) +
                         "/count: value " + std::to_string(gen.count) +
                         " is too many: only " + std::to_string(k) +
                         " pedestrians fit in the region with radius and min_gap clear of "
                         "obstacles, the vehicle and each other");
      }
      p.goals = &gen.goals;
      const bool stop = gen.stop_fraction > 0 && rng.uniform() < gen.stop_fraction;
      p.intention = stop ? kStopIntention
                         : gen.goals[static_cast<std::size_t>(rng.below(gen.goals.size()))];
      p.pref_speed = gen.pref_speed_min == gen.pref_speed_max
                         ? gen.pref_speed_min
                         : rng.uniform(gen.pref_speed_min, gen.pref_speed_max);
      if (gen.start_moving && p.intention != kStopIntention) {
        const Vec2 to = s.goals[static_cast<std::size_t>(p.intention)] - p.agent.position;
        if (to.norm() > 1e-9) p.agent.velocity = p.pref_speed * to.normalized();
      }
      crowd.push_back(p);
    }
  }
  return crowd;
}

World::World(ScenarioPtr scenario, std::vector<Pedestrian> crowd, const VehicleState& vehicle)
    : scenario_(std::move(scenario)), pedestrians_(std::move(crowd)), vehicle_(vehicle) {
  if (!scenario_ || !scenario_->obstacle_set || !scenario_->crowd_model) {
    throw std::logic_error("World: the scenario is not compiled (sim::compile)");
  }
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world_->SetAllowSleeping(false);

  // Static geometry: obstacles (outward normals: counter-clockwise loops) and the bounds
  // (inward normals: the box's corners clockwise).
  {
    b2BodyDef def;
    def.type = b2_staticBody;
    b2Body* body = world_->CreateBody(&def);
    auto add_loop = [&](const std::vector<Vec2>& pts) {
      std::vector<b2Vec2> v;
      for (const auto& p : pts) v.push_back(to_b2(p));
      b2ChainShape chain;
      chain.CreateLoop(v.data(), static_cast<int32>(v.size()));
      b2FixtureDef fd;
      fd.shape = &chain;
      fd.friction = 0.0f;
      fd.userData.pointer = kTagStatic;
      body->CreateFixture(&fd);
    };
    for (const auto& poly : scenario_->obstacles) add_loop(poly);
    const Box& b = scenario_->bounds;
    add_loop({b.min, Vec2(b.min.x(), b.max.y()), b.max, Vec2(b.max.x(), b.min.y())});
  }

  for (const auto& p : pedestrians_) {
    if (p.track) {  // replayed: moved by its recording, not by Box2D
      bodies_.push_back(nullptr);
      continue;
    }
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = to_b2(p.agent.position);
    def.linearVelocity = to_b2(p.agent.velocity);
    def.fixedRotation = true;
    def.allowSleep = false;
    def.bullet = false;
    b2Body* body = world_->CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(p.agent.radius);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = 1.0f;
    fd.friction = 0.0f;
    fd.restitution = 0.0f;
    fd.userData.pointer = kTagPedestrianBase + static_cast<std::uintptr_t>(p.id);
    body->CreateFixture(&fd);
    body->SetEnabled(p.present);
    bodies_.push_back(body);
  }

  for (std::size_t i = 0; i < pedestrians_.size(); ++i) {
    if (!index_of_id_.emplace(pedestrians_[i].id, i).second) {
      throw InputError(scenario_->file + ": two pedestrians share the id " + std::to_string(pedestrians_[i].id));
    }
  }
  agents_.resize(pedestrians_.size());
  step_start_.resize(pedestrians_.size());
  episodes_.resize(pedestrians_.size());
  if (scenario_->recording) other_overlap_.assign(scenario_->recording->vehicles.size(), false);
  update_other_vehicles();
  last_min_clearance_ = clearance();
}

World::~World() = default;

models::VehicleAgent World::vehicle_agent() const {
  return sim::vehicle_agent(scenario_->vehicle, vehicle_.pose, vehicle_.speed);
}

double World::clearance() const {
  const models::Footprint footprint(vehicle_agent());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : pedestrians_) {
    if (p.present) best = std::min(best, footprint.distance(p.agent.position) - p.agent.radius);
  }
  return best;
}

std::optional<std::size_t> World::index_of(int id) const {
  const auto it = index_of_id_.find(id);
  if (it == index_of_id_.end()) return std::nullopt;
  return it->second;
}

void World::update_other_vehicles() {
  others_.clear();
  other_ids_.clear();
  if (!scenario_->recording) return;
  for (const auto& v : scenario_->recording->vehicles) {
    if (!track_covers<VehicleSample>(v.track, time_)) continue;
    others_.push_back(recorded_vehicle_at(v, time_));
    other_ids_.push_back(v.id);
  }
}

void World::leave(std::size_t i) {
  pedestrians_[i].present = false;
  episodes_[i] = {};
  if (bodies_[i]) bodies_[i]->SetEnabled(false);
}

void World::update_presence() {
  for (std::size_t i = 0; i < pedestrians_.size(); ++i) {
    Pedestrian& p = pedestrians_[i];
    if (p.track) {
      const std::span<const TrackSample> track = *p.track;
      p.agent.position = track_position(track, time_);
      p.agent.velocity = track_velocity(track, time_);
      p.entered = p.entered || time_ >= p.appear_s - kTrackTimeSlack;
      const bool now = track_covers(track, time_);
      if (p.present && !now) leave(i);
      p.present = now;
    } else if (!p.entered && time_ >= p.appear_s - kTrackTimeSlack) {
      p.entered = p.present = true;
      bodies_[i]->SetEnabled(true);
      bodies_[i]->SetTransform(to_b2(p.agent.position), 0.0f);
      bodies_[i]->SetLinearVelocity(to_b2(p.agent.velocity));
    }
  }
}

int World::next_goal(const Pedestrian& p, Rng& rng) const {
  // Uniformly among the person's own goals other than the one reached (for every goal of the
  // scenario: one draw of below(n - 1), the others in index order).
  const std::size_t n_all = scenario_->goals.size();
  const std::size_t n = p.goals ? p.goals->size() : n_all;
  const auto own = [&](std::size_t k) { return p.goals ? (*p.goals)[k] : static_cast<int>(k); };
  std::size_t here = n;
  for (std::size_t k = 0; k < n; ++k) {
    if (own(k) == p.intention) here = k;
  }
  const std::size_t others = here < n ? n - 1 : n;
  if (others == 0) return kStopIntention;
  std::size_t k = static_cast<std::size_t>(rng.below(others));
  if (here < n && k >= here) ++k;
  return own(k);
}

void World::update_preferred_velocities(Rng& rng) {
  const double dt = scenario_->simulation.physics_dt();
  const auto& crowd = scenario_->crowd;
  for (std::size_t i = 0; i < pedestrians_.size(); ++i) {
    Pedestrian& p = pedestrians_[i];
    if (!p.present) continue;
    if (p.track) {  // sees nobody: its "preferred" velocity is its recorded one
      p.agent.pref_velocity = p.agent.velocity;
      continue;
    }
    if (p.goal) {
      if ((*p.goal - p.agent.position).norm() <= crowd.goal_radius && crowd.at_goal == AtGoal::kExit) {
        leave(i);
        continue;
      }
      p.agent.pref_velocity = models::preferred_velocity_toward(p.agent.position, *p.goal, p.pref_speed, dt);
      if (crowd.noise > 0) {
        p.agent.pref_velocity += Vec2(rng.normal(0.0, crowd.noise), rng.normal(0.0, crowd.noise));
      }
      continue;
    }
    if (p.intention == kStopIntention) {
      p.agent.pref_velocity = Vec2::Zero();
      continue;
    }
    Vec2 goal = scenario_->goals[static_cast<std::size_t>(p.intention)];
    if ((goal - p.agent.position).norm() <= crowd.goal_radius) {
      if (crowd.at_goal == AtGoal::kExit) {
        leave(i);
        continue;
      }
      if (crowd.at_goal == AtGoal::kStop) {
        p.intention = kStopIntention;
        p.agent.pref_velocity = Vec2::Zero();
        continue;
      }
      p.intention = next_goal(p, rng);
      if (p.intention == kStopIntention) {  // a generator with this one goal: the walk is over
        p.agent.pref_velocity = Vec2::Zero();
        continue;
      }
      goal = scenario_->goals[static_cast<std::size_t>(p.intention)];
    }
    p.agent.pref_velocity = models::preferred_velocity_toward(p.agent.position, goal, p.pref_speed, dt);
    if (crowd.noise > 0) {
      p.agent.pref_velocity += Vec2(rng.normal(0.0, crowd.noise), rng.normal(0.0, crowd.noise));
    }
  }
}

const std::vector<int>& World::step(double speed, double steering, const Path& path, Rng& rng) {
  const double dt = scenario_->simulation.physics_dt();
  update_preferred_velocities(rng);

  // Phase one: every present pedestrian's new velocity from this snapshot (replayed people are
  // neighbours that do not react).
  active_.clear();
  bool any_replayed = false;
  for (std::size_t i = 0; i < pedestrians_.size(); ++i) {
    if (!pedestrians_[i].present) continue;
    active_.push_back(i);
    any_replayed = any_replayed || pedestrians_[i].track;
  }
  agents_.resize(active_.size());
  simulated_.assign(any_replayed ? active_.size() : 0, 1);
  for (std::size_t k = 0; k < active_.size(); ++k) {
    agents_[k] = pedestrians_[active_[k]].agent;
    if (any_replayed && pedestrians_[active_[k]].track) simulated_[k] = 0;
  }
  crowd_vehicles_.assign(1, vehicle_agent());
  crowd_vehicles_.insert(crowd_vehicles_.end(), others_.begin(), others_.end());
  models::CrowdView view{agents_, scenario_->obstacle_set.get(), crowd_vehicles_, simulated_};
  workspace_.updates.resize(agents_.size());
  scenario_->crowd_model->compute(view, dt, workspace_.updates, workspace_);
  for (std::size_t k = 0; k < active_.size(); ++k) {
    const std::size_t i = active_[k];
    if (!bodies_[i]) continue;
    const auto& u = workspace_.updates[k];
    pedestrians_[i].agent.patience = u.patience;
    bodies_[i]->SetLinearVelocity(to_b2(u.velocity));
  }

  // The vehicle moves by its own kinematics while Box2D moves the pedestrians.
  const models::VehicleSweep sweep = vehicle_sweep(scenario_->vehicle, vehicle_.pose, speed, steering, dt);
  const Pose next = step_pose(scenario_->vehicle, vehicle_.pose, speed, steering, dt);
  for (std::size_t i = 0; i < pedestrians_.size(); ++i) step_start_[i] = pedestrians_[i].agent.position;
  world_->Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);

  vehicle_.pose = next;
  vehicle_.speed = speed;
  vehicle_.steering = steering;
  vehicle_.path_arc = path.project(next.position, vehicle_.path_arc, 3.0 + speed * dt);
  for (const std::size_t i : active_) {
    if (!bodies_[i]) continue;
    const b2Vec2 p = bodies_[i]->GetPosition();
    const b2Vec2 v = bodies_[i]->GetLinearVelocity();
    pedestrians_[i].agent.position = Vec2(p.x, p.y);
    pedestrians_[i].agent.velocity = Vec2(v.x, v.y);
  }
  time_ += dt;
  update_other_vehicles();
  // Arrivals and departures first: contacts are measured for the people present at both ends of
  // the step, the ones a trace lists in both of its steps.
  update_presence();
  measure_contacts(sweep, speed);
  measure_vehicle_contacts(speed);
  return new_collisions_;
}

void World::measure_vehicle_contacts(double speed) {
  vehicle_contacts_.clear();
  if (!scenario_->recording) return;
  const models::Footprint ours(vehicle_agent());
  const auto& recorded = scenario_->recording->vehicles;
  std::size_t k = 0;  // others_ holds the present ones, in recorded order
  for (std::size_t v = 0; v < recorded.size(); ++v) {
    const bool present = k < other_ids_.size() && other_ids_[k] == recorded[v].id;
    const bool overlap = present && models::footprints_overlap(ours, models::Footprint(others_[k]));
    if (present) ++k;
    if (overlap && !other_overlap_[v] && speed > scenario_->simulation.collision_speed) {
      vehicle_contacts_.push_back(recorded[v].id);
    }
    other_overlap_[v] = overlap;
  }
}

void World::measure_contacts(const models::VehicleSweep& sweep, double speed) {
  new_collisions_.clear();
  contacts_.clear();
  overlaps_.clear();
  const bool moving = speed > scenario_->simulation.collision_speed;
  const models::SweptFootprint footprint(sweep);
  double best = std::numeric_limits<double>::infinity();
  for (const std::size_t i : active_) {
    const Pedestrian& p = pedestrians_[i];
    if (!p.present) continue;  // left during the step
    // Resolving each pedestrian's minimum only below the best so far keeps far ones at two
    // evaluations; the step's minimum is exact all the same.
    const models::SweptContact c = footprint.contact(step_start_[i], p.agent.position, p.agent.radius, best);
    best = std::min(best, c.min_clearance);
    Episode& e = episodes_[i];
    if (!c.overlapped()) {
      e = {};
      continue;
    }
    // The depth exactly (the call above resolves it only below the best so far): rare, cheap.
    const double depth = -footprint.contact(step_start_[i], p.agent.position, p.agent.radius,
                                            std::numeric_limits<double>::infinity()).min_clearance;
    overlaps_.push_back({p.id, depth});
    if (!e.open) e = {};  // a new episode
    // An episode is judged once, at its first moment with the vehicle moving: a contact, and a
    // collision (the paper's sense: the vehicle drives into the pedestrian) if the pedestrian is
    // then ahead of the footprint. One who walks into the flank or the tail of a vehicle driving
    // past or away is a contact only; one touched by a standing vehicle that then drives on
    // into them is a collision.
    if (moving && !e.judged) {
      e.judged = true;
      contacts_.push_back(p.id);
      if (c.ahead) new_collisions_.push_back(p.id);
    }
    e.open = c.overlap_at_end;
  }
  last_min_clearance_ = best;
}

}  // namespace porca::sim
