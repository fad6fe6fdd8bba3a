// A contributor's crowd model, written as CONTRIBUTING.md says: this one file and one entry in a
// list (list.cpp). Everyone walks at a share of their preferred velocity, whoever is around.
#include <memory>

#include "models/motion_model.h"
#include "sim/model_spec.h"
#include "toys.h"

namespace porca::toys {

namespace {

struct DawdleParams {
  double dawdle_share = 0.5;  ///< Share of the preferred velocity walked, [0, 1].
};

class Dawdle final : public models::MotionModel {
 public:
  explicit Dawdle(const DawdleParams& p) : params_(p) {}
  std::string_view name() const override { return "toy-dawdle"; }
  void compute(const models::CrowdView& crowd, double, std::span<models::AgentUpdate> out,
               models::ModelWorkspace&) const override {
    for (std::size_t i = 0; i < crowd.agents.size(); ++i) {
      out[i].velocity = params_.dawdle_share * models::preferred_velocity_within_max(crowd.agents[i]);
      out[i].patience = crowd.agents[i].patience;
    }
  }
  bool agents_independent() const override { return true; }

 private:
  DawdleParams params_;
};

const core::FieldTable<DawdleParams>& dawdle_fields() {
  using F = core::Fields<DawdleParams>;
  static const core::FieldTable<DawdleParams> table(DawdleParams{}, {
      F::number("dawdle_share", "", core::in(0.0, 1.0), &DawdleParams::dawdle_share,
                "share of the preferred velocity walked (toy-dawdle)"),
  });
  return table;
}

}  // namespace

const sim::ModelSpec& toy_model_spec() {
  static const sim::ModelSpec spec = sim::make_model_spec<DawdleParams>(
      "toy-dawdle", "walks at a share of the preferred velocity (a test build's toy)", dawdle_fields(),
      [](const DawdleParams& p) { return std::make_unique<Dawdle>(p); });
  return spec;
}

}  // namespace porca::toys
