// SPDX-License-Identifier: MIT
#pragma once

// `b720 coeff` and `b720 data`: evaluate any generated table, formula, linkage or
// constant by id, list the ids, and summarise provenance. Tools only; the
// simulation calls the typed generated functions directly.

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace b720::cli {

/// Evaluates entry `id` at NAME=VALUE assignments and prints the value at full
/// (shortest round-trip) precision. Returns the process exit status.
int RunCoeff(std::string_view id, const std::vector<std::string>& assignments, std::ostream& out,
             std::ostream& err);

/// One line per id: kind, result unit, inputs with units, provenance.
void ListEntries(std::ostream& out);

/// Counts of report / erratum / estimated entries and where the data sheet is.
void PrintDataSummary(std::ostream& out);

}  // namespace b720::cli
