// SPDX-License-Identifier: MIT
#include "b720/campaign/statistics.h"

#include <algorithm>

#include "b720/campaign/dispersion.h"

namespace b720::campaign {

double Percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return NAN;
  const double h = (static_cast<double>(sorted.size()) - 1.0) * q / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

Moments Describe(const std::vector<double>& values) {
  Moments m;
  std::vector<double> v;
  v.reserve(values.size());
  for (const double x : values) {
    if (std::isfinite(x)) v.push_back(x);
  }
  m.n = static_cast<long>(v.size());
  m.percentile.fill(NAN);
  if (v.empty()) return m;
  double sum = 0.0;
  for (const double x : v) sum += x;
  m.mean = sum / static_cast<double>(m.n);
  if (m.n > 1) {
    double ss = 0.0;  // two passes: no cancellation between a large mean and a small spread
    for (const double x : v) ss += (x - m.mean) * (x - m.mean);
    m.sd = std::sqrt(ss / static_cast<double>(m.n - 1));
  }
  std::sort(v.begin(), v.end());
  m.min = v.front();
  m.max = v.back();
  for (std::size_t k = 0; k < kPercentiles.size(); ++k) m.percentile[k] = Percentile(v, kPercentiles[k]);
  return m;
}

Interval Wilson95(long k, long n) {
  if (n <= 0) return {NAN, NAN};
  constexpr double z = 1.959963984540054;  // the normal's 97.5th percentile
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double denom = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn)) / denom;
  // At k = 0 (k = n) the lower (upper) end is 0 (1) exactly; the arithmetic leaves a rounding.
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

namespace {
constexpr double kOneSidedAlpha = 0.05;  // 95 % one-sided
}  // namespace

double ZeroEventUpper95(long n) { return n > 0 ? -std::expm1(std::log(kOneSidedAlpha) / static_cast<double>(n)) : NAN; }

long RunsForZeroEventDemonstration(double p) {
  long n = static_cast<long>(std::ceil(std::log(kOneSidedAlpha) / std::log1p(-p)));
  // The division's rounding can land one either side of the least n: settle it on the bound itself.
  while (n > 1 && ZeroEventUpper95(n - 1) <= p) --n;
  while (ZeroEventUpper95(n) > p) ++n;
  return n;
}

double NormalTailOutside(double mean, double sd, double min, double max) {
  if (!std::isfinite(mean) || !(sd > 0.0)) return NAN;
  double p = 0.0;
  if (!std::isnan(min)) p += NormalUpperTail((mean - min) / sd);
  if (!std::isnan(max)) p += NormalUpperTail((max - mean) / sd);
  return p;
}

}  // namespace b720::campaign
