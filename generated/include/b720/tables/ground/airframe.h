// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/airframe.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Points of the airframe other than the wheels that can meet the runway: belly, aft body (tail strike), wingtips, engine nacelles and fin tip, as body-axis coordinates (x forward, y right, z down, ft) from the cg at .25 MAC, as gear.yaml measures its contact points. A run ends as a crash the moment any of them is below the runway surface (and touchdown with the gear up is a crash, not a touchdown). The report has no three-view (Figure 5 was lost), so every point is an estimate from published 707/720 dimensions.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/ground/airframe_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::ground {

namespace detail_airframe {
}  // namespace detail_airframe

}  // namespace b720::tables::ground
