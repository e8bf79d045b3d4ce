// SPDX-License-Identifier: MIT
#pragma once

// Airframe strikes: the points other than the wheels that can meet the runway (belly, aft body,
// wingtips, nacelles, fin tip; tables/ground/airframe.yaml). Frames as in gear.h: body axes from
// the cg, the runway flat and level, heights positive up.

#include "b720/core/rigid_body.h"

namespace b720::ground {

enum class AirframePoint { kNone, kNoseBelly, kAftBody, kLeftWingtip, kRightWingtip, kLeftOutboardNacelle, kRightOutboardNacelle,
                           kLeftInboardNacelle, kRightInboardNacelle, kFinTip };

struct AirframeClearance {
  AirframePoint lowest;  ///< the point nearest the runway (kNone never: one is always lowest)
  double height_ft;      ///< its height above the runway; below 0 it has struck
};

/// Square of the farthest reach of any airframe point or landing-gear contact point from the
/// reference cg, plus the largest cg shift: with the cg higher than this above the runway nothing
/// can touch it, at any attitude.
[[nodiscard]] double AirframeReachSquaredFt2() noexcept;

/// The airframe point lowest over the runway at this attitude and cg height above it.
[[nodiscard]] AirframeClearance LowestAirframePoint(const eom::EulerTrig& e, double h_ref_ft, double cg_aft_of_reference_ft) noexcept;

/// The lowest engine nacelle's and the lower wingtip's heights above the runway (the landing
/// criteria's clearances, tables/ground/landing.yaml), at this attitude and cg height.
struct StrikeClearances {
  double nacelle_ft, wingtip_ft;
};
[[nodiscard]] StrikeClearances NacelleAndWingtipClearance(const eom::EulerTrig& e, double h_ref_ft, double cg_aft_of_reference_ft) noexcept;

/// "left wingtip", "aft body (tail strike)", ...
[[nodiscard]] const char* AirframePointName(AirframePoint p) noexcept;

}  // namespace b720::ground
