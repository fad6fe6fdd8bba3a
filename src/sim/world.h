// The crowd world (docs/DESIGN.md): Box2D 2.4 integrates the bodies, the crowd model chooses
// the pedestrians' velocities, the vehicle moves by its own kinematics.
//
//  - Pedestrians are dynamic circles. Every step the crowd model (PORCA by default) computes
//    their velocities from one snapshot, Box2D moves them and resolves contacts with each other,
//    the obstacles and the vehicle. Box2D's (single-precision) positions and velocities are read
//    back as the authoritative pedestrian state.
//  - The vehicle is not a Box2D body: it moves by its own kinematics (double precision) and pushes
//    nobody (driving through a pedestrian is one collision, not a shove that makes many).
//    Pedestrians avoid it by their model.
//  - Obstacles are static chain loops (any simple polygon; one-sided, normals outward); the world
//    bounds are a chain loop facing inward.
//  - Vehicle-pedestrian contact is measured in continuous time over each step by
//    models::swept_contact (the test the POMDP plans with): an overlap at any moment of the step
//    is a contact episode; judged at its first moment with the vehicle faster than
//    simulation.collision_speed, it is a contact, and a collision when the vehicle then moves
//    toward the pedestrian; once per episode (docs/METRICS.md).
// The crowd model's neighbour queries use its kd-tree (models/agent_kd_tree.h), rebuilt each
// step in O(n log n) with a per-agent query cost that does not grow with the crowd (`porca
// crowd-bench` measures it), and which keeps the reference library's neighbour order.
#pragma once

#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "models/agent.h"
#include "models/motion_model.h"
#include "core/rng.h"
#include "sim/scenario.h"
#include "sim/vehicle.h"

class b2World;
class b2Body;

namespace porca::sim {

struct Pedestrian {
  int id = 0;
  models::Agent agent;       ///< Position, velocity, radius, max speed, patience.
  int intention = kStopIntention;  ///< Hidden: a goal index or kStopIntention.
  double pref_speed = 1.2;   ///< m/s.
  /// Hidden: walks here instead of the intention's goal (PedestrianSpec::goal).
  std::optional<Vec2> goal;
  /// In the scene now. Absent people (not yet entered, left, or a replay's track over) are not
  /// seen, not simulated and not hit.
  bool present = true;
  double appear_s = 0.0;     ///< s: enters the scene then (PedestrianSpec::appear_s).
  bool entered = true;       ///< Has appeared (and may have left since).
  /// The goals `at_goal: new_goal` chooses among: the generator's own (owned by the scenario), or
  /// null for every goal of the scenario (an explicit pedestrian).
  const std::vector<int>* goals = nullptr;
  /// A replayed person's recording (owned by the scenario), or null for a simulated one.
  const std::vector<TrackSample>* track = nullptr;
};

/// The crowd of trial `crowd_rng`'s draw: explicit pedestrians first, then each generator's.
/// Throws InputError when a generator cannot place its pedestrians (region too small or crowded).
std::vector<Pedestrian> generate_crowd(const Scenario& scenario, Rng& crowd_rng);

class World {
 public:
  World(ScenarioPtr scenario, std::vector<Pedestrian> crowd, const VehicleState& vehicle);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Scenario& scenario() const { return *scenario_; }
  /// Every pedestrian of the trial, present or not (Pedestrian::present).
  const std::vector<Pedestrian>& pedestrians() const { return pedestrians_; }
  /// The index in pedestrians() of the pedestrian with this id, if any. Ids are what observations,
  /// traces and results name; indices are the world's own order.
  std::optional<std::size_t> index_of(int id) const;
  const VehicleState& vehicle() const { return vehicle_; }
  double time() const { return time_; }

  /// One physics step of scenario.simulation.physics_dt: pedestrians' preferred velocities
  /// (with noise from `rng`, which also draws new goals), the crowd model reacting to the vehicle
  /// as it is now, then the vehicle moving at `speed` with `steering` while Box2D moves the
  /// pedestrians. Returns the ids of pedestrians hit in this step (collisions: contact episodes
  /// counted in this step in which the moving vehicle drives toward the pedestrian).
  const std::vector<int>& step(double speed, double steering, const Path& path, Rng& rng);
  /// The contact episodes counted in the last step (collisions included): overlaps at any moment
  /// of the step while the vehicle moved faster than simulation.collision_speed.
  const std::vector<int>& last_contacts() const { return contacts_; }
  /// The collisions of the last step (what step() returned).
  const std::vector<int>& last_collisions() const { return new_collisions_; }
  /// Smallest clearance (m) between the footprint and any pedestrian's disc at any moment of the
  /// last step (negative: overlap depth); infinity with no pedestrians.
  double last_min_clearance() const { return last_min_clearance_; }
  /// Every pedestrian the footprint overlapped at some moment of the last step, moving or not:
  /// id and the step's deepest overlap (m, > 0), exact (a meter's contact depth).
  struct Overlap {
    int id;
    double depth;
  };
  const std::vector<Overlap>& last_overlaps() const { return overlaps_; }
  /// Recorded vehicles (Scenario::recording) our footprint began to overlap in the last step while
  /// moving faster than collision_speed: their ids. Counted apart from pedestrian collisions.
  const std::vector<long long>& last_vehicle_contacts() const { return vehicle_contacts_; }
  /// The recorded vehicles in the scene now, as pedestrians and planners see them, with their ids.
  const std::vector<models::VehicleAgent>& other_vehicles() const { return others_; }
  const std::vector<long long>& other_vehicle_ids() const { return other_ids_; }

  /// The vehicle as pedestrians see it.
  models::VehicleAgent vehicle_agent() const;
  /// Smallest distance (m) between the vehicle's footprint and any pedestrian's disc now
  /// (negative when overlapping); infinity with no pedestrians.
  double clearance() const;

 private:
  /// One vehicle-pedestrian contact episode: consecutive steps with an overlap.
  struct Episode {
    bool open = false;    ///< Overlapping at the end of the last step.
    bool judged = false;  ///< Counted (as a contact, and maybe a collision) already.
  };
  void update_preferred_velocities(Rng& rng);
  /// The goal `at_goal: new_goal` sends `p` to next (kStopIntention when it has no other).
  int next_goal(const Pedestrian& p, Rng& rng) const;
  void measure_contacts(const models::VehicleSweep& sweep, double speed);
  void measure_vehicle_contacts(double speed);
  /// Replayed people to their recorded places at time_; arrivals and departures.
  void update_presence();
  void leave(std::size_t i);
  void update_other_vehicles();

  ScenarioPtr scenario_;
  std::vector<Pedestrian> pedestrians_;
  VehicleState vehicle_;
  double time_ = 0.0;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> bodies_;
  std::vector<models::Agent> agents_;  ///< Scratch: the snapshot the crowd model reads.
  std::vector<Vec2> step_start_;       ///< Scratch: pedestrians' positions at the step's start.
  models::ModelWorkspace workspace_;
  std::vector<Episode> episodes_;      ///< Per pedestrian (indexed like pedestrians_).
  std::vector<int> new_collisions_;
  std::vector<int> contacts_;
  std::vector<Overlap> overlaps_;
  double last_min_clearance_ = 0.0;
  std::vector<std::size_t> active_;     ///< Scratch: indices of the present pedestrians.
  std::vector<unsigned char> simulated_;  ///< Scratch: 0 for replayed people (CrowdView::simulated).
  std::vector<models::VehicleAgent> crowd_vehicles_;  ///< Scratch: ours, then the recorded ones.
  std::vector<models::VehicleAgent> others_;
  std::vector<long long> other_ids_;
  std::vector<bool> other_overlap_;     ///< Per recorded vehicle: overlapping after the last step.
  std::vector<long long> vehicle_contacts_;
  std::unordered_map<int, std::size_t> index_of_id_;
};

}  // namespace porca::sim
