// PORCA: pedestrian ORCA (the paper's §IV-C). ORCA's half-planes with two changes:
//  1. the objective of eq. (7), which penalises slowing down more as the pedestrian loses
//     patience, so that a blocked pedestrian detours at speed instead of freezing
//     (patience.h; patience is carried per agent between steps);
//  2. the changing responsibility toward the vehicle (responsibility.h): near it, the pedestrian
//     takes up to 95% of the avoidance instead of 50%.
// When the half-planes have no common point PORCA falls back to ORCA's least-violation velocity.
#pragma once

#include "models/orca.h"
#include "models/patience.h"
#include "models/responsibility.h"

namespace porca::models {

struct PorcaParams {
  OrcaParams orca;
  PatienceParams patience;
  ResponsibilityParams responsibility;
};

class Porca final : public Orca {
 public:
  explicit Porca(const PorcaParams& params = {}) : Orca(params.orca), params_(params) {}
  std::string_view name() const override { return "porca"; }
  const PorcaParams& porca_params() const { return params_; }

 protected:
  double vehicle_responsibility(double gap) const override {
    return params_.responsibility.share(gap);
  }
  AgentUpdate choose_velocity(const Agent& agent, std::span<const Line> lines,
                              std::size_t num_hard, double dt,
                              ThreadScratch& scratch) const override;

 private:
  PorcaParams params_;
};

}  // namespace porca::models
