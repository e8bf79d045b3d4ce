// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/autopilot/retard.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The scenario pilot's throttle retard for the landing (issue 24 item 3), not part of the 720B autopilot: the speed hold keeps the throttles until the retard height, then they close to idle at a rate that reaches idle at the contact. Additions beyond the report.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/autopilot/retard_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::autopilot {

namespace detail_retard {
}  // namespace detail_retard

}  // namespace b720::tables::autopilot
