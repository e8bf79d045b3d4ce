// SPDX-License-Identifier: MIT
#include "b720/ground/airframe.h"

#include <array>
#include <cmath>

#include "b720/ground/gear.h"
#include "b720/tables/engine/installation_constants.h"
#include "b720/tables/ground/airframe.h"

namespace b720::ground {
namespace detail_airframe {

namespace ta = b720::tables::ground;
namespace ti = b720::tables::engine;

struct Point {
  AirframePoint id;
  double x_ft, y_ft, z_ft;
};

constexpr std::array<Point, 9> kPoints{{
    {AirframePoint::kNoseBelly, ta::kNoseBellyXFt, 0.0, ta::kNoseBellyZFt},
    {AirframePoint::kAftBody, ta::kAftBodyXFt, 0.0, ta::kAftBodyZFt},
    {AirframePoint::kLeftWingtip, ta::kWingtipXFt, -ta::kWingtipYFt, ta::kWingtipZFt},
    {AirframePoint::kRightWingtip, ta::kWingtipXFt, ta::kWingtipYFt, ta::kWingtipZFt},
    {AirframePoint::kLeftOutboardNacelle, ta::kOutboardNacelleXFt, -ti::kEngineOutboardLateralArmFt, ta::kOutboardNacelleZFt},
    {AirframePoint::kRightOutboardNacelle, ta::kOutboardNacelleXFt, ti::kEngineOutboardLateralArmFt, ta::kOutboardNacelleZFt},
    {AirframePoint::kLeftInboardNacelle, ta::kInboardNacelleXFt, -ti::kEngineInboardLateralArmFt, ta::kInboardNacelleZFt},
    {AirframePoint::kRightInboardNacelle, ta::kInboardNacelleXFt, ti::kEngineInboardLateralArmFt, ta::kInboardNacelleZFt},
    {AirframePoint::kFinTip, ta::kFinTipXFt, 0.0, ta::kFinTipZFt},
}};

}  // namespace detail_airframe

double AirframeReachSquaredFt2() noexcept {
  // The gear's reach (gear.h, the cg envelope's shift included) and the airframe points' alike.
  double r2 = detail_gear::kGearReachSquaredFt2;
  for (const auto& p : detail_airframe::kPoints) r2 = detail_gear::Max(r2, detail_gear::Reach2(p.x_ft, p.y_ft, p.z_ft));
  return r2;
}

AirframeClearance LowestAirframePoint(const eom::EulerTrig& e, double h_ref_ft, double cg_aft_of_reference_ft) noexcept {
  AirframeClearance c{AirframePoint::kNone, 0.0};
  bool first = true;
  for (const auto& p : detail_airframe::kPoints) {
    // Reach below the cg: the NED down component of the point's body vector (psi plays no part).
    const double x = p.x_ft + cg_aft_of_reference_ft;
    const double down = eom::DownOf(e, x, p.y_ft, p.z_ft);
    const double h = h_ref_ft - down;
    if (first || h < c.height_ft) {
      c = AirframeClearance{p.id, h};
      first = false;
    }
  }
  return c;
}

StrikeClearances NacelleAndWingtipClearance(const eom::EulerTrig& e, double h_ref_ft, double cg_aft_of_reference_ft) noexcept {
  StrikeClearances c{INFINITY, INFINITY};
  for (const auto& p : detail_airframe::kPoints) {
    const bool tip = p.id == AirframePoint::kLeftWingtip || p.id == AirframePoint::kRightWingtip;
    const bool nacelle = p.id == AirframePoint::kLeftOutboardNacelle || p.id == AirframePoint::kRightOutboardNacelle ||
                         p.id == AirframePoint::kLeftInboardNacelle || p.id == AirframePoint::kRightInboardNacelle;
    if (!tip && !nacelle) continue;
    const double h = h_ref_ft - eom::DownOf(e, p.x_ft + cg_aft_of_reference_ft, p.y_ft, p.z_ft);
    double& lowest = tip ? c.wingtip_ft : c.nacelle_ft;
    lowest = std::fmin(lowest, h);
  }
  return c;
}

const char* AirframePointName(AirframePoint p) noexcept {
  switch (p) {
    case AirframePoint::kNone: return "none";
    case AirframePoint::kNoseBelly: return "nose belly";
    case AirframePoint::kAftBody: return "aft body (tail strike)";
    case AirframePoint::kLeftWingtip: return "left wingtip";
    case AirframePoint::kRightWingtip: return "right wingtip";
    case AirframePoint::kLeftOutboardNacelle: return "left outboard nacelle (engine 1)";
    case AirframePoint::kRightOutboardNacelle: return "right outboard nacelle (engine 4)";
    case AirframePoint::kLeftInboardNacelle: return "left inboard nacelle (engine 2)";
    case AirframePoint::kRightInboardNacelle: return "right inboard nacelle (engine 3)";
    case AirframePoint::kFinTip: return "fin tip";
  }
  return "none";
}

}  // namespace b720::ground
