// A crowd on its own (no vehicle, no Box2D): the agents of an agents CSV stepped by a motion
// model, as `porca crowd` and the reference comparison need.
#pragma once

#include <string>
#include <vector>

#include "models/motion_model.h"
#include "sim/crowd_file.h"

namespace porca {

class CrowdSimulation {
 public:
  CrowdSimulation(std::vector<CrowdAgentSpec> specs, std::vector<models::Polygon> polygons,
                  const models::MotionModel& model, double dt);

  /// One step: preferred velocities from the current positions (or the fixed ones), then the
  /// model's two-phase update.
  void step();
  const std::vector<models::Agent>& agents() const { return agents_; }
  const std::vector<CrowdAgentSpec>& specs() const { return specs_; }
  /// Appends the rows "step,id,x,y,vx,vy" of the current state.
  void append_rows(int step, std::string& out) const;

 private:
  std::vector<CrowdAgentSpec> specs_;
  models::ObstacleSet obstacles_;
  const models::MotionModel& model_;
  double dt_;
  std::vector<models::Agent> agents_;
  models::ModelWorkspace workspace_;
};

}  // namespace porca
