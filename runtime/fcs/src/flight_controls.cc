// SPDX-License-Identifier: MIT
#include "b720/fcs/flight_controls.h"

#include <cmath>

#include "b720/tables/aero/hinge.h"
#include "b720/tables/aero/roll.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/aircraft/envelope_constants.h"
#include "b720/tables/autopilot/align_constants.h"
#include "b720/tables/autopilot/autopilot_constants.h"
#include "b720/tables/common/axes.h"
#include "b720/tables/controls/aileron.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/tables/controls/forces.h"
#include "b720/tables/controls/rudder.h"
#include "b720/tables/controls/spoiler.h"
#include "b720/tables/support.h"
#include "b720/core/units.h"

namespace b720::fcs {
namespace {

using namespace b720::eom;
namespace ta = b720::tables::aircraft;
namespace th = b720::tables::aero;
namespace tc = b720::tables::controls;
namespace tp = b720::tables::autopilot;
using units::kDegPerRad;

using tables::ClampTo;
// Comparisons, not std::fmin/fmax: those are out-of-line calls for their NaN rules.
double Min(double a, double b) noexcept { return b < a ? b : a; }
double Max(double a, double b) noexcept { return b > a ? b : a; }
double Sign(double v) noexcept { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

// Commanded tab angles at the quadrants (Tables 16/19 and 17/20).
double ElevatorTabCommand(const StateVector& x, const Controls& u) noexcept {
  return tc::kElevTabPerColumnDegPerIn * u.column_in + tc::kElevTabPerServoDegPerDeg * x[kServoElevatorDeg];
}
double AileronTabCommand(const StateVector& x, const Controls& u) noexcept {
  return tc::kAilTabPerWheelDegPerDeg * u.wheel_deg + tc::kAilTabPerServoDegPerDeg * x[kServoAileronDeg];
}
double RudderLimit(double ve_kt) noexcept { return Min(tc::kRudderLimitDeg, tc::RudderBoostLimit(ve_kt)); }

/// Surface acceleration from a mechanical stop, beyond it only.
double StopAccel(double pos, double rate, double lo, double hi) noexcept {
  const double over = pos > hi ? pos - hi : (pos < lo ? pos - lo : 0.0);
  return over == 0.0 ? 0.0 : -ta::kSurfaceStopStiffnessPerS2 * over - ta::kSurfaceStopDampingPerS * rate;
}

double ServoRate(double pos, double cmd, double limit_deg = tp::kServoLimitDeg, double rate_limit_degps = tp::kServoRateLimitDegps) noexcept {
  const double c = ClampTo(cmd, -limit_deg, limit_deg);
  return ClampTo((c - pos) / tp::kServoTimeConstantS, -rate_limit_degps, rate_limit_degps);
}

}  // namespace

Surfaces SurfacePositions(const StateVector& x, const Controls& u, double ve_kt) noexcept {
  Surfaces s{};
  const double ratio_o = th::AileronOutboardRatio(x[kFlapDeg]);
  if (!u.cockpit) {
    s.elevator_deg = u.elevator_deg;
    s.aileron_inboard_deg = u.aileron_deg;
    s.rudder_deg = u.rudder_deg;
    s.spoiler_lateral_deg = u.spoiler_deg;
    s.spoiler_right_deg = x[kAirbrakeDeg] + Max(0.0, u.spoiler_deg);
    s.spoiler_left_deg = x[kAirbrakeDeg] + Max(0.0, -u.spoiler_deg);
    s.wheel_equivalent_deg = u.aileron_deg / (tc::kAilTabPerWheelDegPerDeg * tc::kAileronPerTabDegPerDeg);
  } else {
    s.elevator_deg = ClampTo(x[kElevatorDeg], tc::kElevatorUpLimitDeg, tc::kElevatorDownLimitDeg);
    s.aileron_inboard_deg = ClampTo(x[kAileronDeg], -tc::kAileronInboardStopDeg, tc::kAileronInboardStopDeg);
    s.rudder_deg = x[kRudderDeg];
    // The spoiler valve follows the inboard aileron quadrant (wheel and servo both drive it).
    s.wheel_equivalent_deg = u.wheel_deg + x[kServoAileronDeg] * tc::kAilQuadrantPerServoDegPerDeg / tc::kAilQuadrantPerWheelDegPerDeg;
    const auto w = tables::common::LocateSpoilerWheel(std::fabs(s.wheel_equivalent_deg));
    const auto ab = tables::common::LocateAirbrakeFour(x[kAirbrakeDeg]);
    const double max_dev = tc::AirbrakeMaxDeflection(ve_kt);
    const double up = Min(max_dev, tc::SpoilerUpWingWithAirbrakeAt(w, ab));
    const double down = Min(max_dev, tc::SpoilerDownWingWithAirbrakeAt(w, ab));
    const bool right = s.wheel_equivalent_deg >= 0.0;
    s.spoiler_right_deg = right ? up : down;
    s.spoiler_left_deg = right ? down : up;
    s.spoiler_lateral_deg = s.spoiler_right_deg - s.spoiler_left_deg;
  }
  s.aileron_outboard_deg = ClampTo(ratio_o * s.aileron_inboard_deg, -tc::kAileronOutboardStopDeg, tc::kAileronOutboardStopDeg);
  return s;
}

void SurfaceDerivatives(const StateVector& x, const Controls& u, const FlightCondition& fc, double q_dot_degps2,
                        StateVector* xdot) noexcept {
  StateVector& d = *xdot;
  if (!u.cockpit) {
    for (std::size_t i = kElevatorDeg; i <= kServoRudderDeg; ++i) d[i] = 0.0;
    return;
  }
  // Hinge-moment equations (report HINGE MOMENT EQUATIONS); the bracket is in hinge-moment
  // coefficient, q S c / (2 I) in rad/s^2, so the surface acceleration in deg/s^2 carries 57.3.
  const double de = x[kElevatorDeg], de_dot = x[kElevatorRateDegps];
  const double da = x[kAileronDeg], da_dot = x[kAileronRateDegps];
  // The hinge-moment coefficients are build-ups (tables/aero/hinge.yaml).
  th::HingeCondition hc;
  hc.alpha_deg = fc.alpha_deg;
  hc.beta_deg = fc.beta_deg;
  hc.p_degps = fc.p_degps;
  hc.elevator_deg = de;
  hc.elevator_tab_deg = ElevatorTabCommand(x, u) - de;  // follow-up ratio 1:1
  hc.elevator_rate_degps = de_dot;
  hc.aileron_deg = da;
  hc.aileron_tab_deg = AileronTabCommand(x, u) - da;
  hc.aileron_rate_degps = da_dot;
  const double ch_e = th::ElevatorHingeMoment(hc);
  const double k_e = fc.qbar_psf * ta::kElevatorAreaFt2 * ta::kElevatorChordFt / (2.0 * ta::kElevatorInertiaSlugft2);
  d[kElevatorDeg] = de_dot;
  d[kElevatorRateDegps] = kDegPerRad * k_e * ch_e - q_dot_degps2 +
                     StopAccel(de, de_dot, tc::kElevatorUpLimitDeg, tc::kElevatorDownLimitDeg);

  const double ch_a = th::AileronHingeMoment(hc);
  const double k_a = fc.qbar_psf * ta::kAileronAreaInboardFt2 * ta::kAileronChordInboardFt / (2.0 * ta::kAileronInertiaSlugft2);
  d[kAileronDeg] = da_dot;
  d[kAileronRateDegps] = kDegPerRad * k_a * ch_a + StopAccel(da, da_dot, -tc::kAileronInboardStopDeg, tc::kAileronInboardStopDeg);

  // Rudder: operated directly from the quadrant through the programmed-boost PCU (the report
  // leaves its hinge equation out), inside the boost limit line.
  const double lim = RudderLimit(fc.ve_kt);
  const double dr_cmd = ClampTo(tc::kRudderPerPedalDegPerIn * u.pedal_in + tc::kRudderPerServoDegPerDeg * x[kServoRudderDeg], -lim, lim);
  d[kRudderDeg] = (dr_cmd - x[kRudderDeg]) / tc::kRudderPcuTimeConstantS;

  d[kServoElevatorDeg] = ServoRate(x[kServoElevatorDeg], u.servo_elevator_cmd_deg);
  d[kServoAileronDeg] = ServoRate(x[kServoAileronDeg], u.servo_aileron_cmd_deg, tables::autopilot::kAlignAileronServoLimitDeg, tables::autopilot::kAlignAileronServoRateLimitDegps);
  // The aileron and rudder servos' travel is the runway align's; the autopilot holds its other
  // modes to aileron_servo_limit and servo_limit (tables/autopilot/align.yaml).
  d[kServoRudderDeg] = ServoRate(x[kServoRudderDeg], u.servo_rudder_cmd_deg, tables::autopilot::kAlignRudderServoLimitDeg);
}

void ControlForces(const StateVector& x, const Controls& u, const FlightCondition& fc, const StateVector& xdot,
                   Outputs* y) noexcept {
  const Surfaces s = SurfacePositions(x, u, fc.ve_kt);
  // The report's control-force equations use q = Ve^2/295 psf.
  const double q = fc.ve_kt * fc.ve_kt / ta::kQbarFromVeDivisor;
  const double tab_e = ElevatorTabCommand(x, u) - s.elevator_deg;
  const double tab_a = AileronTabCommand(x, u) - s.aileron_inboard_deg;
  y->elevator_tab_deg = tab_e;
  y->aileron_tab_deg = tab_a;
  y->rudder_tab_deg = std::fabs(s.rudder_deg) <= tc::kRudderProgrammedBoostLimitDeg ? tc::kRudderTabRatioDegPerDeg * s.rudder_deg : 0.0;

  // The column, wheel and pedal forces are build-ups (tables/controls/forces.yaml).
  tc::ControlForceCondition c;
  c.qbar_psf = q;
  c.flap_deg = x[kFlapDeg];
  c.beta_deg = fc.beta_deg;
  c.column_in = u.column_in;
  c.column_rate_sign = Sign(u.column_rate_inps);
  c.elevator_deg = s.elevator_deg;
  c.elevator_tab_deg = tab_e;
  c.wheel_deg = u.wheel_deg;
  c.wheel_magnitude_deg = std::fabs(u.wheel_deg);
  c.wheel_sign = Sign(u.wheel_deg);
  c.wheel_rate_sign = Sign(u.wheel_rate_degps);
  c.wheel_accel_degps2 = u.wheel_accel_degps2;
  c.wheel_stop_deg = tc::WheelStopAngle(x[kFlapDeg]);
  c.wheel_tab_stop_deg = tc::WheelTabStopAngle(x[kFlapDeg]);
  c.wheel_beyond_tab_stop_deg = c.wheel_magnitude_deg - c.wheel_tab_stop_deg;
  c.pedal_in = u.pedal_in;
  c.pedal_rate_sign = Sign(u.pedal_rate_inps);
  c.rudder_deg = s.rudder_deg;
  c.rudder_magnitude_deg = std::fabs(s.rudder_deg);
  c.rudder_accel_degps2 = xdot[kRudderDeg] / tc::kRudderPcuTimeConstantS;  // derivative of the PCU lag's rate
  y->stick_force_lbf = tc::StickForce(c);
  y->wheel_force_lbf = tc::WheelForce(c);
  y->wheel_corrected_deg = u.wheel_deg + tc::kCableStretchCorrectionDegPerLbf * y->wheel_force_lbf;
  y->pedal_force_lbf = tc::PedalForce(c);
}

void CockpitFromSurfaces(const FlightCondition& fc, StateVector* x, Controls* u) noexcept {
  // Equilibrium of the hinge equations with the servos at zero (follow-up tab, 1:1):
  // Ch_a alpha + Ch_d d + Ch_t (tc - d) = 0  ->  tc = (d (Ch_t - Ch_d) - Ch_a alpha) / Ch_t.
  const double de = u->elevator_deg;
  const double tc_e = (de * (th::kChElevatorTabPerDeg - th::kChElevatorDeltaPerDeg) - th::kChElevatorAlphaPerDeg * fc.alpha_deg) /
                      th::kChElevatorTabPerDeg;
  u->column_in = tc_e / tc::kElevTabPerColumnDegPerIn;
  const double da = u->aileron_deg;
  const double tc_a = (da * (th::kChAileronTabPerDeg - th::kChAileronDeltaPerDeg) - th::kChAileronBetaPerDeg * fc.beta_deg -
                       th::kChAileronRollRateSPerDeg * fc.p_degps) / th::kChAileronTabPerDeg;
  u->wheel_deg = tc_a / tc::kAilTabPerWheelDegPerDeg;
  u->pedal_in = u->rudder_deg / tc::kRudderPerPedalDegPerIn;
  u->cockpit = true;
  (*x)[kElevatorDeg] = de;
  (*x)[kElevatorRateDegps] = 0.0;
  (*x)[kAileronDeg] = da;
  (*x)[kAileronRateDegps] = 0.0;
  (*x)[kRudderDeg] = u->rudder_deg;
  (*x)[kServoElevatorDeg] = (*x)[kServoAileronDeg] = (*x)[kServoRudderDeg] = 0.0;
  u->servo_elevator_cmd_deg = u->servo_aileron_cmd_deg = u->servo_rudder_cmd_deg = 0.0;
}

}  // namespace b720::fcs
