// SPDX-License-Identifier: MIT
#pragma once

// The one check of a floating-point option, used by every subcommand: CLI11 reads "nan", "inf"
// and "" as numbers (CLI::Range lets NaN through, and "" becomes 0), and no option of b720 means
// anything by them. tests/bad_input/test_bad_options.py walks every subcommand's --help and
// sends each FLOAT option nan, inf, -inf and "", so an option added without this check fails it.
// Also the runway site (--site) of b720 fly and b720 replay.

#include <string>

#include <CLI/CLI.hpp>

#include "b720/realtime/geodetic.h"

namespace b720::cli {

/// A finite number within [lo, hi] (inclusive); the message names the range as the YAML gives
/// it, its unit, and `why` (what the range is, where it comes from).
[[nodiscard]] CLI::Validator FiniteIn(double lo, double hi, const std::string& unit, const std::string& why);

/// --time-scale of b720 fly and b720 replay (tables/common/realtime.yaml).
[[nodiscard]] CLI::Validator TimeScaleCheck();

/// --fdm-rate-hz of b720 fly and b720 replay (tables/common/realtime.yaml).
[[nodiscard]] CLI::Validator FdmRateCheck();

/// LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG: a runway threshold the user surveyed. An empty
/// text is refused (leave --site out for the default runway).
[[nodiscard]] bool ParseSite(const std::string& text, realtime::RunwaySite* site, std::string* why);

/// ParseSite as a CLI11 check, so a bad --site is refused with the other usage errors.
[[nodiscard]] CLI::Validator SiteCheck();

}  // namespace b720::cli
