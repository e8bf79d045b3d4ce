// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aircraft/domain.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/aircraft/domain.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aircraft {

/// Least angle of attack the model may reach in flight. [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item c (alpha 0 to 10 deg) (estimated)
inline constexpr double kDomainAlphaMinDeg = -20.0;

/// Largest angle of attack the model may reach in flight. [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item c (alpha 0 to 10 deg) (estimated)
inline constexpr double kDomainAlphaMaxDeg = 30.0;

/// Largest sideslip (either side) the model may reach in flight. [deg]
/// Section DEFINITION OF FLIGHT REGIME; Text item d (beta -15 to +15 deg) (estimated)
inline constexpr double kDomainBetaMaxDeg = 30.0;

/// Least true airspeed the model may reach in flight (the ground roll has its own floor, rollout.yaml). [kt]
/// Section DEFINITION OF FLIGHT REGIME; Text item b (Mach .1 to .4) (estimated)
inline constexpr double kDomainAirspeedMinKt = 40.0;

/// Largest true airspeed the model may reach in flight. [kt]
/// Section DEFINITION OF FLIGHT REGIME; Text item b (Mach .1 to .4) (estimated)
inline constexpr double kDomainAirspeedMaxKt = 500.0;

/// Least normal load factor the model may reach in flight (no gear in contact). [1]
/// Section DEFINITION OF FLIGHT REGIME (estimated)
inline constexpr double kDomainLoadFactorMin = -2.0;

/// Largest normal load factor the model may reach in flight (no gear in contact). [1]
/// Section DEFINITION OF FLIGHT REGIME (estimated)
inline constexpr double kDomainLoadFactorMax = 4.0;

/// Largest bank (either side) the model may reach in flight. [deg]
/// Section DEFINITION OF FLIGHT REGIME (estimated)
inline constexpr double kDomainBankMaxDeg = 90.0;

/// Largest pitch attitude (either sign) the model may reach in flight. [deg]
/// Section DEFINITION OF FLIGHT REGIME (estimated)
inline constexpr double kDomainPitchMaxDeg = 60.0;

/// How often the load factor is checked against its bounds when nothing else has computed it (the check needs a full evaluation of the model). [s]
/// Section DEFINITION OF FLIGHT REGIME (estimated)
inline constexpr double kDomainLoadCheckIntervalS = 0.5;

}  // namespace b720::tables::aircraft
