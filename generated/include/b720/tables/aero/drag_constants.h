// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/drag.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/aero/drag.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aero {

/// Drag increment due to Mach number, dC_DM: negligible over the flight regime. [1]
/// Table 5; Text This effect is negligible over the flight regime of interest (report)
inline constexpr double kDcdMach = 0.0;

/// Drag increment of the extended landing gear, dC_DG. [1]
/// Table 5; Text dC_DG = .0221 for the flight regime of interest (report)
inline constexpr double kDcdGear = 0.0221;

}  // namespace b720::tables::aero
