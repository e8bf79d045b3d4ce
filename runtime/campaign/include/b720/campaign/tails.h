// SPDX-License-Identifier: MIT
#pragma once

// The probability beyond a limit from the tail of a sample, past where the runs reach: peaks over
// a threshold with a generalised Pareto distribution (Pickands 1975; Coles, "An Introduction to
// Statistical Modeling of Extreme Values", 2001, ch. 4).
//
// - Threshold: the top k = max(20, 10 % of n) values are the exceedances; u is the largest value
//   below them (the (k+1)-th largest). At least 100 values (so k is at most a fifth of them).
// - Fit: probability-weighted moments (Hosking and Wallis, Technometrics 29, 1987): closed form,
//   never fails to converge, and unbiased enough at the k of a campaign; reliable for shape
//   xi < 0.5 (a tail lighter than a Pareto with a finite variance, as touchdown metrics are).
// - P(X > limit) = (k / n) (1 + xi (limit - u) / sigma)^(-1 / xi) (exp(-(limit - u) / sigma) at
//   xi = 0; 0 beyond the end point of a bounded tail, xi < 0). A limit below u needs no model:
//   the sample's own fraction above it is returned.
// - Interval: a bootstrap of the whole procedure (threshold chosen again in each resample), 1,000
//   resamples drawn with Philox at a fixed key, the 2.5th and 97.5th percentiles: deterministic.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace b720::campaign {

struct TailEstimate {
  bool ok = false;
  std::string why;  ///< when not ok: what is missing ("not enough data: ...")
  long n = 0;       ///< the finite values
  long k = 0;       ///< exceedances of the threshold
  long observed_above = 0;  ///< values above the limit in the sample itself
  double threshold = NAN, xi = NAN, sigma = NAN;
  double probability = NAN;  ///< P(X > limit)
  double lo = NAN, hi = NAN; ///< the bootstrap 95 % interval
  bool extrapolated = false; ///< the limit above the threshold (the GPD used); else the sample's fraction
  std::string method;
};

/// A sample with fewer distinct values than this is a flag or a count, not a continuous value: no
/// tail is fitted to it (a GPD on two levels is meaningless).
inline constexpr std::size_t kTailDistinctValuesAtLeast = 10;

inline constexpr std::uint64_t kTailBootstrapSeed = 0x7a11ULL;

/// P(X > limit) from `values` (NaN entries are dropped; their order does not matter).
[[nodiscard]] TailEstimate TailAbove(const std::vector<double>& values, double limit, int resamples = 1000,
                                     std::uint64_t seed = kTailBootstrapSeed);
/// P(X < limit): TailAbove of the negated values.
[[nodiscard]] TailEstimate TailBelow(const std::vector<double>& values, double limit, int resamples = 1000,
                                     std::uint64_t seed = kTailBootstrapSeed);

}  // namespace b720::campaign
