// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/airframe.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/ground/airframe.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::ground {

/// Fuselage underside below the flight deck: body x. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kNoseBellyXFt = 60.0;

/// Fuselage underside below the flight deck: body z. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kNoseBellyZFt = 6.0;

/// Underside of the aft fuselage where it sweeps up (the tail-strike point): body x. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kAftBodyXFt = -45.0;

/// Underside of the aft fuselage where it sweeps up (the tail-strike point): body z. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kAftBodyZFt = 5.0;

/// Wingtips (left at -y, right at +y): body x. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kWingtipXFt = -25.0;

/// Wingtips (left at -y, right at +y): body y. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kWingtipYFt = 65.4;

/// Wingtips (left at -y, right at +y): body z. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kWingtipZFt = -7.0;

/// Underside of the outboard engine nacelles (engines 1 and 4, at -y and +y): body x. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kOutboardNacelleXFt = 5.0;

/// Underside of the outboard engine nacelles (engines 1 and 4, at -y and +y): body z. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kOutboardNacelleZFt = 6.5;

/// Underside of the inboard engine nacelles (engines 2 and 3, at -y and +y): body x. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kInboardNacelleXFt = 10.0;

/// Underside of the inboard engine nacelles (engines 2 and 3, at -y and +y): body z. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kInboardNacelleZFt = 8.5;

/// Top of the fin (what an inverted or rolled-over airframe meets first): body x. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kFinTipXFt = -60.0;

/// Top of the fin (what an inverted or rolled-over airframe meets first): body z. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kFinTipZFt = -29.6;

}  // namespace b720::tables::ground
