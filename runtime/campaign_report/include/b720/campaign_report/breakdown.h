// SPDX-License-Identifier: MIT
#pragma once

// `b720 campaign report DIR --by PATH[=EDGES]`: the runs of a campaign binned by one column (or
// two, crossed), each bin's outcome fractions with their Wilson 95 % intervals and the means of
// chosen metrics. A numeric column is binned on its edges: given, or about five bins of a round
// width; a word column (a choice, the outcome) by its values.

#include <optional>
#include <string>
#include <vector>

#include "b720/campaign/statistics.h"
#include "b720/campaign_report/campaign_table.h"

namespace b720::campaign_report {

/// One --by argument: a column and, optionally, its bin edges (`PATH=E0,E1,...`).
struct ByArgument {
  std::string text;  ///< as given
  std::string column;
  std::vector<double> edges;  ///< empty: default bins
};
/// Parses `PATH[=E0,E1,...]`; edges must be finite numbers, at least two, strictly increasing.
[[nodiscard]] std::optional<ByArgument> ParseBy(const std::string& text, std::string* err);

struct Bin {
  enum class Kind { kRange, kBelow, kAbove, kNoValue, kWord } kind = Kind::kRange;
  double lo = NAN, hi = NAN;  ///< kRange: [lo, hi), the last range [lo, hi]; kBelow: < hi; kAbove: > lo
  bool closed = false;        ///< kRange: includes hi
  std::string word;           ///< kWord
  [[nodiscard]] std::string Label() const;
};

struct Binning {
  std::string column;
  bool numeric = true;
  std::vector<double> edges;
  std::string rule;  ///< how the edges were chosen
  std::vector<Bin> bins;
};

struct BreakdownRow {
  std::vector<std::size_t> bin;  ///< per binning
  long n = 0;
  std::vector<long> count;  ///< per outcome
  std::vector<campaign::Interval> wilson95;
  std::vector<campaign::Moments> metric;  ///< per metric, over the bin's runs with a value
};

struct Breakdown {
  std::string campaign, runs_csv;
  long runs = 0;
  std::vector<Binning> by;
  std::vector<std::string> outcomes, metrics;
  std::vector<BreakdownRow> rows;  ///< the bins' cross product, first binning outermost; empty rows left out
};

[[nodiscard]] std::optional<Breakdown> MakeBreakdown(const CampaignRuns& c, const std::vector<ByArgument>& by, const std::vector<std::string>& metrics,
                                                     std::string* err);

[[nodiscard]] std::string BreakdownText(const Breakdown& b);
[[nodiscard]] std::string BreakdownCsv(const Breakdown& b);
[[nodiscard]] std::string BreakdownJson(const Breakdown& b);

/// About five bins of a round width (1, 2, 2.5 or 5 x 10^k, the largest not above a fifth of the
/// range) on multiples of that width, covering [min, max]; one bin [min, max] when they are equal.
[[nodiscard]] std::vector<double> DefaultEdges(double min, double max);

}  // namespace b720::campaign_report
