// SPDX-License-Identifier: MIT
#pragma once

// A CSV file read whole (RFC 4180: a quoted field may hold commas, doubled quotes and line
// breaks; CRLF or LF line ends). runs.csv quotes its messages, so a split on commas is not enough.

#include <optional>
#include <string>
#include <vector>

namespace b720::campaign_report {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each as long as the header
  std::vector<long> row_line;                  ///< the file line each row starts on (1-based)
  /// The column's index, or -1.
  [[nodiscard]] int Column(const std::string& name) const;
};

/// Parses `text` (named `file` in errors). On failure nullopt and `err` as file:line:column: error: ...
[[nodiscard]] std::optional<CsvTable> ParseCsv(const std::string& text, const std::string& file, std::string* err);
/// Reads and parses `path`.
[[nodiscard]] std::optional<CsvTable> ReadCsv(const std::string& path, std::string* err);

/// A cell as a finite number (the whole text, C locale); nullopt for empty or non-numeric text.
[[nodiscard]] std::optional<double> CellNumber(const std::string& cell);

}  // namespace b720::campaign_report
