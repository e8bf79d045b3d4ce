// SPDX-License-Identifier: MIT
// Manual flight controls: the free-floating elevator settles at K_e/(1+K_e) of its tab
// command (report Tables 16/19), the linkages reach the surfaces with the report's signs,
// the outboard aileron and airbrake cam follow the flaps, and the control forces respond.

#include "b720/fcs/flight_controls.h"

#include <cmath>

#include <gtest/gtest.h>

#include "b720/model/aircraft_model.h"
#include "b720/model/integrator.h"
#include "b720/analysis/trim.h"
#include "b720/tables/controls/aileron_constants.h"
#include "b720/tables/controls/elevator_constants.h"
#include "b720/core/units.h"
#include "../../common/reference_conditions.h"

namespace {

using namespace b720::eom;
using namespace b720::fcs;
namespace tc = b720::tables::controls;

TEST(FlightControlsTest, ElevatorFloatsToTheSpringTabEquilibrium) {
  // No air-load dependence at alpha = 0: d_e = K_e/(1+K_e) x tab command = .625 x 5.69 x column.
  StateVector x{};
  x[kTrueAirspeedFps] = 300.0;
  x[kAltitudeFt] = 5000.0;
  Controls u;
  u.cockpit = true;
  u.column_in = 1.0;
  const FlightCondition fc{100.0, 170.0, 0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 2000; ++k) {  // 4 s of the hinge equation alone, semi-implicit Euler
    StateVector d{};
    SurfaceDerivatives(x, u, fc, 0.0, &d);
    x[kElevatorRateDegps] += 0.002 * d[kElevatorRateDegps];
    x[kElevatorDeg] += 0.002 * x[kElevatorRateDegps];
  }
  const double ratio = tc::kElevatorAeroGain / (1.0 + tc::kElevatorAeroGain);
  EXPECT_NEAR(x[kElevatorDeg], ratio * tc::kElevTabPerColumnDegPerIn, 0.01);
  EXPECT_NEAR(ratio, tc::kElevatorPerTabDegPerDeg, 0.0005);  // the report's .625
}

TEST(FlightControlsTest, CockpitTrimHoldsTheDirectTrim) {
  const b720::sim::TrimRequest r = b720::testing::ApproachTrim();
  const auto t = b720::sim::Trim(r);
  ASSERT_TRUE(t.converged);
  StateVector x = t.x;
  Controls u = t.u;
  const FlightCondition fc{t.y.qbar_psf, t.y.ve_kt, b720::units::RadToDeg(x[kAlphaRad]), 0.0, 0.0, 0.0};
  CockpitFromSurfaces(fc, &x, &u);
  StateVector d;
  Outputs y;
  Derivatives(x, u, r.env, ModelOptions{}, &d, &y);
  EXPECT_LT(std::fabs(d[kElevatorRateDegps]), 1e-9);
  EXPECT_LT(std::fabs(d[kQRadps]), 1e-9);
  EXPECT_NEAR(y.elevator_deg, t.u.elevator_deg, 1e-12);
  // The outboard aileron is slaved at 1.33 with flaps 50; the cam has the outboard airbrakes at 7 deg.
  u.wheel_deg = 30.0;
  Derivatives(x, u, r.env, ModelOptions{}, &d, &y);
  EXPECT_GT(d[kAileronRateDegps], 0.0);  // right wheel drives the aileron right-roll
  EXPECT_GT(y.wheel_force_lbf, 0.0);
  EXPECT_NEAR(y.airbrake_outboard_deg, 7.0, 1e-9);
  // Friction opposes motion, inertia follows acceleration, cable stretch adds .187 deg per lb.
  Controls moving = u;
  moving.wheel_rate_degps = 10.0;
  moving.wheel_accel_degps2 = 100.0;
  Outputs ym;
  Derivatives(x, moving, r.env, ModelOptions{}, &d, &ym);
  EXPECT_NEAR(ym.wheel_force_lbf - y.wheel_force_lbf, tc::kWheelFrictionLbf + tc::kWheelInertiaLbfS2PerDeg * 100.0, 1e-9);
  EXPECT_NEAR(ym.wheel_corrected_deg, 30.0 + 0.187 * ym.wheel_force_lbf, 1e-12);
  u.column_in = 1.0;  // forward column: nose-down elevator, push force
  Derivatives(x, u, r.env, ModelOptions{}, &d, &y);
  EXPECT_GT(d[kElevatorRateDegps], 0.0);
  EXPECT_GT(y.stick_force_lbf, 0.0);
  u.pedal_in = 1.0;
  Derivatives(x, u, r.env, ModelOptions{}, &d, &y);
  EXPECT_GT(d[kRudderDeg], 0.0);
  EXPECT_GT(y.pedal_force_lbf, 0.0);
}

TEST(FlightControlsTest, WheelSpoilersFollowTheQuadrantAndSpeedBrakes) {
  StateVector x{};
  Controls u;
  u.cockpit = true;
  u.wheel_deg = 60.0;
  const Surfaces s = SurfacePositions(x, u, 150.0);
  EXPECT_GT(s.spoiler_right_deg, 0.0);
  EXPECT_EQ(s.spoiler_left_deg, 0.0);
  x[kAirbrakeDeg] = 30.0;
  const Surfaces b = SurfacePositions(x, u, 150.0);
  EXPECT_GT(b.spoiler_right_deg, 30.0);
  EXPECT_LT(b.spoiler_left_deg, 30.0);
  // Above 200 KEAS the hydraulics cannot hold full deflection (Figure 47 estimate).
  x[kAirbrakeDeg] = 60.0;
  const Surfaces fast = SurfacePositions(x, u, 300.0);
  EXPECT_LT(fast.spoiler_right_deg, 60.0);
}

}  // namespace
