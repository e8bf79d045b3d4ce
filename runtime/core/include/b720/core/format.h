// SPDX-License-Identifier: MIT
#pragma once

// The one number formatter: shortest round-trip decimal text, what every output (JSON, CSV,
// reports, messages) writes a double as.

#include <string>

namespace b720::sim {

/// Shortest round-trip decimal text of v ("null" when not finite).
std::string FormatNumber(double v);

}  // namespace b720::sim
