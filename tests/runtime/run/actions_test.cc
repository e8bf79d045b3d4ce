// SPDX-License-Identifier: MIT
// The crew's actions and the crew composed, on hand-built scenarios and synthetic states (no
// trim, no integration): each event action's effect and log line, the live link's controls held
// to their travel and its refusals, the name tables the loader and the panel share, and the crew
// firing a step's events in the scenario's order.

#include "b720/run/actions.h"

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "b720/core/format.h"
#include "b720/run/crew.h"
#include "b720/run/crew_state.h"
#include "b720/run/scenario_pilot.h"
#include "b720/scenario/event_names.h"
#include "b720/scenario/scenario.h"
#include "b720/tables/autopilot/pilot_aid_constants.h"

namespace {

using namespace b720;
using namespace b720::sim;

struct Bench {
  explicit Bench(const Scenario& s) : sc(s), crew(sc), pilot(sc) {}
  void Apply(const EventAction& a, double t = 1.0) {
    autopilot::Sensors s{};
    s.t_s = t;
    ApplyAction(a, s, x, il, &crew, &pilot);
  }
  std::vector<std::string> Log() const {
    std::vector<std::string> out;
    for (const auto& e : crew.log) out.push_back(e.what);
    return out;
  }
  const Scenario sc;  // a copy: a Bench is often built from a temporary scenario
  CrewState crew;
  ScenarioPilot pilot;
  eom::StateVector x{};
  ils::IlsSignals il{};
};

EventAction Act(EventAction::Kind k, double value = 0.0) { return EventAction{k, value}; }
EventAction Channel(EventAction::Kind k, ApChannel c) {
  EventAction a{k};
  a.channel = c;
  return a;
}
EventAction Selector(EventAction::Kind k, autopilot::Selector s) {
  EventAction a{k};
  a.selector = s;
  return a;
}

using Lines = std::vector<std::string>;

TEST(ActionsTest, ConfigurationActionsSetTheBaseControlsAndAreLogged) {
  const Scenario sc;
  Bench b(sc);
  b.Apply(Act(EventAction::kFlaps, 30.0));
  b.Apply(Act(EventAction::kGear, 1.0));
  b.Apply(Act(EventAction::kAirbrake, 40.0));
  b.Apply(Act(EventAction::kColumn, -1.5));
  b.Apply(Act(EventAction::kWheel, 10.0));
  b.Apply(Act(EventAction::kPedal, 0.5));
  b.Apply(Act(EventAction::kStabilizer, -2.0));
  EXPECT_EQ(b.crew.base.flap_cmd_deg, 30.0);
  EXPECT_EQ(b.crew.base.gear_cmd, 1.0);
  EXPECT_EQ(b.crew.base.airbrake_cmd_deg, 40.0);
  EXPECT_EQ(b.crew.base.column_in, -1.5);
  EXPECT_EQ(b.crew.base.wheel_deg, 10.0);
  EXPECT_EQ(b.crew.base.pedal_in, 0.5);
  EXPECT_EQ(b.crew.base.stabilizer_cmd_deg, -2.0);
  EXPECT_EQ(b.Log(), (Lines{"flaps 30", "gear down", "speed brakes 40", "column -1.5 in", "wheel 10 deg", "pedal 0.5 in", "stabilizer trim to -2"}));
}

TEST(ActionsTest, EngageAndSelectActOnTheChannelAndSelectorResolvedAtLoad) {
  const Scenario sc;
  Bench b(sc);
  b.Apply(Channel(EventAction::kEngage, ApChannel::kRoll));
  EXPECT_TRUE(b.crew.ap.roll_engaged());
  EXPECT_FALSE(b.crew.ap.pitch_engaged() || b.crew.ap.yaw_engaged());
  b.Apply(Channel(EventAction::kEngage, ApChannel::kPitch));
  b.Apply(Channel(EventAction::kEngage, ApChannel::kYaw));
  EXPECT_TRUE(b.crew.any_channel_engaged() && b.crew.ap.pitch_engaged() && b.crew.ap.yaw_engaged());
  b.Apply(Selector(EventAction::kSelect, autopilot::Selector::kLocalizer));
  EXPECT_TRUE(b.crew.ap.selection().localizer);
  b.Apply(Selector(EventAction::kDeselect, autopilot::Selector::kLocalizer));
  EXPECT_FALSE(b.crew.ap.selection().localizer);
  b.Apply(Channel(EventAction::kDisengage, ApChannel::kYaw));
  EXPECT_FALSE(b.crew.ap.yaw_engaged());
  EXPECT_TRUE(b.crew.ap.roll_engaged());
  EXPECT_TRUE(b.Log().empty());  // the autopilot logs its own engagements and selections
}

TEST(ActionsTest, ThrottleAndSpeedHandOverBetweenHandAndSpeedHold) {
  Scenario sc;
  sc.options.mass.weight_lbf = 160000.0;
  sc.pilot.speeds_at_weight_lbf = 185000.0;
  Bench b(sc);
  b.crew.throttle_target = 0.75;
  b.Apply(Act(EventAction::kSpeed, 140.0));
  EXPECT_TRUE(b.crew.speed_hold.active());
  EXPECT_DOUBLE_EQ(b.crew.speed_hold.target_kt(), SpeedFor(sc, 140.0));
  EXPECT_LT(b.crew.throttle_target, 0.0);
  b.Apply(Act(EventAction::kThrottle, 0.3));
  EXPECT_FALSE(b.crew.speed_hold.active());
  for (const double th : b.crew.base.throttle) EXPECT_EQ(th, 0.3);
  b.Apply(Act(EventAction::kSpeed, 150.0));
  b.Apply(Act(EventAction::kSpeedHoldOff));
  EXPECT_FALSE(b.crew.speed_hold.active());
  EXPECT_EQ(b.Log(), (Lines{"pilot: speed 130.2 KEAS (140 at 185000 lbf)", "pilot: throttles 0.3", "pilot: speed 139.5 KEAS (150 at 185000 lbf)",
                            "pilot: speed hold off"}));
}

TEST(ActionsTest, AnEngineFailureInTheCockpitStartsThePilotsRudder) {
  Scenario sc;
  sc.u0.cockpit = true;
  Bench b(sc);
  b.Apply(Act(EventAction::kEngineFail, 1.0), 100.0);
  EXPECT_TRUE(b.crew.base.engine_failed[0]);
  EXPECT_TRUE(b.pilot.engine_out_active());
  b.Apply(Act(EventAction::kEngineFail, 4.0), 101.0);  // the pilot is already on the rudder
  EXPECT_TRUE(b.crew.base.engine_failed[3]);
  const std::string from = core::FormatNumber(100.0 + tables::autopilot::kEngineOutReactionTimeS);
  EXPECT_EQ(b.Log(), (Lines{"engine 1 failed", "pilot: rudder to centre the slip from " + from + " s", "engine 4 failed"}));
}

TEST(ActionsTest, SwitchesGoAroundAndDescent) {
  const Scenario sc;
  Bench b(sc);
  b.Apply(Act(EventAction::kPitchSwitch, 1.0));
  b.Apply(Act(EventAction::kRollSwitch, -1.0));
  b.Apply(Act(EventAction::kGoAround));  // refused by the autopilot: no pitch and roll channels
  EXPECT_NE(b.crew.ap.pitch_mode(), autopilot::PitchMode::kGoAround);
  EXPECT_LT(b.crew.throttle_target, 0.0);
  b.Apply(EventAction{EventAction::kDescent, 3000.0, 95000.0});
  EXPECT_EQ(b.Log(), (Lines{"pitch command switch 1", "roll command switch -1", "pilot: planned descent refused: the pitch channel is not engaged"}));
}

TEST(ActionsTest, LiveControlsAreHeldToTheirTravelAndTheHandTakesTheThrottles) {
  Scenario sc;
  sc.u0.cockpit = true;
  CrewState crew(sc);
  crew.speed_hold.Engage(140.0, 0.5);
  LiveChanges c;
  c.column_in = 1e3;
  c.wheel_deg = -1e3;
  c.throttle = std::array<double, 4>{1.5, 0.5, -1.0, 0.25};
  c.flaps_deg = 30.0;
  c.gear = 1.0;
  c.notes = {"input stale"};
  ApplyLiveControls(2.0, 0.01, c, &crew);
  EXPECT_EQ(crew.base.column_in, TravelOf(sim::Channel::kColumn).hi);
  EXPECT_EQ(crew.base.wheel_deg, TravelOf(sim::Channel::kWheel).lo);
  EXPECT_EQ(crew.base.throttle, (std::array<double, 4>{1.0, 0.5, 0.0, 0.25}));
  EXPECT_FALSE(crew.speed_hold.active());
  std::vector<std::string> log;
  for (const auto& e : crew.log) log.push_back(e.what);
  EXPECT_EQ(log, (Lines{"pilot: speed hold off (the throttles are taken by hand)", "pilot: flaps 30", "pilot: gear down", "input stale"}));
  // The trim switch moves the stabilizer at the trim rate, nose up is + switch, - stabilizer.
  const double stab0 = crew.base.stabilizer_cmd_deg;
  LiveChanges trim;
  trim.stab_trim = 1;
  ApplyLiveControls(2.01, 0.01, trim, &crew);
  EXPECT_LT(crew.base.stabilizer_cmd_deg, stab0);
}

TEST(ActionsTest, AMovingTrimWheelIsLoggedOnceAnIntervalWithTheMovesNotLogged) {
  // FlightGear's trim wheel sends a position a packet: 28k log lines in 3 s before.
  Scenario sc;
  sc.u0.cockpit = true;
  CrewState crew(sc);
  for (int i = 0; i < 300; ++i) {  // 3 s of a wheel turning at 100 Hz, then 2 s at rest
    LiveChanges c;
    c.stabilizer_deg = -2.0 - 0.01 * i;
    ApplyLiveControls(0.01 * i, 0.01, c, &crew);
  }
  for (int i = 300; i < 500; ++i) ApplyLiveControls(0.01 * i, 0.01, LiveChanges{}, &crew);
  std::vector<std::string> log;
  for (const auto& e : crew.log) log.push_back(e.what);
  ASSERT_EQ(log.size(), 4u) << ::testing::PrintToString(log);  // at 0, 1, 2 and 3 s
  EXPECT_EQ(log[0], "pilot: stabilizer trim wheel to -2 deg");
  EXPECT_EQ(log[1], "pilot: stabilizer trim wheel to -3 deg (99 moves before it not logged)");
  EXPECT_EQ(log[3], "pilot: stabilizer trim wheel to " + core::FormatNumber(-2.0 - 0.01 * 299) + " deg (98 moves before it not logged)");
  EXPECT_EQ(crew.base.stabilizer_cmd_deg, -2.0 - 0.01 * 299);
}

TEST(ActionsTest, APanelActionReturnsItsRefusal) {
  const Scenario sc;
  CrewState crew(sc);
  ScenarioPilot pilot(sc);
  const eom::StateVector x{};
  const ils::IlsSignals il{};
  const autopilot::Sensors s{};
  const std::string why = ApplyLiveAction(3.0, Selector(EventAction::kSelect, autopilot::Selector::kGsAuto), s, x, il, &crew, &pilot);
  EXPECT_FALSE(why.empty());
  ASSERT_EQ(crew.log.size(), 1u);
  EXPECT_EQ(crew.log[0].what, "panel: refused: " + why);
  EXPECT_EQ(ApplyLiveAction(3.0, Act(EventAction::kFlaps, 10.0), s, x, il, &crew, &pilot), "");
  EXPECT_EQ(crew.base.flap_cmd_deg, 10.0);
  EXPECT_NE(ApplyLiveAction(3.0, Act(EventAction::kGoAround), s, x, il, &crew, &pilot), "");
}

TEST(EventNamesTest, EachTableResolvesItsNamesBothWays) {
  for (const auto& n : kApChannelNames) {
    EXPECT_EQ(FromName(kApChannelNames, n.name), n.value);
    EXPECT_EQ(NameOf(kApChannelNames, n.value), n.name);
  }
  for (const auto& n : kSelectorNames) {
    EXPECT_EQ(FromName(kSelectorNames, n.name), n.value);
    EXPECT_EQ(NameOf(kSelectorNames, n.value), n.name);
  }
  for (const auto& n : kEngagedModeNames) {
    EXPECT_EQ(FromName(kEngagedModeNames, n.name), n.value);
    EXPECT_EQ(NameOf(kEngagedModeNames, n.value), n.name);
  }
  EXPECT_FALSE(FromName(kSelectorNames, "approach").has_value());
  EXPECT_FALSE(FromName(kApChannelNames, "Pitch").has_value());
  EXPECT_EQ(NamesText(kApChannelNames), "pitch, roll or yaw");
  EXPECT_EQ(NamesText(kSelectorNames), "manual, localizer, alt_hold, gs_auto or gs_man");
  EXPECT_EQ(NameSet(kEngagedModeNames), (std::set<std::string>{"altitude_hold", "flare", "glideslope", "go_around", "localizer"}));
}

// The crew composed: Act fires the step's events (in the scenario's order, the last action
// winning) before the pilot and the autopilot, on a synthetic level state.
TEST(CrewTest, ActFiresAStepsEventsInTheScenariosOrder) {
  Scenario sc;
  auto at = [](double t_s, EventAction a) {
    ScenarioEvent ev;
    ev.when = {EventCondition::kTime, t_s};
    ev.actions = {a};
    return ev;
  };
  sc.events = {at(9.0, Act(EventAction::kFlaps, 30.0)), at(5.0, Act(EventAction::kFlaps, 20.0)), at(5.0, Act(EventAction::kFlaps, 10.0)),
               at(0.0, Act(EventAction::kAirbrake, 5.0))};
  Crew crew(sc);
  eom::StateVector x{};
  x[eom::kTrueAirspeedFps] = 300.0;
  const eom::Outputs y{};
  const ils::IlsSignals il{};
  for (int k = 0; k < 1000; ++k) crew.Act(k * 0.01, 0.01, x, y, il);
  std::vector<std::pair<double, std::string>> log;
  for (const auto& e : crew.log()) log.emplace_back(e.t_s, e.what);
  const std::vector<std::pair<double, std::string>> want = {{0.0, "speed brakes 5"}, {5.0, "flaps 20"}, {5.0, "flaps 10"}, {9.0, "flaps 30"}};
  ASSERT_EQ(log.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(log[i].first, want[i].first, 1e-9) << i;
    EXPECT_EQ(log[i].second, want[i].second) << i;
  }
  EXPECT_EQ(crew.base().flap_cmd_deg, 30.0);
  EXPECT_EQ(crew.base().airbrake_cmd_deg, 5.0);
}

TEST(CrewTest, BeginRolloutHandsThePilotsControlsToTheRolloutCrew) {
  Scenario sc;
  sc.u0.cockpit = true;
  sc.speed_hold_keas = 140.0;
  Crew crew(sc);
  EXPECT_TRUE(crew.pilot().active());
  const eom::StateVector x{};
  eom::Outputs y{};
  const ils::IlsSignals il{};
  crew.BeginRollout(50.0, x, y, il);
  EXPECT_TRUE(crew.rolling_out());
  EXPECT_FALSE(crew.pilot().active());
  // The next step is the rollout crew's: it notes the nose gear's first load.
  y.gear_load_lbf[0] = 1.0;
  crew.Act(50.01, 0.01, x, y, il);
  EXPECT_EQ(crew.t_nose_gear_s(), 50.01);
}

}  // namespace
