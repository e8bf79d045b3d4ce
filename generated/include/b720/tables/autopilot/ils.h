// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/ils.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// ILS geometry and receiver limits. The runway itself (threshold position, heading, length, elevation) is given by each scenario; these are the facility's standard placement and signal widths (public-facts.md section 5).

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/ils_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_ils {
}  // namespace detail_ils

}  // namespace b720::tables::autopilot
