// The built-in metrics measured beside the world (comfort, social, collision depth, the human
// driver's comfort), for the metric list (metrics.cpp). See trial_meters.cpp.
#pragma once

#include <vector>

#include "sim/metric_spec.h"

namespace porca::sim {

std::vector<MetricSpec> trial_meter_specs();

}  // namespace porca::sim
