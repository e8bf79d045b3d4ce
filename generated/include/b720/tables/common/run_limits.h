// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/common/run_limits.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Bounds on what one run may ask of the machine, checked before the first step: the CSV it would write, and how many inputs, events and gusts a scenario may list. None is aircraft data; each is a design bound far above any scenario in the repository, so that a typo (output_rate_hz: 10000 for 10) or a generated scenario gone wrong is refused with a message instead of filling a disk or slowing every step.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/common/run_limits_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::common {

namespace detail_run_limits {
}  // namespace detail_run_limits

}  // namespace b720::tables::common
