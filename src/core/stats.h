// Intervals for the benchmark's metrics (docs/METRICS.md).
#pragma once

#include <array>
#include <vector>

namespace porca::core {

/// Wilson score interval for k successes in n trials at 95% (z = 1.959964); [0, 1] for n = 0.
std::array<double, 2> wilson_interval(long long k, long long n, double z = 1.959963984540054);

/// The two-sided 95% Student t quantile for `df` degrees of freedom (df >= 1).
double t_quantile_975(long long df);

struct MeanInterval {
  double mean = 0.0;
  std::array<double, 2> ci95 = {0.0, 0.0};
  long long n = 0;
};

/// Mean with a t interval; n = 0 gives zeros, n = 1 a zero-width interval.
MeanInterval mean_interval(const std::vector<double>& values);

/// The q-quantile by nearest rank: the smallest value with at least q of the sample at or below
/// it (q = 1: the maximum); 0 for an empty sample. The one percentile of trials, summaries and
/// benchmarks.
double nearest_rank(std::vector<double> values, double q);

}  // namespace porca::core
