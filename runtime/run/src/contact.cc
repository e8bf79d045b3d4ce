// SPDX-License-Identifier: MIT
#include "b720/run/contact.h"

#include <cmath>

#include "b720/core/format.h"
#include "b720/core/rigid_body.h"
#include "b720/core/units.h"
#include "b720/core/wrap_deg.h"
#include "b720/ground/airframe.h"
#include "b720/ground/gear.h"
#include "b720/ground/oleo.h"
#include "b720/model/aircraft_model.h"
#include "b720/model/integrator.h"
#include "b720/tables/ground/gear_constants.h"
#include "b720/tables/ground/rollout_constants.h"

namespace b720::sim {

using namespace b720::eom;
using units::RadToDeg;
namespace tg = b720::tables::ground;

namespace {

/// Two decimals for a figure in a message ("1.53 ft"), three when that would hide a limit.
std::string Ft(double v) { return core::FormatNumber(std::round(v * 1000.0) / 1000.0); }

/// The record of a crash at state `x` (full outputs `y`).
Crash MakeCrash(const Scenario& sc, double t_s, const std::string& what, const StateVector& x, const Outputs& y) {
  const ils::IlsSignals il = ils::Compute(sc.runway, x[kNorthFt], x[kEastFt], x[kAltitudeFt], RadToDeg(x[kPsiRad]));
  return Crash{t_s, what, il.along_ft, il.cross_ft, -y.h_dot_fps, RadToDeg(x[kThetaRad]), RadToDeg(x[kPhiRad]), units::FpsToKt(y.ground_speed_fps)};
}

/// The outboard main wheel's distance from the centreline at state `x`: each main wheel's
/// contact point carried into runway axes (heading taken from the runway's), added to the cg's
/// distance from the centreline.
double OutboardGearFromCentrelineFt(const Scenario& sc, const StateVector& x) {
  const double cg_aft_ft = sc.options.mass.cg_aft_of_reference_ft;
  const double hdg = units::DegToRad(sc.runway.heading_deg);
  const double dn = x[kNorthFt] - sc.runway.threshold_north_ft, de = x[kEastFt] - sc.runway.threshold_east_ft;
  const double cross_ft = -dn * std::sin(hdg) + de * std::cos(hdg);
  double out_ft = 0.0;
  for (const double side : {-1.0, 1.0}) {
    const Vec3 r = BodyToNed(x[kPhiRad], x[kThetaRad], x[kPsiRad] - hdg, Vec3{tg::kMainGearXFt + cg_aft_ft, side * tg::kMainGearYFt, tg::kMainGearZFt});
    out_ft = std::fmax(out_ft, std::fabs(cross_ft + r.y));
  }
  return out_ft;
}

/// The nacelles' and wingtips' clearance at state `x`.
ground::StrikeClearances Clearances(const Scenario& sc, const StateVector& x) {
  const double h_ref_ft = x[kAltitudeFt] - sc.env.runway_elevation_ft;
  return ground::NacelleAndWingtipClearance(MakeEulerTrig(x[kPhiRad], x[kThetaRad], 0.0), h_ref_ft, sc.options.mass.cg_aft_of_reference_ft);
}

}  // namespace

Touchdown MakeTouchdown(const Scenario& sc, double t, const StateVector& x, const Outputs& y) {
  const double hdg = units::DegToRad(sc.runway.heading_deg);
  const double dn = x[kNorthFt] - sc.runway.threshold_north_ft, de = x[kEastFt] - sc.runway.threshold_east_ft;
  Touchdown td{};
  td.t_s = t;
  td.distance_past_threshold_ft = dn * std::cos(hdg) + de * std::sin(hdg);
  td.lateral_offset_ft = -dn * std::sin(hdg) + de * std::cos(hdg);
  td.sink_rate_fps = -y.h_dot_gear_fps;
  td.pitch_deg = RadToDeg(x[kThetaRad]);
  td.bank_deg = RadToDeg(x[kPhiRad]);
  td.airspeed_kt = units::FpsToKt(x[kTrueAirspeedFps]);
  td.ve_kt = y.ve_kt;
  td.north_ft = x[kNorthFt];
  td.east_ft = x[kEastFt];
  td.heading_deg = RadToDeg(x[kPsiRad]);
  td.crab_deg = core::WrapDeg180(RadToDeg(x[kPsiRad] - y.track_rad));
  td.ground_speed_kt = units::FpsToKt(y.ground_speed_fps);
  td.vertical_load_factor = y.n_z;
  return td;
}

std::string GroundStrike(const StateVector& x, const Outputs& y, const Environment& env, const ModelOptions& opt, bool gear_down,
                         bool wheels_can_touch) {
  const ground::AirframeClearance c =
      ground::LowestAirframePoint(MakeEulerTrig(x[kPhiRad], x[kThetaRad], 0.0), x[kAltitudeFt] - env.runway_elevation_ft, opt.mass.cg_aft_of_reference_ft);
  if (c.height_ft < 0.0) return std::string(ground::AirframePointName(c.lowest)) + " struck the runway" + (gear_down ? "" : " (gear not down)");
  // An oleo on its bottoming stop: the stop is stiff enough to carry the airplane, but a landing
  // that reaches it breaks the gear.
  const double nose_stroke_ft = ground::kNoseOleo.stroke_ft, main_stroke_ft = ground::kMainOleo.stroke_ft;
  if (wheels_can_touch && y.gear_stroke_ft[0] > nose_stroke_ft) {
    return "nose gear bottomed (oleo stroke " + Ft(y.gear_stroke_ft[0]) + " ft, stroke " + Ft(nose_stroke_ft) + " ft)";
  }
  if (wheels_can_touch && (y.gear_stroke_ft[1] > main_stroke_ft || y.gear_stroke_ft[2] > main_stroke_ft)) {
    return "main gear bottomed (oleo stroke " + Ft(std::fmax(y.gear_stroke_ft[1], y.gear_stroke_ft[2])) + " ft, stroke " +
           Ft(main_stroke_ft) + " ft)";
  }
  return {};
}

void WatchLandingWindow(const Scenario& sc, const StateVector& x, const Outputs& y, Touchdown* td) {
  const ground::StrikeClearances c = Clearances(sc, x);
  td->min_nacelle_clearance_ft = std::fmin(td->min_nacelle_clearance_ft, c.nacelle_ft);
  td->min_wingtip_clearance_ft = std::fmin(td->min_wingtip_clearance_ft, c.wingtip_ft);
  td->max_outboard_gear_from_centreline_ft = std::fmax(td->max_outboard_gear_from_centreline_ft, OutboardGearFromCentrelineFt(sc, x));
  td->peak_gear_side_force_lbf = std::fmax(td->peak_gear_side_force_lbf, std::fabs(y.gear_side_force_lbf));
  td->side_load_ratio = td->peak_gear_load_lbf > 0.0 ? td->peak_gear_side_force_lbf / td->peak_gear_load_lbf : NAN;
}

LookAhead FlyOn(const Scenario& sc, const Environment& env, const Controls& u_held, const StateVector& x, double n_z_now, double window_s,
                Touchdown* td, Crew* crew, const Outputs* y_now, double t0_s) {
  const double dt = 1.0 / sc.rate_hz;
  StateVector xs = x;
  Controls u = u_held;
  auto f = [&](double, const StateVector& s, StateVector* d) { Derivatives(s, u, env, sc.options, d, nullptr); };
  LookAhead la{n_z_now, 0.0, {}};
  StateVector d;
  Outputs yo = y_now != nullptr ? *y_now : Outputs{};
  const long n = std::lround(window_s * sc.rate_hz);
  const bool gear_down = xs[kGear] >= tg::kGearDownThreshold;
  for (long i = 0; i < n; ++i) {
    if (crew != nullptr && y_now != nullptr) {
      // The rollout crew acts after the contact as it would on a rollout: its wheel holds the
      // wings level and its pedals and nose wheel steer (rollout.yaml), not the flare's controls.
      const ils::IlsSignals il = ils::Compute(sc.runway, xs[kNorthFt], xs[kEastFt], xs[kAltitudeFt], RadToDeg(xs[kPsiRad]));
      crew->Act(t0_s + i * dt, dt, xs, yo, il);
      u = crew->base();
    }
    Step(sc.method, f, i * dt, dt, &xs);
    Derivatives(xs, u, env, sc.options, &d, &yo);
    if (!std::isfinite(yo.n_z)) break;
    la.peak_n_z = std::fmax(la.peak_n_z, yo.n_z);
    la.peak_gear_load_lbf = std::fmax(la.peak_gear_load_lbf, GearLoadLbf(yo));
    td->peak_gear_load_lbf = std::fmax(td->peak_gear_load_lbf, la.peak_gear_load_lbf);
    WatchLandingWindow(sc, xs, yo, td);
    la.what = GroundStrike(xs, yo, env, sc.options, gear_down, gear_down);
    if (!la.what.empty()) {
      la.dt_s = (i + 1) * dt;
      la.x_crash = xs;
      la.y_crash = yo;
      break;
    }
  }
  return la;
}

GroundProximity Proximity(RunState* rs) {
  // Near the runway every step has the full outputs: gear loads and compressions for the
  // contact bookkeeping, the crew and the crash checks.
  const double h_ref_ft = rs->x[kAltitudeFt] - rs->env.runway_elevation_ft;
  GroundProximity g{};
  g.near_ground = h_ref_ft < 0.0 || h_ref_ft * h_ref_ft < rs->near_ground_reach2_ft2;
  g.gear_down = rs->x[kGear] >= tg::kGearDownThreshold;
  // Gear loads and compressions (full outputs) only once a wheel can touch.
  g.wheels_can_touch = g.gear_down && ground::GearCanTouch(h_ref_ft);
  if (g.wheels_can_touch) FullOutputs(rs);
  return g;
}

void NoteFirstContact(double t1, const GroundProximity& g, RunState* rs) {
  if (g.wheels_can_touch && std::isnan(rs->contact.t_first_contact_s) && (rs->y.gear_load_lbf[0] > 0.0 || rs->y.weight_on_wheels)) {
    rs->contact.t_first_contact_s = t1;
    rs->contact.nose_first = !rs->y.weight_on_wheels;
  }
}

bool MainGearTouched(const GroundProximity& g, const RunState& rs, const RunOutcome& out) {
  return g.gear_down && rs.y.h_gear_ft <= 0.0 && rs.h_gear_prev_ft > 0.0 && !out.touchdown;
}

void RecordTouchdown(double t, double t1, RunState* rs, Crew* crew, RunOutcome* out) {
  const Scenario& sc = rs->sc;
  const StateVector& x = rs->x;
  const Outputs& y = rs->y;
  // Touchdown between the two steps: interpolate to where the gear height is zero.
  const double f = rs->h_gear_prev_ft / (rs->h_gear_prev_ft - y.h_gear_ft);
  StateVector xt;
  for (std::size_t i = 0; i < kStateCount; ++i) xt[i] = rs->x_prev[i] + f * (x[i] - rs->x_prev[i]);
  // The ground track, ground speed and load factor at the contact instant; the other
  // touchdown values as they always were (the sensed outputs after the step).
  Outputs yt;
  StateVector dt_unused;
  Derivatives(xt, rs->u, rs->env, sc.options, &dt_unused, &yt);
  const Outputs y_full_t = yt;
  yt = y;
  yt.track_rad = y_full_t.track_rad;
  yt.ground_speed_fps = y_full_t.ground_speed_fps;
  yt.n_z = y_full_t.n_z;
  yt.h_dot_gear_fps = rs->h_dot_gear_prev_fps + f * (y.h_dot_gear_fps - rs->h_dot_gear_prev_fps);
  out->touchdown = MakeTouchdown(sc, t + f * rs->dt_s, xt, yt);
  Touchdown& td = *out->touchdown;
  const bool nose_first = rs->contact.nose_first;
  td.on_runway = ils::OnRunway(sc.runway, td.distance_past_threshold_ft, td.lateral_offset_ft);
  td.nose_gear_first = nose_first;
  // The mains' contact is interpolated within the step; a nose gear first is known to the step.
  td.t_first_contact_s = nose_first ? rs->contact.t_first_contact_s : td.t_s;
  td.peak_vertical_load_factor = y.n_z;
  td.peak_gear_load_lbf = GearLoadLbf(y);
  td.peak_gear_load_factor = td.peak_gear_load_lbf / sc.options.mass.weight_lbf;
  WatchLandingWindow(sc, x, y, &td);
  if (sc.stop != Scenario::StopAt::kTouchdown) {
    crew->BeginRollout(t1, x, y, rs->il);
    out->rollout = Rollout{};
    return;
  }
  // The run ends at the contact as always; the landing's load comes from flying on
  // landing_load_window on a copy of the state, with a copy of the crew rolling out: with the
  // flare's controls held, the rudder that held the align's slip went on yawing the aircraft and
  // the held aileron let the gear's side force roll it onto a nacelle (docs/autoland.md).
  Crew look(*crew);
  look.BeginRollout(t1, x, y, rs->il);
  const LookAhead la = FlyOn(sc, rs->env, look.base(), x, y.n_z, tg::kLandingLoadWindowS, &td, &look, &y, t1);
  td.peak_vertical_load_factor = la.peak_n_z;
  td.peak_gear_load_lbf = std::fmax(td.peak_gear_load_lbf, la.peak_gear_load_lbf);
  td.peak_gear_load_factor = td.peak_gear_load_lbf / sc.options.mass.weight_lbf;
  if (!la.what.empty()) {
    // The landing breaks the aircraft a moment after the contact: that is the run's end.
    out->crash = MakeCrash(sc, t1 + la.dt_s,
                           la.what + ", " + core::FormatNumber(std::round(la.dt_s * 100.0) / 100.0) + " s after the touchdown (flown on by the rollout crew)",
                           la.x_crash, la.y_crash);
  }
  out->status = RunStatus::kTouchdown;
  out->message = td.on_runway ? "touchdown" : "touchdown off the runway";
  if (nose_first) out->message += " (nose gear first)";
  if (out->crash) {
    out->status = RunStatus::kCrashed;
    out->message = "crashed: " + out->crash->what;
  }
}

void CheckGroundStrike(double t1, const GroundProximity& g, RunState* rs, RunOutcome* out) {
  if (!g.near_ground || !(out->status == RunStatus::kCompleted || out->status == RunStatus::kTouchdown)) return;
  const std::string what = GroundStrike(rs->x, rs->y, rs->env, rs->sc.options, g.gear_down, g.wheels_can_touch);
  if (what.empty()) return;
  if (!g.wheels_can_touch) FullOutputs(rs);  // ground speed for the record
  out->crash = MakeCrash(rs->sc, t1, what, rs->x, rs->y);
  out->status = RunStatus::kCrashed;
  out->message = "crashed: " + what + " at t = " + core::FormatNumber(std::round(t1 * 1000.0) / 1000.0) + " s";
}

void WatchRollout(double t1, const GroundProximity& g, RunState* rs, Crew* crew, RunOutcome* out) {
  if (!g.wheels_can_touch) FullOutputs(rs);  // the crew and the stop checks read the full outputs
  const Scenario& sc = rs->sc;
  const Outputs& y = rs->y;
  const ils::IlsSignals& il = rs->il;
  Rollout& ro = *out->rollout;
  ro.watched = true;
  if (t1 <= out->touchdown->t_s + tg::kLandingLoadWindowS) {
    Touchdown& td = *out->touchdown;
    td.peak_vertical_load_factor = std::fmax(td.peak_vertical_load_factor, y.n_z);
    td.peak_gear_load_lbf = std::fmax(td.peak_gear_load_lbf, GearLoadLbf(y));
    td.peak_gear_load_factor = td.peak_gear_load_lbf / sc.options.mass.weight_lbf;
    WatchLandingWindow(sc, rs->x, y, &td);
  }
  const bool on_ground = y.weight_on_wheels || y.gear_load_lbf[0] > 0.0;
  if (on_ground) ro.max_lateral_offset_ft = std::fmax(ro.max_lateral_offset_ft, std::fabs(il.cross_ft));
  // The rollout's geometry every step from the contact, on the ground or bounced (a bounce's roll
  // can lay a nacelle down as well as the roll on the struts).
  const ground::StrikeClearances c = Clearances(sc, rs->x);
  ro.min_nacelle_clearance_ft = std::fmin(ro.min_nacelle_clearance_ft, c.nacelle_ft);
  ro.min_wingtip_clearance_ft = std::fmin(ro.min_wingtip_clearance_ft, c.wingtip_ft);
  ro.max_outboard_gear_from_centreline_ft = std::fmax(ro.max_outboard_gear_from_centreline_ft, OutboardGearFromCentrelineFt(sc, rs->x));
  if (on_ground && std::isnan(ro.t_excursion_s) && !ils::OnRunway(sc.runway, il.along_ft, il.cross_ft)) {
    ro.t_excursion_s = t1;
    ro.excursion_distance_past_threshold_ft = il.along_ft;
    ro.excursion_lateral_offset_ft = il.cross_ft;
    // Under simulation.stop: duration the run rolls on after its stop: leaving the runway then
    // is an excursion too, and the stop on the runway no longer stands.
    ro.stopped_on_runway = false;
    crew->Note(t1, il.along_ft > sc.runway.length_ft ? "runway excursion: past the far end" : "runway excursion: off the side");
  }
  if (!ro.stopped && y.weight_on_wheels && y.ground_speed_fps < units::KtToFps(tg::kRolloutStopGroundSpeedKt)) {
    ro.stopped = true;
    ro.t_stop_s = t1;
    ro.stop_distance_past_threshold_ft = il.along_ft;
    ro.stop_lateral_offset_ft = il.cross_ft;
    ro.stopped_on_runway = ils::OnRunway(sc.runway, il.along_ft, il.cross_ft) && std::isnan(ro.t_excursion_s);
    if (sc.stop == Scenario::StopAt::kStopped) {
      out->status = RunStatus::kStopped;
      out->message = ro.stopped_on_runway ? "stopped on the runway" : "stopped after a runway excursion";
    }
  }
  if (out->status == RunStatus::kCompleted && y.airspeed_fps < units::KtToFps(tg::kRolloutMinAirspeedKt)) {
    // The air-relative states are singular at zero airspeed: the run cannot go on.
    out->status = RunStatus::kLowAirspeed;
    out->message = "airspeed below " + core::FormatNumber(tg::kRolloutMinAirspeedKt) + " kt on the ground while still rolling at " +
                   core::FormatNumber(std::round(units::FpsToKt(y.ground_speed_fps) * 10.0) / 10.0) +
                   " kt: the model's air-relative states end the run here, before the requested stop";
    if (ro.stopped) {
      // At rest the run is over: the air-relative states cannot carry it further in calm air.
      out->status = RunStatus::kStopped;
      out->message = std::string(ro.stopped_on_runway ? "stopped on the runway" : "stopped after a runway excursion") +
                     "; at rest the air-relative states (airspeed below " + core::FormatNumber(tg::kRolloutMinAirspeedKt) +
                     " kt) end the run before duration_s";
    }
  }
}

}  // namespace b720::sim
