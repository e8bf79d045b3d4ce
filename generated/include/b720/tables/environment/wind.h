// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/environment/wind.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Mean wind field: the wind-shear profiles of the steady wind with height (MIL-F-8785C 3.7.3 log profile, and a power law), the Oseguera-Bowles axisymmetric downburst (NASA TM-100632) and the defaults of a scenario's microburst. None of it is in the 720B report; every entry is estimated from the public standard or paper it names. docs/environment.md gives the equations.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/environment/wind_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::environment {

namespace detail_wind {
}  // namespace detail_wind

}  // namespace b720::tables::environment
