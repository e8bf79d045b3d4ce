// SPDX-License-Identifier: MIT
#pragma once

// The run's CSV: header and rows in a fixed column order, numbers in shortest round-trip
// form (std::to_chars), "not applicable" as an empty field.

#include <array>
#include <cstdint>
#include <string>

#include "b720/run/row.h"
#include "b720/state/state.h"

namespace b720::sim {


inline constexpr int kCsvColumns = 104;

/// CSV header (names carry units).
std::string CsvHeader();

/// A row's values in the header's column order, as doubles (NaN: the empty "not applicable"
/// field); the Python module's trajectory arrays take them without the text round trip.
std::array<double, kCsvColumns> CsvRowValues(double t_s, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y,
                                             const RowExtras& e);

/// One row, every value through std::to_chars: the reference formatting.
void AppendCsvRow(std::string* out, double t_s, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y,
                  const RowExtras& e);

/// The same text as AppendCsvRow, made faster for a stream of rows: a value whose bits equal
/// the previous row's in its column reuses that text (more than half the values of an
/// every-step log), and whole numbers below 10,000 in magnitude skip the shortest-digits
/// search (their shortest form is the plain integer). No allocation after construction.
class CsvRowFormatter {
 public:
  void Append(std::string* out, double t_s, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y,
              const RowExtras& e);

 private:
  struct Cell {
    std::uint64_t bits = 0;
    bool valid = false;
    std::uint8_t len = 0;
    char text[30];
  };
  std::array<Cell, kCsvColumns> cells_{};
};

}  // namespace b720::sim
