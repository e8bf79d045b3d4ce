// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aircraft/aircraft.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Geometry (report Table 2) and the constants of the equations of motion. Weight, cg and inertias, which a run may set, are in mass.yaml.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/aircraft/aircraft_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aircraft {

namespace detail_aircraft {
}  // namespace detail_aircraft

}  // namespace b720::tables::aircraft
