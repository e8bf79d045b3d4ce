// SPDX-License-Identifier: MIT
// The error models: sensors: (radio altimeter, ILS receiver), the ILS installation's beam bends
// and threshold crossing height, and the MIL-F-8785C wind model (environment.wind_model).
#include "b720/scenario/read_parts.h"

#include <cmath>
#include <string>

#include <yaml-cpp/yaml.h>

#include "b720/core/format.h"
#include "b720/core/units.h"
#include "b720/environment/wind_field.h"
#include "b720/scenario/yaml_read.h"
#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/common/error_model_limits_constants.h"
#include "b720/tables/common/scenario_limits_constants.h"
#include "b720/tables/environment/wind_constants.h"

namespace b720::sim::scenario_read {

namespace el = b720::tables::common;
using yamlread::Keys;
using yamlread::Throw;

namespace {

/// noise_correlation_s: when given, inside the loader's range; else 0 (the table's default).
double Correlation(const YAML::Node& n) { return Num(n, "noise_correlation_s", el::kScenarioSensorCorrelationMinS, el::kScenarioSensorCorrelationMaxS, 0.0); }

/// A correlation time without a noise to correlate is a mistake worth naming.
void NeedsNoise(const YAML::Node& n, bool noisy, const std::string& what) {
  if (n["noise_correlation_s"] && !noisy) Throw(n["noise_correlation_s"], "noise_correlation_s", "noise_correlation_s without a noise: give " + what + " too");
}

}  // namespace

void ParseSensors(const YAML::Node& n, Scenario* sc) {
  Keys(n, "sensors", {"radio_altimeter", "ils_receiver", "seed"});
  // The noises' and bends' seed; without it they draw from the turbulence's (a campaign sets it
  // per run, so that calm-air runs do not all fly one noise).
  if (n["seed"]) {
    sc->sensors.seed = ParseSeed(n["seed"]);
    sc->sensors.seeded = true;
  }
  if (const YAML::Node r = n["radio_altimeter"]) {
    Keys(r, "sensors.radio_altimeter", {"bias_ft", "scale_error", "noise_ft", "noise_correlation_s"});
    ils::RadioAltimeterErrors& e = sc->sensors.radio_altimeter;
    e.bias_ft = Num(r, "bias_ft", -el::kScenarioRadioAltimeterBiasMaxFt, el::kScenarioRadioAltimeterBiasMaxFt, 0.0);
    e.scale_error = Num(r, "scale_error", -el::kScenarioRadioAltimeterScaleErrorMax, el::kScenarioRadioAltimeterScaleErrorMax, 0.0);
    e.noise_ft = Num(r, "noise_ft", 0.0, el::kScenarioRadioAltimeterNoiseMaxFt, 0.0);
    e.noise_correlation_s = Correlation(r);
    NeedsNoise(r, e.noise_ft > 0.0, "noise_ft");
  }
  if (const YAML::Node i = n["ils_receiver"]) {
    Keys(i, "sensors.ils_receiver", {"localizer_bias_ua", "glideslope_bias_ua", "localizer_noise_ua", "glideslope_noise_ua", "noise_correlation_s"});
    ils::IlsReceiverErrors& e = sc->sensors.ils_receiver;
    const double m = el::kScenarioIlsCurrentMax;
    e.localizer_bias_ua = Num(i, "localizer_bias_ua", -m, m, 0.0);
    e.glideslope_bias_ua = Num(i, "glideslope_bias_ua", -m, m, 0.0);
    e.localizer_noise_ua = Num(i, "localizer_noise_ua", 0.0, m, 0.0);
    e.glideslope_noise_ua = Num(i, "glideslope_noise_ua", 0.0, m, 0.0);
    e.noise_correlation_s = Correlation(i);
    NeedsNoise(i, e.localizer_noise_ua > 0.0 || e.glideslope_noise_ua > 0.0, "localizer_noise_ua or glideslope_noise_ua");
  }
}

void ParseIlsInstallation(const YAML::Node& il, Scenario* sc) {
  namespace ti = b720::tables::autopilot;
  if (il["threshold_crossing_height_ft"]) {
    // The path rises from the antenna at the angle the beam flies (nominal plus the scenario's
    // glide_slope_angle_error_deg, read before this): TCH = d tan(angle), the height flown.
    const double tch_ft = Num(il, "threshold_crossing_height_ft", el::kScenarioThresholdCrossingHeightMinFt, el::kScenarioThresholdCrossingHeightMaxFt);
    sc->runway.glideslope_antenna_past_threshold_ft = tch_ft / std::tan(units::DegToRad(ti::kGlideslopeAngleDeg + sc->runway.glideslope_angle_error_deg));
  }
  if (const YAML::Node b = il["beam_bends"]) {
    Keys(b, "environment.ils.beam_bends", {"localizer_ua", "glideslope_ua", "correlation_length_ft"});
    ils::BeamBends& e = sc->sensors.beam_bends;
    e.localizer_ua = Num(b, "localizer_ua", 0.0, el::kScenarioIlsCurrentMax, 0.0);
    e.glideslope_ua = Num(b, "glideslope_ua", 0.0, el::kScenarioIlsCurrentMax, 0.0);
    e.correlation_length_ft = Num(b, "correlation_length_ft", el::kScenarioBeamBendLengthMinFt, el::kScenarioBeamBendLengthMaxFt, 0.0);
  }
}

void ParseWindModel(const YAML::Node& env, double from_deg, Scenario* sc) {
  namespace tw = b720::tables::environment;
  const YAML::Node n = env["wind_model"];
  Keys(n, "environment.wind_model", {"model", "w20_kt", "terrain"});
  if (Str(n, "model", {"mil_f_8785c"}, "").empty()) Throw(n, "model", "wind_model needs 'model: mil_f_8785c'");
  if (!n["w20_kt"]) Throw(n, "w20_kt", "wind_model needs w20_kt (the mean wind at 20 ft)");
  // One W20 sets all three; a second source for any of them would be ambiguous.
  for (const char* k : {"wind_speed_kt", "wind_shear"}) {
    if (env[k]) Throw(env[k], k, std::string(k) + " and wind_model both set the wind: wind_model takes it from w20_kt (keep wind_from_deg for its direction)");
  }
  const double w20_kt = Num(n, "w20_kt", 0.0, tables::common::kScenarioWindSpeedMaxKt);
  sc->wind_model_w20_kt = w20_kt;
  // MIL-F-8785C 3.7.3: the mean wind at 20 ft, the log profile below and above it.
  const environment::SteadyWind w = environment::SteadyWindFrom(from_deg, w20_kt);
  sc->env.wind.steady_north_fps = w.north_fps;
  sc->env.wind.steady_east_fps = w.east_fps;
  environment::WindShear& s = sc->env.wind.shear;
  s.model = environment::WindShear::Model::kLog;
  s.reference_height_ft = tw::kShearReferenceHeightFt;
  s.z0_ft = Str(n, "terrain", {"category_c", "other"}, "category_c") == "category_c" ? tw::kShearZ0CategoryCFt : tw::kShearZ0OtherFt;
  // MIL-F-8785C 3.7.3.1: the low-altitude Dryden intensities and scales from the same W20.
  environment::TurbulenceSpec& t = sc->turbulence;
  t.on = true;
  t.w20_kt = w20_kt;
  if (const YAML::Node tn = env["turbulence"]) {
    // Only the seed may be given here (a campaign sets it per run); the intensity is W20's.
    for (const char* k : {"intensity", "w20_kt", "sigma_fps"}) {
      if (tn[k]) Throw(tn[k], k, std::string("environment.turbulence.") + k + " and wind_model: the wind model sets the turbulence from its w20_kt; keep only seed here");
    }
    Keys(tn, "environment.turbulence", {"model", "seed"});
    if (tn["model"]) Str(tn, "model", {"dryden"}, "");
    if (tn["seed"]) t.seed = ParseSeed(tn["seed"]);
  }
}

}  // namespace b720::sim::scenario_read
