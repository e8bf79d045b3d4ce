// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/ground/gear.yaml   Template: constants.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// The constants and linkages of tables/ground/gear.yaml, apart from its tables: code that needs one
// of these values includes this header, and does not recompile when the file's tables change.

#include "b720/tables/support.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::ground {

/// Body x of the main-gear contact points (each bogie's centre at the runway) at full extension, from the cg at .25 MAC; negative is aft. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kMainGearXFt = -3.0;

/// Body y of the right main-gear contact point (half the main-gear track); the left one is at -y. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kMainGearYFt = 10.96;

/// Body z of the main-gear contact points at full extension (below the cg). [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kMainGearZFt = 12.0;

/// Body x of the nose-gear contact point at full extension, from the cg at .25 MAC. [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kNoseGearXFt = 47.67;

/// Body y of the nose-gear contact point (on the centreline). [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kNoseGearYFt = 0.0;

/// Body z of the nose-gear contact point at full extension (below the cg). [ft]
/// Figure 5; Text three-view not reproduced (estimated)
inline constexpr double kNoseGearZFt = 11.77;

/// Usable compression of one main gear (oleo plus tyre) before it bottoms. [ft]
/// Text Landing Gear: Retracted or fully extended (no strut data) (estimated)
inline constexpr double kMainGearStrokeFt = 1.5;

/// Usable compression of the nose gear (oleo plus tyre) before it bottoms. [ft]
/// Text Landing Gear: Retracted or fully extended (no strut data) (estimated)
inline constexpr double kNoseGearStrokeFt = 1.25;

/// Linear spring rate of one main gear (bogie of four 46 x 16 tyres), along the runway normal. [lbf/ft]
/// Text Landing Gear: Retracted or fully extended (no strut data) (estimated)
inline constexpr double kMainGearStiffnessLbfPerFt = 145000.0;

/// Linear spring rate of the nose gear (two 39 x 13 tyres), along the runway normal. [lbf/ft]
/// Text Landing Gear: Retracted or fully extended (no strut data) (estimated)
inline constexpr double kNoseGearStiffnessLbfPerFt = 30000.0;

/// Linear damping rate of one main gear, on the compression rate along the runway normal. [lbf*s/ft]
/// Text Landing Gear: Retracted or fully extended (no strut data) (estimated)
inline constexpr double kMainGearDampingLbfSPerFt = 20000.0;

/// Linear damping rate of the nose gear, on the compression rate along the runway normal. [lbf*s/ft]
/// Text Landing Gear: Retracted or fully extended (no strut data) (estimated)
inline constexpr double kNoseGearDampingLbfSPerFt = 3200.0;

/// Spring rate beyond the stroke as a multiple of the strut's rate (the strut bottomed, tyres and structure only). [1]
/// Text Landing Gear: Retracted or fully extended (no strut data) (estimated)
inline constexpr double kBottomingStiffnessFactor = 10.0;

/// Compression over which a strut's damping builds up from zero to its full rate: the tyre deflects before the oleo's orifice flow is established. [ft]
/// Text Landing Gear: Retracted or fully extended (no strut data) (estimated)
inline constexpr double kDampingOnsetCompressionFt = 0.1;

/// Rolling-resistance coefficient of a free-rolling tyre (force along the wheel over normal load). [1]
/// Text Landing Gear: Retracted or fully extended (no tyre data) (estimated)
inline constexpr double kRollingFriction = 0.02;

/// Braking-force coefficient of a main gear at full brake on a dry runway (brake fraction 1). [1]
/// Text Landing Gear: Retracted or fully extended (no brake data) (estimated)
inline constexpr double kBrakingFrictionMax = 0.5;

/// Largest tyre-runway friction coefficient on a dry runway: the cornering force saturates at it, and the combined along-and-across friction of a wheel is held inside this friction circle. [1]
/// Text Landing Gear: Retracted or fully extended (no tyre data) (estimated)
inline constexpr double kTyreFrictionPeak = 0.6;

/// Side force per unit normal load per degree of tyre slip angle, at small slip angles. [1/deg]
/// Text Landing Gear: Retracted or fully extended (no tyre data) (estimated)
inline constexpr double kCorneringCoefficientPerDeg = 0.1;

/// Largest nose-wheel steering angle either side; commands beyond are clamped. [deg]
/// Text Landing Gear: Retracted or fully extended (no steering data) (estimated)
inline constexpr double kNoseSteerLimitDeg = 60.0;

/// Slip speed below which tyre friction grows linearly from zero instead of jumping to its full value: friction is continuous through zero speed, the airplane comes to rest without sign chatter, and at rest it acts as a stiff viscous brake. [fps]
/// Text Landing Gear: Retracted or fully extended (no tyre data) (estimated)
inline constexpr double kFrictionRegularisationSpeedFps = 0.5;

/// Gear position (0 up .. 1 down) at or above which the gear is down and locked and can carry load; below it no gear touches the runway. [1]
/// Text Landing Gear: Retracted or fully extended (estimated)
inline constexpr double kGearDownThreshold = 0.99;

}  // namespace b720::tables::ground
