// The motion-model interface: one step of a crowd, computed from one snapshot.
//
// Models are immutable after construction and keep no state between calls: per-agent memory
// (PORCA's patience) lives in the Agent, and scratch memory (the neighbour index, line buffers)
// in a ModelWorkspace owned by the caller. One model object may therefore serve any number of
// threads, each with its own workspace; this is what makes trials safe to run in parallel.
//
// The models are deterministic. Noise (the POMDP's transition noise, the world's) is added by
// the caller with its own random stream.
#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "models/agent.h"
#include "models/agent_grid.h"
#include "models/agent_kd_tree.h"
#include "models/half_plane.h"
#include "models/linear_program.h"
#include "models/obstacle_set.h"
#include "models/vehicle_footprint.h"

namespace porca::models {

/// Everything a model may look at: the agents (with their preferred velocities already set),
/// the static obstacles and the non-reactive vehicles.
struct CrowdView {
  std::span<const Agent> agents;
  const ObstacleSet* obstacles = nullptr;  ///< May be null: no obstacles.
  std::span<const VehicleAgent> vehicles = {};
  /// Optional, indexed like agents: agents marked 0 are not simulated by the model but walk at
  /// their preferred velocity (Pref-Vel, within max_speed); they still count as neighbours of the
  /// others. Empty: every agent is simulated. The POMDP's cheaper rollouts use it for pedestrians
  /// far from the vehicle (planners/pomdp/driving_pomdp.h). Models whose agents move
  /// independently (agents_independent()) ignore it.
  std::span<const unsigned char> simulated = {};
};

/// Pref-Vel's choice for one agent: its preferred velocity, shortened to max_speed.
inline Vec2 preferred_velocity_within_max(const Agent& a) {
  Vec2 v = a.pref_velocity;
  if (abs_sq(v) > sqr(a.max_speed)) v = normalized(v) * a.max_speed;
  return v;
}

/// The outcome of phase one for one agent.
struct AgentUpdate {
  Vec2 velocity = Vec2::Zero();  ///< m/s: the new velocity.
  double patience = 1.0;         ///< The agent's patience after this step.
  bool feasible = true;          ///< False when the constraints had no common point (LP3 used).
};

/// Scratch memory for one thread.
struct alignas(64) ThreadScratch {  // A cache line of its own: threads write their vectors' ends.
  std::vector<Line> lines;
  NeighborList neighbors;
  std::vector<std::pair<double, int>> obstacle_neighbors;
  LpScratch lp;
};

/// The step's neighbour indexes over the crowd, built by the model in compute().
struct NeighborIndex {
  const AgentKdTree& tree;               ///< Defines the answer (ties in its visit order).
  const AgentGrid* grid = nullptr;       ///< Optional: answers when the answer is unique.
};

/// What a model keeps between its steps in a caller's workspace: each model its own type
/// (OrcaScratch, SocialForceScratch), made on first use by ModelWorkspace::scratch<T>().
struct ModelScratch {
  virtual ~ModelScratch() = default;
};

/// Mutable memory a model uses during a step. Owned by the caller (a trial, a POMDP search), one
/// per thread; it keeps the model's scratch (a neighbour tree's permutation, say) from step to
/// step.
class ModelWorkspace {
 public:
  /// Threads used inside one step (>= 1). Only worth it for crowds of hundreds; leave at 1 when
  /// the caller already runs in parallel (trials, particles).
  int threads = 1;
  /// Phase one's output for step_crowd (the caller's, not the model's).
  std::vector<AgentUpdate> updates;

  /// The scratch of type T, made empty the first time it is asked for, or when the workspace
  /// held another model's (one workspace serves one model at a time).
  template <class T>
  T& scratch() {
    static const char tag = 0;  // one address per type: no RTTI in the step's path
    if (scratch_type_ != &tag) {
      scratch_ = std::make_unique<T>();
      scratch_type_ = &tag;
    }
    return static_cast<T&>(*scratch_);
  }

 private:
  std::unique_ptr<ModelScratch> scratch_;
  const char* scratch_type_ = nullptr;
};

class MotionModel {
 public:
  virtual ~MotionModel() = default;
  /// The model's name as the CLI spells it ("orca", "porca", "const-vel", "pref-vel").
  virtual std::string_view name() const = 0;
  /// Phase one: every agent's new velocity (and patience) from the same snapshot, written to
  /// `out` (out.size() == crowd.agents.size()). Agent order does not matter.
  virtual void compute(const CrowdView& crowd, double dt, std::span<AgentUpdate> out,
                       ModelWorkspace& ws) const = 0;
  /// True when compute() gives each agent's update from that agent alone: not from the other
  /// agents, the obstacles, the vehicles, CrowdView::simulated, dt or the workspace (Const-Vel,
  /// Pref-Vel). A caller may then reuse a crowd's step wherever the same agents start it again
  /// (the driving POMDP's planners/pomdp/crowd_memo.h). Claiming it wrongly breaks such callers:
  /// tests/models check it against each agent stepped alone.
  virtual bool agents_independent() const { return false; }
};

/// One whole step: phase one into ws.updates, then for every agent v = v_new, p += v * dt and the
/// new patience. The two phases make the result independent of the agents' order.
void step_crowd(const MotionModel& model, std::span<Agent> agents, const ObstacleSet* obstacles,
                std::span<const VehicleAgent> vehicles, double dt, ModelWorkspace& ws);

}  // namespace porca::models
