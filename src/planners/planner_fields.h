// Each planner's parameters, one table per planner (sim/field_table.h): what make_planner reads
// from `--param PLANNER.NAME=VALUE`, what `porca list` prints and docs/PLANNERS.md's tables show.
// A planner's defaults are its table's defaults object, here and nowhere else (the structs'
// own initialisers are generic defaults: DespotParams' K = 500 is RockSample's, not the
// driving planners').
#pragma once

#include <string>

#include "planners/dynamic_hybrid_astar.h"
#include "planners/planner_params.h"
#include "planners/pomdp/belief.h"
#include "planners/pomdp/despot.h"
#include "planners/pomdp/driving_pomdp.h"
#include "planners/reactive.h"
#include "sim/field_table.h"
#include "sim/scenario.h"

namespace porca::planners {

struct ConstSpeedParams {
  double speed = 0.0;  ///< m/s: the table's default is the scenario's vehicle.default_speed.
};

/// Everything POMDP-PORCA and POMDP-Pref-Vel read: the search, the model, the belief.
struct PomdpConfig {
  DespotParams despot;
  DrivingPomdpParams pomdp;
  BeliefParams belief;
  std::string motion_model;  ///< The model inside the POMDP (models/model_registry.h).
};

const sim::FieldTable<ConstSpeedParams>& const_speed_fields();
const sim::FieldTable<ReactiveParams>& reactive_fields();
const sim::FieldTable<DynamicHybridAStarParams>& dynamic_hybrid_astar_fields();
/// `planner`: "pomdp-porca" or "pomdp-pref-vel" (they differ in the default motion model).
const sim::FieldTable<PomdpConfig>& pomdp_fields(const std::string& planner);

/// Resolves the scenario fields that planner tables name (sim::scenario_value on `scenario`).
sim::Resolve resolver(const sim::Scenario& scenario);

/// Reads `planner`'s parameters from `params` into the table's defaults, in table order: each
/// given value checked against its range, each absent one its default clamped into its range.
/// `scenario` resolves the scenario fields that bounds and defaults name (`vehicle.max_speed`).
/// Throws InputError "--param PLANNER.NAME=VALUE: expected ...".
template <class T>
T read_params(const sim::FieldTable<T>& table, const std::string& planner, const PlannerParams& params,
              const sim::Resolve& scenario);

}  // namespace porca::planners
