// SPDX-License-Identifier: MIT
#include "b720/run/rollout_crew.h"

#include <cmath>

#include "b720/core/format.h"
#include "b720/core/units.h"
#include "b720/core/wrap_deg.h"
#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/controls/aileron_constants.h"
#include "b720/tables/controls/rudder_constants.h"
#include "b720/tables/ground/rollout_constants.h"
#include "b720/tables/support.h"

namespace b720::sim {

using namespace b720::eom;
using units::RadToDeg;
namespace tg = b720::tables::ground;

void RolloutCrew::Begin(double t, const autopilot::Sensors& s, CrewState* crew) {
  active_ = true;
  crew->throttle_target = -1.0;  // a late go-around's throttle ramp ends with the landing
  if (crew->any_channel_engaged()) crew->ap.Engage(false, false, false, s);
  Controls& base = crew->base;
  base.servo_elevator_cmd_deg = base.servo_aileron_cmd_deg = base.servo_rudder_cmd_deg = 0.0;
  crew->speed_hold.Disengage();
  base.throttle.fill(0.0);
  base.airbrake_cmd_deg = tg::kRolloutSpeedBrakeDeg;
  crew->Note(t, "rollout: autopilot off, throttles idle, speed brakes " + core::FormatNumber(tg::kRolloutSpeedBrakeDeg));
}

void RolloutCrew::Step(double t, const StateVector& x, const Outputs& y, const ils::IlsSignals& il, CrewState* crew) {
  Controls& base = crew->base;
  if (std::isnan(t_nose_s_) && y.gear_load_lbf[0] > 0.0) {
    t_nose_s_ = t;
    crew->Note(t, "nose gear on the runway");
  }
  if (!brakes_on_ && !std::isnan(t_nose_s_) && t >= t_nose_s_ + tg::kRolloutBrakeDelayS) {
    brakes_on_ = true;
    base.brake_left = base.brake_right = tg::kRolloutBrakeFraction;
    crew->Note(t, "brakes " + core::FormatNumber(tg::kRolloutBrakeFraction));
  }
  const double heading_error_deg = core::WrapDeg180(RadToDeg(x[kPsiRad]) - crew->sc.runway.heading_deg);
  // Localizer guidance on the ground: the deviation from the beam's course in feet (its angle
  // times the range to the antenna beyond the far end), as a rollout guidance receiver has it.
  const double loc_range_ft = crew->sc.runway.length_ft + tables::autopilot::kLocalizerBeyondFarEndFt - il.along_ft;
  const double loc_cross_ft = std::fmax(loc_range_ft, 0.0) * std::tan(units::DegToRad(il.loc_error_deg));
  // A heading to regain the course, at most the intercept limit, then steering onto it.
  const double lateral_deg = -tg::kRolloutSteerCrossGainDegPerFt / tg::kRolloutSteerHeadingGainDegPerDeg * loc_cross_ft;
  const double heading_cmd_deg =
      tables::ClampTo(lateral_deg + integral_deg_, -tg::kRolloutInterceptLimitDeg, tg::kRolloutInterceptLimitDeg);
  // The centreline's integral takes out the steady offset the crosswind's weathervaning leaves,
  // once the nose is down and the heading has settled on its command (not in the decrab).
  const double dt_s = std::isnan(t_prev_s_) ? 0.0 : t - t_prev_s_;
  t_prev_s_ = t;
  if (!std::isnan(t_nose_s_) && std::fabs(RadToDeg(x[kRRadps])) <= tg::kRolloutSteerIntegralGateDegps) {
    integral_deg_ = tables::ClampTo(integral_deg_ + tg::kRolloutSteerIntegralRatePerS * lateral_deg * dt_s, -tg::kRolloutSteerIntegralLimitDeg,
                                    tg::kRolloutSteerIntegralLimitDeg);
  }
  const double steer = -tg::kRolloutSteerHeadingGainDegPerDeg * (heading_error_deg - heading_cmd_deg) -
                       tg::kRolloutSteerYawRateGainDegPerDegps * RadToDeg(x[kRRadps]);
  base.nose_steer_deg = tables::ClampTo(steer, -tg::kRolloutSteerLimitDeg, tg::kRolloutSteerLimitDeg);
  // The pedals move the rudder with the nose wheel (+ rudder is nose left, + steering nose right).
  namespace tc = b720::tables::controls;
  const double rudder_deg = tables::ClampTo(-tg::kRolloutRudderPerSteerDegPerDeg * base.nose_steer_deg, -tc::kRudderLimitDeg, tc::kRudderLimitDeg);
  if (base.cockpit) base.pedal_in = rudder_deg / tc::kRudderPerPedalDegPerIn;
  else base.rudder_deg = rudder_deg;
  // The wheel holds the wings level, into the wind as the slip builds (+ sideslip, the wind from
  // the right, rolls the aircraft left): the slip the alignment puts on it must not lay a nacelle
  // on the runway (rollout.yaml).
  namespace ta = b720::tables::controls;
  const double wheel_deg = tg::kRolloutWheelSideslipGainDegPerDeg * RadToDeg(x[kBetaRad]) - tg::kRolloutWheelBankGainDegPerDeg * RadToDeg(x[kPhiRad]) -
                           tg::kRolloutWheelRollRateGainDegPerDegps * RadToDeg(x[kPRadps]);
  if (base.cockpit) base.wheel_deg = tables::ClampTo(wheel_deg, -ta::kWheelTravelDeg, ta::kWheelTravelDeg);
}

}  // namespace b720::sim
