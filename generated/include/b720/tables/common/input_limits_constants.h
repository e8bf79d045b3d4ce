// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/input_limits.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/common/input_limits.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::common {

/// Lowest threshold elevation b720 fly --site and b720 replay --site accept. [ft]
/// Text --site LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG (estimated)
inline constexpr double kSiteElevationMinFt = -1500.0;

/// Highest threshold elevation b720 fly --site and b720 replay --site accept. [ft]
/// Text --site LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG (estimated)
inline constexpr double kSiteElevationMaxFt = 15000.0;

/// Largest record (CSV) b720 replay reads: past it the record is refused after reading one byte beyond the bound, never held whole (a FIFO or /dev/zero cannot exhaust memory). [MB]
/// Text RECORD.csv (estimated)
inline constexpr double kReplayRecordMaxMb = 1000.0;

/// Longest line (the header or a row) of a record b720 replay reads; a longer one is refused with its line number before more is read. [byte]
/// Text RECORD.csv (estimated)
inline constexpr double kReplayLineMaxBytes = 65536.0;

}  // namespace b720::tables::common
