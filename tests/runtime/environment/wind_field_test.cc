// SPDX-License-Identifier: MIT
// Mean wind field: steady pass-through, MIL-F-8785C log and power-law shear, Oseguera-Bowles
// microburst (peak outflow, centre, downflow, continuity) and every gradient against central differences.
#include "b720/environment/wind_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "b720/tables/environment/wind_constants.h"
#include "b720/core/units.h"

namespace b720::environment {
namespace {

namespace t = b720::tables::environment;

double Component(const WindSample& w, int i) { return i == 0 ? w.north_fps : i == 1 ? w.east_fps : w.down_fps; }

// Central differences of the wind in (north, east, down); x_down = -height.
void ExpectGradientMatchesCentralDifferences(const WindField& f, double n, double e, double h, double step_ft,
                                             double tol_ps) {
  const WindSample w = MeanWindAt(f, n, e, h);
  for (int j = 0; j < 3; ++j) {
    const double dn = j == 0 ? step_ft : 0.0, de = j == 1 ? step_ft : 0.0, dd = j == 2 ? step_ft : 0.0;
    const WindSample plus = MeanWindAt(f, n + dn, e + de, h - dd);
    const WindSample minus = MeanWindAt(f, n - dn, e - de, h + dd);
    for (int i = 0; i < 3; ++i) {
      const double numeric = (Component(plus, i) - Component(minus, i)) / (2.0 * step_ft);
      EXPECT_NEAR(w.gradient_ps[i][j], numeric, tol_ps) << "d W" << i << " / d x" << j << " at n " << n << " e " << e
                                                       << " h " << h;
    }
  }
}

WindField SteadyWind() {
  WindField f;
  f.steady_north_fps = 20.0;
  f.steady_east_fps = -10.0;
  f.steady_down_fps = 1.5;
  return f;
}

WindField DefaultMicroburst() {
  WindField f;
  f.microburst.on = true;
  f.microburst.center_north_ft = 5000.0;
  f.microburst.center_east_ft = -2000.0;
  return f;
}

TEST(MeanWindTest, UniformFieldReturnsTheSteadyWindExactly) {
  const WindField f = SteadyWind();
  ASSERT_TRUE(IsUniform(f));
  for (double h : {-5.0, 0.0, 2.0, 20.0, 750.0, 40000.0}) {
    const WindSample w = MeanWindAt(f, 1234.5, -987.6, h);
    EXPECT_EQ(w.north_fps, f.steady_north_fps);
    EXPECT_EQ(w.east_fps, f.steady_east_fps);
    EXPECT_EQ(w.down_fps, f.steady_down_fps);
    for (const auto& row : w.gradient_ps)
      for (double g : row) EXPECT_EQ(g, 0.0);
  }
}

TEST(MeanWindTest, ShearOrMicroburstMakesTheFieldNonUniform) {
  WindField f = SteadyWind();
  f.shear.model = WindShear::Model::kLog;
  EXPECT_FALSE(IsUniform(f));
  EXPECT_FALSE(IsUniform(DefaultMicroburst()));
}

TEST(WindShearTest, LogProfileAtThreeHeightsMatchesTheFormula) {
  WindField f = SteadyWind();
  f.shear.model = WindShear::Model::kLog;  // Category C z0 0.15 ft, W20
  // Hand value: ln(200/0.15) / ln(20/0.15) = 7.19543 / 4.89285 = 1.4706018026647394.
  const WindSample w200 = MeanWindAt(f, 0.0, 0.0, 200.0);
  EXPECT_NEAR(w200.north_fps, 20.0 * 1.4706018026647394, 1e-12);
  for (double h : {10.0, 50.0, 400.0}) {
    const double factor = std::log(h / 0.15) / std::log(20.0 / 0.15);
    const WindSample w = MeanWindAt(f, 0.0, 0.0, h);
    EXPECT_NEAR(w.north_fps, 20.0 * factor, 1e-12) << h;
    EXPECT_NEAR(w.east_fps, -10.0 * factor, 1e-12) << h;
    EXPECT_EQ(w.down_fps, 1.5) << "the vertical steady wind is not sheared";
    EXPECT_NEAR(w.gradient_ps[0][2], -20.0 / (h * std::log(20.0 / 0.15)), 1e-15) << h;
  }
  const WindSample w20 = MeanWindAt(f, 0.0, 0.0, 20.0);
  EXPECT_EQ(w20.north_fps, 20.0) << "the steady wind is the wind at the reference height";
}

TEST(WindShearTest, OtherPhaseRoughnessGivesItsOwnProfile) {
  WindField f = SteadyWind();
  f.shear.model = WindShear::Model::kLog;
  f.shear.z0_ft = t::kShearZ0OtherFt;
  const WindSample w = MeanWindAt(f, 0.0, 0.0, 100.0);
  EXPECT_NEAR(w.north_fps, 20.0 * std::log(100.0 / 2.0) / std::log(20.0 / 2.0), 1e-12);
}

TEST(WindShearTest, PowerLawAtThreeHeightsMatchesTheFormula) {
  WindField f = SteadyWind();
  f.shear.model = WindShear::Model::kPowerLaw;  // n = 1/7
  // Hand value: (200/20)^(1/7) = 1.3894954943731377.
  EXPECT_NEAR(MeanWindAt(f, 0.0, 0.0, 200.0).north_fps, 20.0 * 1.3894954943731377, 1e-12);
  for (double h : {5.0, 80.0, 900.0}) {
    const double factor = std::pow(h / 20.0, 1.0 / 7.0);
    const WindSample w = MeanWindAt(f, 0.0, 0.0, h);
    EXPECT_NEAR(w.north_fps, 20.0 * factor, 1e-12) << h;
    EXPECT_NEAR(w.east_fps, -10.0 * factor, 1e-12) << h;
    EXPECT_NEAR(w.gradient_ps[1][2], 10.0 * factor / (7.0 * h), 1e-15) << h;
  }
}

TEST(WindShearTest, ProfileHoldsOutsideItsLimits) {
  for (auto model : {WindShear::Model::kLog, WindShear::Model::kPowerLaw}) {
    WindField f = SteadyWind();
    f.shear.model = model;
    const WindSample low = MeanWindAt(f, 0.0, 0.0, t::kShearMinHeightFt);
    const WindSample high = MeanWindAt(f, 0.0, 0.0, t::kShearMaxHeightFt);
    for (double h : {-10.0, 0.0, 1.0}) {
      const WindSample w = MeanWindAt(f, 0.0, 0.0, h);
      EXPECT_EQ(w.north_fps, low.north_fps);
      EXPECT_EQ(w.gradient_ps[0][2], 0.0);
    }
    for (double h : {1001.0, 5000.0}) {
      const WindSample w = MeanWindAt(f, 0.0, 0.0, h);
      EXPECT_EQ(w.north_fps, high.north_fps);
      EXPECT_EQ(w.gradient_ps[0][2], 0.0);
    }
  }
}

TEST(WindShearTest, GradientMatchesCentralDifferences) {
  for (auto model : {WindShear::Model::kLog, WindShear::Model::kPowerLaw}) {
    WindField f = SteadyWind();
    f.shear.model = model;
    for (double h : {5.0, 20.0, 150.0, 700.0}) ExpectGradientMatchesCentralDifferences(f, 100.0, 200.0, h, 1e-4, 1e-9);
  }
}

TEST(MicroburstTest, RadialPeakConstantIsTheRootOfItsEquation) {
  // d/dx[(1 - e^-x^2)/x] = 0  <=>  e^(x^2) = 1 + 2 x^2.
  const double s = t::kMicroburstRadialPeak * t::kMicroburstRadialPeak;
  EXPECT_NEAR(std::exp(s), 1.0 + 2.0 * s, 1e-14);
}

TEST(MicroburstTest, MaximumOutflowIsTheRequestedSpeedAtItsRadiusAndAltitude) {
  const WindField f = DefaultMicroburst();
  const Microburst& m = f.microburst;
  const double r_peak_ft = t::kMicroburstRadialPeak * m.radius_ft;  // 3362.7 ft
  const auto speed_kt = [&](double r, double h) {
    // Due east of the centre: the outflow is all east.
    const WindSample w = MeanWindAt(f, m.center_north_ft, m.center_east_ft + r, h);
    EXPECT_NEAR(w.north_fps, 0.0, 1e-12);
    return units::FpsToKt(w.east_fps);
  };
  EXPECT_NEAR(speed_kt(r_peak_ft, m.altitude_of_max_ft), 30.0, 1e-12);
  // It is the maximum: lower a little way off in radius and in height.
  for (double dr : {-100.0, 100.0}) EXPECT_LT(speed_kt(r_peak_ft + dr, m.altitude_of_max_ft), 30.0);
  for (double dh : {-20.0, 20.0}) EXPECT_LT(speed_kt(r_peak_ft, m.altitude_of_max_ft + dh), 30.0);
  // Outflow points away from the centre on every side.
  const WindSample west = MeanWindAt(f, m.center_north_ft, m.center_east_ft - r_peak_ft, m.altitude_of_max_ft);
  EXPECT_NEAR(units::FpsToKt(west.east_fps), -30.0, 1e-12);
  const WindSample north = MeanWindAt(f, m.center_north_ft + r_peak_ft, m.center_east_ft, m.altitude_of_max_ft);
  EXPECT_NEAR(units::FpsToKt(north.north_fps), 30.0, 1e-12);
}

TEST(MicroburstTest, NoOutflowAtTheCentre) {
  const WindField f = DefaultMicroburst();
  for (double h : {50.0, 250.0, 1500.0}) {
    const WindSample w = MeanWindAt(f, f.microburst.center_north_ft, f.microburst.center_east_ft, h);
    EXPECT_EQ(w.north_fps, 0.0);
    EXPECT_EQ(w.east_fps, 0.0);
    EXPECT_GT(w.down_fps, 0.0) << "downflow at the centre";
  }
}

TEST(MicroburstTest, DownflowAtTheCentreMatchesTheHandComputedFormula) {
  // Hand computation for R 3000 ft, 30 kt at 250 ft. Reference shape z* 656.168, eps 98.425 ft has
  // z_m = eps z* ln(z*/eps)/(z* - eps) = 219.676 ft; scale 250/219.676 gives z* 746.746, eps 112.012.
  // lambda = 2 u_max / (R g(1.12091) H(250)) = 2 (50.6343) / (3000 * 0.638173 * 0.608243) = 0.0869745 /s.
  // w(0, 500) = -lambda [eps (e^-500/eps - 1) - z* (e^-500/z* - 1)] = -22.0692860 ft/s (up), so
  // 22.0692860 ft/s down.
  const WindField f = DefaultMicroburst();
  const MicroburstShape sh = MicroburstShapeOf(f.microburst);
  EXPECT_NEAR(sh.zstar_ft, 746.7459506794899, 1e-9);
  EXPECT_NEAR(sh.epsilon_ft, 112.01189260192346, 1e-9);
  EXPECT_NEAR(sh.lambda_ps, 0.08697451917305216, 1e-14);
  const WindSample w500 = MeanWindAt(f, f.microburst.center_north_ft, f.microburst.center_east_ft, 500.0);
  EXPECT_NEAR(w500.down_fps, 22.069286037303996, 1e-9);
  const WindSample w250 = MeanWindAt(f, f.microburst.center_north_ft, f.microburst.center_east_ft, 250.0);
  EXPECT_NEAR(w250.down_fps, 9.781622201260486, 1e-9);
  // Far aloft the downflow tends to lambda (z* - eps) = 55.2057 ft/s, so u_max / w_max = 0.9172:
  // the paper's relation among the velocity ratio, the radius, the depth and the height of outflow.
  const WindSample high = MeanWindAt(f, f.microburst.center_north_ft, f.microburst.center_east_ft, 20000.0);
  EXPECT_NEAR(high.down_fps, sh.lambda_ps * (sh.zstar_ft - sh.epsilon_ft), 1e-9);
  EXPECT_NEAR(high.down_fps, 55.205689504056494, 1e-9);
}

TEST(MicroburstTest, NoWindAtTheGround) {
  const WindField f = DefaultMicroburst();
  for (double r : {0.0, 1000.0, 3500.0}) {
    const WindSample w = MeanWindAt(f, f.microburst.center_north_ft + r, f.microburst.center_east_ft, 0.0);
    EXPECT_EQ(w.north_fps, 0.0);
    EXPECT_EQ(w.east_fps, 0.0);
    EXPECT_EQ(w.down_fps, 0.0);
  }
}

TEST(MicroburstTest, FieldIsDivergenceFree) {
  // The model satisfies continuity (1/r) d(r u)/dr + dw/dz = 0 everywhere above the ground.
  const WindField f = DefaultMicroburst();
  const double n0 = f.microburst.center_north_ft, e0 = f.microburst.center_east_ft;
  for (double dn : {0.0, 0.01, 800.0, -3300.0, 9000.0})
    for (double de : {0.0, 1500.0, -4000.0})
      for (double h : {10.0, 250.0, 1200.0}) {
        const WindSample w = MeanWindAt(f, n0 + dn, e0 + de, h);
        const double div = w.gradient_ps[0][0] + w.gradient_ps[1][1] + w.gradient_ps[2][2];
        const double scale = std::abs(w.gradient_ps[0][0]) + std::abs(w.gradient_ps[1][1]) + std::abs(w.gradient_ps[2][2]);
        EXPECT_NEAR(div, 0.0, 1e-14 + 1e-12 * scale) << dn << " " << de << " " << h;
        // And by central differences, independently of the analytic gradient.
        const double step = 0.01;
        const double num = (MeanWindAt(f, n0 + dn + step, e0 + de, h).north_fps -
                            MeanWindAt(f, n0 + dn - step, e0 + de, h).north_fps) / (2 * step) +
                           (MeanWindAt(f, n0 + dn, e0 + de + step, h).east_fps -
                            MeanWindAt(f, n0 + dn, e0 + de - step, h).east_fps) / (2 * step) +
                           (MeanWindAt(f, n0 + dn, e0 + de, h - step).down_fps -
                            MeanWindAt(f, n0 + dn, e0 + de, h + step).down_fps) / (2 * step);
        EXPECT_NEAR(num, 0.0, 1e-8) << dn << " " << de << " " << h;
      }
}

TEST(MicroburstTest, GradientMatchesCentralDifferences) {
  WindField f = DefaultMicroburst();
  f.shear.model = WindShear::Model::kLog;  // shear and microburst together
  f.steady_north_fps = -15.0;
  f.steady_east_fps = 8.0;
  const double n0 = f.microburst.center_north_ft, e0 = f.microburst.center_east_ft;
  // On the axis, inside the series branch (s < 1e-4, r < 30 ft), and across the field.
  ExpectGradientMatchesCentralDifferences(f, n0, e0, 300.0, 1e-3, 1e-9);
  ExpectGradientMatchesCentralDifferences(f, n0 + 12.0, e0 - 7.0, 300.0, 1e-3, 1e-9);
  for (double dn : {-2500.0, 600.0, 3400.0, 8000.0})
    for (double de : {-3000.0, 0.0, 1700.0})
      for (double h : {15.0, 250.0, 900.0}) ExpectGradientMatchesCentralDifferences(f, n0 + dn, e0 + de, h, 1e-3, 1e-9);
}

TEST(MicroburstTest, ShapeOfTheDefaultsPutsTheOutflowPeakAtItsAltitude) {
  const Microburst m;  // defaults from tables/environment/wind.yaml
  const MicroburstShape sh = MicroburstShapeOf(m);
  // dH/dz = -e^-z/z*/z* + e^-z/eps/eps vanishes at the altitude of maximum outflow.
  const double z = m.altitude_of_max_ft;
  EXPECT_NEAR(-std::exp(-z / sh.zstar_ft) / sh.zstar_ft + std::exp(-z / sh.epsilon_ft) / sh.epsilon_ft, 0.0, 1e-15);
  EXPECT_NEAR(sh.zstar_ft / sh.epsilon_ft, t::kMicroburstZstarReferenceFt / t::kMicroburstEpsilonReferenceFt, 1e-12);
}

}  // namespace
}  // namespace b720::environment
