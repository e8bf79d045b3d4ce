// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/rollout.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// What the crew does after touchdown when a run goes on to roll out (simulation.stop: stopped or duration): the report ends at touchdown and gives no ground procedure, so every value here is an estimate of ordinary 707/720 practice, flagged as such. At main-gear touchdown the autopilot is disconnected, the throttles go to idle and the speed brakes deploy; once the nose gear is on the runway the brakes come on after a delay and the nose wheel steers to the centreline.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/ground/rollout_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::ground {

namespace detail_rollout {
}  // namespace detail_rollout

}  // namespace b720::tables::ground
