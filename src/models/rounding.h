// Exact inline forms of two libm calls that the search makes millions of times per decision
// (an observation hash per particle step, a neighbour-search range per agent step). Each returns
// what the library call returns, bit for bit, on every input (tests/models/rounding_test.cpp);
// they exist because the calls are not inlined without -ffast-math, which we do not use.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace porca::models {

/// std::llround(x): to the nearest integer, halves away from zero.
inline long long round_half_away(double x) {
  // Beyond 2^52 every double is an integer already; NaN and out-of-range go to the library
  // (whose result for them is its own business).
  if (!(std::fabs(x) < 0x1p52)) return std::llround(x);
  const auto whole = static_cast<long long>(x);            // towards zero
  const double fraction = x - static_cast<double>(whole);  // exact below 2^52
  return whole + (fraction >= 0.5 ? 1 : 0) - (fraction <= -0.5 ? 1 : 0);
}

/// std::nextafter(x, y) for 0 < x < y (both finite): the next double above x.
inline double next_up_below(double x, double y) {
  if (!(x > 0.0 && x < y && y <= 0x1.fffffffffffffp+1023)) return std::nextafter(x, y);
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) + 1);
}

}  // namespace porca::models
