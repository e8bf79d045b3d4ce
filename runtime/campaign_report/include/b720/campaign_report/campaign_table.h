// SPDX-License-Identifier: MIT
#pragma once

// A campaign's folder read back for its reports: DIR/runs.csv (every column by its header name)
// and, when present, DIR/summary.json's seed and run count (what makes two campaigns paired).

#include <optional>
#include <string>
#include <vector>

#include "b720/campaign_report/csv_table.h"

namespace b720::campaign_report {

struct CampaignRuns {
  std::string dir, runs_csv;  ///< as given; DIR/runs.csv
  std::string name;           ///< summary.json's campaign, else DIR's last component
  CsvTable table;
  std::vector<long> run;             ///< each row's run index
  std::vector<std::string> outcome;  ///< each row's outcome
  bool has_summary = false;
  unsigned long long seed = 0;
  long runs = 0;  ///< the campaign's run count (summary.json), else the rows
};

/// Reads DIR/runs.csv (its `run` and `outcome` columns are required) and DIR/summary.json.
[[nodiscard]] std::optional<CampaignRuns> ReadCampaignRuns(const std::string& dir, std::string* err);

/// A column's values: numeric when every non-empty cell is a finite number (empty cells are
/// NaN), else words.
struct ColumnValues {
  bool numeric = true;
  std::vector<double> number;  ///< numeric: per row, NaN where empty
  const std::vector<std::vector<std::string>>* rows = nullptr;
  int column = -1;
  std::size_t first_word = 0;  ///< words: the first row whose cell is not a finite number
  long first_word_line = 0;    ///< and its line in runs.csv
  [[nodiscard]] const std::string& text(std::size_t row) const { return (*rows)[row][column]; }
};
/// The first name listed twice in `names` (a metric asked for twice), or empty.
[[nodiscard]] std::string Repeated(const std::vector<std::string>& names);

/// The column `name`, or nullopt with `err` naming the file and listing its columns.
[[nodiscard]] std::optional<ColumnValues> Column(const CampaignRuns& c, const std::string& name, const std::string& argument, std::string* err);

/// The outcomes that occur in any of `tables`, in the campaign's order (run_record.h), then any
/// other words sorted.
[[nodiscard]] std::vector<std::string> OutcomeOrder(const std::vector<const CampaignRuns*>& tables);

/// The metric columns a report shows when none is asked for (those runs.csv has).
[[nodiscard]] std::vector<std::string> DefaultMetrics(const CampaignRuns& c);

}  // namespace b720::campaign_report
