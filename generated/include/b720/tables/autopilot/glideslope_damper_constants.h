// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/glideslope_damper.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/autopilot/glideslope_damper.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

/// Pitch command per ft/s of the blended rate at which the aircraft goes below the glide path (+ pitch up while sinking through it). [deg/fps]
/// Section GLIDE SLOPE TRACK MODE; Text no rate term given (estimated)
inline constexpr double kGlideslopeDamperGainDegPerFps = 0.3;

/// Time constant of the washout on the inertial rate below the path (only its faster part reaches the pitch command). [s]
/// Section GLIDE SLOPE TRACK MODE; Text no rate term given (estimated)
inline constexpr double kGlideslopeDamperWashoutS = 5.0;

}  // namespace b720::tables::autopilot
