// The intention POMDP of the paper's §V-B (docs/PLANNERS.md), as a DESPOT model.
//
// State: the vehicle's arc length along its path and speed (its pose follows from the path), and
// for each of the n nearest pedestrians (within `range`, at most `max_pedestrians`): position,
// velocity, patience, intention (a goal index, or "stop"), radius.
// Actions: 0 ACCELERATE, 1 MAINTAIN, 2 DECELERATE: +-acceleration x period plus the vehicle's
// Gaussian control noise on every action (the world's sim::noisy_speed), clamped to [0, v_max].
// Transition, in the world's order (one clock): pedestrians choose their velocities by the
// planner's motion model (Pref-Vel or PORCA) toward their intention at 1.2 m/s, seeing the
// vehicle as a non-reactive agent at its current speed v_t (the paper's eq. 10); then the
// vehicle moves at v_{t+1} and the pedestrians at their new velocities, plus Gaussian position
// noise. A collision is the world's test, models::swept_contact: an overlap at any moment of the
// step, at any speed (the paper's; `collision_gate` can exempt slow contacts as the metric does).
// Reward (the paper's): collision -1000 (v^2 + 0.5) (terminal); goal 0 (terminal); otherwise
// (v - v_max)/v_max per step and -0.1 for ACCELERATE or DECELERATE. Discount 0.95.
// Observation: the vehicle's arc (0.5 m cells) and speed step, and each pedestrian's position in
// `observation_cell` cells, hashed to 64 bits (the pedestrians' part once per step: it is the
// same under every action).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "models/motion_model.h"
#include "models/swept_contact.h"
#include "planners/pomdp/crowd_memo.h"
#include "planners/pomdp/despot.h"
#include "planners/pomdp/step_noise.h"
#include "sim/path.h"
#include "sim/planner_interface.h"
#include "sim/scenario.h"

namespace porca::planners {

/// DESPOT's action indices in the paper's words: 0 ACCELERATE, 1 MAINTAIN, 2 DECELERATE.
inline sim::SpeedAction speed_action(int action) { return static_cast<sim::SpeedAction>(1 - action); }
/// m: the distance covered over the next period at `speed` (m/s) and then braking by `dv` (m/s)
/// every period of `period` (s) to a stop: the POMDP's kinematics, each period at the speed its
/// command reaches.
inline double reach_to_stop(double speed, double dv, double period) {
  double d = 0.0;
  for (double v = speed; v > 1e-12; v -= dv) d += v * period;
  return d;
}

struct DrivingPomdpParams {
  int max_pedestrians = 20;       ///< n, [0, 100]: the paper's bound.
  double range = 10.0;            ///< m: pedestrians farther from the vehicle are left out.
  double pref_speed = 1.2;        ///< m/s: walking speed toward an intention (the paper's).
  /// m, >= 0: std. dev. of position noise per step for a pedestrian at the preferred speed;
  /// scaled by speed / pref_speed, but never below pedestrian_noise_floor of it.
  double pedestrian_noise = 0.1;
  /// [0, 1]: that fraction, the least noise anyone gets: a person standing still drifts by
  /// pedestrian_noise x this per step, a random walk (nothing in the model pulls them back to
  /// their spot). 0.2 (the paper planners'): 2 cm per 1/3 s, which PORCA people undo by avoiding
  /// the vehicle, but a person who ignores it (pomdp-adaptive's oblivious) walks into a vehicle
  /// that passes them closer than a few of those steps. Small: standing people stand.
  double pedestrian_noise_floor = 0.2;
  double observation_cell = 1.0;  ///< m, > 0: cells of the observation hash.
  double collision_reward = -1000.0;  ///< x (v^2 + 0.5).
  /// m/s, [0, 1]: inside the POMDP a contact is a collision (R_col, terminal) only while the
  /// vehicle moves faster than this. 0 (the default): at any speed, standing included, the
  /// paper's R_col. The world's metric keeps its own gate (simulation.collision_speed, 0.05 m/s),
  /// and a planner gated like the metric (0.05) learns that nudging people at 0.05 m/s is free:
  /// in the standing crowd it drives through by touching them (docs/PLANNERS.md).
  double collision_gate = 0.0;
  /// m, [0, 1]: a pedestrian closer than this to the footprint counts as hit. The world counts a
  /// contact within Box2D's skin (about 0.01 m) at any moment of a step, the POMDP only at the
  /// step's end, so a margin should stop it planning to brush past people; but a vehicle with a
  /// margin freezes beside people standing just clear of its path (none of them moves for a
  /// vehicle that stands still; docs/TABLE2.md). Hence 0: larger is safer against standing people
  /// and deadlocks dense crowds.
  double collision_margin = 0.0;
  double action_penalty = -0.1;   ///< Per ACCELERATE or DECELERATE.
  double discount = 0.95;
  /// The rollout policy (the default policy behind the lower bound):
  ///  - kBrakeNear: DECELERATE while a pedestrian is within close_ahead ahead in the corridor,
  ///    else ACCELERATE to v_max. The planner's policy since its first version (the default).
  ///  - kStopShort: the fastest action after which braking every period still stops stop_margin
  ///    short of the nearest pedestrian ahead in the corridor. It creeps up to people standing in
  ///    the way, into the range where PORCA pedestrians give way (docs/TABLE2.md).
  enum class RolloutPolicy { kBrakeNear, kStopShort };
  RolloutPolicy rollout_policy = RolloutPolicy::kBrakeNear;
  /// The value after a truncated rollout (the lower bound's tail):
  ///  - kKeepSpeed: the rollout's last speed kept to the goal without incident (the default).
  ///    A rollout that ends braking for someone beside the path is charged that slow speed to
  ///    the goal, which can make waiting out of the braking zone look better than progress
  ///    (docs/performance-history.md, trial 38).
  ///  - kResume: accelerating at once to v_max without incident, the upper bound's value from
  ///    the rollout's end: no charge for a brake that ends with the rollout, none either for
  ///    someone who would still be in the way.
  enum class LeafValue { kKeepSpeed, kResume };
  LeafValue leaf = LeafValue::kKeepSpeed;
  /// m: kBrakeNear's distance ahead of the footprint.
  double close_ahead = 3.0;
  /// m: kStopShort's margin. Small: creeps close; large: stops far off.
  double stop_margin = 0.2;
  /// m: the corridor of that rule, beyond the footprint's half width plus the pedestrian's radius.
  double corridor_margin = 0.3;
  /// m, [0, 1000] or infinity: in rollouts (the lower bound only; the tree always uses the full
  /// model), pedestrians farther than this from the footprint walk straight to their intention
  /// (Pref-Vel) instead of by the motion model; they still count as the near ones' neighbours.
  /// Infinity (the default): rollouts use the full model, the exact DESPOT lower bound, the
  /// paper's planner. 0: only people touching the footprint run the model. Trade-off: the smaller, the cheaper the rollouts and the more pessimistic they
  /// are near people: walkers walk into the vehicle, and people standing who began to step aside
  /// in the tree stop where they are (docs/performance-history.md has the measurements).
  double rollout_model_range = std::numeric_limits<double>::infinity();
};

class DrivingPomdp {
 public:
  struct Pedestrian {
    sim::Vec2 position = sim::Vec2::Zero();
    sim::Vec2 velocity = sim::Vec2::Zero();
    double patience = 1.0;
    double radius = 0.3;
    int intention = 0;  ///< A goal index; goals.size() is "stop".
    /// How this person moves: an index into the POMDP's behaviours (0 when it has one model).
    int behaviour = 0;
    /// Equal in every field's bits (CrowdMemo's test: -0.0 is not 0.0 here).
    bool same_bits(const Pedestrian& o) const;
  };
  struct State {
    double arc = 0.0;
    double speed = 0.0;
    int step = 0;  ///< Planner periods since the decision: where the other vehicles are.
    std::vector<Pedestrian> pedestrians;
    /// vehicle_pose(arc), kept by the model (pose_of()): a step needs it three times, and it is a
    /// path lookup and an atan2. Valid while pose_arc holds arc's bits; anything that sets arc
    /// may leave it stale.
    mutable sim::Pose pose{};
    mutable double pose_arc = std::numeric_limits<double>::quiet_NaN();
  };
  struct Scratch {
    models::ModelWorkspace workspace;
    std::vector<models::Agent> agents;
    std::vector<models::AgentUpdate> updates;
    std::vector<sim::Vec2> starts;  ///< Pedestrians' positions at the step's start.
    std::vector<unsigned char> simulated;  ///< Rollouts: which pedestrians the model moves.
    std::vector<models::VehicleAgent> vehicles;  ///< Ours, then the other vehicles, this step.
    StepNoise noise;  ///< The steps' normals by stream value.
    std::vector<models::AgentUpdate> behaviour_updates;  ///< One behaviour's pass (mixed crowds).
    std::vector<unsigned char> of_behaviour;  ///< That pass's marks.
    /// The pedestrians' moves by stream value, when the crowd model's agents move independently.
    CrowdMemo<Pedestrian> memo;
  };
  /// m/s: the pedestrians' speed limit inside the POMDP (models::Agent's default).
  static constexpr double kPedestrianMaxSpeed = 1.5;

  /// `others`: the other vehicles seen now (sim::Observation::vehicles); the model moves them at
  /// their current velocity, pedestrians avoid them, and our footprint touching one is a
  /// collision (it cannot be made to give way).
  DrivingPomdp(const sim::Scenario& scenario, const models::MotionModel& model,
               const sim::Path& path, const DrivingPomdpParams& params,
               std::vector<models::VehicleAgent> others = {});
  /// Keeps references to the scenario and the path: temporaries would dangle.
  DrivingPomdp(sim::Scenario&&, const models::MotionModel&, const sim::Path&, const DrivingPomdpParams&,
               std::vector<models::VehicleAgent> = {}) = delete;
  /// A crowd of several behaviours (the adaptive POMDP, docs/PLANNERS.md): pedestrian i moves by
  /// behaviours[p.behaviour], a null entry meaning oblivious (Pref-Vel toward its intention,
  /// blind to the vehicle and to the others). Each model sees every pedestrian as a neighbour,
  /// whatever theirs: a step is everybody's reaction to the same snapshot. The models must
  /// outlive the POMDP; `model` (the first non-null behaviour) is what rollouts fall back to.
  DrivingPomdp(const sim::Scenario& scenario, std::vector<const models::MotionModel*> behaviours,
               const sim::Path& path, const DrivingPomdpParams& params,
               std::vector<models::VehicleAgent> others = {});

  int num_actions() const { return 3; }
  /// A scratch that acts as a fresh one, its tables' memory kept (normals are pure values; the
  /// memo of pedestrian moves is emptied, as it holds this model's moves).
  void reset_scratch(Scratch& scratch) const;
  double discount() const { return params_.discount; }
  StepOutcome step(State& s, std::uint64_t random, int action, Scratch& scratch) const;
  /// step() as rollouts see it: with a finite rollout_model_range, far pedestrians by Pref-Vel.
  StepOutcome rollout_step(State& s, std::uint64_t random, int action, Scratch& scratch) const;
  /// Every action from `s` at once: pedestrians react to the vehicle's current speed, so they
  /// move the same under every action and are stepped once (next[a] equals step(s, a)).
  void step_actions(const State& s, std::uint64_t random, State* next, StepOutcome* out,
                    Scratch& scratch) const;
  /// step_actions() when `after` is step(s, random, action) (a rollout's first step): the
  /// pedestrians are taken from it instead of moved again. Needs rollouts_move_as_steps().
  void step_actions_after(const State& s, std::uint64_t random, const State& after, int action, State* next,
                          StepOutcome* out, Scratch& scratch) const;
  /// Rollout steps move the pedestrians as tree steps do: the paper's planner (the model for
  /// everyone, rollout_model_range infinite), or a crowd that ignores the vehicle.
  bool rollouts_move_as_steps() const;
  double upper_bound(const State& s) const;
  /// What a state holds beyond sizeof(State) (DESPOT's memory bound).
  double state_bytes(const State& s) const { return static_cast<double>(s.pedestrians.capacity() * sizeof(Pedestrian)); }
  double leaf_value(const State& s) const;
  /// The rollout policy (params.rollout_policy).
  int default_action(const State& s) const;

  /// The reward of one step, for tests: speed after the step, the action, collided, at goal.
  double reward(double speed, int action, bool collided, bool at_goal) const;
  sim::Pose vehicle_pose(double arc) const;
  /// vehicle_pose(s.arc), from the state's cache when it is for this arc.
  const sim::Pose& pose_of(const State& s) const;
  /// A pedestrian overlaps the footprint (widened by collision_margin) now.
  bool collides(const State& s) const;
  bool at_goal(const State& s) const;

 private:
  /// The footprint's motion over one period from `start` to `end` (poses on the path),
  /// `distance` apart along it.
  models::VehicleSweep sweep(const sim::Pose& start, const sim::Pose& end, double distance) const;
  /// The two halves of a step: the pedestrians' (scratch.starts gets where they began), then the
  /// vehicle's with the collision test, reward and observation.
  void move_pedestrians(State& s, std::span<const double> normals, Scratch& scratch,
                        bool rollout = false) const;
  /// The pedestrians' half of the step with stream value `random`, from the memo when the crowd
  /// model allows it and it holds the move; returns the vehicle's normal for the other half.
  double advance_pedestrians(State& s, std::uint64_t random, Scratch& scratch, bool rollout) const;
  /// The reward and the end; the observation is left to the caller (rollouts need none).
  StepOutcome move_vehicle(State& s, double vehicle_normal, int action,
                           const std::vector<sim::Vec2>& starts) const;
  /// next[0] holds the step's pedestrians and the vehicle before it: every action's vehicle half
  /// (next[a], out[a]), the pedestrians' cells hashed once.
  void move_vehicle_all_actions(State* next, StepOutcome* out, double vehicle_normal,
                                const std::vector<sim::Vec2>& starts) const;
  /// The observation's pedestrian half: each position's cell, in order.
  std::uint64_t crowd_observation(const State& s) const;
  /// The observation of `s`: the vehicle's arc and speed cells, then `crowd`
  /// (crowd_observation(s), which the actions of one step share).
  std::uint64_t observation(const State& s, std::uint64_t crowd) const;

  /// The pedestrians' velocities for this step (scratch.updates) from the behaviours' models,
  /// each computing its own pedestrians (a mixed crowd).
  void compute_mixed(models::CrowdView view, const State& s, Scratch& scratch) const;
  bool agents_independent() const;

  const sim::Scenario& scenario_;
  const models::MotionModel& model_;
  std::vector<const models::MotionModel*> behaviours_;  ///< Empty: every pedestrian by model_.
  const sim::Path& path_;
  DrivingPomdpParams params_;
  double dv_;  ///< Speed change of one action (m/s).
  double goal_arc_;
  std::vector<models::VehicleAgent> others_;  ///< At the decision's time.
  /// Other vehicle k after `step` planner periods at its velocity.
  models::VehicleAgent other_at(std::size_t k, int step) const;
  bool hits_other_vehicle(const sim::Pose& pose, int step) const;
};

}  // namespace porca::planners
