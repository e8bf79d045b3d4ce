// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/input_limits.yaml   Template: concern_registry.cc.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
// Registry rows of one concern (b720 coeff); the table of all concerns is registry.cc.

#include "b720/tables/registry.h"

#include "b720/tables/common/input_limits.h"

namespace b720::tables {
namespace {

constexpr RegistryEntry kEntries[] = {
    {"site_elevation_min", "constant", "b720::tables::common::kSiteElevationMinFt", "ft", "estimated",
     "Text --site LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG", "tables/common/input_limits.yaml", "Lowest threshold elevation b720 fly --site and b720 replay --site accept.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kSiteElevationMinFt; }},
    {"site_elevation_max", "constant", "b720::tables::common::kSiteElevationMaxFt", "ft", "estimated",
     "Text --site LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG", "tables/common/input_limits.yaml", "Highest threshold elevation b720 fly --site and b720 replay --site accept.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kSiteElevationMaxFt; }},
    {"replay_record_max", "constant", "b720::tables::common::kReplayRecordMaxMb", "MB", "estimated",
     "Text RECORD.csv", "tables/common/input_limits.yaml", "Largest record (CSV) b720 replay reads: past it the record is refused after reading one byte beyond the bound, never held whole (a FIFO or /dev/zero cannot exhaust memory).",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kReplayRecordMaxMb; }},
    {"replay_line_max", "constant", "b720::tables::common::kReplayLineMaxBytes", "byte", "estimated",
     "Text RECORD.csv", "tables/common/input_limits.yaml", "Longest line (the header or a row) of a record b720 replay reads; a longer one is refused with its line number before more is read.",
     std::span<const RegistryInput>(),
     [](const double*) { return common::kReplayLineMaxBytes; }},
};

}  // namespace

std::span<const RegistryEntry> CommonInputLimitsEntries() noexcept { return kEntries; }

}  // namespace b720::tables
