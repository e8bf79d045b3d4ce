// SPDX-License-Identifier: MIT
#pragma once

// A real-time session (b720 fly): the run's live link. It paces the run against the wall
// clock, takes the pilot's and the instructor's inputs (the panel's HTTP API, FlightGear's
// native controls packet, JSON controls over UDP) into the run before each step, and hands the
// state after it to the panel (a JSON snapshot) and to FlightGear (the native FDM packet).
//
// Threads: the run's thread calls the LiveLink methods; the panel server's threads call the
// command and state methods. They meet under one mutex, held briefly on both sides; the run
// thread never waits for a server thread.

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "b720/output/json.h"
#include "b720/realtime/ctrls_packet.h"
#include "b720/realtime/geodetic.h"
#include "b720/realtime/pacer.h"
#include "b720/realtime/udp.h"
#include "b720/run/live_link.h"
#include "b720/scenario/scenario.h"
#include "b720/tables/common/realtime_constants.h"

namespace b720::realtime {

/// Cockpit inputs as a person gives them (the panel, JSON over UDP): any subset.
struct ControlInput {
  std::optional<double> column_in, wheel_deg, pedal_in;
  std::optional<std::array<double, 4>> throttle;
  std::optional<double> flaps_deg, speed_brake_deg;
  std::optional<bool> gear_down;
  std::optional<int> stab_trim;  ///< -1 nose down, 0 off, +1 nose up
};

/// What the panel shows of the autopilot: the live one's state, or a record's (b720 replay).
struct ApView {
  bool pitch_engaged = false, roll_engaged = false, yaw_engaged = false;
  autopilot::RollMode roll_mode = autopilot::RollMode::kAttitude;
  autopilot::PitchMode pitch_mode = autopilot::PitchMode::kAttitude;
  autopilot::Selection selection;
  const std::vector<autopilot::ModeEvent>* events = nullptr;  ///< the autopilot's own log, if any
  const std::vector<autopilot::Alert>* alerts = nullptr;      ///< the approach guards' alerts, if any
};
[[nodiscard]] ApView ViewOf(const autopilot::Autopilot& ap);

/// Parses the JSON controls message (docs/panel-protocol.md; the same text over UDP and in
/// POST /api/controls). Nullopt with `err` naming the field on anything malformed.
[[nodiscard]] std::optional<ControlInput> ParseControlInput(const std::string& json, std::string* err);

struct SessionOptions {
  double time_scale = 1.0;
  int max_catchup_steps = static_cast<int>(tables::common::kMaxCatchupSteps);
  std::string fdm_host;  ///< empty: no FDM output
  std::uint16_t fdm_port = 0;
  double fdm_rate_hz = tables::common::kFdmRateDefaultHz;
  std::uint16_t ctrls_in_port = 0;     ///< FlightGear native controls (0: none)
  std::uint16_t controls_in_port = 0;  ///< JSON controls over UDP (0: none)
  std::string bind_address = "127.0.0.1";  ///< where the control sockets listen (a cockpit on the network: 0.0.0.0)
  double stale_timeout_s = tables::common::kStaleInputTimeoutS;
  double panel_rate_hz = tables::common::kPanelRateHz;
  RunwaySite site;
  VerticalReference vertical = VerticalReference::kHeightAboveRunway;
  const volatile int* stop = nullptr;  ///< a signal: end the session
};

struct CommandResult {
  bool ok = true;
  std::string why;  ///< a refusal's reason; for an accepted command, a note (or empty)
};

class Session final : public sim::LiveLink {
 public:
  /// Opens the sockets; nullopt with `err` (naming the address) when one cannot be opened.
  static std::unique_ptr<Session> Open(const SessionOptions& o, std::string* err);
  ~Session() override;

  /// A new run segment (the start, a reset, a reposition): the scenario it flies. Commands taken
  /// and not yet applied (sent while the segment before ended) are applied in this one.
  void BeginSegment(const sim::Scenario& sc);
  enum class Next { kEnd, kReset, kReposition };
  struct NextSegment {
    Next next = Next::kEnd;
    std::string point;  ///< kReposition's
  };
  /// What the segment that just ended asks for, taken: a reset or reposition asked for from now
  /// on ends the next segment.
  NextSegment TakeNext();

  // --- From the panel server's threads (and the JSON controls socket). ---
  CommandResult Controls(const ControlInput& c);
  /// engage / disengage a channel, select / deselect a selector, go_around: waits (up to a
  /// second) for the run to apply it and returns the autopilot's refusal, if any.
  CommandResult Autopilot(const sim::EventAction& a);
  /// Several actions in one step (the A/P disconnect): the first refusal, if any.
  CommandResult Autopilot(const std::vector<sim::EventAction>& actions);
  CommandResult Freeze(bool frozen);
  CommandResult Reset();
  CommandResult Reposition(const std::string& point);
  CommandResult Weather(const sim::LiveChanges::Weather& w);
  CommandResult FailEngine(int engine);
  CommandResult SetTimeScale(double s);
  /// The latest state (docs/panel-protocol.md) and its version; WaitForState blocks until a
  /// newer one than `version` exists or `timeout` passes (the SSE stream's pace).
  std::string State(std::uint64_t* version) const;
  bool WaitForState(std::uint64_t version, std::chrono::milliseconds timeout) const;
  /// Travel limits of the cockpit controls, as JSON (GET /api/limits).
  std::string LimitsJson() const;
  /// The weather now (what an instructor changes from).
  sim::LiveChanges::Weather CurrentWeather() const;
  /// Ends the session at the next step (the server's shutdown, a signal).
  void Quit();
  /// After a segment ended by itself: the panel shows `outcome` on the last state until a reset,
  /// a reposition, Quit or the stop signal.
  void Hold(const std::string& outcome);

  PacingStats Pacing() const;
  /// Answers kept for commands' waiters (bounded by live_pending_commands; for tests).
  std::size_t replies_held() const;
  /// The time scale the run is paced at now (the command line's, or the last POST /api/time_scale taken).
  double time_scale() const;

  /// A replay of `sc`'s record: the site placement and the panel's runway, no pacer.
  void BeginReplay(const sim::Scenario& sc);
  /// A recorded state shown as a live one is (b720 replay): the panel's state and the FDM
  /// packet, no pacing (the caller paces), no inputs taken. `xdot` is the state's derivative
  /// (the packet's accelerations).
  void Show(double t, const eom::StateVector& x, const eom::StateVector& xdot, const eom::Controls& u, const eom::Outputs& y,
            const sim::RowExtras& e, const ApView& ap, const std::vector<autopilot::ModeEvent>& log);
  /// Whether the panel asked to freeze (a replay pauses).
  bool frozen() const;

  // --- sim::LiveLink, on the run's thread. ---
  void BeforeStep(double t, sim::LiveChanges* c) override;
  void Replied(const sim::LiveReply& r) override;
  bool AfterStep(double t, const eom::StateVector& x, const eom::StateVector& xdot, const eom::Controls& u, const eom::Outputs& y,
                 const sim::RowExtras& e, const autopilot::Autopilot& ap, const std::vector<autopilot::ModeEvent>& log) override;

 private:
  explicit Session(const SessionOptions& o);
  void PollSockets(double t);
  struct Source;
  struct Packet;
  /// Reads up to live_packets_drained_per_step datagrams and hands the newest
  /// live_packets_per_step of them to `take`, oldest first (session_controls.cc).
  template <class Take>
  void Drain(UdpReceiver& in, Source& src, Take take);
  void LogLimited(Source& s, double now_s);
  void TakeFgControls(const Packet& p, Source& src);
  void TakeJsonControls(const Packet& p, Source& src);
  /// Queues an action for the run (under m_): while frozen, a pending one of its kind is replaced
  /// (answered as superseded); past live_pending_commands, refused.
  CommandResult Enqueue(const sim::EventAction& a, std::uint64_t* ticket);
  void PushReply(std::uint64_t ticket, std::string why);  ///< under m_; the oldest dropped past the bound
  void MergeControls(const ControlInput& c);
  double WallSeconds() const;  ///< since the session started
  void Publish(double t, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y, const sim::RowExtras& e, const ApView& ap,
               const std::vector<autopilot::ModeEvent>& log);
  void SendFdm(const eom::StateVector& x, const eom::StateVector& xdot, const eom::Controls& u, const eom::Outputs& y, bool stall_warning);

  SessionOptions opt_;
  const sim::Scenario* sc_ = nullptr;
  std::optional<SitePlacement> placement_;
  std::unique_ptr<Pacer> pacer_;
  double pacer_step_s_ = 0.0;
  std::optional<UdpSender> fdm_;
  std::optional<UdpReceiver> ctrls_in_, controls_in_;
  long steps_ = 0, fdm_every_ = 1, panel_every_ = 1;
  long fdm_sent_ = 0, fdm_errors_ = 0;
  std::array<long, 2> bad_packets_{};
  std::optional<double> last_fg_stab_deg_;  ///< FlightGear's trim as last seen (its first value is not a command)
  std::array<double, 4> cockpit_throttle_{};  ///< the run's throttles after the last step (a packet's missing engines keep them)
  std::optional<std::array<double, 4>> last_fg_throttle_;  ///< FlightGear's levers as last seen (only their moves are the hand's)
  int stab_switch_ = 0;
  double stab_renewed_s_ = 0.0;  ///< when the held trim switch was last renewed (s since the session started)

  mutable std::mutex m_;
  mutable std::condition_variable state_cv_, reply_cv_;
  // Pending inputs, under m_.
  ControlInput pending_;
  std::vector<sim::EventAction> pending_actions_;
  std::vector<std::uint64_t> pending_tickets_;
  std::vector<std::uint64_t> applied_tickets_;  ///< this step's, in the order of the actions
  std::vector<std::pair<std::uint64_t, std::string>> replies_;
  std::uint64_t next_ticket_ = 1;
  std::optional<sim::LiveChanges::Weather> pending_weather_;
  std::optional<double> pending_wheel_stab_deg_;  ///< FlightGear's trim wheel moved there
  sim::LiveChanges::Weather weather_;
  bool frozen_ = false, quit_ = false;
  Next next_ = Next::kEnd;
  std::string reposition_;
  std::optional<double> pending_scale_;
  double step_wall_s_ = 0.0;
  bool replay_ = false;
  bool direct_ = false;  ///< the segment flies simulation.controls: direct (the column, wheel and pedals move nothing)  ///< a replay: nothing flies, so only freeze is taken  ///< one step's wall time at the present scale (a command waits for a step)
  // Stale-input watch and flood accounting (run thread).
  struct Source {
    const char* name;
    bool seen = false, stale = false;
    double last_t_s = 0.0;  ///< wall time of the last packet, s since the session started
    long refused = 0, dropped = 0;  ///< since the last note of them
    std::string last_refusal{};
    double logged_s = -1e300;  ///< when the last such note was made
  };
  struct Packet {
    std::vector<std::uint8_t> bytes;  ///< sized once
    std::size_t size = 0;
    bool truncated = false;
  };
  std::vector<Packet> packets_;  ///< live_packets_per_step of them, reused every step
  std::array<Source, 2> sources_{{{"FlightGear controls"}, {"JSON controls"}}};
  std::vector<std::string> notes_;  ///< for the run's log (stale, fresh again, bad packets)
  std::vector<std::string> alerts_;
  std::chrono::steady_clock::time_point wall0_;
  // The published state, under m_.
  std::string state_;
  sim::JsonWriter state_head_;  ///< the last state's object, open, without its outcome
  bool state_head_fresh_ = false;  ///< state_head_ is this segment's (Hold closes only that one)
  std::uint64_t state_version_ = 0;
  std::string outcome_;  ///< the segment's judged outcome once it ended (the state's "outcome")
  sim::LiveChanges* changes_ = nullptr;  ///< this step's, while BeforeStep fills it

  /// The published state: state_head_ closed with the outcome (under m_).
  std::string StateWithOutcome() const;
};

}  // namespace b720::realtime
