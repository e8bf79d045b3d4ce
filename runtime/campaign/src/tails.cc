// SPDX-License-Identifier: MIT
#include "b720/campaign/tails.h"

#include <algorithm>
#include <cmath>

#include "b720/campaign/philox.h"
#include "b720/campaign/statistics.h"

namespace b720::campaign {
namespace {

constexpr long kMinExceedances = 20;
constexpr long kExceedanceShare = 10;  // the top tenth
constexpr long kMinValues = 5 * kMinExceedances;  // k at most a fifth of the values
constexpr double kXiZero = 1e-9;                  // |xi| below: the exponential limit

struct Fit {
  bool ok = false;
  long k = 0;
  double u = NAN, xi = NAN, sigma = NAN;
};

/// Threshold and PWM fit of `v` (finite values; reordered).
Fit FitTail(std::vector<double>& v) {
  Fit f;
  const long n = static_cast<long>(v.size());
  f.k = std::max(kMinExceedances, n / kExceedanceShare);
  const auto kth = v.begin() + (n - f.k - 1);
  std::nth_element(v.begin(), kth, v.end());
  f.u = *kth;
  std::vector<double> y(kth + 1, v.end());
  for (double& x : y) x -= f.u;
  std::sort(y.begin(), y.end());
  // a0 = E[Y], a1 = E[Y (1 - F(Y))], unbiased from the order statistics (Hosking and Wallis, eq. 8).
  double a0 = 0.0, a1 = 0.0;
  const double k = static_cast<double>(f.k);
  for (long j = 0; j < f.k; ++j) {
    a0 += y[j];
    a1 += y[j] * (k - 1.0 - static_cast<double>(j)) / (k - 1.0);
  }
  a0 /= k;
  a1 /= k;
  const double d = a0 - 2.0 * a1;
  if (!(a0 > 0.0) || !(d > 0.0)) return f;  // exceedances all equal: no tail to fit
  f.xi = 2.0 - a0 / d;
  f.sigma = 2.0 * a0 * a1 / d;
  f.ok = f.sigma > 0.0 && std::isfinite(f.xi);
  return f;
}

/// P(X > limit) from a fit over n values; `sorted`'s own fraction below the threshold.
double Probability(const Fit& f, long n, double limit, const std::vector<double>& values, bool* extrapolated) {
  *extrapolated = limit >= f.u;
  if (!*extrapolated) {
    long above = 0;
    for (const double x : values) above += x > limit ? 1 : 0;
    return static_cast<double>(above) / static_cast<double>(n);
  }
  const double z = (limit - f.u) / f.sigma, zeta = static_cast<double>(f.k) / static_cast<double>(n);
  if (std::fabs(f.xi) < kXiZero) return zeta * std::exp(-z);
  const double base = 1.0 + f.xi * z;
  return base <= 0.0 ? 0.0 : zeta * std::pow(base, -1.0 / f.xi);
}

}  // namespace

TailEstimate TailAbove(const std::vector<double>& values, double limit, int resamples, std::uint64_t seed) {
  TailEstimate t;
  t.method = "peaks over a threshold: the top k = max(20, 10 % of n) values over u, the (k+1)-th largest; generalised Pareto fitted by "
             "probability-weighted moments (Hosking and Wallis 1987); P = (k/n)(1 + xi (limit - u)/sigma)^(-1/xi); 95 % interval: "
             "percentile bootstrap of the whole procedure, " + std::to_string(resamples) + " resamples (Philox, fixed key)";
  std::vector<double> v;
  for (const double x : values) {
    if (std::isfinite(x)) v.push_back(x);
  }
  t.n = static_cast<long>(v.size());
  for (const double x : v) t.observed_above += x > limit ? 1 : 0;
  if (t.n < kMinValues) {
    t.why = "not enough data: " + std::to_string(t.n) + " values, the tail fit needs at least " + std::to_string(kMinValues) + " (" +
            std::to_string(kMinExceedances) + " exceedances at most a fifth of them)";
    return t;
  }
  if (!std::isfinite(limit)) {
    t.why = "the limit is not a finite number";
    return t;
  }
  std::vector<double> work = v;
  const Fit f = FitTail(work);
  t.k = f.k;
  t.threshold = f.u;
  if (!f.ok) {
    t.why = "not enough data: the " + std::to_string(f.k) + " exceedances of the threshold are all equal (no tail to fit)";
    return t;
  }
  t.xi = f.xi;
  t.sigma = f.sigma;
  t.probability = Probability(f, t.n, limit, v, &t.extrapolated);
  t.ok = true;
  // The bootstrap: resample b's value i is v[floor(U n)], U from Philox at counter (i, b).
  const PhiloxKey key = {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)};
  std::vector<double> p, r(v.size());
  for (int b = 0; b < resamples; ++b) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      const PhiloxCounter c = Philox4x32({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(b), 0u, 0u}, key);
      const auto j = static_cast<std::size_t>(UnitOpen(c[0], c[1]) * static_cast<double>(v.size()));
      r[i] = v[std::min(j, v.size() - 1)];
    }
    std::vector<double> w = r;
    const Fit g = FitTail(w);
    if (!g.ok) continue;  // a resample whose exceedances are all equal says nothing
    bool unused = false;
    p.push_back(Probability(g, t.n, limit, r, &unused));
  }
  std::sort(p.begin(), p.end());
  t.lo = Percentile(p, 2.5);
  t.hi = Percentile(p, 97.5);
  return t;
}

TailEstimate TailBelow(const std::vector<double>& values, double limit, int resamples, std::uint64_t seed) {
  std::vector<double> neg(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) neg[i] = -values[i];
  TailEstimate t = TailAbove(neg, -limit, resamples, seed);
  t.threshold = -t.threshold;  // in the values' own sign: the tail is below it
  t.method = "of the negated values (P(X < limit) = P(-X > -limit)): " + t.method;
  return t;
}

}  // namespace b720::campaign
