// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aircraft/mass.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Weight, centre of gravity and moments of inertia (report Table 1), and the operating envelope a run's `initial.trim` or `initial.state` `weight_lbf` and `cg_mac` must lie in. The report flies one loading (185,000 lb at .25 MAC, "Gross wt.: constant", "C.G.: constant"); a run may choose another inside the envelope. Mass is weight over gravity (aircraft.yaml `gravity`), computed once at run time. Inertias scale with weight at constant radii of gyration from the reference values below.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/aircraft/mass_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aircraft {

namespace detail_mass {
}  // namespace detail_mass

}  // namespace b720::tables::aircraft
