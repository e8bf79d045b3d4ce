// SPDX-License-Identifier: MIT
#pragma once

// A record (b720 run -o, b720 fly -o) as b720 replay reads it: checked whole before the first
// frame is shown, so a malformed file is a located usage error rather than NaN positions sent
// to FlightGear or a replay that never ends. Its columns are those b720 writes (sim::CsvHeader),
// each at most once; the state's columns are present and hold a finite number in every row;
// every other field is a finite number or empty ("not applicable", as the writer leaves it);
// each row has the header's field count; time increases. The file is read in bounded pieces
// (tables/common/input_limits.yaml replay_record_max, replay_line_max), never held whole.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace b720::cli {

struct Record {
  std::map<std::string, int> column;  ///< the header's columns by name, 0-based
  std::size_t width = 0;              ///< fields per row
  std::vector<double> values;         ///< rows one after another; an empty field is NaN

  [[nodiscard]] std::size_t rows() const { return width == 0 ? 0 : values.size() / width; }
  /// The value of `name` in `row`; NaN when the record has no such column or the field is empty.
  [[nodiscard]] double At(std::size_t row, const char* name) const;
};

/// Reads and checks `path`. On failure *why is one gcc-style line, "PATH:LINE:COLUMN: error: ..."
/// (the column a byte position in the line, from 1).
[[nodiscard]] bool ReadRecord(const std::string& path, Record* record, std::string* why);

}  // namespace b720::cli
