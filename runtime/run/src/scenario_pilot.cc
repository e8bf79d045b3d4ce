// SPDX-License-Identifier: MIT
#include "b720/run/scenario_pilot.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "b720/core/format.h"
#include "b720/core/units.h"
#include "b720/core/wrap_deg.h"
#include "b720/tables/autopilot/approach_guard_constants.h"
#include "b720/tables/autopilot/pilot_aid_constants.h"
#include "b720/tables/autopilot/retard_constants.h"

namespace b720::sim {

using namespace b720::eom;
using units::RadToDeg;

double SpeedFor(const Scenario& sc, double keas) noexcept {
  const double w_ref = sc.pilot.speeds_at_weight_lbf;
  if (w_ref <= 0.0 || sc.options.mass.weight_lbf == w_ref) return keas;
  return keas * std::sqrt(sc.options.mass.weight_lbf / w_ref);
}

void ScenarioPilot::Fly(double t, double dt, const StateVector& x, const Outputs& y, const ils::IlsSignals& il,
                        const autopilot::Sensors& s, const Vec3& v, CrewState* crew) {
  autopilot::Autopilot& ap = crew->ap;
  Controls& base = crew->base;
  if (descent_.active()) {
    if (!ap.pitch_engaged() || ap.pitch_mode() != autopilot::PitchMode::kAttitude) {
      descent_.Stop();
      ap.SetPitchCommand(0.0);
      crew->Note(t, "pilot: planned descent ended (the autopilot left pitch attitude hold)");
    } else {
      const double hdg = units::DegToRad(sc_.runway.heading_deg);
      const double closing_fps = v.x * std::cos(hdg) + v.y * std::sin(hdg);
      const double range_ft = -il.along_ft;
      ap.SetPitchCommand(descent_.Update(x[kAltitudeFt], y.h_dot_fps, range_ft, closing_fps));
      if (descent_.Levelled(x[kAltitudeFt], y.h_dot_fps, range_ft)) {
        descent_.Stop();
        ap.SetPitchCommand(0.0);
        crew->Note(t, "pilot: descent complete at " + core::FormatNumber(std::round(x[kAltitudeFt])) + " ft, ALT HOLD selected");
        ap.Select(autopilot::Selector::kAltHold, true, s);
      }
    }
  }
  // The autopilot's guards ask for a go-around (a gate, a loss low down, wind shear): the pilot
  // flies it, and after it levels at the missed-approach height in ALT HOLD at the speed he has.
  if (!ap.go_around_request().empty()) GoAround(t, s, crew);
  if (ap.shear_escape() && !escape_thrust_) {
    // A go-around that met shear became the escape: full thrust.
    escape_thrust_ = true;
    crew->throttle_target = tables::autopilot::kShearEscapeThrottle;
    crew->speed_hold.Disengage();
    crew->Note(t, "pilot: wind-shear escape thrust, throttles to " + core::FormatNumber(tables::autopilot::kShearEscapeThrottle));
  }
  if (ap.pitch_mode() == autopilot::PitchMode::kGoAround && ap.guarded_go_around() && s.h_radio_ft > tables::autopilot::kGoAroundLevelOffHeightFt) {
    ap.Select(autopilot::Selector::kAltHold, true, s);
    crew->throttle_target = -1.0;
    crew->speed_hold.Engage(y.ve_kt, base.throttle[0]);
    crew->Note(t, "pilot: go-around levelled at " + core::FormatNumber(std::round(s.h_radio_ft)) + " ft, ALT HOLD, speed hold " +
                      core::FormatNumber(std::round(y.ve_kt)) + " KEAS");
  }
  const PilotOrders& po = sc_.pilot;
  // Heights are crossed going down: a run that starts below one has not crossed it. The pilot
  // reads the radio altimeter and the ILS indicator (s: with their errors), as the autopilot does.
  auto crossed = [&](double h_ft) { return h_gear_prev_ > h_ft && s.h_radio_ft <= h_ft; };
  if (po.decision_height.on && !decided_ && crossed(po.decision_height.height_ft)) {
    decided_ = true;
    const bool tracking = ap.roll_mode() == autopilot::RollMode::kLocalizer &&
                          (ap.pitch_mode() == autopilot::PitchMode::kGlideslope || ap.pitch_mode() == autopilot::PitchMode::kFlare);
    const bool within = std::fabs(s.ils.loc_dots) <= po.decision_height.localizer_dots && std::fabs(s.ils.gs_dots) <= po.decision_height.glideslope_dots;
    char b[200];
    std::snprintf(b, sizeof(b), "pilot: decision height %.0f ft: localizer %.2f dot, glide slope %.2f dot, %s", po.decision_height.height_ft,
                  s.ils.loc_dots, s.ils.gs_dots, tracking ? "both beams tracked" : "the autopilot is not tracking both beams");
    if (tracking && within) {
      crew->Note(t, std::string(b) + "; continuing");
    } else {
      crew->Note(t, std::string(b) + "; go-around");
      GoAround(t, s, crew);
    }
  }
  const bool decrab_now = po.decrab.on && !decrabbing_ && !decrabbed_ && crossed(po.decrab.height_ft) &&
                          ap.pitch_mode() != autopilot::PitchMode::kGoAround;
  const bool retard_now = po.retard.on && !retarded_ && crossed(po.retard.height_ft) && ap.pitch_mode() != autopilot::PitchMode::kGoAround;
  h_gear_prev_ = s.h_radio_ft;
  if (retard_now) Retard(t, s, crew);
  if (decrab_now) {
    decrabbing_ = decrabbed_ = true;
    decrab_pedal0_in_ = base.pedal_in;  // an engine-out pedal stays in under the decrab's
    ap.Engage(ap.pitch_engaged(), false, false, s);
    base.servo_aileron_cmd_deg = base.servo_rudder_cmd_deg = 0.0;
    crew->Note(t, "pilot: decrab at " + core::FormatNumber(po.decrab.height_ft) + " ft: roll and yaw channels off, rudder to align, wing down to hold the track");
  }
  if (engine_out_.active() && !decrabbing_) base.pedal_in = engine_out_.Update(t, RadToDeg(x[kBetaRad]), dt);
  if (decrabbing_) {
    const DecrabControls c = Decrab(core::WrapDeg180(RadToDeg(x[kPsiRad]) - sc_.runway.heading_deg), RadToDeg(x[kRRadps]), s.track_error_deg,
                                    RadToDeg(x[kPhiRad]), RadToDeg(x[kPRadps]));
    base.wheel_deg = c.wheel_deg;
    base.pedal_in = decrab_pedal0_in_ + c.pedal_in;
  }
}

void ScenarioPilot::GoAround(double t, const autopilot::Sensors& s, CrewState* crew) {
  if (decrabbing_) {
    // The pilot lets go of the decrab and gives the roll and yaw back to the autopilot, which
    // the go-around needs.
    decrabbing_ = false;
    crew->base.wheel_deg = 0.0;
    crew->base.pedal_in = decrab_pedal0_in_;
    crew->ap.Engage(crew->ap.pitch_engaged(), true, true, s);
    crew->Note(t, "pilot: decrab ended for the go-around, roll and yaw channels back on");
  }
  if (!crew->ap.GoAround(s).empty()) return;
  descent_.Stop();
  crew->speed_hold.Disengage();
  // The throttles go up at the pilot's throttle rate, not in one step: the thrust's nose-up
  // moment then builds no faster than the pitch loop holds the attitude.
  // The wind-shear escape is flown at full thrust (approach_guard.yaml shear_escape_throttle).
  escape_thrust_ = crew->ap.shear_escape();
  const double throttle = escape_thrust_ ? tables::autopilot::kShearEscapeThrottle : tables::autopilot::kGoAroundThrottle;
  crew->throttle_target = throttle;
  crew->throttle_rate_per_s = -1.0;  // at the pilot's fastest, whatever a retard had set
  crew->Note(t, "pilot: go-around thrust, throttles to " + core::FormatNumber(throttle));
}

void ScenarioPilot::Retard(double t, const autopilot::Sensors& s, CrewState* crew) {
  namespace tr = b720::tables::autopilot;
  retarded_ = true;
  crew->speed_hold.Disengage();
  // Idle at the contact: the time to it from the height and sink now (the flare makes the real
  // contact later, so the throttles are at idle by then), the rate no faster than the pilot's.
  const double sink_fps = std::fmax(tr::kRetardSinkMinFps, -s.h_dot_fps);
  const double to_contact_s = tr::kRetardTimeFactor * std::fmax(0.0, s.h_radio_ft) / sink_fps;
  const double throttle = crew->base.throttle[0];
  crew->throttle_target = 0.0;
  crew->throttle_rate_per_s = to_contact_s > 0.0 ? std::fmin(tr::kThrottleRateLimitPerS, throttle / to_contact_s) : tr::kThrottleRateLimitPerS;
  char b[160];
  std::snprintf(b, sizeof(b), "pilot: retard at %.0f ft: speed hold off, throttles %.2f to idle in %.1f s", sc_.pilot.retard.height_ft, throttle,
                throttle / crew->throttle_rate_per_s);
  crew->Note(t, b);
}

void ScenarioPilot::StartDescent(const EventAction& a, double h_ft, double range_ft, const autopilot::Sensors& s, CrewState* crew) {
  if (!crew->ap.pitch_engaged()) {
    crew->Note(s.t_s, "pilot: planned descent refused: the pitch channel is not engaged");
    return;
  }
  if (crew->ap.selection().alt_hold) crew->ap.Select(autopilot::Selector::kAltHold, false, s);
  descent_.Start(h_ft, range_ft, a.value, a.value2);
  crew->Note(s.t_s, "pilot: planned descent to " + core::FormatNumber(a.value) + " ft at " + core::FormatNumber(a.value2) + " ft from the threshold");
}

bool ScenarioPilot::EngineFailed(double t_s, const Controls& base) {
  if (!base.cockpit || !sc_.pilot.engine_out_rudder || on_ground_ || engine_out_.active()) return false;
  engine_out_.Start(t_s, base.pedal_in);
  return true;
}

void ScenarioPilot::HandOver(CrewState* crew) {
  on_ground_ = true;
  descent_.Stop();
  engine_out_.Stop();  // the rollout crew steers with the pedals
  if (decrabbing_) crew->base.wheel_deg = 0.0;
  decrabbing_ = false;
}

}  // namespace b720::sim
