// SPDX-License-Identifier: MIT
// Issue 27: SensorOutputs keeps the state part of its kinematics for the next Derivatives at the
// same state (a run's next RK4 stage 1). Whatever changed in between (the step's turbulence, the
// temperature, the wind field, the runway, the cg, the state itself), Derivatives must give the
// bits it gives with no SensorOutputs before it.

#include <cstring>
#include <functional>

#include <gtest/gtest.h>

#include "b720/analysis/trim.h"
#include "b720/atmosphere/air_data.h"
#include "b720/model/aircraft_model.h"
#include "../../common/reference_conditions.h"

namespace {

using namespace b720::eom;

bool SameBits(const StateVector& a, const StateVector& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0; }

struct Case {
  StateVector x;
  Controls u;
  Environment env;
  ModelOptions opt;
};

Case Approach() {
  Case c;
  b720::sim::ToCockpitControls(b720::sim::Trim(b720::testing::ApproachTrim()), &c.x, &c.u);
  c.env.wind.steady_north_fps = -20.0;
  c.env.wind.steady_east_fps = 9.0;
  c.env.wind.shear.model = b720::environment::WindShear::Model::kLog;
  return c;
}

// Derivatives at `after` with nothing kept (SensorOutputs last ran at another state), against
// Derivatives at `after` right after SensorOutputs at `before`.
void ExpectSameAfterSensing(const Case& before, const Case& after, const char* what) {
  Outputs y{};
  StateVector fresh, kept;
  Outputs y_fresh{}, y_kept{};
  StateVector elsewhere = after.x;
  elsewhere[kAltitudeFt] += 1.0;
  SensorOutputs(elsewhere, after.u, after.env, after.opt, &y);
  Derivatives(after.x, after.u, after.env, after.opt, &fresh, &y_fresh);
  SensorOutputs(before.x, before.u, before.env, before.opt, &y);
  Derivatives(after.x, after.u, after.env, after.opt, &kept, &y_kept);
  EXPECT_TRUE(SameBits(fresh, kept)) << what;
  EXPECT_EQ(std::memcmp(&y_fresh.qbar_psf, &y_kept.qbar_psf, sizeof(double)), 0) << what;
  EXPECT_EQ(std::memcmp(&y_fresh.h_gear_ft, &y_kept.h_gear_ft, sizeof(double)), 0) << what;
  EXPECT_EQ(std::memcmp(&y_fresh.wind_north_fps, &y_kept.wind_north_fps, sizeof(double)), 0) << what;
}

TEST(KinematicsMemoTest, DerivativesAfterSensingGiveTheSameBits) {
  const Case base = Approach();
  const std::pair<const char*, std::function<void(Case&)>> changes[] = {
      {"nothing", [](Case&) {}},
      {"turbulence drawn", [](Case& c) { c.env.disturbance = AirDisturbance{true, 3.0, -2.0, 4.0, 0.01, -0.02, 0.005}; }},
      {"temperature", [](Case& c) { c.env.delta_t_degR = 18.0; }},
      {"steady wind", [](Case& c) { c.env.wind.steady_east_fps = -9.0; }},
      {"shear roughness", [](Case& c) { c.env.wind.shear.z0_ft = 2.0; }},
      {"microburst", [](Case& c) { c.env.wind.microburst.on = true; }},
      {"runway elevation", [](Case& c) { c.env.runway_elevation_ft = 600.0; }},
      {"cg", [](Case& c) { c.opt.mass.cg_aft_of_reference_ft = 1.5; }},
      {"heading", [](Case& c) { c.x[kPsiRad] += 0.3; }},
      {"pitch rate", [](Case& c) { c.x[kQRadps] = 0.02; }},
  };
  for (const auto& [what, change] : changes) {
    Case after = base;
    change(after);
    ExpectSameAfterSensing(base, after, what);
    // And sensed in turbulence, derived in calm air at the same state.
    Case before = after;
    before.env.disturbance = AirDisturbance{true, -1.0, 1.0, -2.0, 0.0, 0.01, 0.0};
    ExpectSameAfterSensing(before, after, what);
  }
}

// The crew's ground velocity takes the sensing's rotation only when it was of this state and
// these body velocities: it must be BodyToNed's bits then, and refused otherwise.
TEST(KinematicsMemoTest, KeptAirVelocityIsTheRotationOfThisState) {
  const Case c = Approach();
  Outputs y{};
  SensorOutputs(c.x, c.u, c.env, c.opt, &y);
  Vec3 kept{};
  ASSERT_TRUE(KeptAirVelocityNed(c.x, y, &kept));
  const Vec3 fresh = BodyToNed(c.x[kPhiRad], c.x[kThetaRad], c.x[kPsiRad], Vec3{y.u_fps, y.v_fps, y.w_fps});
  EXPECT_EQ(std::memcmp(&kept, &fresh, sizeof(Vec3)), 0);
  for (std::size_t angle : {kPhiRad, kThetaRad, kPsiRad}) {
    StateVector turned = c.x;
    turned[angle] += 1e-9;
    EXPECT_FALSE(KeptAirVelocityNed(turned, y, &kept)) << angle;  // another attitude
  }
  // The rest of the state plays no part in the rotation: kept, and still BodyToNed's bits.
  StateVector higher = c.x;
  higher[kAltitudeFt] += 10.0;
  higher[kQRadps] = 0.02;
  ASSERT_TRUE(KeptAirVelocityNed(higher, y, &kept));
  EXPECT_EQ(std::memcmp(&kept, &fresh, sizeof(Vec3)), 0);
  Outputs other = y;
  other.v_fps += 1.0;
  EXPECT_FALSE(KeptAirVelocityNed(c.x, other, &kept));  // another sensing's velocities
}

// The memo's turbulent stage 1 keeps the pressure at its altitude and redoes the rest: every
// field must be the fresh air data's, below and above the tropopause, hot or cold, slow or fast.
TEST(KinematicsMemoTest, AirDataAtAKeptPressureIsTheFreshAirData) {
  for (double h_ft : {-500.0, 0.0, 1500.3, 20000.0, 36089.0, 40000.0}) {
    for (double dt_degR : {-20.0, 0.0, 18.0}) {
      for (double v_fps : {120.0, 236.7, 700.0}) {
        const b720::atmosphere::AirData fresh = b720::atmosphere::ComputeAirData(h_ft, dt_degR, v_fps);
        // The pressure as the memo holds it: worked out at another speed and temperature.
        const double kept_psf = b720::atmosphere::ComputeAirData(h_ft, 0.0, 300.0).pressure_psf;
        const b720::atmosphere::AirData kept = b720::atmosphere::ComputeAirDataAtPressure(h_ft, dt_degR, v_fps, kept_psf);
        EXPECT_EQ(std::memcmp(&fresh, &kept, sizeof fresh), 0) << h_ft << " ft, " << dt_degR << " degR, " << v_fps << " ft/s";
      }
    }
  }
}

}  // namespace
