// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/environment/airport.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Where on the Earth a run is shown when it is sent to FlightGear (b720 fly): the surveyed threshold of runway 13 at Atlantic City International (KACY), beside the FAA William J. Hughes Technical Center (the report's NAFEC). The flight itself stays on b720's flat Earth; the threshold of the scenario's runway is placed on this one, its heading turned onto this runway's (runtime/realtime/src/geodetic.cc, docs/flightgear.md). None of it is in the 720B report: each entry is the FAA's published figure as the source names it.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/environment/airport_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::environment {

namespace detail_airport {
}  // namespace detail_airport

}  // namespace b720::tables::environment
