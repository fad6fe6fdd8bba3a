#include "planners/pomdp/driving_pomdp.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>

#include "models/preferred_velocity.h"
#include "models/rounding.h"
#include "models/simple_models.h"
#include "models/vehicle_footprint.h"
#include "sim/vehicle.h"

namespace porca::planners {

DrivingPomdp::DrivingPomdp(const sim::Scenario& scenario, const models::MotionModel& model,
                           const sim::Path& path, const DrivingPomdpParams& params,
                           std::vector<models::VehicleAgent> others)
    : scenario_(scenario), model_(model), path_(path), params_(params),
      dv_(scenario.vehicle.acceleration * scenario.simulation.planner_period), others_(std::move(others)) {
  // The episode ends where the vehicle counts as arrived: the goal tolerance short of the end.
  goal_arc_ = std::max(0.0, path.length() - scenario.vehicle.goal_tolerance);
}

namespace {
const models::MotionModel& first_model(const std::vector<const models::MotionModel*>& behaviours) {
  for (const auto* m : behaviours) {
    if (m != nullptr) return *m;
  }
  static const models::PrefVel pref_vel;  // an all-oblivious crowd
  return pref_vel;
}
}  // namespace

DrivingPomdp::DrivingPomdp(const sim::Scenario& scenario, std::vector<const models::MotionModel*> behaviours,
                           const sim::Path& path, const DrivingPomdpParams& params,
                           std::vector<models::VehicleAgent> others)
    : DrivingPomdp(scenario, first_model(behaviours), path, params, std::move(others)) {
  if (behaviours.size() > 1 || (behaviours.size() == 1 && behaviours[0] == nullptr)) behaviours_ = std::move(behaviours);
}

bool DrivingPomdp::agents_independent() const {
  if (behaviours_.empty()) return model_.agents_independent();
  return std::all_of(behaviours_.begin(), behaviours_.end(),
                     [](const models::MotionModel* m) { return m == nullptr || m->agents_independent(); });
}

void DrivingPomdp::compute_mixed(models::CrowdView view, const State& s, Scratch& scratch) const {
  const std::size_t n = s.pedestrians.size();
  const std::span<const unsigned char> near = view.simulated;  // the rollouts' range, if any
  for (std::size_t i = 0; i < n; ++i) {
    scratch.updates[i] = {models::preferred_velocity_within_max(scratch.agents[i]), scratch.agents[i].patience, true};
  }
  scratch.behaviour_updates.resize(n);
  scratch.of_behaviour.resize(n);
  for (std::size_t b = 0; b < behaviours_.size(); ++b) {
    if (behaviours_[b] == nullptr) continue;  // oblivious: Pref-Vel, set above
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      const bool mine = s.pedestrians[i].behaviour == static_cast<int>(b) && (near.empty() || near[i] != 0);
      scratch.of_behaviour[i] = mine;
      any = any || mine;
    }
    if (!any) continue;
    view.simulated = scratch.of_behaviour;
    behaviours_[b]->compute(view, scenario_.simulation.planner_period, scratch.behaviour_updates, scratch.workspace);
    for (std::size_t i = 0; i < n; ++i) {
      if (scratch.of_behaviour[i]) scratch.updates[i] = scratch.behaviour_updates[i];
    }
  }
}

namespace {
bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
}  // namespace

bool DrivingPomdp::Pedestrian::same_bits(const Pedestrian& o) const {
  return same(position.x(), o.position.x()) && same(position.y(), o.position.y()) &&
         same(velocity.x(), o.velocity.x()) && same(velocity.y(), o.velocity.y()) &&
         same(patience, o.patience) && same(radius, o.radius) && intention == o.intention &&
         behaviour == o.behaviour;
}

void DrivingPomdp::reset_scratch(Scratch& scratch) const {
  StepNoise noise = std::move(scratch.noise);
  CrowdMemo<Pedestrian> memo = std::move(scratch.memo);
  scratch = Scratch{};
  scratch.noise = std::move(noise);
  scratch.memo = std::move(memo);
  scratch.memo.clear();
}

models::VehicleAgent DrivingPomdp::other_at(std::size_t k, int step) const {
  models::VehicleAgent v = others_[k];
  v.position += (step * scenario_.simulation.planner_period) * v.velocity;
  return v;
}

bool DrivingPomdp::hits_other_vehicle(const sim::Pose& pose, int step) const {
  if (others_.empty()) return false;
  const models::Footprint ours(pose.position, sim::Vec2(std::cos(pose.heading), std::sin(pose.heading)),
                               0.5 * scenario_.vehicle.length + params_.collision_margin,
                               0.5 * scenario_.vehicle.width + params_.collision_margin);
  for (std::size_t k = 0; k < others_.size(); ++k) {
    if (models::footprints_overlap(ours, models::Footprint(other_at(k, step)))) return true;
  }
  return false;
}

sim::Pose DrivingPomdp::vehicle_pose(double arc) const {
  const sim::Vec2 t = path_.tangent_at(arc);
  return {path_.point_at(arc), std::atan2(t.y(), t.x())};
}

const sim::Pose& DrivingPomdp::pose_of(const State& s) const {
  if (!same(s.pose_arc, s.arc)) {
    s.pose = vehicle_pose(s.arc);
    s.pose_arc = s.arc;
  }
  return s.pose;
}

double DrivingPomdp::reward(double speed, int action, bool collided, bool goal) const {
  const double vmax = scenario_.vehicle.max_speed;
  if (collided) return params_.collision_reward * (speed * speed + 0.5);
  if (goal) return 0.0;
  return (speed - vmax) / vmax + (action != 1 ? params_.action_penalty : 0.0);
}

models::VehicleSweep DrivingPomdp::sweep(const sim::Pose& start, const sim::Pose& end, double distance) const {
  models::VehicleSweep v;
  v.position = start.position;
  v.heading = start.heading;
  v.distance = distance;
  // remainder(d, 2 pi) is d itself for |d| <= pi (exactly; a half goes to the even multiple, 0):
  // the library call only for the rare wrap across +-pi.
  const double turn = end.heading - start.heading;
  v.turn = std::fabs(turn) <= M_PI ? turn : std::remainder(turn, 2.0 * M_PI);
  v.duration = scenario_.simulation.planner_period;
  v.half_length = 0.5 * scenario_.vehicle.length;
  v.half_width = 0.5 * scenario_.vehicle.width;
  return v;
}

bool DrivingPomdp::collides(const State& s) const {
  const models::SweptFootprint still(sweep(pose_of(s), pose_of(s), 0.0));
  return std::any_of(s.pedestrians.begin(), s.pedestrians.end(), [&](const Pedestrian& p) {
    return still.overlaps(p.position, p.position, p.radius + params_.collision_margin);
  });
}

bool DrivingPomdp::at_goal(const State& s) const { return s.arc >= goal_arc_; }

void DrivingPomdp::move_pedestrians(State& s, std::span<const double> normals, Scratch& scratch,
                                   bool rollout) const {
  // The pedestrians' noise has its own stream (StepNoise), so it does not depend on the action.
  const auto& veh = scenario_.vehicle;
  const double period = scenario_.simulation.planner_period;
  // The world's order (one clock): pedestrians react to the vehicle as it moves now (v_t, the
  // paper's eq. 10); the vehicle's move over the same period follows in move_vehicle().
  const models::VehicleAgent va = sim::vehicle_agent(veh, pose_of(s), s.speed);
  const std::size_t n = s.pedestrians.size();
  scratch.agents.resize(n);
  scratch.starts.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Pedestrian& p = s.pedestrians[i];
    models::Agent& a = scratch.agents[i];
    a.position = p.position;
    a.velocity = p.velocity;
    a.radius = p.radius;
    a.max_speed = kPedestrianMaxSpeed;
    a.patience = p.patience;
    a.pref_velocity = p.intention < static_cast<int>(scenario_.goals.size())
                          ? models::preferred_velocity_toward(
                                p.position, scenario_.goals[static_cast<std::size_t>(p.intention)],
                                params_.pref_speed, period)
                          : sim::Vec2::Zero();
    scratch.starts[i] = p.position;
  }
  scratch.updates.resize(n);
  if (n > 0) {
    models::CrowdView view{scratch.agents, scenario_.obstacle_set.get(), {&va, 1}};
    if (!others_.empty()) {
      scratch.vehicles.assign(1, va);
      for (std::size_t k = 0; k < others_.size(); ++k) scratch.vehicles.push_back(other_at(k, s.step));
      view.vehicles = scratch.vehicles;
    }
    // (A model whose agents move independently ignores the marks: none to make.)
    if (rollout && params_.rollout_model_range < std::numeric_limits<double>::infinity() &&
        !agents_independent()) {
      const models::Footprint footprint(va);
      scratch.simulated.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const auto& a = scratch.agents[i];
        scratch.simulated[i] = footprint.distance(a.position) - a.radius <= params_.rollout_model_range;
      }
      view.simulated = scratch.simulated;
    }
    if (behaviours_.empty()) {
      model_.compute(view, period, scratch.updates, scratch.workspace);
    } else {
      compute_mixed(view, s, scratch);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    Pedestrian& p = s.pedestrians[i];
    p.velocity = scratch.updates[i].velocity;
    p.patience = scratch.updates[i].patience;
    p.position += p.velocity * period;
    if (params_.pedestrian_noise > 0) {
      // Walkers are less predictable than people standing still.
      const double sigma = params_.pedestrian_noise *
                           std::max(params_.pedestrian_noise_floor, std::min(1.0, p.velocity.norm() / params_.pref_speed));
      // y takes the first of the pair: the order the draws had when they were made in place
      // (GCC evaluated Vec2(normal(), normal())'s arguments right to left), kept for the numbers.
      p.position += sim::Vec2(0.0 + sigma * normals[2 * i + 1], 0.0 + sigma * normals[2 * i]);
    }
  }
}

StepOutcome DrivingPomdp::move_vehicle(State& s, double vehicle_normal, int action,
                                       const std::vector<sim::Vec2>& starts) const {
  const auto& veh = scenario_.vehicle;
  const double period = scenario_.simulation.planner_period;
  const double speed = sim::noisy_speed(
      veh, sim::commanded_speed(veh, period, s.speed, speed_action(action)), vehicle_normal);
  const double distance = speed * period;
  const sim::Pose end = vehicle_pose(s.arc + distance);
  const models::SweptFootprint motion(sweep(pose_of(s), end, distance));
  s.speed = speed;
  s.arc += distance;
  s.pose = end;
  s.pose_arc = s.arc;
  ++s.step;

  StepOutcome out;
  const bool counted = params_.collision_gate <= 0.0 || speed > params_.collision_gate;
  bool hit = counted && hits_other_vehicle(end, s.step);
  if (counted) {
    for (std::size_t i = 0; i < s.pedestrians.size() && !hit; ++i) {
      const Pedestrian& p = s.pedestrians[i];
      hit = motion.overlaps(starts[i], p.position, p.radius + params_.collision_margin);
    }
  }
  const bool goal = !hit && at_goal(s);
  out.reward = reward(speed, action, hit, goal);
  out.terminal = hit || goal;
  return out;
}

std::uint64_t DrivingPomdp::crowd_observation(const State& s) const {
  std::uint64_t h = 0;
  for (const auto& p : s.pedestrians) {
    h = derive_seed(h, static_cast<std::uint64_t>(models::round_half_away(p.position.x() / params_.observation_cell)));
    h = derive_seed(h, static_cast<std::uint64_t>(models::round_half_away(p.position.y() / params_.observation_cell)));
  }
  return h;
}

std::uint64_t DrivingPomdp::observation(const State& s, std::uint64_t crowd) const {
  std::uint64_t h = mix64(static_cast<std::uint64_t>(models::round_half_away(s.arc / 0.5)));
  h = derive_seed(h, static_cast<std::uint64_t>(models::round_half_away(s.speed / dv_)));
  return derive_seed(h, crowd);
}

double DrivingPomdp::advance_pedestrians(State& s, std::uint64_t random, Scratch& scratch, bool rollout) const {
  // An independent crowd moves the same under every action, in the tree and in rollouts alike
  // (the rollouts' model range changes nothing when no one interacts): crowd_memo.h.
  const bool memo = agents_independent();
  const std::size_t n = s.pedestrians.size();
  if (memo) {
    const CrowdMemo<Pedestrian>::Move move = scratch.memo.find(random, s.pedestrians);
    if (!move.after.empty()) {
      scratch.starts.resize(n);
      for (std::size_t i = 0; i < n; ++i) scratch.starts[i] = s.pedestrians[i].position;
      std::copy(move.after.begin(), move.after.end(), s.pedestrians.begin());
      return move.vehicle_normal;
    }
    scratch.memo.begin(random, s.pedestrians);
  }
  const StepNoise::Normals z = scratch.noise.get(random, n);
  move_pedestrians(s, z.pedestrians, scratch, rollout);
  if (memo) scratch.memo.finish(random, s.pedestrians, z.vehicle);
  return z.vehicle;
}

StepOutcome DrivingPomdp::step(State& s, std::uint64_t random, int action, Scratch& scratch) const {
  const double vehicle_normal = advance_pedestrians(s, random, scratch, false);
  StepOutcome out = move_vehicle(s, vehicle_normal, action, scratch.starts);
  out.observation = observation(s, crowd_observation(s));
  return out;
}

StepOutcome DrivingPomdp::rollout_step(State& s, std::uint64_t random, int action, Scratch& scratch) const {
  const double vehicle_normal = advance_pedestrians(s, random, scratch, true);
  return move_vehicle(s, vehicle_normal, action, scratch.starts);  // rollouts need no observation
}

void DrivingPomdp::step_actions(const State& s, std::uint64_t random, State* next, StepOutcome* out,
                                Scratch& scratch) const {
  next[0] = s;
  const double vehicle_normal = advance_pedestrians(next[0], random, scratch, false);
  move_vehicle_all_actions(next, out, vehicle_normal, scratch.starts);
}

void DrivingPomdp::move_vehicle_all_actions(State* next, StepOutcome* out, double vehicle_normal,
                                            const std::vector<sim::Vec2>& starts) const {
  // The pedestrians end where they do under every action: their half of the observation once.
  const std::uint64_t crowd = crowd_observation(next[0]);
  for (int a = num_actions() - 1; a >= 0; --a) {
    if (a > 0) next[a] = next[0];
    out[a] = move_vehicle(next[a], vehicle_normal, a, starts);
    out[a].observation = observation(next[a], crowd);
  }
}

bool DrivingPomdp::rollouts_move_as_steps() const {
  return params_.rollout_model_range == std::numeric_limits<double>::infinity() || agents_independent();
}

void DrivingPomdp::step_actions_after(const State& s, std::uint64_t random, const State& after, int /*action*/,
                                      State* next, StepOutcome* out, Scratch& scratch) const {
  // Under every action the pedestrians end where they do in `after` (they react to v_t, the same
  // for all), and the vehicle's half of the step is replayed from the same normal.
  const std::size_t n = s.pedestrians.size();
  next[0] = s;
  std::copy(after.pedestrians.begin(), after.pedestrians.end(), next[0].pedestrians.begin());
  scratch.starts.resize(n);
  for (std::size_t i = 0; i < n; ++i) scratch.starts[i] = s.pedestrians[i].position;
  const double vehicle_normal = scratch.noise.get(random, n).vehicle;
  move_vehicle_all_actions(next, out, vehicle_normal, scratch.starts);
}

double DrivingPomdp::upper_bound(const State& s) const {
  // No collision, accelerate as soon as possible: no action sequence does better.
  const double vmax = scenario_.vehicle.max_speed;
  const double period = scenario_.simulation.planner_period;
  double v = s.speed, arc = s.arc, value = 0.0, discount = 1.0;
  for (int t = 0; t < 400 && arc < goal_arc_; ++t) {
    double r = 0.0;
    if (v < vmax - 1e-12) {
      v = std::min(vmax, v + dv_);
      r = (v - vmax) / vmax + params_.action_penalty;
    }
    arc += v * period;
    value += discount * r;
    discount *= params_.discount;
  }
  return value;
}

double DrivingPomdp::leaf_value(const State& s) const {
  if (params_.leaf == DrivingPomdpParams::LeafValue::kResume) return upper_bound(s);
  // After a truncated rollout: keep the current speed to the goal without incident.
  const double vmax = scenario_.vehicle.max_speed;
  const double r = (s.speed - vmax) / vmax;
  if (r == 0.0) return 0.0;
  const double period = scenario_.simulation.planner_period;
  const double steps = s.speed > 1e-9 ? std::ceil((goal_arc_ - s.arc) / (s.speed * period)) : 1e9;
  return r * (1.0 - std::pow(params_.discount, std::max(0.0, steps))) / (1.0 - params_.discount);
}

int DrivingPomdp::default_action(const State& s) const {
  const sim::Pose& pose = pose_of(s);
  const sim::Vec2 axis(std::cos(pose.heading), std::sin(pose.heading));
  const double half_len = 0.5 * scenario_.vehicle.length;
  const double half_width = 0.5 * scenario_.vehicle.width;
  if (params_.rollout_policy == DrivingPomdpParams::RolloutPolicy::kBrakeNear) {
    for (const auto& p : s.pedestrians) {
      const sim::Vec2 d = p.position - pose.position;
      const double ahead = d.dot(axis) - half_len;
      const double lateral = std::fabs(models::det(axis, d));
      if (ahead > -half_len && ahead < params_.close_ahead && lateral < half_width + p.radius + params_.corridor_margin) {
        return 2;  // decelerate
      }
    }
    return s.speed < scenario_.vehicle.max_speed - 1e-9 ? 0 : 1;
  }
  double gap = std::numeric_limits<double>::infinity();  // front edge to the nearest disc ahead
  for (const auto& p : s.pedestrians) {
    const sim::Vec2 d = p.position - pose.position;
    const double along = d.dot(axis);
    if (along > -half_len && std::fabs(models::det(axis, d)) < half_width + p.radius + params_.corridor_margin) {
      gap = std::min(gap, along - half_len - p.radius);
    }
  }
  const double period = scenario_.simulation.planner_period;
  const double vmax = scenario_.vehicle.max_speed;
  const auto reach = [&](double u) { return reach_to_stop(u, dv_, period); };
  const double room = gap - params_.stop_margin;
  const double faster = std::min(vmax, s.speed + dv_);
  if (s.speed < vmax - 1e-9 && reach(faster) <= room) return 0;  // accelerate
  if (reach(s.speed) <= room) return 1;                          // maintain
  return 2;                                                      // decelerate
}

}  // namespace porca::planners
