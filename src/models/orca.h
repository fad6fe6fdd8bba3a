// ORCA: optimal reciprocal collision avoidance (van den Berg, Guy, Lin, Manocha, ISRR 2011; the
// paper's §IV-A, eqs. (3)-(6)). Each agent takes half of the avoidance of every neighbour and
// the whole of every obstacle, and picks the permitted velocity closest to its preferred one.
//
// Agrees with the reference library (RVO2 2.0.3, double build) step for step: same neighbour
// set and order, same half-planes, same LP and fallback. The vehicle, which the reference
// library does not know, is a non-reactive neighbour (see vehicle_footprint.h) added after the
// obstacles and before the other agents; ORCA assumes it takes half of the avoidance, which is
// the mistake PORCA's changing responsibility corrects.
#pragma once

#include "models/motion_model.h"
#include "models/orca_params.h"

namespace porca::models {

/// What ORCA and PORCA keep in a workspace between steps.
struct OrcaScratch final : ModelScratch {
  AgentKdTree tree;
  AgentGrid grid;  ///< Answers neighbour queries whose answer is unique; the tree the rest.
  std::vector<Vec2> positions;
  std::vector<ThreadScratch> per_thread;
  /// Per agent, its neighbours of the previous step (max_neighbors slots each, -1 = none). Their
  /// farthest present distance bounds the search range (see AgentKdTree::query): a speed-up
  /// only, the results never depend on it.
  std::vector<int> previous_neighbors;
  /// The crowd's vehicles, resolved once per step (indexed like CrowdView::vehicles).
  std::vector<VehicleShape> vehicle_shapes;
};

class Orca : public MotionModel {
 public:
  explicit Orca(const OrcaParams& params = {}) : params_(params) {}
  std::string_view name() const override { return "orca"; }
  void compute(const CrowdView& crowd, double dt, std::span<AgentUpdate> out,
               ModelWorkspace& ws) const override;
  const OrcaParams& params() const { return params_; }

  /// Builds agent i's half-planes into scratch.lines (obstacle lines first); returns how many are
  /// obstacle lines (kept hard by the fallback). `shapes` are crowd.vehicles resolved, in the same
  /// order; `index` is built over the crowd's positions. `previous_neighbors` holds agent i's
  /// neighbours of the last step (max_neighbors slots, -1 = none; a speed-up only, any content
  /// gives the same answer) and is overwritten with this step's.
  std::size_t build_constraints(const CrowdView& crowd, std::span<const VehicleShape> shapes,
                                std::size_t i, double dt, const NeighborIndex& index,
                                std::span<int> previous_neighbors, ThreadScratch& scratch) const;
  /// True when agent i stands (v = v_pref = 0) and no half-plane can exclude 0: not
  /// `fixed_lines` (its obstacle and vehicle lines), nor any agent's within neighbor_dist. Then
  /// its LP returns 0 whichever neighbours are chosen, and compute() skips the search; agents at
  /// rest that do not touch it are passed without building their lines (see orca.cpp).
  bool stays_at_rest(const CrowdView& crowd, std::size_t i, double dt,
                     std::span<const Line> fixed_lines) const;

 protected:
  /// The pedestrian's share of the avoidance of the vehicle at footprint gap `gap` (m).
  virtual double vehicle_responsibility(double /*gap*/) const { return 0.5; }
  /// Picks the new velocity from the half-planes (eq. (6)); PORCA replaces this by eq. (7).
  /// Contract the at-rest shortcut relies on: for v_pref = 0, every set of lines that 0 satisfies
  /// gives the same answer as no lines.
  virtual AgentUpdate choose_velocity(const Agent& agent, std::span<const Line> lines,
                                      std::size_t num_hard, double dt,
                                      ThreadScratch& scratch) const;

 private:
  /// Obstacle lines (returned: how many, the fallback keeps them hard), then the vehicles'.
  std::size_t fixed_constraints(const CrowdView& crowd, std::span<const VehicleShape> shapes,
                                std::size_t i, double dt, ThreadScratch& scratch) const;
  /// Appends the nearest agents' lines (the k-d tree's choice and order).
  void neighbor_constraints(const CrowdView& crowd, std::size_t i, double dt, const NeighborIndex& index,
                            std::span<int> previous_neighbors, ThreadScratch& scratch) const;
  AgentUpdate update_agent(const CrowdView& crowd, std::span<const VehicleShape> shapes, std::size_t i,
                           double dt, const NeighborIndex& index, std::span<int> previous_neighbors,
                           ThreadScratch& scratch) const;

  OrcaParams params_;
};

}  // namespace porca::models
