// The two baselines of the paper's Table I that ignore interactions.
#pragma once

#include "models/motion_model.h"

namespace porca::models {

/// Const-Vel: every agent keeps its current velocity.
class ConstVel final : public MotionModel {
 public:
  std::string_view name() const override { return "const-vel"; }
  bool agents_independent() const override { return true; }
  void compute(const CrowdView& crowd, double dt, std::span<AgentUpdate> out,
               ModelWorkspace& ws) const override;
};

/// Pref-Vel: every agent walks at its preferred velocity (toward its intention), capped at its
/// maximum speed, ignoring everyone else.
class PrefVel final : public MotionModel {
 public:
  std::string_view name() const override { return "pref-vel"; }
  bool agents_independent() const override { return true; }
  void compute(const CrowdView& crowd, double dt, std::span<AgentUpdate> out,
               ModelWorkspace& ws) const override;
};

}  // namespace porca::models
