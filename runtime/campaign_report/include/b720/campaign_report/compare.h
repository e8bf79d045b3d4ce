// SPDX-License-Identifier: MIT
#pragma once

// `b720 campaign compare A B`: two campaigns flown on the same seed and run count, so run i of
// each has the same draws (Philox: a pure function of seed, i and the path) and differs only in
// what the two campaign files change. Paired on the run index: the outcome transition table
// (A's outcome -> B's), each metric's paired difference B - A with its mean, sd and Student t
// 95 % interval, and the runs that changed most.
//
// Refused: a folder without summary.json, a different seed or run count (the runs would not be
// paired). Runs flown in one only
// (an interrupted campaign) are left out with a warning; so is a dispersed column both have whose
// values differ (the runs are then not paired on it: a changed dispersion).

#include <optional>
#include <string>
#include <vector>

#include "b720/campaign/statistics.h"
#include "b720/campaign_report/campaign_table.h"

namespace b720::campaign_report {

struct PairedDifference {
  std::string metric;
  long n = 0;  ///< runs with a value in both
  double mean = NAN, sd = NAN, lo = NAN, hi = NAN;
  long a_only = 0, b_only = 0;  ///< runs with a value in one campaign only (a touchdown gained or lost)
};

struct PairedRun {
  long run = 0;
  std::string a_outcome, b_outcome;
  std::vector<double> a, b;  ///< per metric
};

struct Comparison {
  std::string a_name, b_name, a_dir, b_dir;
  unsigned long long seed = 0;
  long runs = 0;
  std::vector<std::string> outcomes;
  std::vector<std::vector<long>> transitions;  ///< [A's outcome][B's outcome]
  std::vector<std::string> metrics;
  std::vector<PairedDifference> differences;
  std::vector<PairedRun> paired;    ///< every common run, in run order
  std::vector<std::size_t> top;     ///< indices into paired: the runs that changed most
  std::vector<std::string> warnings;
};

/// `top`: how many runs the most-changed list keeps: those whose outcome changed first, then by
/// |difference| of the first metric, largest first (ties by run index).
[[nodiscard]] std::optional<Comparison> Compare(const CampaignRuns& a, const CampaignRuns& b, const std::vector<std::string>& metrics, int top,
                                                std::string* err);

[[nodiscard]] std::string ComparisonText(const Comparison& c);
[[nodiscard]] std::string ComparisonCsv(const Comparison& c);   ///< one row per common run
[[nodiscard]] std::string ComparisonJson(const Comparison& c);

/// Student t's quantile for probability p and nu degrees of freedom: closed forms at nu 1 and 2,
/// bisection on the exact finite series of the distribution up to nu 1,000 (Abramowitz and
/// Stegun 26.7.3-4), the Cornish-Fisher expansion in 1/nu above (26.7.5).
[[nodiscard]] double StudentQuantile(double p, long nu);

}  // namespace b720::campaign_report
