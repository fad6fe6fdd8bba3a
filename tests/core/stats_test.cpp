// The intervals every aggregate uses (core/stats.h).
#include <cmath>

#include <gtest/gtest.h>

#include "core/stats.h"

namespace porca::testing {
namespace {

TEST(Stats, WilsonIntervalsMatchKnownValues) {
  // Reference values (Wilson 1927; e.g. R's binom.confint(method = "wilson")).
  auto ci = core::wilson_interval(0, 10);
  EXPECT_NEAR(ci[0], 0.0, 1e-12);
  EXPECT_NEAR(ci[1], 0.2775328, 1e-6);
  ci = core::wilson_interval(5, 10);
  EXPECT_NEAR(ci[0], 0.2365931, 1e-6);
  EXPECT_NEAR(ci[1], 0.7634069, 1e-6);
  ci = core::wilson_interval(10, 10);
  EXPECT_NEAR(ci[0], 0.7224672, 1e-6);
  EXPECT_NEAR(ci[1], 1.0, 1e-12);
  // p = 289/300: centre (p + z^2/600) / (1 + z^2/300) +- z sqrt(p(1-p)/300 + z^2/360000) /
  // (1 + z^2/300), evaluated independently in Python.
  ci = core::wilson_interval(289, 300);
  EXPECT_NEAR(ci[0], 0.9355461518, 1e-9);
  EXPECT_NEAR(ci[1], 0.9794046948, 1e-9);
}

TEST(Stats, AWilsonIntervalHoldsItsEstimateExactlyAtTheEnds) {
  // 0 of 3 gave a lower end of 5.6e-17 (a rounded difference of equal terms), above the estimate.
  for (long long n : {1, 3, 7, 300, 100000}) {
    EXPECT_EQ(core::wilson_interval(0, n)[0], 0.0) << n;
    EXPECT_EQ(core::wilson_interval(n, n)[1], 1.0) << n;
  }
}

TEST(Stats, MeanIntervalUsesStudentT) {
  const auto m = core::mean_interval({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  // sd = 1.2910, se = 0.6455, t(3) = 3.1824
  EXPECT_NEAR(m.ci95[0], 2.5 - 3.1824 * 0.6454972, 1e-4);
  EXPECT_NEAR(m.ci95[1], 2.5 + 3.1824 * 0.6454972, 1e-4);
  EXPECT_NEAR(core::t_quantile_975(100), 1.98397, 1e-4);
  EXPECT_EQ(core::mean_interval({}).n, 0);
}

}  // namespace
}  // namespace porca::testing
