// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/engine/installation.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/engine/installation.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::engine {

/// Spanwise distance of the inboard engines' thrust lines (engines 2 and 3) from the plane of symmetry; engine 2 is on the left (y = -arm), engine 3 on the right. [ft]
/// Figure 5; Text three-view lost in extraction (estimated)
inline constexpr double kEngineInboardLateralArmFt = 30.1;

/// Spanwise distance of the outboard engines' thrust lines (engines 1 and 4) from the plane of symmetry; engine 1 is on the left (y = -arm), engine 4 on the right. [ft]
/// Figure 5; Text three-view lost in extraction (estimated)
inline constexpr double kEngineOutboardLateralArmFt = 44.9;

/// Inlet (fan face) area of one JT3D, the reference area of the windmilling drag. [ft2]
/// Section ENGINE THRUST DATA; Text not given (estimated)
inline constexpr double kEngineInletAreaFt2 = 15.4;

/// Drag of a failed, windmilling engine over dynamic pressure times inlet area. [1]
/// Section ENGINE THRUST DATA; Text not given (estimated)
inline constexpr double kWindmillDragCoefficient = 0.3;

}  // namespace b720::tables::engine
