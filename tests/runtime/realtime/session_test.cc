// SPDX-License-Identifier: MIT
// The real-time session on its own: FlightGear's controls packet reaches the cockpit inputs
// (its first trim value only sets where the trim wheel is), JSON controls are parsed strictly,
// an input source that stops sending goes stale in the log and comes back, and the pacer keeps
// absolute deadlines (no drift) and counts what it cannot keep.

#include <chrono>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "b720/realtime/controls_mapping.h"
#include "b720/realtime/ctrls_packet.h"
#include "b720/realtime/pacer.h"
#include "b720/realtime/session.h"
#include "b720/realtime/udp.h"
#include "b720/scenario/scenario.h"

namespace {

using namespace b720;
using namespace b720::realtime;

std::uint16_t FreePort() {
  std::string err;
  auto r = UdpReceiver::Open("127.0.0.1", 0, &err);
  EXPECT_TRUE(r) << err;
  return r ? r->port() : 0;  // closed again when r goes: free for the session (a race a test can afford)
}

sim::Scenario Approach() {
  sim::ScenarioError err;
  auto sc = sim::LoadScenario(std::string(B720_SCENARIO_DIR) + "/approach.yaml", &err);
  EXPECT_TRUE(sc) << err.Format();
  return *sc;
}

TEST(SessionTest, FlightGearControlsReachTheCockpitInputs) {
  SessionOptions o;
  o.ctrls_in_port = FreePort();
  std::string err;
  auto s = Session::Open(o, &err);
  ASSERT_TRUE(s) << err;
  const sim::Scenario sc = Approach();
  s->BeginSegment(sc);
  auto tx = UdpSender::Open("127.0.0.1", o.ctrls_in_port, &err);
  ASSERT_TRUE(tx) << err;
  FgControls fg;
  fg.elevator = 0.5;  // half forward
  fg.aileron = -0.25;
  fg.num_engines = 4;
  fg.throttle = {0.7, 0.7, 0.7, 0.7};
  fg.flaps = 0.6;
  fg.gear_handle_down = true;
  fg.elevator_trim = 0.2;
  CtrlsPacket p;
  EncodeCtrls(fg, &p);
  ASSERT_TRUE(tx->Send(p));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  sim::LiveChanges c;
  s->BeforeStep(0.0, &c);
  ASSERT_TRUE(c.column_in && c.wheel_deg && c.flaps_deg && c.gear);
  EXPECT_GT(*c.column_in, 0.0);  // FlightGear's + elevator is nose down: b720's column forward
  EXPECT_LT(*c.wheel_deg, 0.0);
  EXPECT_FALSE(c.throttle) << "the first packet says where the levers are, not a command";
  EXPECT_NEAR(*c.flaps_deg, 30.0, 1e-9);  // 0.6 of 50 deg
  EXPECT_EQ(*c.gear, 1.0);
  EXPECT_FALSE(c.stabilizer_deg) << "the first trim value is where the wheel is, not a command";
  fg.elevator_trim = 0.3;  // the trim wheel moves: now it trims
  fg.throttle = {0.7, 0.7, 0.72, 0.7};  // and a lever: now the levers are the hand's
  EncodeCtrls(fg, &p);
  ASSERT_TRUE(tx->Send(p));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  c.Clear();
  s->BeforeStep(0.01, &c);
  EXPECT_TRUE(c.actions.empty()) << "a wheel's position, not a queued command";
  ASSERT_TRUE(c.throttle);
  EXPECT_EQ(*c.throttle, (std::array<double, 4>{0.7, 0.7, 0.72, 0.7}));
  ASSERT_TRUE(c.stabilizer_deg);
  EXPECT_NEAR(*c.stabilizer_deg, StabilizerDegFromFgTrim(0.3), 1e-12);
  // A garbled packet is refused with a note, the held values stay.
  const std::uint8_t junk[5] = {1, 2, 3, 4, 5};
  ASSERT_TRUE(tx->Send(junk));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  c.Clear();
  s->BeforeStep(0.02, &c);
  ASSERT_FALSE(c.notes.empty());
  EXPECT_NE(c.notes[0].find("FlightGear controls: 1 packet refused (the last: "), std::string::npos) << c.notes[0];
  EXPECT_FALSE(c.column_in);
}

TEST(SessionTest, AStaleInputIsLoggedAndHeldThenFreshAgain) {
  SessionOptions o;
  o.controls_in_port = FreePort();
  o.stale_timeout_s = 0.2;
  std::string err;
  auto s = Session::Open(o, &err);
  ASSERT_TRUE(s) << err;
  const sim::Scenario sc = Approach();
  s->BeginSegment(sc);
  auto tx = UdpSender::Open("127.0.0.1", o.controls_in_port, &err);
  ASSERT_TRUE(tx) << err;
  const std::string msg = R"({"column_in": 1.5, "gear": "down"})";
  ASSERT_TRUE(tx->Send(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(msg.data()), msg.size())));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  sim::LiveChanges c;
  s->BeforeStep(0.0, &c);
  ASSERT_TRUE(c.column_in);
  EXPECT_EQ(*c.column_in, 1.5);
  EXPECT_TRUE(c.notes.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  c.Clear();
  s->BeforeStep(0.01, &c);
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_EQ(c.notes[0], "stale input: JSON controls, no packet for 0.2 s; its last values are held");
  EXPECT_FALSE(c.column_in) << "held: nothing new is passed, the run keeps the last value";
  ASSERT_TRUE(tx->Send(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(msg.data()), msg.size())));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  c.Clear();
  s->BeforeStep(0.02, &c);
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_EQ(c.notes[0], "JSON controls: input again");
}

TEST(SessionTest, JsonControlsAreParsedStrictly) {
  std::string err;
  auto c = ParseControlInput(R"({"column_in": -2, "throttle": [0.1, 0.2, 0.3, 0.4], "stab_trim": 1})", &err);
  ASSERT_TRUE(c) << err;
  EXPECT_EQ(*c->column_in, -2.0);
  EXPECT_EQ((*c->throttle)[3], 0.4);
  EXPECT_EQ(*c->stab_trim, 1);
  EXPECT_FALSE(ParseControlInput(R"({"colum_in": 1})", &err));
  EXPECT_NE(err.find("unknown field 'colum_in'"), std::string::npos) << err;
  EXPECT_FALSE(ParseControlInput(R"({"throttle": [1, 2]})", &err));
  EXPECT_FALSE(ParseControlInput(R"({"gear": "sideways"})", &err));
  EXPECT_FALSE(ParseControlInput(R"({"stab_trim": 2})", &err));
  EXPECT_FALSE(ParseControlInput("[1, 2]", &err));
  EXPECT_FALSE(ParseControlInput("{", &err));
  EXPECT_EQ(err, "not JSON");
}

void SendText(UdpSender& tx, const std::string& msg) {
  ASSERT_TRUE(tx.Send(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(msg.data()), msg.size())));
}

TEST(SessionTest, AFloodGivesTheRunOnlyItsNewestPacketsAndANote) {
  // Every packet of a flood was parsed each step: steps 1-2.7 s late.
  SessionOptions o;
  o.controls_in_port = FreePort();
  std::string err;
  auto s = Session::Open(o, &err);
  ASSERT_TRUE(s) << err;
  const sim::Scenario sc = Approach();
  s->BeginSegment(sc);
  auto tx = UdpSender::Open("127.0.0.1", o.controls_in_port, &err);
  ASSERT_TRUE(tx) << err;
  // 60 waiting (below the 64 read a step): the newest 8 are taken.
  for (int i = 0; i < 60; ++i) SendText(*tx, "{\"column_in\": " + std::to_string(i * 0.01) + (i == 50 ? ", \"gear\": \"down\"}" : "}"));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  sim::LiveChanges c;
  s->BeforeStep(0.0, &c);
  ASSERT_TRUE(c.column_in);
  EXPECT_DOUBLE_EQ(*c.column_in, 59 * 0.01) << "the newest wins";
  EXPECT_FALSE(c.gear) << "packet 50 is older than the newest 8: not taken";
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_EQ(c.notes[0], "JSON controls: 52 packets not taken (more than 8 a step: the newest are)");
  // More waiting than a step reads: 64 read, the rest left in the kernel's buffer for the next.
  for (int i = 0; i < 100; ++i) SendText(*tx, R"({"column_in": 2})");
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  c.Clear();
  s->BeforeStep(0.005, &c);
  EXPECT_TRUE(c.column_in);
  c.Clear();
  s->BeforeStep(0.006, &c);
  EXPECT_TRUE(c.column_in) << "36 were left for this step";
  c.Clear();
  s->BeforeStep(0.007, &c);
  EXPECT_FALSE(c.column_in) << "all read";
  // The next note of it waits for the log interval: a flood is one line a second, not a line a step.
  for (int i = 0; i < 50; ++i) SendText(*tx, R"({"column_in": 1})");
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  c.Clear();
  s->BeforeStep(0.01, &c);
  EXPECT_TRUE(c.notes.empty());
}

TEST(SessionTest, FlightGearsLeversMoveOnlyTheThrottlesItCountsAndOnlyWhenMoved) {
  // Every packet set all four throttles (a packet with two engines set the others to 0.5),
  // cancelling the pilot's speed hold each time.
  SessionOptions o;
  o.ctrls_in_port = FreePort();
  std::string err;
  auto s = Session::Open(o, &err);
  ASSERT_TRUE(s) << err;
  const sim::Scenario sc = Approach();
  s->BeginSegment(sc);
  auto tx = UdpSender::Open("127.0.0.1", o.ctrls_in_port, &err);
  ASSERT_TRUE(tx) << err;
  FgControls fg;
  fg.num_engines = 2;
  fg.throttle = {0.9, 0.8, 0.0, 0.0};
  CtrlsPacket p;
  sim::LiveChanges c;
  auto send = [&](double t) {
    EncodeCtrls(fg, &p);
    ASSERT_TRUE(tx->Send(p));
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    c.Clear();
    s->BeforeStep(t, &c);
  };
  send(0.0);
  EXPECT_FALSE(c.throttle) << "where the levers are";
  send(0.01);
  EXPECT_TRUE(c.column_in);
  EXPECT_FALSE(c.throttle) << "the same levers again: the speed hold keeps the throttles";
  fg.throttle[1] = 0.85;
  send(0.02);
  ASSERT_TRUE(c.throttle);
  EXPECT_EQ(*c.throttle, (std::array<double, 4>{0.9, 0.85, sc.u0.throttle[2], sc.u0.throttle[3]}));
  fg.num_engines = 0;  // no levers at all
  fg.throttle = {0.1, 0.1, 0.1, 0.1};
  send(0.03);
  EXPECT_TRUE(c.column_in);
  EXPECT_FALSE(c.throttle);
}

TEST(SessionTest, FrozenCommandsCoalesceAndAFullQueueRefuses) {
  SessionOptions o;
  std::string err;
  auto s = Session::Open(o, &err);
  ASSERT_TRUE(s) << err;
  const sim::Scenario sc = Approach();
  s->BeginSegment(sc);
  ASSERT_TRUE(s->Freeze(true).ok);
  for (int i = 0; i < 100000; ++i) ASSERT_TRUE(s->FailEngine(2).ok);  // 380k piled up: 97 MB
  EXPECT_LE(s->replies_held(), 40u) << "the superseded ones' answers are bounded too";
  sim::EventAction engage{sim::EventAction::kEngage};
  sim::EventAction off{sim::EventAction::kDisengage};
  EXPECT_TRUE(s->Autopilot(engage).ok);
  EXPECT_TRUE(s->Autopilot(off).ok);
  ASSERT_TRUE(s->Freeze(false).ok);
  sim::LiveChanges c;
  s->BeforeStep(0.0, &c);
  ASSERT_EQ(c.actions.size(), 2u) << "the last of each kind";
  EXPECT_EQ(c.actions[0].kind, sim::EventAction::kEngineFail);
  EXPECT_EQ(c.actions[1].kind, sim::EventAction::kDisengage);
  s->Replied(sim::LiveReply{{"", ""}});
  // Not frozen, and no step taking them: past the bound a command is refused, never dropped.
  int taken = 0;
  CommandResult last;
  for (int i = 0; i < 100; ++i) {
    last = s->FailEngine(1 + i % 4);
    taken += last.ok;
  }
  EXPECT_EQ(taken, 40);
  EXPECT_FALSE(last.ok);
  EXPECT_NE(last.why.find("too many commands waiting"), std::string::npos) << last.why;
}

TEST(SessionTest, CommandsTakenWhileASegmentEndsAreAppliedInTheNext) {
  // A reset, weather or engine failure answered ok during a reposition was lost.
  SessionOptions o;
  std::string err;
  auto s = Session::Open(o, &err);
  ASSERT_TRUE(s) << err;
  const sim::Scenario sc = Approach();
  s->BeginSegment(sc);
  ASSERT_TRUE(s->Reposition("final_10nmi").ok);
  // Between the segment's end and the next's start:
  sim::LiveChanges::Weather w;
  w.wind_from_deg = 123.0;
  w.wind_speed_kt = 32.0;
  EXPECT_TRUE(s->Weather(w).ok);
  EXPECT_TRUE(s->FailEngine(3).ok);
  const CommandResult again = s->Reset();
  EXPECT_FALSE(again.ok) << "one reset or reposition at a time";
  EXPECT_EQ(again.why, "a reposition is under way: send it again after");
  const Session::NextSegment n = s->TakeNext();
  EXPECT_EQ(n.next, Session::Next::kReposition);
  EXPECT_EQ(n.point, "final_10nmi");
  EXPECT_TRUE(s->Reset().ok) << "taken: a reset may be asked for again";
  s->BeginSegment(sc);
  EXPECT_EQ(s->CurrentWeather().wind_speed_kt, 32.0);
  sim::LiveChanges c;
  s->BeforeStep(0.0, &c);
  ASSERT_TRUE(c.weather);
  EXPECT_EQ(c.weather->wind_from_deg, 123.0);
  ASSERT_EQ(c.actions.size(), 1u);
  EXPECT_EQ(c.actions[0].value, 3.0);
  EXPECT_EQ(s->TakeNext().next, Session::Next::kReset) << "the reset asked during the transition ends the new segment";
}

TEST(PacerTest, AbsoluteDeadlinesDoNotDrift) {
  // 200 steps of 5 ms: 1 s of wall time whatever each wait's error; the drift stays within a step.
  Pacer p(0.005, 1.0, 10);
  const auto t0 = std::chrono::steady_clock::now();
  p.Start();
  for (int k = 0; k < 200; ++k) p.EndStep();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const PacingStats s = p.Stats();
  // One step, plus the scheduler's wake-up slack on a loaded machine; a stall beyond the
  // catch-up window (a slip) is time given up, and counted.
  EXPECT_NEAR(wall, 1.0 + s.slipped_s, 0.005 + 0.02);
  EXPECT_EQ(s.frames, 200);
  EXPECT_LT(std::abs(s.sim_minus_wall_s), 0.005 + 0.02);
  if (s.slips == 0) {
    EXPECT_NEAR(s.frame_p50_ms, 5.0, 1.0);
  }
}

TEST(PacerTest, ALongStallIsASlipNotACatchUp) {
  Pacer p(0.001, 1.0, 10);
  p.Start();
  p.EndStep();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // 50 steps behind: beyond the 10 allowed
  p.EndStep();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 10; ++k) p.EndStep();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const PacingStats s = p.Stats();
  EXPECT_EQ(s.slips, 1);
  EXPECT_GE(s.overruns, 1);
  EXPECT_GT(s.slipped_s, 0.04);
  EXPECT_GT(wall, 0.008) << "after the slip the schedule goes on from now, at its pace, not flying the lost 50 steps at once";
}

TEST(PacerTest, AShortStallIsCaughtUp) {
  Pacer p(0.002, 1.0, 10);
  p.Start();
  p.EndStep();
  std::this_thread::sleep_for(std::chrono::milliseconds(10));  // 5 steps behind: within the 10 allowed
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 4; ++k) p.EndStep();  // back to back: no waiting while late
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(wall, 0.008);  // four steps due 4 ms apart in all, flown at once (up to a preemption)
  const PacingStats s = p.Stats();
  EXPECT_EQ(s.slips, 0);
  EXPECT_GE(s.overruns, 1);
}

}  // namespace
