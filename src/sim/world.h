// The crowd world (ARCHITECTURE.md): Box2D 2.4 integrates the bodies, the crowd model chooses
// the pedestrians' velocities, the vehicle moves by its own kinematics.
//
//  - Pedestrians are dynamic circles. Every step the crowd model (PORCA by default) computes
//    their velocities from one snapshot, Box2D moves them and resolves contacts with each other,
//    the obstacles and the vehicle. Box2D's (single-precision) positions and velocities are read
//    back as the authoritative pedestrian state.
//  - The vehicle is a kinematic box (a sensor: it reports contacts but pushes nobody, so driving
//    through a pedestrian is one collision, not a shove that makes many). Its double-precision
//    pose (ours) is authoritative; Box2D gets the velocity that carries it to the next pose.
//  - Obstacles are static chain loops (any simple polygon; one-sided, normals outward); the world
//    bounds are a chain loop facing inward.
//  - A contact listener records each new vehicle-pedestrian contact; while the vehicle moves faster
//    than simulation.collision_speed it is a contact, and a collision when the vehicle moves
//    toward the pedestrian (docs/METRICS.md).
// The crowd model's neighbour queries use its kd-tree (models/agent_kd_tree.h), rebuilt each
// step in O(n log n) with a per-agent query cost that does not grow with the crowd (measured by
// `porca crowd-bench`), and which keeps the reference library's neighbour order.
#pragma once

#include <memory>
#include <vector>

#include "models/agent.h"
#include "models/motion_model.h"
#include "sim/rng.h"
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
};

/// The crowd of trial `crowd_rng`'s draw: explicit pedestrians first, then each generator's.
/// Throws InputError when a generator cannot place its pedestrians (region too small or crowded).
std::vector<Pedestrian> generate_crowd(const Scenario& scenario, Rng& crowd_rng);

class World {
 public:
  World(const Scenario& scenario, std::vector<Pedestrian> crowd, const VehicleState& vehicle);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const std::vector<Pedestrian>& pedestrians() const { return pedestrians_; }
  const VehicleState& vehicle() const { return vehicle_; }
  double time() const { return time_; }

  /// One physics step of scenario.simulation.physics_dt: pedestrians' preferred velocities
  /// (with noise from `rng`, which also draws new goals), the crowd model, the vehicle moving at `speed` with
  /// `steering`, Box2D. Returns the ids of pedestrians newly hit (collisions) in this step:
  /// new contacts while the vehicle moves, in which it moves toward the pedestrian.
  const std::vector<int>& step(double speed, double steering, const Path& path, Rng& rng);
  /// Every new contact of the last step while the vehicle moved (collisions included).
  const std::vector<int>& last_contacts() const { return contacts_; }

  /// The vehicle as pedestrians see it.
  models::VehicleAgent vehicle_agent() const;
  /// Smallest distance (m) between the vehicle's footprint and any pedestrian's disc (negative
  /// when overlapping); infinity with no pedestrians.
  double clearance() const;

 private:
  class ContactListener;
  void update_preferred_velocities(Rng& rng);

  const Scenario& scenario_;
  std::vector<Pedestrian> pedestrians_;
  VehicleState vehicle_;
  double time_ = 0.0;
  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactListener> listener_;
  std::vector<b2Body*> bodies_;
  b2Body* vehicle_body_ = nullptr;
  std::vector<models::Agent> agents_;  ///< Scratch: the snapshot the crowd model reads.
  models::ModelWorkspace workspace_;
  std::vector<int> new_collisions_;
  std::vector<int> contacts_;
};

}  // namespace porca::sim
