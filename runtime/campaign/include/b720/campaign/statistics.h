// SPDX-License-Identifier: MIT
#pragma once

// The statistics of a campaign's summary: sample moments, percentiles, and for each touchdown
// criterion the empirical fraction outside its limits, its Wilson 95 % interval, and the
// normal-tail estimate of the probability outside (the metric taken as normal with the sample
// mean and sd: an extrapolation, optimistic when the real tails are heavier).

#include <array>
#include <cmath>
#include <vector>

namespace b720::campaign {

inline constexpr std::array<double, 5> kPercentiles = {1.0, 5.0, 50.0, 95.0, 99.0};

struct Moments {
  long n = 0;
  double mean = NAN, sd = NAN, min = NAN, max = NAN;  ///< sd: the sample sd (n - 1); NaN below two values
  std::array<double, kPercentiles.size()> percentile{};  ///< NaN without values
};

/// The moments of the finite values (NaN entries are not counted), in the given order: the sums
/// run in run order, so the result does not depend on how the runs were split.
[[nodiscard]] Moments Describe(const std::vector<double>& values);

/// The q-th percentile (0..100) of sorted values, by linear interpolation between order
/// statistics (Hyndman and Fan's type 7, numpy's default).
[[nodiscard]] double Percentile(const std::vector<double>& sorted, double q);

/// Wilson's score interval at 95 % for k of n.
struct Interval {
  double lo, hi;
};
[[nodiscard]] Interval Wilson95(long k, long n);

/// The one-sided 95 % upper bound on a probability when none of n runs showed the event:
/// 1 - 0.05^(1/n), about 3 / n (the "rule of three"). NaN for n <= 0.
[[nodiscard]] double ZeroEventUpper95(long n);
/// The runs needed for zero events in them to show P <= p at one-sided 95 %: the least n with
/// ZeroEventUpper95(n) <= p, ln 0.05 / ln(1 - p) rounded up (about 3 / p).
[[nodiscard]] long RunsForZeroEventDemonstration(double p);

/// P(X < min) + P(X > max) for X normal(mean, sd); a NaN limit is no limit on that side.
[[nodiscard]] double NormalTailOutside(double mean, double sd, double min, double max);

}  // namespace b720::campaign
