// The state of one simulated or predicted pedestrian, and of the vehicle as pedestrians see it.
#pragma once

#include "models/geometry.h"

namespace porca::models {

/// A pedestrian (an ORCA agent). Plain data: every motion model reads it, none keeps a copy.
struct Agent {
  Vec2 position = Vec2::Zero();       ///< m.
  Vec2 velocity = Vec2::Zero();       ///< m/s: the current velocity (ORCA's optimisation velocity).
  Vec2 pref_velocity = Vec2::Zero();  ///< m/s: toward the intention; zero for "stop".
  /// m, > 0. Body radius; 0.3 m for an adult's shoulders (RVO2's pedestrian examples use 0.3-0.5,
  /// smaller packs denser crowds than people accept).
  double radius = 0.3;
  /// m/s, >= 0. Fastest the agent will walk; a little above the preferred speed so that it can
  /// hurry around an obstacle (1.2 preferred, 1.5 max by default).
  double max_speed = 1.5;
  /// PORCA's patience rho in [rho_min, 1] (paper §IV-C1): 1 is calm; it decays while the agent
  /// is stuck. Memory carried from step to step; ignored by the other models.
  double patience = 1.0;
};

/// The vehicle seen by pedestrians: an agent that does not react (its velocity is given by its
/// planner) with a rectangular footprint (paper §IV-C2). Pedestrians avoid it as a row of discs
/// that covers the rectangle (see vehicle_discs()); the gap used for the changing responsibility is
/// measured to the rectangle itself.
struct VehicleAgent {
  Vec2 position = Vec2::Zero();  ///< m: centre of the footprint.
  double heading = 0.0;          ///< rad, counter-clockwise from +x.
  Vec2 velocity = Vec2::Zero();  ///< m/s.
  double length = 1.54;          ///< m, > 0: the paper's scooter.
  double width = 0.87;           ///< m, > 0.
};

}  // namespace porca::models
