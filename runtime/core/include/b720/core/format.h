// SPDX-License-Identifier: MIT
#pragma once

// The one number formatter: every output and message writes a double through one of these, all
// std::to_chars underneath (shortest round trip, locale-independent), differing only in what a
// non-finite value becomes and in how a message shows a large or small one. (The CSV row
// formatter, output/csv_row.h, writes the same shortest text through a per-column cache.)

#include <string>

namespace b720::core {

/// Shortest round-trip decimal text of v; "null" when not finite (JSON).
[[nodiscard]] std::string FormatNumber(double v);

/// Shortest round-trip decimal text of v; nan, inf and -inf as to_chars writes them (messages).
[[nodiscard]] std::string FormatShortest(double v);

/// Appends the shortest text of v, or nothing when v is not finite ("not applicable": an empty
/// CSV field).
void AppendNumberOrEmpty(std::string* out, double v);

/// A number as a message shows it: fixed notation between 1e-4 and 1e15 (300000, not 3e+05),
/// else FormatNumber.
[[nodiscard]] std::string FormatForMessage(double v);

}  // namespace b720::core
