// SPDX-License-Identifier: MIT
#include "b720/validation/drop_test.h"

#include <cmath>
#include <string>

#include "b720/aircraft/mass_properties.h"
#include "b720/analysis/trim.h"
#include "b720/atmosphere/air_data.h"
#include "b720/core/format.h"
#include "b720/core/units.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/tables/aircraft/mass_constants.h"
#include "b720/tables/common/scenario_limits_constants.h"
#include "b720/tables/ground/rollout_constants.h"

namespace b720::validation {
namespace {

using core::FormatNumber;

// The air-relative flight path that sinks at sink_fps: the drop comes from a straight descent.
double DropGammaDeg(const tables::BandCondition& c, double altitude_ft) {
  const auto air = atmosphere::ComputeAirData(altitude_ft, 0.0, 1.0);
  const auto sl = atmosphere::ComputeAirData(0.0, 0.0, 1.0);
  const double v_fps = units::KtToFps(c.keas_kt) / std::sqrt(air.density_slugpft3 / sl.density_slugpft3);
  return -units::RadToDeg(std::asin(c.sink_rate_fps / v_fps));
}

sim::TrimRequest Request(const tables::BandCondition& c, double altitude_ft) {
  sim::TrimRequest r;
  r.altitude_ft = altitude_ft;
  r.keas = c.keas_kt;
  r.flaps_deg = c.flaps_deg;
  r.gear_down = c.gear_down;
  r.gamma_deg = DropGammaDeg(c, altitude_ft);
  return r;
}

}  // namespace

DropResult DropTest(const tables::BandCondition& c) {
  DropResult out;
  // The landing attitude and the lift of the approach at the drop's sink rate: trimmed on that
  // straight descent near sea level, the runway put at the loader's lowest altitude so that the
  // trim is out of ground effect (a drop rig's lift equals the weight; the ground effect's lift
  // in the last foot is the model's own).
  eom::ModelOptions opt;
  opt.mass = aircraft::MakeMassProperties(c.weight_lbf, tables::aircraft::kCgPosition);
  sim::TrimRequest req = Request(c, 0.0);
  req.env.runway_elevation_ft = tables::common::kScenarioAltitudeMinFt;
  const sim::TrimResult t = sim::Trim(req, opt);
  if (!t.converged) {
    out.why = "no trim for the drop: " + t.message;
    return out;
  }
  // The cg's height above the main-gear contact point depends on the attitude alone.
  const double cg_above_gear_ft = t.x[eom::kAltitudeFt] - req.env.runway_elevation_ft - t.y.h_gear_ft;
  const auto& x = t.x;
  auto deg = [&](std::size_t i) { return FormatNumber(units::RadToDeg(x[i])); };
  // Flown from the drop through contact and the landing-load window, every step an output row.
  const double rate_hz = tables::common::kScenarioRateDefaultHz;
  // A whole number of steps: the loader refuses a duration between two.
  const double duration_s = std::ceil((c.h_gear_ft / c.sink_rate_fps + tables::ground::kLandingLoadWindowS) * rate_hz) / rate_hz;
  // The trimmed state as a scenario's initial.state gives it, moved down to the drop height over
  // the runway: the loader prepares the run exactly as `b720 run` does.
  const std::string text = "name: b720 validate gear drop\ninitial:\n  state: {airspeed_kt: " +
                           FormatNumber(units::FpsToKt(x[eom::kTrueAirspeedFps])) + ", alpha_deg: " + deg(eom::kAlphaRad) +
                           ", theta_deg: " + deg(eom::kThetaRad) + ", altitude_ft: " + FormatNumber(cg_above_gear_ft + c.h_gear_ft) +
                           ", flaps_deg: " + FormatNumber(c.flaps_deg) + ", gear: " + (c.gear_down ? "down" : "up") +
                           ", stabilizer_deg: " + FormatNumber(x[eom::kStabilizerDeg]) + ", elevator_deg: " + FormatNumber(t.u.elevator_deg) +
                           ", thrust_lbf: " + FormatNumber(x[eom::kThrust1Lbf]) + ", weight_lbf: " + FormatNumber(c.weight_lbf) +
                           "}\nsimulation: {stop: duration, duration_s: " + FormatNumber(duration_s) + ", rate_hz: " + FormatNumber(rate_hz) +
                           ", output_rate_hz: " + FormatNumber(rate_hz) + "}\n";
  sim::ScenarioError err;
  const auto sc = sim::LoadScenarioText(text, "gear drop", &err);
  if (!sc) {
    out.why = "the drop's scenario was refused: " + err.Format();
    return out;
  }
  // The rig's load factor: the gears' load over the weight, plus the 1 g the wing's lift holds
  // (a drop rig's lift equals the weight). The run's own n_z also counts the ground effect's lift,
  // which here appears all at once at contact (the trim is out of ground effect).
  double t_contact_s = -1.0, peak_gear_lbf = 0.0;
  const sim::RunOutcome r = sim::Simulate(*sc, [&](double t_s, const eom::StateVector&, const eom::Controls&, const eom::Outputs& y,
                                                   const sim::RowExtras&) {
    const double load_lbf = y.gear_load_lbf[0] + y.gear_load_lbf[1] + y.gear_load_lbf[2];
    if (t_contact_s < 0.0 && (y.gear_load_lbf[1] > 0.0 || y.gear_load_lbf[2] > 0.0)) t_contact_s = t_s;
    if (t_contact_s >= 0.0 && t_s <= t_contact_s + tables::ground::kLandingLoadWindowS) peak_gear_lbf = std::fmax(peak_gear_lbf, load_lbf);
  });
  if (r.crash) {
    out.why = "crashed: " + r.crash->what;
    return out;
  }
  if (!r.touchdown) {
    out.why = "no touchdown: " + r.message;
    return out;
  }
  out.ok = true;
  out.peak_n_z = 1.0 + peak_gear_lbf / c.weight_lbf;
  out.run_peak_n_z = r.touchdown->peak_vertical_load_factor;
  out.contact_sink_fps = r.touchdown->sink_rate_fps;
  out.pitch_deg = r.touchdown->pitch_deg;
  return out;
}

}  // namespace b720::validation
