// SPDX-License-Identifier: MIT
#include "b720/autopilot/align.h"

#include <cmath>

#include "b720/autopilot/symmetric_clamp.h"
#include "b720/tables/autopilot/align_constants.h"

namespace b720::autopilot {
namespace {
namespace t = b720::tables::autopilot;
}  // namespace

double BankExcessDeg(double phi_deg, double p_degps, double limit_deg) noexcept {
  // The roll loop lags its command: the rate says where the bank is going before it gets there.
  const double led_deg = phi_deg + t::kBankEnvelopeLeadS * p_degps;
  if (led_deg > limit_deg) return led_deg - limit_deg;
  if (led_deg < -limit_deg) return led_deg + limit_deg;
  return 0.0;
}

double BankEnvelopeAileronDeg(double phi_deg, double p_degps, double limit_deg) noexcept {
  return -t::kBankEnvelopeGainDegPerDeg * BankExcessDeg(phi_deg, p_degps, limit_deg);
}

double AileronExcessBankDeg(double aileron_demand_deg) noexcept {
  // A demand + (roll right) past the margin means the aircraft is being rolled left: it counts as
  // a led bank beyond the limit to the left, by the bank error the align's roll gain would need.
  const double margin_deg = t::kAlignAileronRelaxFraction * t::kAlignAileronServoLimitDeg;
  const double over_deg = aileron_demand_deg - std::fmin(std::fmax(aileron_demand_deg, -margin_deg), margin_deg);
  return -over_deg / t::kAlignRollGainDegPerDeg;
}

double UpwindBankDeg(double course_error_deg) noexcept { return t::kAlignUpwindBankPerCrabDegPerDeg * course_error_deg; }

void RunwayAlign::Engage(double course_error_deg) noexcept {
  on_ = true;
  crab0_deg_ = course_error_deg;
  heading_cmd_deg_ = course_error_deg;  // from the crab, so the rudder does not step
}

double RunwayAlign::GivingBackExcessDeg(double aileron_demand_deg) const noexcept {
  const double excess_deg = AileronExcessBankDeg(aileron_demand_deg);
  // Crab back toward the wind is a command moving toward crab0, i.e. an excess of crab0's
  // opposite sign (RudderServoDeg); the other sign, mostly a gust's roll rate through the rate
  // gain, would only take more crab off, past the crab kept.
  return excess_deg * crab0_deg_ < 0.0 ? excess_deg : 0.0;
}

double RunwayAlign::RudderServoDeg(double course_error_deg, double r_degps, double bank_excess_deg, double dt) noexcept {
  // Toward the runway heading while the bank is inside its limit; beyond it the command goes
  // back toward the crab (less slip, less of the slip's rolling moment), never past the crab.
  const double before_deg = heading_cmd_deg_;
  // The crab kept is toward the wind (the sign of the crab at engagement).
  const double keep_deg = std::copysign(std::fmin(t::kAlignResidualCrabDeg, std::fabs(crab0_deg_)), crab0_deg_);
  if (bank_excess_deg == 0.0) {
    heading_cmd_deg_ -= Clamp(heading_cmd_deg_ - keep_deg, t::kAlignDecrabRateDegps * dt);
  } else {
    heading_cmd_deg_ -= t::kAlignBankRelaxGainPerS * bank_excess_deg * dt;
    heading_cmd_deg_ = std::fmin(std::fmax(heading_cmd_deg_, std::fmin(0.0, crab0_deg_)), std::fmax(0.0, crab0_deg_));
  }
  // A nose right of the command (+) needs nose-left (+) rudder. The rate damped is the yaw rate
  // less the command's own: a damper on the whole rate would hold the nose against the decrab.
  const double r_cmd_degps = dt > 0.0 ? (heading_cmd_deg_ - before_deg) / dt : 0.0;
  const double servo = t::kAlignHeadingGainDegPerDeg * (course_error_deg - heading_cmd_deg_) + t::kAlignYawRateGainDegPerDegps * (r_degps - r_cmd_degps);
  return Clamp(servo, t::kAlignRudderServoLimitDeg);
}

}  // namespace b720::autopilot
