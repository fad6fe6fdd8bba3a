// The test build's toy extensions (tests/extensions/): a planner, a crowd model and a metric, each
// one file, entered in list.cpp.
#pragma once

#include "planners/planner_spec.h"
#include "sim/metric_spec.h"
#include "sim/model_spec.h"

namespace porca::toys {

const planners::PlannerSpec& toy_planner_spec();
const sim::ModelSpec& toy_model_spec();
const sim::MetricSpec& toy_metric_spec();

}  // namespace porca::toys
