#include "core/stats.h"

#include <algorithm>
#include <cmath>

namespace porca::core {

double nearest_rank(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

std::array<double, 2> wilson_interval(long long k, long long n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  // At k = 0 (k = n) the lower (upper) end is exactly 0 (1): centre and half are equal there,
  // but their rounded difference is not (5.6e-17), and an interval must hold its estimate.
  const double lo = k == 0 ? 0.0 : std::max(0.0, centre - half);
  const double hi = k == n ? 1.0 : std::min(1.0, centre + half);
  return {lo, hi};
}

double t_quantile_975(long long df) {
  // Exact values for small df; the Cornish-Fisher expansion (error < 1e-4) beyond.
  static const double table[] = {0,      12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469,
                                 2.3646, 2.3060,  2.2622, 2.2281, 2.2010, 2.1788, 2.1604,
                                 2.1448, 2.1314,  2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
                                 2.0796, 2.0739,  2.0687, 2.0639, 2.0595, 2.0555, 2.0518,
                                 2.0484, 2.0452,  2.0423};
  if (df < 1) return 0.0;
  if (df <= 30) return table[df];
  const double z = 1.959963984540054;
  const double d = static_cast<double>(df);
  return z + (z * z * z + z) / (4 * d) + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * d * d);
}

MeanInterval mean_interval(const std::vector<double>& values) {
  MeanInterval m;
  m.n = static_cast<long long>(values.size());
  if (values.empty()) return m;
  double sum = 0.0;
  for (const double v : values) sum += v;
  m.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) {
    m.ci95 = {m.mean, m.mean};
    return m;
  }
  double ss = 0.0;
  for (const double v : values) ss += (v - m.mean) * (v - m.mean);
  const double se = std::sqrt(ss / static_cast<double>(values.size() - 1) / static_cast<double>(values.size()));
  const double h = t_quantile_975(m.n - 1) * se;
  m.ci95 = {m.mean - h, m.mean + h};
  return m;
}

}  // namespace porca::core
