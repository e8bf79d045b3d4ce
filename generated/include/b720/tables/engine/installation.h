// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/engine/installation.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Where each engine's thrust acts and what a failed engine does. The report sums the four thrusts along the FRL and keeps their pitching moment inside dC_m_T (pitch.yaml); it has no lateral arms, so an asymmetric thrust had no yawing moment. The arms below give each engine its own yawing moment; a failed engine (fuel cut) spools down to windmilling, whose drag acts at the same arm.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/engine/installation_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::engine {

namespace detail_installation {
}  // namespace detail_installation

/// Drag of one windmilling engine: C_D,wm q A_inlet. A failed engine's net thrust spools down to minus this value.
/// Section ENGINE THRUST DATA; Text not given (estimated)
/// @param qbar_psf [psf], valid on [0.0, 1000.0]
/// @return drag_lbf [lbf]
/// drag = windmill_drag_coefficient * engine_inlet_area * qbar
[[nodiscard]] inline double WindmillDrag(double qbar_psf) noexcept {
  return ((b720::tables::engine::kWindmillDragCoefficient * b720::tables::engine::kEngineInletAreaFt2) * qbar_psf);
}

}  // namespace b720::tables::engine
