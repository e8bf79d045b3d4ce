// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/side.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/aero/side.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aero {

/// Side force due to aileron, dC_Y_da: negligible over the flight regime. [1/deg]
/// Table 8; Section SIDE FORCE CHARACTERISTICS (report)
inline constexpr double kDcyAileronPerDeg = 0.0;

/// Side force due to rudder C_Y_dr, per deg (positive rudder gives positive side force). [1/deg]
/// Table 8; Section SIDE FORCE CHARACTERISTICS; Text C_Ydr = .00394 over the flight regime of interest (report)
inline constexpr double kCyRudderPerDeg = 0.00394;

}  // namespace b720::tables::aero
