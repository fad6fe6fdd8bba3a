#include "sim/crowd_sim.h"

#include "models/preferred_velocity.h"
#include "core/text_format.h"

namespace porca {

CrowdSimulation::CrowdSimulation(std::vector<CrowdAgentSpec> specs,
                                 std::vector<models::Polygon> polygons,
                                 const models::MotionModel& model, double dt)
    : specs_(std::move(specs)), obstacles_(polygons), model_(model), dt_(dt) {
  agents_.reserve(specs_.size());
  for (const CrowdAgentSpec& s : specs_) agents_.push_back(s.agent);
}

void CrowdSimulation::step() {
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const CrowdAgentSpec& s = specs_[i];
    agents_[i].pref_velocity =
        s.fixed_pref_velocity
            ? *s.fixed_pref_velocity
            : models::preferred_velocity_toward(agents_[i].position, s.goal, s.pref_speed, dt_);
  }
  models::step_crowd(model_, agents_, &obstacles_, {}, dt_, workspace_);
}

void CrowdSimulation::append_rows(int step, std::string& out) const {
  const std::string prefix = std::to_string(step) + ",";
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const models::Agent& a = agents_[i];
    out += prefix;
    out += std::to_string(specs_[i].id);
    for (const double v : {a.position.x(), a.position.y(), a.velocity.x(), a.velocity.y()}) {
      out += ',';
      out += format_double(v);
    }
    out += '\n';
  }
}

}  // namespace porca
