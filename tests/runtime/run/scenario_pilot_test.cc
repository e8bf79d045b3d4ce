// SPDX-License-Identifier: MIT
// The scenario pilot on synthetic state sequences (no trim, no integration): the decision height
// crossed going down (continue, or go around), the decrab below its height and its hand-back for
// a go-around, the engine-out rudder, the planned descent's refusal and its level-off, the speeds
// flown at the run's weight, and the hand-over to the rollout crew.

#include "b720/run/scenario_pilot.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "b720/core/units.h"
#include "b720/run/crew_state.h"
#include "b720/run/pilot_aid.h"
#include "b720/scenario/scenario.h"
#include "b720/tables/autopilot/pilot_aid_constants.h"

namespace {

using namespace b720;
using namespace b720::sim;
namespace ta = b720::tables::autopilot;

/// One synthetic step: main-gear height, sideslip and the ILS deviations; everything else zero.
struct Step {
  double h_gear_ft;
  double beta_deg = 0.0;
  double loc_dots = 0.0, gs_dots = 0.0;
  double h_radio_ft = NAN;  ///< the radio altimeter's reading, when it is not the gear height (NaN: it is)
};

/// Flies the pilot through `steps` (0.01 s apart from t0), the autopilot engaged on all channels.
struct Bench {
  explicit Bench(const Scenario& s) : sc(s), crew(sc), pilot(sc) {}
  void Fly(double t, const Step& st) {
    eom::StateVector x{};
    x[eom::kBetaRad] = units::DegToRad(st.beta_deg);
    eom::Outputs y{};
    y.h_gear_ft = st.h_gear_ft;
    ils::IlsSignals il{};
    il.loc_dots = st.loc_dots;
    il.gs_dots = st.gs_dots;
    autopilot::Sensors s{};
    s.t_s = t;
    s.ils = il;
    s.h_radio_ft = std::isnan(st.h_radio_ft) ? st.h_gear_ft : st.h_radio_ft;  // an exact radio altimeter unless the step says
    pilot.Fly(t, 0.01, x, y, il, s, eom::Vec3{}, &crew);
  }
  bool Logged(const std::string& prefix) const {
    for (const auto& e : crew.log) {
      if (e.what.rfind(prefix, 0) == 0) return true;
    }
    return false;
  }
  const Scenario sc;  // a copy: a Bench is often built from a temporary scenario
  CrewState crew;
  ScenarioPilot pilot;
};

Scenario Cockpit() {
  Scenario sc;
  sc.u0.cockpit = true;
  return sc;
}

TEST(ScenarioPilotTest, DecisionHeightOffTheBeamsIsAGoAround) {
  Scenario sc = Cockpit();
  sc.pilot.decision_height = {true, 200.0, 0.5, 0.5};
  Bench b(sc);
  const autopilot::Sensors s{};
  b.crew.ap.Engage(true, true, true, s);
  b.Fly(0.0, {260.0});
  b.Fly(0.01, {230.0});
  EXPECT_FALSE(b.pilot.decided());
  b.Fly(0.02, {199.0});  // crossed going down: the autopilot tracks neither beam
  EXPECT_TRUE(b.pilot.decided());
  ASSERT_GE(b.crew.log.size(), 2u);
  EXPECT_EQ(b.crew.log[0].what,
            "pilot: decision height 200 ft: localizer 0.00 dot, glide slope 0.00 dot, the autopilot is not tracking both beams; go-around");
  EXPECT_EQ(b.crew.ap.pitch_mode(), autopilot::PitchMode::kGoAround);
  EXPECT_EQ(b.crew.throttle_target, ta::kGoAroundThrottle);
  EXPECT_TRUE(b.Logged("pilot: go-around thrust"));
  const std::size_t n = b.crew.log.size();
  b.Fly(0.03, {260.0});
  b.Fly(0.04, {150.0});  // decided once
  EXPECT_EQ(b.crew.log.size(), n);
}

TEST(ScenarioPilotTest, TheDecisionHeightIsTheRadioAltimetersReading) {
  // A radio altimeter reading 10 ft high: the pilot decides at 190 ft of true gear height, on the
  // dial's 200 ft, and reads the deviations the receiver gives (s.ils), not the true ones.
  Scenario sc = Cockpit();
  sc.pilot.decision_height = {true, 200.0, 0.5, 0.5};
  Bench b(sc);
  b.Fly(0.0, {215.0, 0.0, 0.0, 0.0, 225.0});
  b.Fly(0.01, {195.0, 0.0, 0.0, 0.0, 205.0});  // the gear below 200 ft, the dial not yet
  EXPECT_FALSE(b.pilot.decided());
  b.Fly(0.02, {189.0, 0.0, 0.3, 0.0, 199.0});
  EXPECT_TRUE(b.pilot.decided());
  ASSERT_FALSE(b.crew.log.empty());
  EXPECT_EQ(b.crew.log[0].what.rfind("pilot: decision height 200 ft: localizer 0.30 dot", 0), 0u) << b.crew.log[0].what;
}

TEST(ScenarioPilotTest, ARunStartingBelowTheDecisionHeightHasNotCrossedIt) {
  Scenario sc = Cockpit();
  sc.pilot.decision_height = {true, 200.0, 0.5, 0.5};
  Bench b(sc);
  b.Fly(0.0, {150.0});
  b.Fly(0.01, {140.0});
  EXPECT_FALSE(b.pilot.decided());
  EXPECT_TRUE(b.crew.log.empty());
}

TEST(ScenarioPilotTest, DecrabBelowItsHeightTakesRollAndYawAndSteersWithWheelAndPedals) {
  Scenario sc = Cockpit();
  sc.pilot.decrab = {true, 20.0};
  sc.runway.heading_deg = 0.0;
  Bench b(sc);
  const autopilot::Sensors s{};
  b.crew.ap.Engage(true, true, true, s);
  b.crew.base.pedal_in = 0.4;  // held from before (an engine-out pedal stays in)
  b.crew.base.servo_aileron_cmd_deg = 3.0;
  b.Fly(0.0, {25.0});
  EXPECT_FALSE(b.pilot.decrabbing());
  b.Fly(0.01, {19.5});
  EXPECT_TRUE(b.pilot.decrabbing());
  EXPECT_TRUE(b.crew.ap.pitch_engaged());
  EXPECT_FALSE(b.crew.ap.roll_engaged());
  EXPECT_FALSE(b.crew.ap.yaw_engaged());
  EXPECT_EQ(b.crew.base.servo_aileron_cmd_deg, 0.0);
  EXPECT_TRUE(b.Logged("pilot: decrab at 20 ft: roll and yaw channels off"));
  // Level, on the heading and the track: the decrab's own wheel and pedal are zero.
  const DecrabControls c = Decrab(0.0, 0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(b.crew.base.wheel_deg, c.wheel_deg);
  EXPECT_EQ(b.crew.base.pedal_in, 0.4 + c.pedal_in);

  // A go-around under the decrab: the pilot lets go, gives roll and yaw back, the pedal as it was.
  b.pilot.GoAround(0.02, s, &b.crew);
  EXPECT_FALSE(b.pilot.decrabbing());
  EXPECT_TRUE(b.crew.ap.roll_engaged() && b.crew.ap.yaw_engaged());
  EXPECT_EQ(b.crew.base.wheel_deg, 0.0);
  EXPECT_EQ(b.crew.base.pedal_in, 0.4);
  EXPECT_TRUE(b.Logged("pilot: decrab ended for the go-around"));
  b.Fly(0.03, {30.0});
  b.Fly(0.04, {15.0});  // decrabbed once
  EXPECT_FALSE(b.pilot.decrabbing());
}

TEST(ScenarioPilotTest, EngineOutRudderAfterTheReactionTime) {
  Bench b(Cockpit());
  b.crew.base.pedal_in = 0.1;
  EXPECT_TRUE(b.pilot.EngineFailed(1.0, b.crew.base));
  EXPECT_FALSE(b.pilot.EngineFailed(1.5, b.crew.base));  // already on the rudder
  b.Fly(1.0 + ta::kEngineOutReactionTimeS - 0.01, {1000.0, 2.0});
  EXPECT_EQ(b.crew.base.pedal_in, 0.1);  // still reacting
  b.Fly(1.0 + ta::kEngineOutReactionTimeS, {1000.0, 2.0});
  EXPECT_LT(b.crew.base.pedal_in, 0.1);  // + sideslip: nose-right rudder, pedal negative
}

TEST(ScenarioPilotTest, NoEngineOutRudderInDirectModeOrOnTheGround) {
  Scenario direct;
  ScenarioPilot a(direct);
  EXPECT_FALSE(a.EngineFailed(1.0, direct.u0));
  Scenario off = Cockpit();
  off.pilot.engine_out_rudder = false;
  ScenarioPilot b(off);
  EXPECT_FALSE(b.EngineFailed(1.0, off.u0));
  const Scenario sc = Cockpit();
  CrewState crew(sc);
  ScenarioPilot c(sc);
  c.HandOver(&crew);
  EXPECT_FALSE(c.EngineFailed(1.0, sc.u0));
}

TEST(ScenarioPilotTest, APlannedDescentNeedsThePitchChannelAndLevelsInAltHold) {
  Bench b(Cockpit());
  EventAction a{EventAction::kDescent, 3000.0, 95000.0};
  autopilot::Sensors s{};
  s.t_s = 20.0;
  b.pilot.StartDescent(a, 20000.0, 250000.0, s, &b.crew);
  EXPECT_FALSE(b.pilot.descending());
  ASSERT_EQ(b.crew.log.size(), 1u);
  EXPECT_EQ(b.crew.log[0].what, "pilot: planned descent refused: the pitch channel is not engaged");
  b.crew.ap.Engage(true, true, true, s);
  ASSERT_EQ(b.crew.ap.Select(autopilot::Selector::kManual, true, s), "");  // so that ALT HOLD may be added
  b.pilot.StartDescent(a, 20000.0, 250000.0, s, &b.crew);
  EXPECT_TRUE(b.pilot.descending());
  EXPECT_EQ(b.crew.log.back().what, "pilot: planned descent to 3000 ft at 95000 ft from the threshold");
  // At the end altitude and level: the descent is complete, ALT HOLD selected.
  eom::StateVector x{};
  x[eom::kAltitudeFt] = 3000.0;
  eom::Outputs y{};
  y.h_gear_ft = 3000.0;
  ils::IlsSignals il{};
  il.along_ft = -90000.0;
  b.pilot.Fly(300.0, 0.01, x, y, il, s, eom::Vec3{300.0, 0.0, 0.0}, &b.crew);
  EXPECT_FALSE(b.pilot.descending());
  EXPECT_EQ(b.crew.log.back().what, "pilot: descent complete at 3000 ft, ALT HOLD selected");
  EXPECT_TRUE(b.crew.ap.selection().alt_hold);
}

TEST(ScenarioPilotTest, TheDescentEndsWhenTheAutopilotLeavesPitchAttitudeHold) {
  Bench b(Cockpit());
  autopilot::Sensors s{};
  b.crew.ap.Engage(true, true, true, s);
  b.pilot.StartDescent(EventAction{EventAction::kDescent, 3000.0, 95000.0}, 20000.0, 250000.0, s, &b.crew);
  ASSERT_EQ(b.crew.ap.GoAround(s), "");
  b.Fly(1.0, {20000.0});
  EXPECT_FALSE(b.pilot.descending());
  EXPECT_EQ(b.crew.log.back().what, "pilot: planned descent ended (the autopilot left pitch attitude hold)");
}

TEST(ScenarioPilotTest, SpeedsAreFlownAtTheRunsWeight) {
  Scenario sc;
  sc.options.mass.weight_lbf = 160000.0;
  EXPECT_EQ(SpeedFor(sc, 140.0), 140.0);  // no reference weight: as written
  sc.pilot.speeds_at_weight_lbf = 160000.0;
  EXPECT_EQ(SpeedFor(sc, 140.0), 140.0);
  sc.pilot.speeds_at_weight_lbf = 185000.0;
  EXPECT_DOUBLE_EQ(SpeedFor(sc, 140.0), 140.0 * std::sqrt(160000.0 / 185000.0));
}

TEST(ScenarioPilotTest, TheHandOverEndsTheDescentAndTheDecrab) {
  Scenario sc = Cockpit();
  sc.pilot.decrab = {true, 20.0};
  Bench b(sc);
  autopilot::Sensors s{};
  b.crew.ap.Engage(true, true, true, s);
  b.pilot.StartDescent(EventAction{EventAction::kDescent, 3000.0, 95000.0}, 20000.0, 250000.0, s, &b.crew);
  b.Fly(0.0, {25.0});
  b.Fly(0.01, {10.0});
  ASSERT_TRUE(b.pilot.decrabbing());
  b.crew.base.wheel_deg = 4.0;
  b.pilot.HandOver(&b.crew);
  EXPECT_FALSE(b.pilot.decrabbing());
  EXPECT_FALSE(b.pilot.descending());
  EXPECT_EQ(b.crew.base.wheel_deg, 0.0);
}

}  // namespace
