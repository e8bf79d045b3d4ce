// SPDX-License-Identifier: MIT
#include "b720/run/run_state.h"

#include <algorithm>
#include <string>

#include "b720/aircraft/model_domain.h"
#include "b720/core/format.h"
#include "b720/ground/airframe.h"
#include "b720/model/aircraft_model.h"
#include "b720/model/integrator.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/aircraft/domain_constants.h"
#include "b720/core/units.h"

namespace b720::sim {

using namespace b720::eom;
using units::RadToDeg;

namespace {

const char* const kStateNames[kStateCount] = {"V", "alpha", "beta", "p", "q", "r", "phi", "theta", "psi", "north", "east", "h",
                                              "thrust1", "thrust2", "thrust3", "thrust4", "flap", "gear", "airbrake", "le_flap", "stabilizer",
                                              "elevator", "elevator_rate", "aileron", "aileron_rate", "rudder", "servo_elevator",
                                              "servo_aileron", "servo_rudder"};

}  // namespace

StepDisturbance::StepDisturbance(const Scenario& sc, double dt_s)
    : dt_s_(dt_s), gusts_(sc.gusts), spec_(sc.turbulence), dryden_(spec_, tables::aircraft::kWingSpanFt, dt_s) {}

void StepDisturbance::Update(double t, const StateVector& xs, Environment* env) {
  if (gusts_.size() == 0 && !spec_.on && !env->disturbance.any) return;
  const double h_agl_ft = xs[kAltitudeFt] - env->runway_elevation_ft;
  turb_ = {};
  if (spec_.on) {
    const environment::TurbulenceSample ts = dryden_.Next(h_agl_ft, xs[kTrueAirspeedFps]);
    turb_ = {ts.u_fps, ts.v_fps, ts.w_fps, ts.p_radps, ts.q_radps, ts.r_radps};
  }
  // A gust's altitude_below_ft is the cg altitude, as the events' altitude_below_ft is.
  const environment::GustSet::Body g = gusts_.Update(t, xs[kAltitudeFt], air_distance_ft_);
  gust_ = {g.u_fps, g.v_fps, g.w_fps};
  AirDisturbance& d = env->disturbance;
  d.u_fps = turb_[0] + gust_[0];
  d.v_fps = turb_[1] + gust_[1];
  d.w_fps = turb_[2] + gust_[2];
  d.p_radps = turb_[3];
  d.q_radps = turb_[4];
  d.r_radps = turb_[5];
  d.any = d.u_fps != 0.0 || d.v_fps != 0.0 || d.w_fps != 0.0 || d.p_radps != 0.0 || d.q_radps != 0.0 || d.r_radps != 0.0;
}

void StepDisturbance::Restart(const environment::TurbulenceSpec& spec) {
  spec_ = spec;
  dryden_ = environment::DrydenTurbulence(spec_, tables::aircraft::kWingSpanFt, dt_s_);
}

RunState::RunState(const Scenario& scenario)
    : sc(scenario),
      dt_s(1.0 / scenario.rate_hz),
      n_steps(std::lround(scenario.duration_s * scenario.rate_hz)),
      out_every(std::lround(scenario.rate_hz / scenario.output_rate_hz)),
      load_every(std::max(1L, std::lround(scenario.rate_hz * tables::aircraft::kDomainLoadCheckIntervalS))),
      near_ground_reach2_ft2(ground::AirframeReachSquaredFt2()),
      timed_inputs(!scenario.inputs.empty()),
      env(scenario.env),
      disturbance(scenario, dt_s),
      x(scenario.x0),
      x_prev(scenario.x0) {}

void Sample(double t, const Controls& base, RunState* rs) { SampleWith(ControlsAt(rs->sc, base, t), rs); }

void SampleWith(const Controls& u, RunState* rs) {
  rs->u = u;
  SensorOutputs(rs->x, rs->u, rs->env, rs->sc.options, &rs->y);
  rs->il = ils::Compute(rs->sc.runway, rs->x[kNorthFt], rs->x[kEastFt], rs->x[kAltitudeFt], RadToDeg(rs->x[kPsiRad]));
}

void FullOutputs(RunState* rs) {
  Derivatives(rs->x, rs->u, rs->env, rs->sc.options, &rs->xdot, &rs->y);
  rs->full_at_step = rs->step;
}

void EnsureFullOutputs(RunState* rs) {
  if (rs->full_at_step != rs->step) FullOutputs(rs);
}

void Integrate(double t, const Controls& base, RunState* rs) {
  const Scenario& sc = rs->sc;
  auto deriv = [&](double ts, const StateVector& xs, StateVector* d) {
    if (rs->timed_inputs) {
      Derivatives(xs, ControlsAt(sc, base, ts), rs->env, sc.options, d, nullptr);
    } else {
      Derivatives(xs, rs->u_step, rs->env, sc.options, d, nullptr);
    }
  };
  Step(sc.method, deriv, t, rs->dt_s, &rs->x);
  rs->disturbance.Advance(0.5 * (rs->x_prev[kTrueAirspeedFps] + rs->x[kTrueAirspeedFps]) * rs->dt_s);
}

bool StateFinite(double t, double t1, RunState* rs, RunOutcome* out) {
  // A non-finite state makes the sum non-finite, so a finite sum clears all of them at once;
  // only otherwise is each looked at (a finite overflow of the sum just takes the slow path).
  double state_sum = 0.0;
  for (std::size_t i = 0; i < kStateCount; ++i) state_sum += rs->x[i];
  for (std::size_t i = 0; !std::isfinite(state_sum) && i < kStateCount; ++i) {
    if (!std::isfinite(rs->x[i])) {
      out->status = RunStatus::kDiverged;
      out->message = std::string("state '") + kStateNames[i] + "' became non-finite at t = " + core::FormatNumber(t1) +
                     " s; the last good state (t = " + core::FormatNumber(t) + " s) is in the summary";
      rs->x = rs->x_prev;
      out->t_end_s = t;
      return false;
    }
  }
  return true;
}

void CheckStallWarning(double t1, RunState* rs) {
  rs->stall_warning.Update(t1, RadToDeg(rs->x[kAlphaRad]), rs->x[kFlapDeg]);
}

void CheckEnvelope(double t1, const RunState& rs, EnvelopeMonitor* monitor, RunOutcome* out) {
  if (monitor->Check(t1, rs.x, rs.y) && rs.sc.envelope_is_error) {
    out->status = RunStatus::kEnvelopeError;
    out->message = "left the model envelope (" + monitor->events().back().variable + ") at t = " + core::FormatNumber(t1) + " s";
  }
}

void CheckDomain(double t1, RunState* rs, RunOutcome* out) {
  if (rs->full_at_step != rs->step && rs->step % rs->load_every == 0) FullOutputs(rs);
  const bool loads_known = rs->full_at_step == rs->step && !rs->y.weight_on_wheels && !(rs->y.gear_load_lbf[0] > 0.0);
  const std::string why = aircraft::OutsideModelDomain(rs->x, rs->y, loads_known);
  if (!why.empty()) {
    out->status = RunStatus::kLeftModel;
    out->message = "left the model's domain (tables/aircraft/domain.yaml): " + why + " at t = " + core::FormatNumber(t1) + " s";
  }
}

RowExtras Extras(const RunState& rs, const Crew& crew) {
  const autopilot::Autopilot& ap = crew.ap();
  return RowExtras{rs.il, static_cast<int>(ap.roll_mode()), static_cast<int>(ap.pitch_mode()),
                   ap.pitch_engaged() ? ap.theta_cmd_deg() : NAN, ap.roll_engaged() ? ap.phi_cmd_deg() : NAN,
                   crew.pilot().active() ? crew.pilot().target_kt() : NAN, rs.disturbance.turbulence(), rs.disturbance.gust(),
                   rs.sc.options.mass.weight_lbf, rs.sc.options.mass.cg_mac, rs.stall_warning.active()};
}

void EndStep(RunState* rs) {
  rs->h_gear_prev_ft = rs->y.h_gear_ft;
  rs->x_prev = rs->x;
  rs->h_dot_gear_prev_fps = rs->y.h_dot_gear_fps;
}

}  // namespace b720::sim
