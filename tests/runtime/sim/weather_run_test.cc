// SPDX-License-Identifier: MIT
// Weather in the equations of motion and in a run: the shear term against the gradient it
// comes from, a microburst's airspeed loss, turbulence determinism through a whole run, and
// calm-air runs unchanged by the machinery.

#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "b720/model/aircraft_model.h"
#include "b720/core/rigid_body.h"
#include "b720/output/csv_row.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/analysis/trim.h"
#include "b720/core/units.h"
#include "../../common/reference_conditions.h"

namespace {

using namespace b720;
using namespace b720::eom;

TEST(WindDynamicsTest, ShearAddsMinusTheWindRateAlongTheGroundVelocity) {
  // Approach trim heading north into a 20 kt headwind at 20 ft; at 300 ft with the log profile.
  sim::TrimRequest r = b720::testing::ApproachTrim();
  r.altitude_ft = 300.0;
  const sim::TrimResult t = sim::Trim(r);
  ASSERT_TRUE(t.converged) << t.message;
  Environment calm_wind, sheared;
  calm_wind.wind.steady_north_fps = sheared.wind.steady_north_fps = -units::KtToFps(20.0);
  sheared.wind.shear.model = environment::WindShear::Model::kLog;
  // Uniform field with the same wind the profile gives at 300 ft: the only difference left is
  // the gradient term.
  const environment::WindSample w = environment::MeanWindAt(sheared.wind, 0.0, 0.0, 300.0);
  calm_wind.wind.steady_north_fps = w.north_fps;
  StateVector d_u, d_s;
  Outputs y_u, y_s;
  Derivatives(t.x, t.u, calm_wind, ModelOptions{}, &d_u, &y_u);
  Derivatives(t.x, t.u, sheared, ModelOptions{}, &d_s, &y_s);
  EXPECT_EQ(y_u.wind_north_fps, y_s.wind_north_fps);
  // dW/dt = grad(W) v_ground; only d(W_n)/d(down) is non-zero for a profile in height.
  const double v_down = -d_s[kAltitudeFt];  // ground velocity, down component
  const double wdot_n = w.gradient_ps[0][2] * v_down;
  EXPECT_GT(wdot_n, 0.0);  // descending into a weaker headwind: the air's southward speed falls
  // The airspeed rate changes by minus that rate's component along the air velocity.
  const EulerTrig e = MakeEulerTrig(t.x[kPhiRad], t.x[kThetaRad], t.x[kPsiRad]);
  const Vec3 wdot_b = NedToBody(e, Vec3{wdot_n, 0.0, 0.0});
  const double ub = y_s.u_fps, vb = y_s.v_fps, wb = y_s.w_fps, v = t.x[kTrueAirspeedFps];
  const double dv_expected = -(ub * wdot_b.x + vb * wdot_b.y + wb * wdot_b.z) / v;
  EXPECT_NEAR(d_s[kTrueAirspeedFps] - d_u[kTrueAirspeedFps], dv_expected, 1e-9 * std::fabs(dv_expected) + 1e-12);
  EXPECT_LT(d_s[kTrueAirspeedFps] - d_u[kTrueAirspeedFps], 0.0);  // the classic shear loss of airspeed
  // Hand value: the log profile's slope at 300 ft is W20 / (h ln(20/z0)).
  const double slope = units::KtToFps(20.0) / (300.0 * std::log(20.0 / 0.15));
  EXPECT_NEAR(w.gradient_ps[0][2], slope, 1e-12);  // d(W_n)/d(down) = +slope for a wind from the north
}

sim::Scenario Load(const std::string& yaml) {
  sim::ScenarioError err;
  auto sc = sim::LoadScenarioText(yaml, "weather.yaml", &err);
  EXPECT_TRUE(sc.has_value()) << err.Format();
  return *sc;
}

std::string CsvOf(const sim::Scenario& sc, sim::RunOutcome* out = nullptr) {
  std::string text = sim::CsvHeader();
  const sim::RunOutcome o = sim::Simulate(sc, [&](double t, const auto& x, const auto& u, const auto& y, const auto& e) {
    sim::AppendCsvRow(&text, t, x, u, y, e);
  });
  if (out != nullptr) *out = o;
  return text;
}

const char* kApproachLeg = R"(name: weather
initial: {trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}}
simulation: {duration_s: 30, rate_hz: 100, output_rate_hz: 10}
)";

TEST(WeatherRunTest, TurbulenceIsTheSameForTheSameSeedAndDiffersForAnother) {
  const std::string base = kApproachLeg;
  const std::string a = CsvOf(Load(base + "environment: {turbulence: {model: dryden, intensity: moderate, seed: 11}}\n"));
  const std::string b = CsvOf(Load(base + "environment: {turbulence: {model: dryden, intensity: moderate, seed: 11}}\n"));
  const std::string c = CsvOf(Load(base + "environment: {turbulence: {model: dryden, intensity: moderate, seed: 12}}\n"));
  const std::string calm = CsvOf(Load(base));
  EXPECT_TRUE(a == b);
  EXPECT_TRUE(a != c);
  EXPECT_TRUE(a != calm);
}

TEST(WeatherRunTest, TurbulenceMovesTheAirNotTheBookkeeping) {
  sim::RunOutcome o;
  const sim::Scenario sc = Load(std::string(kApproachLeg) + "environment: {turbulence: {model: dryden, intensity: severe, seed: 5}}\n");
  double max_du = 0.0, max_dnz = 0.0, max_dalpha = 0.0;
  sim::Simulate(sc, [&](double, const StateVector& x, const Controls&, const Outputs& y, const sim::RowExtras& e) {
    max_du = std::fmax(max_du, std::fabs(e.turbulence[0]));
    max_dnz = std::fmax(max_dnz, std::fabs(y.n_z - 1.0));
    // The aerodynamics see V_a, not the state's V: they differ by the turbulence.
    max_dalpha = std::fmax(max_dalpha, std::fabs(y.airspeed_fps - x[kTrueAirspeedFps]));
    EXPECT_TRUE(std::isfinite(y.n_z));
  });
  // Severe turbulence at 1,000 ft: sigma_u about 20 ft/s, so 30 s shows gusts of several ft/s.
  EXPECT_GT(max_du, 5.0);
  EXPECT_GT(max_dnz, 0.1);
  EXPECT_GT(max_dalpha, 1.0);
}

TEST(WeatherRunTest, MicroburstOnThePathCostsAirspeedAndHeight) {
  // 1,000 ft, heading north, 140 KEAS; a 35 kt downburst centred 4,000 ft ahead: headwind, then
  // downdraft, then tailwind. Direct controls fixed at trim (nobody flies it).
  const std::string base = kApproachLeg;
  const sim::Scenario calm = Load(base);
  const sim::Scenario mb = Load(base + "environment: {microburst: {center_north_ft: 4000, center_east_ft: 0, radius_ft: 2000, "
                                       "max_outflow_kt: 35, altitude_of_max_ft: 250}}\n");
  const sim::RunOutcome oc = sim::Simulate(calm, nullptr), om = sim::Simulate(mb, nullptr);
  double min_wind_n = 0.0, max_wind_n = 0.0, max_down = 0.0, min_v_mb = 1e9, min_v_calm = 1e9;
  sim::Simulate(mb, [&](double, const StateVector& x, const Controls&, const Outputs& y, const sim::RowExtras&) {
    min_wind_n = std::fmin(min_wind_n, y.wind_north_fps);
    max_wind_n = std::fmax(max_wind_n, y.wind_north_fps);
    max_down = std::fmax(max_down, y.wind_down_fps);
    min_v_mb = std::fmin(min_v_mb, x[kTrueAirspeedFps]);
  });
  sim::Simulate(calm, [&](double, const StateVector& x, const Controls&, const Outputs&, const sim::RowExtras&) {
    min_v_calm = std::fmin(min_v_calm, x[kTrueAirspeedFps]);
  });
  EXPECT_LT(min_wind_n, -10.0);  // headwind on entry (air moving south)
  EXPECT_GT(max_wind_n, 10.0);   // tailwind on exit
  EXPECT_GT(max_down, 10.0);     // the downdraft at the core
  EXPECT_LT(om.x_end[kAltitudeFt], oc.x_end[kAltitudeFt] - 100.0);  // it loses height against the calm run
  // Headwind decaying into the downdraft and the tailwind: the classic loss of airspeed, here
  // about 45 ft/s (240 -> 195) against a few in calm air.
  EXPECT_LT(min_v_mb, min_v_calm - 20.0);
}

TEST(WeatherRunTest, CalmKeysChangeNothing) {
  // Explicitly calm weather keys give the same bytes as none.
  const std::string base = kApproachLeg;
  const std::string none = CsvOf(Load(base));
  const std::string zero = CsvOf(Load(base + "environment: {wind_speed_kt: 0, vertical_wind_fps: 0, isa_deviation_degC: 0, gusts: []}\n"));
  EXPECT_TRUE(none == zero);
}

TEST(WeatherRunTest, OneMinusCosineGustReachesTheAerodynamicsAtItsPeak) {
  // A 12 kt updraft pulse (w negative is air moving up): the crest 500 ft of air path after the
  // start, and the aerodynamics feel it as a rise in load factor while the gust builds.
  const std::string base = kApproachLeg;
  const sim::Scenario sc = Load(base + "environment: {gusts: [{t_s: 2, axis: w, amplitude_kt: -12, length_ft: 500, shape: pulse}]}\n");
  double peak = 0.0, t_peak = 0.0, nz_max = 0.0, nz_at_start = 0.0, va_at_start = 0.0, va_at_peak = 0.0;
  sim::Simulate(sc, [&](double t, const StateVector&, const Controls&, const Outputs& y, const sim::RowExtras& e) {
    if (std::fabs(t - 2.0) < 1e-9) {
      nz_at_start = y.n_z;
      va_at_start = y.airspeed_fps;
    }
    if (std::fabs(e.gust[2]) > std::fabs(peak)) {
      peak = e.gust[2];
      t_peak = t;
      va_at_peak = y.airspeed_fps;
    }
    if (t > 2.0 && t < 6.0) nz_max = std::fmax(nz_max, y.n_z);
  });
  EXPECT_NEAR(peak, -units::KtToFps(12.0), 0.01);  // sampled at 10 Hz: within a row of the crest
  // The crest is 500 ft of air path after the start: about 2.1 s at 236 ft/s.
  EXPECT_NEAR(t_peak, 2.0 + 500.0 / 236.3, 0.15);
  // Alpha up by about atan(20.3 / 236) = 4.9 deg at the crest: lift and n_z rise by 0.3 or more
  // (CL_alpha about 0.1/deg on CL 1.14), less what the aircraft's own heave takes out.
  EXPECT_GT(nz_max - nz_at_start, 0.15);
  // A vertical gust changes the airspeed little: with w = 20.9 ft/s at the trim's 5 deg,
  // V_a = sqrt(u^2 + (w + 20.3)^2) is 2.6 ft/s above V.
  EXPECT_LT(va_at_peak - va_at_start, 5.0);
  EXPECT_GT(va_at_peak - va_at_start, 1.0);
}

TEST(WeatherRunTest, MilRampGustHoldsItsStep) {
  // The default shape, MIL-F-8785C's: a 10 kt headwind ramp (u negative: air moving aft) that
  // stays; the airspeed the aerodynamics see rises by the step and stays up while the aircraft
  // (controls held) slows toward its trim speed in the new air.
  const std::string base = kApproachLeg;
  const sim::Scenario sc = Load(base + "environment: {gusts: [{t_s: 2, axis: u, amplitude_kt: -10, length_ft: 300}]}\n");
  double gust_end = 0.0, va_before = 0.0, va_after = 0.0;
  sim::Simulate(sc, [&](double t, const StateVector&, const Controls&, const Outputs& y, const sim::RowExtras& e) {
    if (std::fabs(t - 1.9) < 1e-9) va_before = y.airspeed_fps;
    if (std::fabs(t - 4.0) < 1e-9) va_after = y.airspeed_fps;
    gust_end = e.gust[0];
  });
  EXPECT_EQ(gust_end, -units::KtToFps(10.0));
  EXPECT_GT(va_after - va_before, 10.0);  // most of the 16.9 ft/s step, 0.7 s after the crest
}

}  // namespace
