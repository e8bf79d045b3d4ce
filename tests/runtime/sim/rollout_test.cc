// SPDX-License-Identifier: MIT
// Touchdown and rollout: the run goes on past the first contact when asked, the crew brings
// the aircraft to a stop on the centreline, and the ways a rollout can end say what they are.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "b720/ground/oleo.h"
#include "b720/run/contact.h"
#include "b720/run/crew.h"
#include "b720/run/run_state.h"
#include "b720/run/runner.h"
#include "b720/scenario/scenario.h"
#include "b720/tables/ground/rollout_constants.h"
#include "b720/core/units.h"

namespace {

using namespace b720;
using namespace b720::eom;

sim::Scenario Load(const std::string& yaml) {
  sim::ScenarioError err;
  auto sc = sim::LoadScenarioText(yaml, "rollout.yaml", &err);
  EXPECT_TRUE(sc.has_value()) << err.Format();
  return *sc;
}

// Short final, direct controls held at the trim: 18 ft of gear height on a -1 deg path
// (about 4 ft/s of sink), the runway straight ahead.
std::string ShortFinal(const std::string& stop, const std::string& environment = "", const std::string& heading_deg = "0") {
  return "name: short_final\n"
         "initial: {trim: {altitude_ft: 30, keas: 135, flaps_deg: 50, gear: down, gamma_deg: -1, heading_deg: " + heading_deg +
         "}, north_ft: -500}\n"
         "simulation: {duration_s: 120, rate_hz: 100, output_rate_hz: 10, stop: " + stop + "}\n" + environment;
}

// The pilot's 1 deg of up elevator over 5 s against the ground effect's nose-down moment, which
// since issue 22 (the 747-100's K, from 60 ft) grows all the way down from the trim at 30 ft; held
// hands off, the nose gear touches first.
const std::string kHoldTheNose = "inputs:\n  - {channel: elevator_deg, shape: ramp, start_s: 0, duration_s: 5, amplitude: -1}\n";

TEST(RolloutTest, DefaultStopIsTheFirstContactAsBefore) {
  const sim::RunOutcome o = sim::Simulate(Load(ShortFinal("touchdown", kHoldTheNose)), nullptr);
  EXPECT_EQ(o.status, sim::RunStatus::kTouchdown);
  ASSERT_TRUE(o.touchdown.has_value());
  EXPECT_FALSE(o.rollout.has_value());
  EXPECT_NEAR(o.t_end_s, o.touchdown->t_s, 0.011);
  EXPECT_GT(o.touchdown->sink_rate_fps, 1.0);  // the -1 deg path flattened by ground effect
  EXPECT_LT(o.touchdown->sink_rate_fps, 4.0);
  EXPECT_NEAR(o.touchdown->vertical_load_factor, 1.0, 0.2);  // the strut force starts from zero
  // The landing's load, from flying on the load window with the controls held: the struts take
  // the 2-4 ft/s sink, more than 1 g but no hard landing.
  EXPECT_GT(o.touchdown->peak_vertical_load_factor, 1.05);
  EXPECT_LT(o.touchdown->peak_vertical_load_factor, 1.8);
  EXPECT_FALSE(o.touchdown->nose_gear_first);
  EXPECT_EQ(o.touchdown->t_first_contact_s, o.touchdown->t_s);
  EXPECT_NEAR(o.touchdown->crab_deg, 0.0, 1e-6);
}

TEST(RolloutTest, CalmRolloutStopsOnTheCentreline) {
  double max_nz = 0.0, min_h_gear = 0.0, max_brake = 0.0;
  bool nose_before_main = false, main_touched = false;
  const sim::Scenario sc = Load(ShortFinal("stopped"));
  const sim::RunOutcome o = sim::Simulate(sc, [&](double, const StateVector&, const Controls& u, const Outputs& y, const sim::RowExtras&) {
    max_nz = std::fmax(max_nz, y.n_z);
    min_h_gear = std::fmin(min_h_gear, y.h_gear_ft);
    max_brake = std::fmax(max_brake, u.brake_left);
    // Before the mains' first contact only (a main leg may unload for a moment later on its
    // recoil orifice while the nose is down; that is not a nose-first landing).
    if (y.gear_load_lbf[0] > 0.0 && !y.weight_on_wheels && !main_touched) nose_before_main = true;
    main_touched = main_touched || y.weight_on_wheels;
  });
  ASSERT_EQ(o.status, sim::RunStatus::kStopped) << o.message;
  EXPECT_EQ(o.message, "stopped on the runway");
  ASSERT_TRUE(o.touchdown && o.rollout);
  const sim::Rollout& r = *o.rollout;
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(nose_before_main);
  EXPECT_GT(r.t_nose_gear_s, o.touchdown->t_s);
  EXPECT_LT(r.t_nose_gear_s, o.touchdown->t_s + 10.0);
  EXPECT_EQ(max_brake, tables::ground::kRolloutBrakeFraction);
  // About 130 kt to 3 kt at 0.2 g or so, with idle thrust and speed brakes: 2,500-6,000 ft.
  const double roll_ft = r.stop_distance_past_threshold_ft - o.touchdown->distance_past_threshold_ft;
  EXPECT_GT(roll_ft, 2500.0);
  EXPECT_LT(roll_ft, 6000.0);
  EXPECT_LT(std::fabs(r.stop_lateral_offset_ft), 1.0);
  EXPECT_LT(o.touchdown->peak_vertical_load_factor, 1.6);
  EXPECT_GT(o.touchdown->peak_vertical_load_factor, 1.05);
  EXPECT_LT(max_nz, 2.0);
  // The legs carry the aircraft: the main-gear point never goes deeper than the oleo's stroke
  // plus the tyres' static deflection (the static compression is 1.67-1.71 ft at 175,000-185,000 lb).
  EXPECT_GT(min_h_gear, -(ground::kMainOleo.stroke_ft + 0.25));
  EXPECT_LT(units::FpsToKt(o.y_end.ground_speed_fps), tables::ground::kRolloutStopGroundSpeedKt);
  EXPECT_NEAR(o.x_end[kThetaRad], 0.0, 0.02);  // sits level on its three gear
}

TEST(RolloutTest, CrosswindTouchdownIsCrabbedAndTheSteeringTakesItBackToTheCentreline) {
  // 15 kt from the right, crabbed into it so that the track is the runway: the nose 6.37 deg
  // right (asin(25.3 ft/s / 228 ft/s)), as a crab approach arrives without a de-crab.
  const sim::Scenario sc = Load(ShortFinal("stopped", "environment: {wind_from_deg: 90, wind_speed_kt: 15}\n" + kHoldTheNose, "6.37"));
  const sim::RunOutcome o = sim::Simulate(sc, nullptr);
  ASSERT_EQ(o.status, sim::RunStatus::kStopped) << o.message;
  ASSERT_TRUE(o.touchdown && o.rollout);
  // Heading minus track: the crab, + with the nose right of the track.
  EXPECT_NEAR(o.touchdown->crab_deg, 6.37, 0.3);
  EXPECT_NEAR(o.touchdown->heading_deg, 6.37, 0.3);
  EXPECT_LT(std::fabs(o.touchdown->lateral_offset_ft), 10.0);
  EXPECT_LT(std::fabs(o.rollout->stop_lateral_offset_ft), 5.0);
  // The crab is taken out and the aircraft stays within 25 ft of the centreline (the runway is 150 ft wide).
  EXPECT_LT(o.rollout->max_lateral_offset_ft, 25.0);
  EXPECT_NEAR(std::remainder(o.x_end[kPsiRad], 2.0 * M_PI), 0.0, units::DegToRad(3.0));
}

TEST(RolloutTest, TailwindRolloutEndsWhereTheAirspeedRunsOutAndSaysSo) {
  const sim::Scenario sc = Load(ShortFinal("stopped", "environment: {wind_from_deg: 180, wind_speed_kt: 10}\n"));
  const sim::RunOutcome o = sim::Simulate(sc, nullptr);
  ASSERT_EQ(o.status, sim::RunStatus::kLowAirspeed);  // not "stopped": it still rolls
  ASSERT_TRUE(o.rollout);
  EXPECT_FALSE(o.rollout->stopped);  // still rolling at about 12 kt over the ground
  EXPECT_NE(o.message.find("air-relative"), std::string::npos) << o.message;
  EXPECT_GT(units::FpsToKt(o.y_end.ground_speed_fps), 8.0);
}

TEST(RolloutTest, DurationKeepsTheStoppedAircraftOnItsBrakesInAHeadwind) {
  const sim::Scenario sc = Load(ShortFinal("duration", "environment: {wind_from_deg: 0, wind_speed_kt: 10}\n"));
  const sim::RunOutcome o = sim::Simulate(sc, nullptr);
  EXPECT_EQ(o.status, sim::RunStatus::kCompleted) << o.message;
  EXPECT_NEAR(o.t_end_s, 120.0, 1e-9);
  ASSERT_TRUE(o.rollout);
  EXPECT_TRUE(o.rollout->stopped);
  EXPECT_LT(units::FpsToKt(o.y_end.ground_speed_fps), 0.5);
  EXPECT_TRUE(o.y_end.weight_on_wheels);
}

TEST(RolloutTest, DurationInCalmAirEndsStoppedWhenAtRest) {
  const sim::RunOutcome o = sim::Simulate(Load(ShortFinal("duration")), nullptr);
  EXPECT_EQ(o.status, sim::RunStatus::kStopped) << o.message;  // not low_airspeed: it has stopped
  ASSERT_TRUE(o.rollout);
  EXPECT_TRUE(o.rollout->stopped);
  EXPECT_NE(o.message.find("at rest"), std::string::npos) << o.message;
}

// The rollout's record step by step (contact.cc WatchRollout), on states set by hand: a stop on
// the runway, then (simulation.stop: duration rolls on) the cg off the side of the paved runway.
TEST(RolloutTest, AnExcursionAfterTheStopUnderDurationClearsStoppedOnRunway) {
  const sim::Scenario sc = Load(ShortFinal("duration"));
  sim::RunState rs(sc);
  sim::Crew crew(sc);
  sim::RunOutcome out;
  out.touchdown = sim::Touchdown{};
  out.touchdown->t_s = 0.0;
  out.rollout = sim::Rollout{};
  EXPECT_FALSE(out.rollout->watched);
  rs.y.weight_on_wheels = true;
  rs.y.ground_speed_fps = 0.0;
  rs.y.airspeed_fps = 20.0;  // above the airspeed floor: the run goes on
  rs.il.along_ft = 0.5 * sc.runway.length_ft;
  rs.il.cross_ft = 0.0;
  const sim::GroundProximity g{true, true, true};
  const double t_s = 2.0 * tables::ground::kLandingLoadWindowS;  // past the landing window
  sim::WatchRollout(t_s, g, &rs, &crew, &out);
  ASSERT_EQ(out.status, sim::RunStatus::kCompleted) << out.message;  // duration: not ended at the stop
  EXPECT_TRUE(out.rollout->watched);
  EXPECT_TRUE(out.rollout->stopped);
  EXPECT_TRUE(out.rollout->stopped_on_runway);
  rs.il.cross_ft = sc.runway.width_ft;  // half a width beyond the edge
  sim::WatchRollout(t_s + 1.0, g, &rs, &crew, &out);
  EXPECT_FALSE(std::isnan(out.rollout->t_excursion_s));
  EXPECT_FALSE(out.rollout->stopped_on_runway);
}

TEST(RolloutTest, AHardLandingThatBottomsTheGearIsACrashEvenWithStopAtTouchdown) {
  // A -5 deg path flown into the runway from 40 ft, no flare: 14.9 ft/s at contact (measured; the
  // path alone is 20.6 ft/s at 140 KEAS, the ground effect's lift takes the rest), beyond what the
  // oleos absorb (issue 22: they take 10 ft/s at 2 g; the old 4 deg elevator balloon from -2 deg
  // now ends at 14 ft/s without bottoming them).
  const sim::Scenario sc = Load("name: hard\n"
                                "initial: {trim: {altitude_ft: 40, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -5}}\n"
                                "simulation: {duration_s: 60, rate_hz: 100, output_rate_hz: 10, stop: touchdown}\n");
  const sim::RunOutcome o = sim::Simulate(sc, nullptr);
  ASSERT_EQ(o.status, sim::RunStatus::kCrashed) << o.message;
  ASSERT_TRUE(o.touchdown && o.crash);
  EXPECT_GT(o.touchdown->sink_rate_fps, 10.0);
  EXPECT_NE(o.crash->what.find("bottomed"), std::string::npos) << o.crash->what;
  EXPECT_GT(o.crash->t_s, o.touchdown->t_s);
  EXPECT_NEAR(o.t_end_s, o.touchdown->t_s, 0.011);  // the run itself still ends at the contact
}

// Ends of a run in the ground that are not landings.
std::string StateStart(const std::string& state, const std::string& extra = "") {
  return "name: ground_strike\ninitial:\n  state: {" + state + "}\nsimulation: {duration_s: 60, rate_hz: 100, output_rate_hz: 10, stop: stopped}\n" + extra;
}

TEST(CrashTest, GearUpLandingIsABellyStrikeNotATouchdown) {
  const sim::RunOutcome o = sim::Simulate(
      Load(StateStart("airspeed_kt: 140, alpha_deg: 4, theta_deg: 1, thrust_lbf: 3000, flaps_deg: 50, gear: up, altitude_ft: 20")), nullptr);
  ASSERT_EQ(o.status, sim::RunStatus::kCrashed) << o.message;
  EXPECT_FALSE(o.touchdown.has_value());  // no wheels, no touchdown
  ASSERT_TRUE(o.crash);
  EXPECT_NE(o.crash->what.find("(gear not down)"), std::string::npos) << o.crash->what;
  EXPECT_GT(o.x_end[kAltitudeFt], 0.0);  // ended at the strike, not somewhere under the runway
}

TEST(CrashTest, BankedTouchdownStrikesAWingPointFirst) {
  // 25 deg of bank a few feet up: a nacelle or the wingtip meets the runway before the wheels do.
  const sim::RunOutcome o = sim::Simulate(
      Load(StateStart("airspeed_kt: 140, alpha_deg: 4, theta_deg: 1, phi_deg: -25, thrust_lbf: 3000, flaps_deg: 50, gear: down, altitude_ft: 30")),
      nullptr);
  ASSERT_EQ(o.status, sim::RunStatus::kCrashed) << o.message;
  ASSERT_TRUE(o.crash);
  EXPECT_NE(o.crash->what.find("left"), std::string::npos) << o.crash->what;  // banked left
  EXPECT_LT(o.crash->bank_deg, -10.0);
}

TEST(CrashTest, ADropBeyondTheStrokeBottomsTheGear) {
  // Dropped nose-up from 40 ft of wheel height at 60 kt (no lift to speak of): about 40 ft/s at contact.
  const sim::RunOutcome o = sim::Simulate(
      Load(StateStart("airspeed_kt: 60, alpha_deg: 6, theta_deg: 6, thrust_lbf: 0, flaps_deg: 50, gear: down, altitude_ft: 52")), nullptr);
  ASSERT_EQ(o.status, sim::RunStatus::kCrashed) << o.message;
  // At 40 ft/s the orifice's force (c v^2, over 1e6 lbf) goes through the tyres first, and the
  // tyre has no deflection limit of its own (docs/ground.md): the legs give way enough for an
  // inboard nacelle to meet the runway before the oleo reaches its stop. Either is the crash.
  EXPECT_TRUE(o.crash->what.find("bottomed") != std::string::npos || o.crash->what.find("struck") != std::string::npos) << o.crash->what;
  ASSERT_TRUE(o.touchdown);
  EXPECT_GT(o.touchdown->sink_rate_fps, 20.0);
}

TEST(CrashTest, RolloutOffTheSideIsAnExcursionAndSaysSo) {
  // Touchdown 120 ft right of the centreline of a 150 ft runway: already off the edge.
  const sim::Scenario sc = Load("name: excursion\n"
                                "initial: {trim: {altitude_ft: 30, keas: 135, flaps_deg: 50, gear: down, gamma_deg: -1}, north_ft: -500, east_ft: 120}\n"
                                "simulation: {duration_s: 120, rate_hz: 100, output_rate_hz: 10, stop: stopped}\n");
  const sim::RunOutcome o = sim::Simulate(sc, nullptr);
  ASSERT_EQ(o.status, sim::RunStatus::kStopped) << o.message;
  ASSERT_TRUE(o.touchdown && o.rollout);
  EXPECT_FALSE(o.touchdown->on_runway);
  EXPECT_FALSE(o.rollout->stopped_on_runway);
  EXPECT_FALSE(std::isnan(o.rollout->t_excursion_s));
  EXPECT_EQ(o.message, "stopped after a runway excursion");
}

TEST(CrashTest, NoseFirstContactIsRecorded) {
  // Nose down 1 deg on a -1 deg path at 14 ft: the nose wheel (47 ft ahead of the cg) is 0.6 ft
  // lower than the mains and reaches the runway first.
  const sim::RunOutcome o = sim::Simulate(
      Load(StateStart("airspeed_kt: 140, alpha_deg: 0, theta_deg: -1, thrust_lbf: 3000, flaps_deg: 50, gear: down, altitude_ft: 14")), nullptr);
  ASSERT_TRUE(o.touchdown) << o.message;
  EXPECT_TRUE(o.touchdown->nose_gear_first);
  EXPECT_LT(o.touchdown->t_first_contact_s, o.touchdown->t_s);
}

}  // namespace
