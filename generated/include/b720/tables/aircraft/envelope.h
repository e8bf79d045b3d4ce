// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aircraft/envelope.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Flight regime and configuration limits (report DEFINITION OF FLIGHT REGIME items a-n): where the data are valid. Leaving them is reported, not prevented. Thrust limits are in engine.yaml; gross weight and cg are fixed at the initial condition.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/aircraft/envelope_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aircraft {

namespace detail_envelope {
}  // namespace detail_envelope

}  // namespace b720::tables::aircraft
