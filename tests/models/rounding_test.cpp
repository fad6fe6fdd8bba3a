#include "models/rounding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace porca::models {
namespace {

std::vector<double> hard_values() {
  std::vector<double> v{0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.49999999999999994,
                        -0.49999999999999994, 1e-300, -1e-300, 0x1p52 - 0.5, -(0x1p52 - 0.5),
                        0x1p52, 0x1p53 + 2, 4503599627370495.5, -4503599627370495.5, 1e18, -1e18,
                        std::numeric_limits<double>::denorm_min(), std::nextafter(0.5, 0.0),
                        std::nextafter(0.5, 1.0), std::nextafter(-0.5, 0.0), std::nextafter(-0.5, -1.0)};
  for (int k = -20; k <= 20; ++k) {
    v.push_back(k + 0.5);
    v.push_back(std::nextafter(k + 0.5, 1e9));
    v.push_back(std::nextafter(k + 0.5, -1e9));
  }
  return v;
}

TEST(Rounding, RoundHalfAwayIsLlround) {
  for (const double x : hard_values()) EXPECT_EQ(round_half_away(x), std::llround(x)) << x;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wide(-1e6, 1e6), narrow(-3.0, 3.0);
  for (int i = 0; i < 200000; ++i) {
    const double a = wide(rng), b = narrow(rng) / 0.3;  // an observation cell's quotient
    ASSERT_EQ(round_half_away(a), std::llround(a)) << a;
    ASSERT_EQ(round_half_away(b), std::llround(b)) << b;
  }
}

TEST(Rounding, NextUpBelowIsNextafter) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<double, double>> pairs{
      {1.0, 2.0}, {1e-310, 1.0}, {99.99, 100.0}, {std::nextafter(100.0, 0.0), 100.0}, {5.0, 5.0},
      {6.0, 5.0}, {0.0, 1.0}, {-1.0, 1.0}, {1.0, inf}, {std::numeric_limits<double>::max(), inf}};
  for (const auto& [x, y] : pairs) {
    EXPECT_EQ(next_up_below(x, y), std::nextafter(x, y)) << x << " " << y;
  }
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> d(0.0, 100.0);
  for (int i = 0; i < 100000; ++i) {
    const double x = d(rng);
    ASSERT_EQ(next_up_below(x, 100.0), std::nextafter(x, 100.0)) << x;
  }
}

}  // namespace
}  // namespace porca::models
