// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/retard.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/autopilot/retard.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

/// Main-gear height (radio altimeter) at which the pilot retards the throttles (default of pilot.retard.height_ft). [ft]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kRetardHeightFt = 50.0;

/// Least sink rate the retard's time to the contact is figured from (time = height / sink). [fps]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kRetardSinkMinFps = 2.0;

/// The retard's time to idle as a multiple of height / sink at the retard. [1]
/// Section APPROACH AND LANDING MODE DESCRIPTION (estimated)
inline constexpr double kRetardTimeFactor = 0.5;

}  // namespace b720::tables::autopilot
