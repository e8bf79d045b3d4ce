// SPDX-License-Identifier: MIT
// SensorOutputs must give exactly (bit for bit) the values Derivatives reports for the same
// fields: a run's autopilot, envelope monitor and touchdown detector read SensorOutputs every
// step and the CSV reads Derivatives, and the two must never disagree.

#include <cstring>

#include <gtest/gtest.h>

#include "b720/model/aircraft_model.h"
#include "b720/run/envelope.h"
#include "b720/analysis/trim.h"
#include "../../common/reference_conditions.h"

namespace {

using namespace b720::eom;

bool Same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSensorFieldsMatch(const StateVector& x, const Controls& u, const Environment& env, const ModelOptions& opt = {}) {
  StateVector d;
  Outputs full{};
  Derivatives(x, u, env, opt, &d, &full);
  Outputs sensed{};
  SensorOutputs(x, u, env, opt, &sensed);
  const struct {
    const char* name;
    double Outputs::*field;
  } fields[] = {{"qbar_psf", &Outputs::qbar_psf}, {"mach", &Outputs::mach}, {"ve_kt", &Outputs::ve_kt},
                {"density", &Outputs::density_slugpft3}, {"sound_speed", &Outputs::sound_speed_fps}, {"u", &Outputs::u_fps},
                {"v", &Outputs::v_fps}, {"w", &Outputs::w_fps}, {"h_dot", &Outputs::h_dot_fps}, {"h_gear", &Outputs::h_gear_ft}, {"h_dot_gear", &Outputs::h_dot_gear_fps},
                {"k_ground", &Outputs::k_ground}, {"elevator", &Outputs::elevator_deg}, {"aileron", &Outputs::aileron_deg},
                {"aileron_outboard", &Outputs::aileron_outboard_deg}, {"rudder", &Outputs::rudder_deg},
                {"spoiler_left", &Outputs::spoiler_left_deg}, {"spoiler_right", &Outputs::spoiler_right_deg},
                {"airbrake_inboard", &Outputs::airbrake_inboard_deg}, {"airbrake_outboard", &Outputs::airbrake_outboard_deg},
                {"airspeed", &Outputs::airspeed_fps}, {"wind_north", &Outputs::wind_north_fps}, {"wind_east", &Outputs::wind_east_fps},
                {"wind_down", &Outputs::wind_down_fps}};
  for (const auto& f : fields) EXPECT_TRUE(Same(full.*f.field, sensed.*f.field)) << f.name << ": " << full.*f.field << " vs " << sensed.*f.field;
}

struct Case {
  StateVector x;
  Controls u;
};

Case Cockpit(const b720::sim::TrimRequest& r) {
  Case c;
  b720::sim::ToCockpitControls(b720::sim::Trim(r), &c.x, &c.u);
  return c;
}

TEST(SensorOutputsTest, MatchesDerivativesBitForBit) {
  Environment env{};
  env.wind.steady_north_fps = -12.0;
  env.wind.steady_east_fps = 7.0;
  env.runway_elevation_ft = 400.0;
  for (const auto& r : {b720::testing::CruiseTrim(), b720::testing::ApproachTrim()}) {
    const auto t = b720::sim::Trim(r);
    ExpectSensorFieldsMatch(t.x, t.u, env);  // direct surfaces
    Case c = Cockpit(r);
    ExpectSensorFieldsMatch(c.x, c.u, env);
    // Off the trim point: rates, bank, sideslip, a deflected wheel and speed brakes.
    c.x[kPRadps] = 0.05;
    c.x[kQRadps] = -0.02;
    c.x[kRRadps] = 0.03;
    c.x[kPhiRad] = 0.3;
    c.x[kBetaRad] = 0.02;
    c.x[kAirbrakeDeg] = 20.0;
    c.x[kServoAileronDeg] = 4.0;
    c.u.wheel_deg = 35.0;
    ExpectSensorFieldsMatch(c.x, c.u, env);
  }
}

TEST(SensorOutputsTest, MatchesDerivativesInShearMicroburstTurbulenceBankAndOffsetCg) {
  Environment env{};
  env.wind.steady_north_fps = -20.0;
  env.wind.shear.model = b720::environment::WindShear::Model::kLog;
  env.wind.microburst.on = true;
  env.wind.microburst.center_north_ft = 3000.0;
  env.runway_elevation_ft = 200.0;
  env.disturbance = AirDisturbance{true, 3.0, -2.0, 4.5, 0.01, -0.004, 0.006};
  ModelOptions opt;
  opt.mass = b720::aircraft::MakeMassProperties(160000.0, 0.3);
  Case c = Cockpit(b720::testing::ApproachTrim());
  c.x[kAltitudeFt] = 230.0;  // low: the gear check, ground effect and the lower wheel all active
  c.x[kPhiRad] = 0.15;
  c.x[kPRadps] = 0.04;
  c.x[kBetaRad] = -0.03;
  ExpectSensorFieldsMatch(c.x, c.u, env, opt);
  c.x[kPhiRad] = -0.2;
  ExpectSensorFieldsMatch(c.x, c.u, env, opt);
}

TEST(EnvelopeTest, ChecksTheSurfacePositionsInEffect) {
  // In cockpit mode the direct-surface fields of Controls are unused (zero); the monitor must
  // read the surfaces the model flies, or a cockpit run could never leave the envelope.
  Case c = Cockpit(b720::testing::CruiseTrim());
  Outputs y{};
  SensorOutputs(c.x, c.u, Environment{}, ModelOptions{}, &y);
  b720::sim::EnvelopeMonitor trimmed;
  EXPECT_FALSE(trimmed.Check(0.0, c.x, y));
  c.x[kElevatorDeg] = 12.0;  // inside the elevator's travel, outside the data's +-10 deg
  SensorOutputs(c.x, c.u, Environment{}, ModelOptions{}, &y);
  ASSERT_EQ(c.u.elevator_deg, 0.0);
  b720::sim::EnvelopeMonitor deflected;
  ASSERT_TRUE(deflected.Check(0.0, c.x, y));
  EXPECT_EQ(deflected.events().front().variable, "elevator_deg");
  EXPECT_EQ(deflected.events().front().value, 12.0);
}

}  // namespace

