// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/yaw.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/aero/yaw.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aero {

/// Yaw due to sideslip rate C_n_beta-dot, per deg (used as (b/2V) C_n_beta-dot beta-dot). [1/deg]
/// Table 9; Section YAWING MOMENT CHARACTERISTICS (report)
inline constexpr double kCnSideslipRatePerDeg = 0.0003;

/// Yaw due to rudder C_n_dr, per deg (positive rudder yaws nose left). [1/deg]
/// Table 9; Section YAWING MOMENT CHARACTERISTICS (report)
inline constexpr double kCnRudderPerDeg = -0.001625;

}  // namespace b720::tables::aero
