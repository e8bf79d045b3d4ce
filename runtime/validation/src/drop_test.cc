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
  // Where the gear is for this attitude: trimmed clear of the ground, the cg's height above the
  // main-gear contact point (it depends on the attitude alone).
  eom::ModelOptions opt;
  opt.mass = aircraft::MakeMassProperties(c.weight_lbf, tables::aircraft::kCgPosition);
  const sim::TrimResult clear = sim::Trim(Request(c, tables::common::kTrimDefaultAltitudeFt), opt);
  if (!clear.converged) {
    out.why = "no trim for the drop: " + clear.message;
    return out;
  }
  const double cg_above_gear_ft = clear.x[eom::kAltitudeFt] - clear.y.h_gear_ft;
  const double altitude_ft = c.h_gear_ft + cg_above_gear_ft;
  // The scenario as a file would give it: the loader trims it (in ground effect, at the start's
  // height) and prepares the run exactly as `b720 run` does.
  const std::string text = "name: b720 validate gear drop\ninitial:\n  trim: {altitude_ft: " + FormatNumber(altitude_ft) +
                           ", keas: " + FormatNumber(c.keas_kt) + ", flaps_deg: " + FormatNumber(c.flaps_deg) +
                           ", gear: " + (c.gear_down ? "down" : "up") + ", gamma_deg: " + FormatNumber(DropGammaDeg(c, altitude_ft)) +
                           ", weight_lbf: " + FormatNumber(c.weight_lbf) + "}\nsimulation: {stop: touchdown}\n";
  sim::ScenarioError err;
  const auto sc = sim::LoadScenarioText(text, "gear drop", &err);
  if (!sc) {
    out.why = "the drop's scenario was refused: " + err.Format();
    return out;
  }
  const sim::RunOutcome r = sim::Simulate(*sc, [](double, const eom::StateVector&, const eom::Controls&, const eom::Outputs&,
                                                   const sim::RowExtras&) {});
  if (r.crash) {
    out.why = "crashed: " + r.crash->what;
    return out;
  }
  if (!r.touchdown) {
    out.why = "no touchdown: " + r.message;
    return out;
  }
  out.ok = true;
  out.peak_n_z = r.touchdown->peak_vertical_load_factor;
  out.contact_sink_fps = r.touchdown->sink_rate_fps;
  out.pitch_deg = r.touchdown->pitch_deg;
  return out;
}

}  // namespace b720::validation
