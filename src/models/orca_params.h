// The parameters of ORCA's constraint construction, shared by ORCA and PORCA.
#pragma once

namespace porca::models {

struct OrcaParams {
  /// s, > 0. How far ahead agents guarantee each other collision-free motion. Longer horizons
  /// make agents react earlier and more gently but also to people who are not really in the way;
  /// 3 s is the pedestrian value of the ORCA reference sample and of the PORCA authors' crowd
  /// code (RVO2's toy examples use 10 s, which makes a crowd visibly timid).
  double time_horizon = 3.0;
  /// s, > 0. The same for static obstacles; shorter than for agents because walls do not move
  /// toward you. 3 s (the reference sample's value).
  double time_horizon_obst = 3.0;
  /// m, > 0. Only agents strictly closer than this are neighbours. 10 m covers the 3 s horizon
  /// at twice walking speed; smaller is cheaper but sees danger later.
  double neighbor_dist = 10.0;
  /// >= 0. At most this many nearest neighbours make constraints; 10 keeps the LP small and is
  /// enough in crowds of 1 person per m^2 (the nearest ring has about 6-8 people).
  int max_neighbors = 10;
  /// m, >= 0. Extra clearance pedestrians keep from the vehicle (added to its footprint discs):
  /// people give a moving machine a wider berth than each other, and the vehicle changes speed
  /// without warning, which ORCA's constant-velocity horizon does not foresee. 0 by default
  /// (the paper's model); the shipped scenarios' crowds use 0.3 m.
  double vehicle_margin = 0.0;
};

}  // namespace porca::models
