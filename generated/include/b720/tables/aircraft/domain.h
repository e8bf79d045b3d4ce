// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aircraft/domain.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Where the model stops making physical sense for this aircraft, far outside the data's validity (envelope.yaml, which only warns): a run whose airborne state leaves these bounds ends with outcome left_model, naming the variable and the time. None is the report's; each is a bound no flyable 720B state reaches, so that a runaway input (a 10,000 deg elevator step) or a loop ends the run instead of flying on to meaningless numbers.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/aircraft/domain_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aircraft {

namespace detail_domain {
}  // namespace detail_domain

}  // namespace b720::tables::aircraft
