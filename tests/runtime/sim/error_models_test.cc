// SPDX-License-Identifier: MIT
// The error models (ils/sensor_errors.h, environment.wind_model): a radio altimeter's bias and
// scale, receiver currents in dots, noise and beam-bend statistics against the commanded rms, the
// bends a function of the place, the exact signals when no error is named; in a run, a radio
// altimeter bias moves the pilot's decision height and the flare; the MIL-F-8785C wind model's
// sigma_w = 0.1 W20 measured; the threshold crossing height; height_below_ft on the gear.

#include "b720/ils/sensor_errors.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "b720/core/units.h"
#include "b720/environment/turbulence.h"
#include "b720/environment/wind_field.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/tables/aircraft/aircraft_constants.h"
#include "b720/tables/autopilot/flare_constants.h"
#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/autopilot/sensor_errors_constants.h"
#include "b720/tables/common/error_model_limits_constants.h"

namespace {

using namespace b720;

ils::IlsSignals OnCourse(double along_ft) {
  ils::Runway rwy;
  rwy.length_ft = 10000.0;
  // On the centreline and on the glide path at `along_ft`.
  const double h_ft = (tables::autopilot::kGlideslopeAntennaPastThresholdFt - along_ft) * std::tan(units::DegToRad(tables::autopilot::kGlideslopeAngleDeg));
  return ils::Compute(rwy, along_ft, 0.0, h_ft, 0.0);
}

TEST(SensorErrorsTest, NoErrorGivesTheSignalsBitForBit) {
  ils::SensorErrors e(ils::SensorErrorSpec{}, 7, 0.01);
  const ils::IlsSignals t = OnCourse(-5000.0);
  e.Step();
  const ils::Sensed s = e.Apply(t, 123.456);
  EXPECT_EQ(std::memcmp(&s.ils, &t, sizeof t), 0);
  EXPECT_EQ(s.h_radio_ft, 123.456);
}

TEST(SensorErrorsTest, RadioAltimeterBiasAndScale) {
  ils::SensorErrorSpec spec;
  spec.radio_altimeter.bias_ft = 10.0;
  spec.radio_altimeter.scale_error = 0.05;
  ils::SensorErrors e(spec, 7, 0.01);
  e.Step();
  EXPECT_DOUBLE_EQ(e.Apply(OnCourse(-5000.0), 100.0).h_radio_ft, 115.0);
  EXPECT_DOUBLE_EQ(e.Apply(OnCourse(-5000.0), 0.0).h_radio_ft, 10.0);
}

TEST(SensorErrorsTest, ReceiverBiasOfSeventyFiveMicroampsIsOneDot) {
  ils::SensorErrorSpec spec;
  spec.ils_receiver.localizer_bias_ua = 0.5 * tables::autopilot::kIlsReceiverFullScale;  // one dot
  spec.ils_receiver.glideslope_bias_ua = -0.25 * tables::autopilot::kIlsReceiverFullScale;
  ils::SensorErrors e(spec, 7, 0.01);
  const ils::IlsSignals t = OnCourse(-20000.0);
  ASSERT_NEAR(t.loc_dots, 0.0, 1e-12);
  ASSERT_NEAR(t.gs_dots, 0.0, 1e-9);
  const ils::Sensed s = e.Apply(t, 500.0);
  EXPECT_NEAR(s.ils.loc_dots, 1.0, 1e-9);   // fly left: the receiver says right of course
  EXPECT_NEAR(s.ils.gs_dots, -0.5, 1e-9);   // below the path
  EXPECT_NEAR(s.ils.loc_error_deg, 0.5 * t.loc_full_scale_deg, 1e-9);
  EXPECT_NEAR(s.ils.gs_error_deg, -0.25 * tables::autopilot::kGlideslopeFullScaleDeg, 1e-9);
  EXPECT_EQ(s.ils.along_ft, t.along_ft);  // the geometry is not the receiver's
  // Beyond full scale the output clips as the true signal's does.
  spec.ils_receiver.localizer_bias_ua = tables::common::kScenarioIlsCurrentMax;
  ils::SensorErrors big(spec, 7, 0.01);
  const ils::IlsSignals right = [&] {
    ils::IlsSignals r = t;
    r.loc_error_deg = t.loc_full_scale_deg;  // already at full scale
    return r;
  }();
  EXPECT_EQ(big.Apply(right, 500.0).ils.loc_dots, tables::autopilot::kReceiverFullScaleDots);
}

/// rms and lag-one correlation of a series.
struct Stats {
  double rms, rho1;
};
Stats Of(const std::vector<double>& v) {
  double s2 = 0.0, s11 = 0.0, mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    s2 += (v[k] - mean) * (v[k] - mean);
    if (k > 0) s11 += (v[k] - mean) * (v[k - 1] - mean);
  }
  return {std::sqrt(s2 / static_cast<double>(v.size())), s11 / s2};
}

TEST(SensorErrorsTest, NoiseHasTheCommandedRmsAndCorrelationTime) {
  ils::SensorErrorSpec spec;
  spec.radio_altimeter.noise_ft = 2.0;
  spec.radio_altimeter.noise_correlation_s = 0.1;
  spec.ils_receiver.localizer_noise_ua = 5.0;
  spec.ils_receiver.noise_correlation_s = 0.5;
  const double dt = 0.01;
  ils::SensorErrors e(spec, 42, dt);
  std::vector<double> ra, loc;
  for (int k = 0; k < 400000; ++k) {  // 4,000 s: 40,000 radio and 8,000 receiver correlation times
    e.Step();
    ra.push_back(e.radio_noise_ft());
    loc.push_back(e.localizer_noise_ua());
  }
  const Stats a = Of(ra), b = Of(loc);
  EXPECT_NEAR(a.rms, 2.0, 0.04);
  EXPECT_NEAR(b.rms, 5.0, 0.2);
  EXPECT_NEAR(a.rho1, std::exp(-dt / 0.1), 0.003);
  EXPECT_NEAR(b.rho1, std::exp(-dt / 0.5), 0.002);
  EXPECT_EQ(e.glideslope_noise_ua(), 0.0);  // no glide-slope noise asked for
}

TEST(SensorErrorsTest, BeamBendsHaveTheCommandedRmsAndDependOnThePlaceOnly) {
  ils::SensorErrorSpec spec;
  spec.beam_bends.localizer_ua = 5.0;
  spec.beam_bends.glideslope_ua = 11.5;
  spec.beam_bends.correlation_length_ft = 500.0;
  ils::SensorErrors e(spec, 3, 0.01), again(spec, 3, 0.01), other(spec, 4, 0.01);
  std::vector<double> loc, gs;
  // Sampled every 100 ft over the 25 nmi before the threshold: 300 correlation lengths.
  for (double x = -150000.0; x <= 0.0; x += 100.0) {
    loc.push_back(e.LocalizerBendUa(x));
    gs.push_back(e.GlideslopeBendUa(x));
  }
  // 300 correlation lengths leave an rms scatter near 1/sqrt(150) = 8 % (1 sigma): 20 %.
  EXPECT_NEAR(Of(loc).rms, 5.0, 1.0);
  EXPECT_NEAR(Of(gs).rms, 11.5, 2.3);
  // At 100 ft (L/5) apart the correlation is exp(-0.2), less the interpolation's smoothing.
  EXPECT_NEAR(Of(loc).rho1, std::exp(-100.0 / 500.0), 0.05);
  // The same place, the same bend, whenever it is flown; another seed, another installation.
  EXPECT_EQ(e.LocalizerBendUa(-12345.6), again.LocalizerBendUa(-12345.6));
  EXPECT_NE(e.LocalizerBendUa(-12345.6), other.LocalizerBendUa(-12345.6));
  const ils::IlsSignals t = OnCourse(-12345.6);
  const double d1 = e.Apply(t, 600.0).ils.loc_error_deg;
  e.Step();
  EXPECT_EQ(e.Apply(t, 600.0).ils.loc_error_deg, d1);  // no time in the bends
  EXPECT_NEAR(d1 - t.loc_error_deg, e.LocalizerBendUa(-12345.6) / tables::autopilot::kIlsReceiverFullScale * t.loc_full_scale_deg, 1e-12);
}

sim::Scenario Load(const std::string& yaml) {
  sim::ScenarioError err;
  auto sc = sim::LoadScenarioText(yaml, "errors.yaml", &err);
  EXPECT_TRUE(sc.has_value()) << err.Format();
  return sc ? *sc : sim::Scenario{};
}

TEST(WindModelTest, OneW20SetsTheWindItsShearAndTheTurbulence) {
  const sim::Scenario sc = Load(
      "initial: {trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}}\n"
      "environment: {wind_from_deg: 90, wind_model: {model: mil_f_8785c, w20_kt: 20}, turbulence: {seed: 9}}\n");
  const environment::SteadyWind w{sc.env.wind.steady_north_fps, sc.env.wind.steady_east_fps};
  EXPECT_NEAR(environment::WindSpeedKt(w), 20.0, 1e-12);
  EXPECT_NEAR(environment::WindFromDeg(w), 90.0, 1e-9);
  EXPECT_EQ(sc.env.wind.shear.model, environment::WindShear::Model::kLog);
  EXPECT_EQ(sc.env.wind.shear.reference_height_ft, 20.0);
  EXPECT_EQ(sc.env.wind.shear.z0_ft, 0.15);
  // The log profile: 20 kt at 20 ft, W20 ln(200/0.15)/ln(20/0.15) at 200 ft.
  const environment::WindSample at200 = environment::MeanWindAt(sc.env.wind, 0.0, 0.0, 200.0);
  EXPECT_NEAR(units::FpsToKt(std::hypot(at200.north_fps, at200.east_fps)), 20.0 * std::log(200.0 / 0.15) / std::log(20.0 / 0.15), 1e-9);
  ASSERT_TRUE(sc.turbulence.on);
  ASSERT_TRUE(sc.turbulence.w20_kt.has_value());
  EXPECT_EQ(*sc.turbulence.w20_kt, 20.0);
  EXPECT_EQ(sc.turbulence.seed, 9u);
  // sigma_w = 0.1 W20 measured at 100 ft over 2,000 s (L_w = 100 ft: about 4,600 correlation
  // lengths at 230 ft/s).
  environment::DrydenTurbulence d(sc.turbulence, tables::aircraft::kWingSpanFt, 0.01);
  double s2 = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double w_fps = d.Next(100.0, 230.0).w_fps;
    s2 += w_fps * w_fps;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 0.1 * units::KtToFps(20.0), 0.05 * 0.1 * units::KtToFps(20.0));
}

TEST(IlsInstallationTest, ThresholdCrossingHeightPlacesTheAntenna) {
  const sim::Scenario sc = Load(
      "initial: {trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}}\n"
      "environment: {ils: {threshold_crossing_height_ft: 60}}\n");
  const double d_ft = sc.runway.glideslope_antenna_past_threshold_ft;
  EXPECT_NEAR(d_ft * std::tan(units::DegToRad(tables::autopilot::kGlideslopeAngleDeg)), 60.0, 1e-9);
  // On the path over the threshold at 60 ft: zero glide-slope error.
  EXPECT_NEAR(ils::Compute(sc.runway, 0.0, 0.0, 60.0, 0.0).gs_error_deg, 0.0, 1e-9);
  // The default stays the table's siting.
  const sim::Scenario nominal = Load("initial: {trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}}\n");
  EXPECT_EQ(nominal.runway.glideslope_antenna_past_threshold_ft, tables::autopilot::kGlideslopeAntennaPastThresholdFt);
}

// tests/closed_loop/flare.yaml with a decision height: on the glide slope 3 nmi out, flare at the
// inner marker, touchdown. Every step is a row (output at the integration rate).
const char* kFlare = R"(name: flare
initial:
  trim: {altitude_ft: 1008, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}
  north_ft: -18228
environment:
  runway: {threshold_north_ft: 0, threshold_east_ft: 0, heading_deg: 0, length_ft: 10000, elevation_ft: 0}
simulation: {duration_s: 150, rate_hz: 100, output_rate_hz: 100, controls: cockpit}
pilot: {speed_hold_keas: 140, decision_height: {height_ft: 150}}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: localizer}, {select: gs_man}]
  - when: {mode_engaged: flare}
    do: [{throttle: 0.0}]
)";

struct Flight {
  sim::RunOutcome out;
  double h_gear_at_decision_ft = NAN;
  double h_gear_at_flare_ft = NAN;
};

Flight FlyFlare(const std::string& extra) {
  const sim::Scenario sc = Load(std::string(kFlare) + extra);
  std::vector<std::pair<double, double>> rows;  // (t, main-gear height)
  Flight f;
  f.out = sim::Simulate(sc, [&](double t, const auto&, const auto&, const eom::Outputs& y, const auto&) { rows.emplace_back(t, y.h_gear_ft); });
  for (const auto& e : f.out.mode_events) {
    double* at = e.what.find("decision height") != std::string::npos ? &f.h_gear_at_decision_ft
                 : e.what == "flare engaged"                        ? &f.h_gear_at_flare_ft
                                                                    : nullptr;
    if (at == nullptr) continue;
    for (const auto& [t, h] : rows) {
      if (std::fabs(t - e.t_s) < 1e-9) *at = h;
    }
  }
  return f;
}

TEST(RadioAltimeterRunTest, ABiasMovesTheDecisionHeightAndTheFlare) {
  const Flight nominal = FlyFlare("");
  const Flight biased = FlyFlare("sensors: {radio_altimeter: {bias_ft: 10}}\n");
  ASSERT_TRUE(nominal.out.touchdown && biased.out.touchdown);
  std::printf("decision at %.3f / %.3f ft of gear height; touchdown %.1f / %.1f ft past the threshold, sink %.2f / %.2f ft/s\n",
              nominal.h_gear_at_decision_ft, biased.h_gear_at_decision_ft, nominal.out.touchdown->distance_past_threshold_ft,
              biased.out.touchdown->distance_past_threshold_ft, nominal.out.touchdown->sink_rate_fps, biased.out.touchdown->sink_rate_fps);
  // The pilot decides when the radio altimeter reads 150 ft: 10 ft lower with the bias (one
  // step of descent, about 0.12 ft, is the crossing's resolution).
  EXPECT_NEAR(nominal.h_gear_at_decision_ft, 150.0, 0.3);
  EXPECT_NEAR(biased.h_gear_at_decision_ft, 140.0, 0.3);
  // The flare engages on the reading (radio-height trigger): 10 ft lower with the bias.
  EXPECT_NEAR(nominal.h_gear_at_flare_ft - biased.h_gear_at_flare_ft, 10.0, 0.5);
  // The flare runs on the height it reads (flare.yaml flare_height_schedule): a reading 10 ft high
  // owes 10 ft / tau more sink at the true contact (tau fixed at the engagement), and the nose-down
  // allowances that fade near the runway and the touchdown attitude's floor fade on the reading
  // too, so at the true contact the law still acts as at 10 ft: the wheels come down sooner and
  // harder, measured 3.8 ft/s more (1.4 -> 5.2) since issue 24's third session, 2.5 ft/s above the
  // schedule's own 10 / tau. (On the report's clock the bias moved the touchdown less, 300 ft and
  // 1.5 ft/s, but an updraft made the flare float.) A 10 ft bias is several times a radio
  // altimeter's error below 100 ft, whose error model scenarios disperse separately
  // (sensors.radio_altimeter).
  EXPECT_LT(biased.out.touchdown->distance_past_threshold_ft, nominal.out.touchdown->distance_past_threshold_ft);
  EXPECT_GT(biased.out.touchdown->sink_rate_fps, nominal.out.touchdown->sink_rate_fps);
  const double more_fps = biased.out.touchdown->sink_rate_fps - nominal.out.touchdown->sink_rate_fps;
  EXPECT_GT(more_fps, 10.0 / tables::autopilot::kFlareTauMaxS - 0.5);
  EXPECT_LT(more_fps, 10.0 / tables::autopilot::kFlareTauMinS + 3.0);
  EXPECT_NEAR(biased.out.touchdown->distance_past_threshold_ft, nominal.out.touchdown->distance_past_threshold_ft, 500.0);
}

TEST(RadioAltimeterRunTest, ZeroErrorsFlyTheNominalRunByteForByte) {
  const Flight nominal = FlyFlare("");
  const Flight zero = FlyFlare(
      "sensors: {radio_altimeter: {bias_ft: 0, scale_error: 0, noise_ft: 0}, ils_receiver: {localizer_bias_ua: 0, glideslope_noise_ua: 0}}\n");
  ASSERT_TRUE(nominal.out.touchdown && zero.out.touchdown);
  EXPECT_EQ(nominal.out.touchdown->distance_past_threshold_ft, zero.out.touchdown->distance_past_threshold_ft);
  EXPECT_EQ(nominal.out.touchdown->sink_rate_fps, zero.out.touchdown->sink_rate_fps);
  EXPECT_EQ(nominal.out.t_end_s, zero.out.t_end_s);
}

/// kFlare over a runway `elevation_ft` above sea level, the trim as far above it.
std::string FlareAt(double elevation_ft) {
  std::string s = kFlare;
  const auto replace = [&s](const std::string& from, const std::string& to) { s.replace(s.find(from), from.size(), to); };
  replace("altitude_ft: 1008", "altitude_ft: " + std::to_string(1008.0 + elevation_ft));
  replace("elevation_ft: 0}", "elevation_ft: " + std::to_string(elevation_ft) + "}");
  return s;
}

class HeightBelowRunTest : public ::testing::TestWithParam<double> {};

TEST_P(HeightBelowRunTest, FiresAtTheMainGearHeight) {
  // The flaps event at 30 ft of gear height: its log line comes at the step the gear crossed it,
  // over a runway at sea level and over one at 5,000 ft, where the cg altitude never comes near 30 ft.
  const sim::Scenario sc = Load(FlareAt(GetParam()) + "  - when: {height_below_ft: 30}\n    do: [{flaps_deg: 50}]\n");
  std::vector<std::pair<double, double>> rows;
  const sim::RunOutcome o = sim::Simulate(sc, [&](double t, const auto&, const auto&, const eom::Outputs& y, const auto&) { rows.emplace_back(t, y.h_gear_ft); });
  double t_fired = NAN;
  for (const auto& e : o.mode_events) {
    if (e.what.find("flaps") != std::string::npos && e.t_s > 1.0) t_fired = e.t_s;
  }
  ASSERT_FALSE(std::isnan(t_fired));
  bool found = false;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (std::fabs(rows[k].first - t_fired) < 1e-9) {
      found = true;
      EXPECT_LT(rows[k].second, 30.0);
      EXPECT_GE(rows[k - 1].second, 30.0);
    }
  }
  EXPECT_TRUE(found) << "no row at the event's time " << t_fired;
  ASSERT_TRUE(o.touchdown.has_value());
}

INSTANTIATE_TEST_SUITE_P(RunwayElevations, HeightBelowRunTest, ::testing::Values(0.0, 5000.0));

TEST(AirportElevationTest, TheSameApproachHigherFliesThinnerAirOnTheSameGeometry) {
  // The ILS, the ground and the shear take heights from the runway; the atmosphere the altitude
  // above sea level: at 5,000 ft the same 140 KEAS is about 8 % more true airspeed, and the
  // approach still ends on the runway, near where it ends at sea level.
  const sim::RunOutcome low = sim::Simulate(Load(FlareAt(0.0)), nullptr);
  const sim::RunOutcome high = sim::Simulate(Load(FlareAt(5000.0)), nullptr);
  ASSERT_TRUE(low.touchdown && high.touchdown);
  const double ratio_low = low.touchdown->airspeed_kt / low.touchdown->ve_kt;
  const double ratio_high = high.touchdown->airspeed_kt / high.touchdown->ve_kt;
  EXPECT_NEAR(ratio_low, 1.0, 0.01);
  EXPECT_NEAR(ratio_high, 1.0 / std::sqrt(0.8617), 0.01);  // sigma = 0.8617 at 5,000 ft (ISA)
  EXPECT_TRUE(high.touchdown->on_runway);
  EXPECT_NEAR(high.touchdown->distance_past_threshold_ft, low.touchdown->distance_past_threshold_ft, 600.0);
}

}  // namespace
