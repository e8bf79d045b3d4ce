// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/pilot_aid.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The scenario pilot's speed aid: the report's autopilot has no autothrottle and its pilot flies the throttles. This proportional-integral speed hold stands in for that pilot so scripted approaches hold their speeds. It is labelled as the pilot in every output and is not part of the 720B autopilot.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/pilot_aid_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_pilot_aid {
}  // namespace detail_pilot_aid

}  // namespace b720::tables::autopilot
