// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/engine/engine.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/engine/engine.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::engine {

/// Maximum continuous thrust, sea-level static, per engine. [lbf]
/// Figure 31 (estimated)
inline constexpr double kEngineMaxContinuousLbf = 14500.0;

/// Take-off thrust, sea-level static, per engine (dry). [lbf]
/// Figure 31 (estimated)
inline constexpr double kEngineTakeoffThrustLbf = 17000.0;

}  // namespace b720::tables::engine
