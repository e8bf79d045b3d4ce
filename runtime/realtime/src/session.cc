// SPDX-License-Identifier: MIT
#include "b720/realtime/session.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "b720/autopilot/mode_logic.h"
#include "b720/model/aircraft_model.h"
#include "b720/realtime/controls_mapping.h"
#include "b720/realtime/fdm_packet.h"
#include "b720/output/json.h"
#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/common/realtime_constants.h"
#include "b720/core/units.h"

namespace b720::realtime {
namespace {

using core::FormatNumber;
using sim::JsonWriter;

double Seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

const char* RollModeKey(autopilot::RollMode m) {
  switch (m) {
    case autopilot::RollMode::kAttitude: return "attitude";
    case autopilot::RollMode::kHeading: return "heading";
    case autopilot::RollMode::kLocalizerArmed: return "localizer_armed";
    case autopilot::RollMode::kLocalizer: return "localizer";
  }
  return "attitude";
}
const char* PitchModeKey(autopilot::PitchMode m) {
  switch (m) {
    case autopilot::PitchMode::kAttitude: return "attitude";
    case autopilot::PitchMode::kAltitudeHold: return "altitude_hold";
    case autopilot::PitchMode::kGlideslope: return "glideslope";
    case autopilot::PitchMode::kFlare: return "flare";
    case autopilot::PitchMode::kGoAround: return "go_around";
  }
  return "attitude";
}

/// A number from a JSON field, finite, or an error naming the field.
bool Number(const nlohmann::json& j, const char* key, std::optional<double>* out, std::string* err) {
  if (!j.contains(key)) return true;
  const auto& v = j.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    *err = std::string("'") + key + "' must be a finite number";
    return false;
  }
  *out = v.get<double>();
  return true;
}

constexpr const char* kReplayRefusal = "a replay: the record plays as flown; only freeze is taken";

}  // namespace

ApView ViewOf(const autopilot::Autopilot& ap) {
  return ApView{ap.pitch_engaged(), ap.roll_engaged(), ap.yaw_engaged(), ap.roll_mode(), ap.pitch_mode(), ap.selection(), &ap.events()};
}

std::optional<ControlInput> ParseControlInput(const std::string& text, std::string* err) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    *err = "not JSON";
    return std::nullopt;
  }
  if (!j.is_object()) {
    *err = "a controls message is a JSON object";
    return std::nullopt;
  }
  static const char* const kKeys[] = {"column_in", "wheel_deg", "pedal_in", "throttle", "flaps_deg", "speed_brake_deg", "gear", "stab_trim"};
  for (const auto& item : j.items()) {
    const std::string& k = item.key();  // not a structured binding: clang 14 cannot capture one
    if (std::find_if(std::begin(kKeys), std::end(kKeys), [&](const char* x) { return k == x; }) == std::end(kKeys)) {
      *err = "unknown field '" + k + "' (column_in, wheel_deg, pedal_in, throttle, flaps_deg, speed_brake_deg, gear, stab_trim)";
      return std::nullopt;
    }
  }
  ControlInput c;
  if (!Number(j, "column_in", &c.column_in, err) || !Number(j, "wheel_deg", &c.wheel_deg, err) || !Number(j, "pedal_in", &c.pedal_in, err) ||
      !Number(j, "flaps_deg", &c.flaps_deg, err) || !Number(j, "speed_brake_deg", &c.speed_brake_deg, err)) {
    return std::nullopt;
  }
  if (j.contains("throttle")) {
    const auto& t = j.at("throttle");
    std::array<double, 4> th{};
    if (t.is_number() && std::isfinite(t.get<double>())) {
      th.fill(t.get<double>());
    } else if (t.is_array() && t.size() == 4 && std::all_of(t.begin(), t.end(), [](const auto& x) { return x.is_number() && std::isfinite(x.template get<double>()); })) {
      for (int e = 0; e < 4; ++e) th[e] = t[e].get<double>();
    } else {
      *err = "'throttle' is a number 0..1 or four of them [t1, t2, t3, t4]";
      return std::nullopt;
    }
    c.throttle = th;
  }
  if (j.contains("gear")) {
    const auto& g = j.at("gear");
    if (!g.is_string() || (g != "up" && g != "down")) {
      *err = "'gear' is \"up\" or \"down\"";
      return std::nullopt;
    }
    c.gear_down = g == "down";
  }
  if (j.contains("stab_trim")) {
    const auto& s = j.at("stab_trim");
    if (!s.is_number_integer() || s.get<double>() < -1.0 || s.get<double>() > 1.0) {  // get<int>() would wrap 4294967297 to 1
      *err = "'stab_trim' is -1 (nose down), 0 or 1 (nose up)";
      return std::nullopt;
    }
    c.stab_trim = s.get<int>();
  }
  return c;
}

Session::Session(const SessionOptions& o) : opt_(o), rx_(2048), wall0_(std::chrono::steady_clock::now()) {
  pending_actions_.reserve(16);
  pending_tickets_.reserve(16);
  applied_tickets_.reserve(16);
  notes_.reserve(8);
}
Session::~Session() = default;

std::unique_ptr<Session> Session::Open(const SessionOptions& o, std::string* err) {
  std::unique_ptr<Session> s(new Session(o));
  if (!o.fdm_host.empty()) {
    std::optional<UdpSender> u = UdpSender::Open(o.fdm_host, o.fdm_port, err);
    if (!u) return nullptr;
    s->fdm_.emplace(std::move(*u));
  }
  if (o.ctrls_in_port != 0) {
    std::optional<UdpReceiver> u = UdpReceiver::Open(o.bind_address, o.ctrls_in_port, err);
    if (!u) return nullptr;
    s->ctrls_in_.emplace(std::move(*u));
  }
  if (o.controls_in_port != 0) {
    std::optional<UdpReceiver> u = UdpReceiver::Open(o.bind_address, o.controls_in_port, err);
    if (!u) return nullptr;
    s->controls_in_.emplace(std::move(*u));
  }
  return s;
}

void Session::BeginSegment(const sim::Scenario& sc) {
  sc_ = &sc;
  placement_.emplace(opt_.site, sc.runway.threshold_north_ft, sc.runway.threshold_east_ft, sc.runway.heading_deg, sc.runway.elevation_ft);
  const double dt = 1.0 / sc.rate_hz;
  fdm_every_ = std::max(1L, std::lround(sc.rate_hz / opt_.fdm_rate_hz));
  panel_every_ = std::max(1L, std::lround(sc.rate_hz / opt_.panel_rate_hz));
  steps_ = 0;
  {
    const std::lock_guard<std::mutex> lock(m_);
    next_ = Next::kEnd;
    reposition_.clear();
    outcome_.clear();
    const environment::SteadyWind wind{sc.env.wind.steady_north_fps, sc.env.wind.steady_east_fps};
    weather_.wind_speed_kt = environment::WindSpeedKt(wind);
    weather_.wind_from_deg = environment::WindFromDeg(wind);
    weather_.isa_deviation_degC = sc.env.delta_t_degR / 1.8;
    weather_.turbulence = sc.turbulence;
    pending_ = ControlInput{};
    pending_actions_.clear();
    pending_tickets_.clear();
    pending_weather_.reset();
    step_wall_s_ = dt / opt_.time_scale;
    direct_ = !sc.cockpit;
  }
  // One pacer for the session: its figures cover every segment.
  if (!pacer_ || pacer_step_s_ != dt) {
    pacer_ = std::make_unique<Pacer>(dt, opt_.time_scale, opt_.max_catchup_steps);
    pacer_step_s_ = dt;
    pacer_->Start();
  } else {
    pacer_->Restart();
  }
}

void Session::BeginReplay(const sim::Scenario& sc) {
  {
    const std::lock_guard<std::mutex> lock(m_);
    replay_ = true;
  }
  sc_ = &sc;
  placement_.emplace(opt_.site, sc.runway.threshold_north_ft, sc.runway.threshold_east_ft, sc.runway.heading_deg, sc.runway.elevation_ft);
}

Session::Next Session::next() const {
  const std::lock_guard<std::mutex> lock(m_);
  return next_;
}
std::string Session::reposition_point() const {
  const std::lock_guard<std::mutex> lock(m_);
  return reposition_;
}

void Session::MergeControls(const ControlInput& c) {
  if (c.column_in) pending_.column_in = c.column_in;
  if (c.wheel_deg) pending_.wheel_deg = c.wheel_deg;
  if (c.pedal_in) pending_.pedal_in = c.pedal_in;
  if (c.throttle) pending_.throttle = c.throttle;
  if (c.flaps_deg) pending_.flaps_deg = c.flaps_deg;
  if (c.speed_brake_deg) pending_.speed_brake_deg = c.speed_brake_deg;
  if (c.gear_down) pending_.gear_down = c.gear_down;
  if (c.stab_trim) pending_.stab_trim = c.stab_trim;
}

CommandResult Session::Controls(const ControlInput& c) {
  const std::lock_guard<std::mutex> lock(m_);
  if (replay_) return {false, kReplayRefusal};
  if (direct_ && (c.column_in || c.wheel_deg || c.pedal_in)) {
    // Taken, the column would show on the panel and move no surface.
    return {false, "the scenario flies simulation.controls: direct (its surfaces from its inputs): the column, wheel and pedals act only with controls: cockpit"};
  }
  MergeControls(c);
  return {true, frozen_ ? "frozen: the controls move when the simulation resumes" : ""};
}

CommandResult Session::Autopilot(const sim::EventAction& a) { return Autopilot(std::vector<sim::EventAction>{a}); }

CommandResult Session::Autopilot(const std::vector<sim::EventAction>& actions) {
  std::unique_lock<std::mutex> lock(m_);
  if (replay_) return {false, kReplayRefusal};
  std::vector<std::uint64_t> tickets;
  for (const sim::EventAction& a : actions) {
    tickets.push_back(next_ticket_++);
    pending_actions_.push_back(a);
    pending_tickets_.push_back(tickets.back());
  }
  if (frozen_) return {true, "frozen: applied when the simulation resumes"};
  const auto replied = [&](std::uint64_t t) { return std::any_of(replies_.begin(), replies_.end(), [&](const auto& r) { return r.first == t; }); };
  const auto done = [&] { return std::all_of(tickets.begin(), tickets.end(), replied) || quit_; };
  // A step is up to 1 s of wall time at time scale 0.01: the wait is 1 s beyond one step.
  const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(1.0 + step_wall_s_));
  if (!reply_cv_.wait_for(lock, wait, done)) return {false, "the run did not take the action within a step and 1 s"};
  CommandResult res;
  for (const std::uint64_t t : tickets) {
    const auto it = std::find_if(replies_.begin(), replies_.end(), [&](const auto& r) { return r.first == t; });
    if (it == replies_.end()) return {false, "the session ended"};
    if (res.ok && !it->second.empty()) res = {false, it->second};
    replies_.erase(it);
  }
  return res;
}

CommandResult Session::Freeze(bool frozen) {
  {
    const std::lock_guard<std::mutex> lock(m_);
    frozen_ = frozen;
  }
  reply_cv_.notify_all();
  return {};
}

CommandResult Session::Reset() {
  {
    const std::lock_guard<std::mutex> lock(m_);
    if (replay_) return {false, kReplayRefusal};
    next_ = Next::kReset;
  }
  reply_cv_.notify_all();
  return {};
}

CommandResult Session::Reposition(const std::string& point) {
  {
    const std::lock_guard<std::mutex> lock(m_);
    if (replay_) return {false, kReplayRefusal};
    next_ = Next::kReposition;
    reposition_ = point;
  }
  reply_cv_.notify_all();
  return {};
}

CommandResult Session::Weather(const sim::LiveChanges::Weather& w) {
  const std::lock_guard<std::mutex> lock(m_);
  if (replay_) return {false, kReplayRefusal};
  pending_weather_ = w;
  weather_ = w;
  return {};
}

sim::LiveChanges::Weather Session::CurrentWeather() const {
  const std::lock_guard<std::mutex> lock(m_);
  return weather_;
}

CommandResult Session::FailEngine(int engine) {
  if (engine < 1 || engine > 4) return {false, "engines are 1 (left outboard) .. 4 (right outboard)"};
  sim::EventAction a{sim::EventAction::kEngineFail, static_cast<double>(engine), 0.0};
  const std::lock_guard<std::mutex> lock(m_);
  if (replay_) return {false, kReplayRefusal};
  pending_actions_.push_back(a);
  pending_tickets_.push_back(next_ticket_++);
  return {};
}

CommandResult Session::SetTimeScale(double s) {
  namespace tr = tables::common;
  if (!(s >= tr::kTimeScaleMin && s <= tr::kTimeScaleMax)) {
    return {false, "the time scale is " + core::FormatNumber(tr::kTimeScaleMin) + " .. " + core::FormatNumber(tr::kTimeScaleMax)};
  }
  const std::lock_guard<std::mutex> lock(m_);
  if (replay_) return {false, kReplayRefusal};
  pending_scale_ = s;
  return {};
}

void Session::Hold(const std::string& outcome) {
  std::unique_lock<std::mutex> lock(m_);
  outcome_ = outcome;
  if (!state_.empty()) {
    state_ = StateWithOutcome();
    ++state_version_;
  }
  state_cv_.notify_all();
  while (next_ == Next::kEnd && !quit_ && !(opt_.stop && *opt_.stop != 0)) reply_cv_.wait_for(lock, std::chrono::milliseconds(100));
}

std::string Session::StateWithOutcome() const {
  sim::JsonWriter w = state_head_;
  if (outcome_.empty()) w.Key("outcome").Null();
  else w.Key("outcome").Value(outcome_);
  w.EndObject();
  return w.str();
}

void Session::Quit() {
  {
    const std::lock_guard<std::mutex> lock(m_);
    quit_ = true;
  }
  reply_cv_.notify_all();
  state_cv_.notify_all();
}

std::string Session::State(std::uint64_t* version) const {
  const std::lock_guard<std::mutex> lock(m_);
  if (version) *version = state_version_;
  return state_;
}

bool Session::WaitForState(std::uint64_t version, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(m_);
  return state_cv_.wait_for(lock, timeout, [&] { return state_version_ > version || quit_; }) && !quit_;
}

std::string Session::LimitsJson() const {
  JsonWriter w;
  auto range = [&](const char* k, sim::Channel c) {
    const sim::Travel t = sim::TravelOf(c);
    w.Key(k).BeginArray().Value(t.lo).Value(t.hi).EndArray();
  };
  w.BeginObject();
  range("column_in", sim::Channel::kColumn);
  range("wheel_deg", sim::Channel::kWheel);
  range("pedal_in", sim::Channel::kPedal);
  range("flaps_deg", sim::Channel::kFlaps);
  range("speed_brake_deg", sim::Channel::kAirbrake);
  range("throttle", sim::Channel::kThrottle);
  w.EndObject();
  return w.str();
}

PacingStats Session::Pacing() const { return pacer_ ? pacer_->Stats() : PacingStats{}; }

double Session::time_scale() const {
  const std::lock_guard<std::mutex> lock(m_);
  return opt_.time_scale;
}

void Session::PollSockets(double) {
  const double now_s = Seconds(std::chrono::steady_clock::now() - wall0_);
  auto seen = [&](Source& s) {
    if (s.stale) notes_.push_back(std::string(s.name) + ": input again");
    s.seen = true;
    s.stale = false;
    s.last_t_s = now_s;
  };
  if (ctrls_in_) {
    for (;;) {
      const UdpReceiver::Received r = ctrls_in_->Receive(rx_);
      if (r.status != UdpReceiver::Status::kDatagram) break;
      std::string err;
      const std::optional<FgControls> fg = r.truncated ? std::nullopt : DecodeCtrls(std::span<const std::uint8_t>(rx_.data(), r.bytes), &err);
      if (!fg) {
        if (bad_packets_[0]++ % 1000 == 0) notes_.push_back("FlightGear controls: packet refused (" + (r.truncated ? "too long" : err) + ")");
        continue;
      }
      seen(sources_[0]);
      // Through the cockpit's inputs only: column, wheel, pedals, throttles, flaps, gear, brakes.
      eom::Controls u;
      u.cockpit = true;
      ApplyFgControls(*fg, &u);
      const std::lock_guard<std::mutex> lock(m_);
      pending_.column_in = u.column_in;
      pending_.wheel_deg = u.wheel_deg;
      pending_.pedal_in = u.pedal_in;
      pending_.throttle = u.throttle;
      pending_.flaps_deg = u.flap_cmd_deg;
      pending_.gear_down = u.gear_cmd > 0.5;
      pending_.speed_brake_deg = u.airbrake_cmd_deg;
      const double stab = StabilizerDegFromFgTrim(fg->elevator_trim);
      // FlightGear's trim starts at its own 0 (-5.75 deg here): the first value is taken as where
      // the trim wheel is, and only its movements trim the stabilizer.
      if (!last_fg_stab_deg_) {
        last_fg_stab_deg_ = stab;
      } else if (std::fabs(stab - *last_fg_stab_deg_) > 1e-9) {
        last_fg_stab_deg_ = stab;
        pending_actions_.push_back(sim::EventAction{sim::EventAction::kStabilizer, stab, 0.0});
        pending_tickets_.push_back(next_ticket_++);
      }
    }
  }
  if (controls_in_) {
    for (;;) {
      const UdpReceiver::Received r = controls_in_->Receive(rx_);
      if (r.status != UdpReceiver::Status::kDatagram) break;
      std::string err = r.truncated ? "longer than 2,048 bytes" : "";
      const std::optional<ControlInput> c =
          r.truncated ? std::nullopt : ParseControlInput(std::string(reinterpret_cast<const char*>(rx_.data()), r.bytes), &err);
      if (!c) {
        if (bad_packets_[1]++ % 1000 == 0) notes_.push_back("JSON controls: packet refused (" + err + ")");
        continue;
      }
      seen(sources_[1]);
      const std::lock_guard<std::mutex> lock(m_);
      MergeControls(*c);
    }
  }
  for (Source& s : sources_) {
    if (s.seen && !s.stale && now_s - s.last_t_s > opt_.stale_timeout_s) {
      s.stale = true;
      notes_.push_back("stale input: " + std::string(s.name) + ", no packet for " + FormatNumber(opt_.stale_timeout_s) + " s; its last values are held");
    }
  }
}

void Session::BeforeStep(double t, sim::LiveChanges* c) {
  PollSockets(t);
  const std::lock_guard<std::mutex> lock(m_);
  c->column_in = pending_.column_in;
  c->wheel_deg = pending_.wheel_deg;
  c->pedal_in = pending_.pedal_in;
  c->throttle = pending_.throttle;
  c->flaps_deg = pending_.flaps_deg;
  if (pending_.gear_down) c->gear = *pending_.gear_down ? 1.0 : 0.0;
  c->airbrake_deg = pending_.speed_brake_deg;
  const double now_s = Seconds(std::chrono::steady_clock::now() - wall0_);
  if (pending_.stab_trim) {
    stab_switch_ = *pending_.stab_trim;
    stab_renewed_s_ = now_s;
  } else if (stab_switch_ != 0 && now_s - stab_renewed_s_ > tables::common::kStabTrimHoldTimeoutS) {
    // Held, but no longer renewed: the hand that held it is gone.
    stab_switch_ = 0;
    c->notes.push_back("stabilizer trim switch released: not renewed for " + FormatNumber(tables::common::kStabTrimHoldTimeoutS) + " s");
  }
  c->stab_trim = stab_switch_;
  // Positions are held by the run once set; only what changed is passed again.
  pending_ = ControlInput{};
  c->actions.insert(c->actions.end(), pending_actions_.begin(), pending_actions_.end());
  applied_tickets_.assign(pending_tickets_.begin(), pending_tickets_.end());
  pending_actions_.clear();
  pending_tickets_.clear();
  if (pending_weather_) {
    c->weather = *pending_weather_;
    pending_weather_.reset();
  }
  c->notes.insert(c->notes.end(), notes_.begin(), notes_.end());
  notes_.clear();
  if (pending_scale_ && pacer_) {
    pacer_->SetTimeScale(*pending_scale_);
    opt_.time_scale = *pending_scale_;
    step_wall_s_ = pacer_step_s_ / opt_.time_scale;
    pending_scale_.reset();
  }
}

void Session::Replied(const sim::LiveReply& r) {
  {
    const std::lock_guard<std::mutex> lock(m_);
    for (std::size_t i = 0; i < applied_tickets_.size() && i < r.refusals.size(); ++i) replies_.emplace_back(applied_tickets_[i], r.refusals[i]);
    // Replies nobody waits for (a frozen session's, an engine failure's) do not pile up.
    if (replies_.size() > 64) replies_.erase(replies_.begin(), replies_.begin() + static_cast<long>(replies_.size() - 64));
    applied_tickets_.clear();
  }
  reply_cv_.notify_all();
}

void Session::SendFdm(const eom::StateVector& x, const eom::StateVector& xdot, const eom::Controls& u, const eom::Outputs& y) {
  FdmPacket p;
  EncodeFdm(FdmFrameFromState(x, xdot, u, y, *placement_, opt_.vertical), &p);
  if (fdm_->Send(p)) {
    ++fdm_sent_;
  } else if (fdm_errors_++ % 1000 == 0) {
    notes_.push_back("FlightGear FDM output to " + fdm_->address() + ": " + fdm_->ErrorText());
  }
}

bool Session::AfterStep(double t, const eom::StateVector& x, const eom::StateVector& xdot, const eom::Controls& u, const eom::Outputs& y,
                        const sim::RowExtras& e,
                        const autopilot::Autopilot& ap, const std::vector<autopilot::ModeEvent>& log) {
  ++steps_;
  if (fdm_ && steps_ % fdm_every_ == 0) SendFdm(x, xdot, u, y);
  if (steps_ % panel_every_ == 0) Publish(t, x, u, y, e, ViewOf(ap), log);
  pacer_->EndStep();
  auto ended = [&] { return quit_ || next_ != Next::kEnd || (opt_.stop && *opt_.stop != 0); };
  std::unique_lock<std::mutex> lock(m_);
  if (frozen_ && !ended()) {
    pacer_->Freeze();
    while (frozen_ && !ended()) {
      lock.unlock();
      Publish(t, x, u, y, e, ViewOf(ap), log);  // the panel shows the frozen state, and FROZEN
      PollSockets(t);                   // inputs keep arriving; stale ones are still told
      lock.lock();
      reply_cv_.wait_for(lock, std::chrono::milliseconds(100), [&] { return !frozen_ || ended(); });
    }
    pacer_->Resume();
  }
  return !ended();
}

void Session::Show(double t, const eom::StateVector& x, const eom::StateVector& xdot, const eom::Controls& u, const eom::Outputs& y,
                   const sim::RowExtras& e, const ApView& ap, const std::vector<autopilot::ModeEvent>& log) {
  if (fdm_) SendFdm(x, xdot, u, y);
  Publish(t, x, u, y, e, ap, log);
}

bool Session::frozen() const {
  const std::lock_guard<std::mutex> lock(m_);
  return frozen_;
}

void Session::Publish(double t, const eom::StateVector& x, const eom::Controls& u, const eom::Outputs& y, const sim::RowExtras& e, const ApView& ap,
                      const std::vector<autopilot::ModeEvent>& log) {
  using namespace eom;
  using units::RadToDeg;
  namespace ti = tables::autopilot;
  const PacingStats ps = pacer_ ? pacer_->Stats() : PacingStats{};
  JsonWriter w;
  w.BeginObject();
  bool frozen = false;
  double scale = 1.0;
  {
    const std::lock_guard<std::mutex> lock(m_);
    frozen = frozen_;
    scale = opt_.time_scale;
  }
  w.Key("t_s").Value(t).Key("frozen").Value(frozen).Key("time_scale").Value(scale).Key("scenario").Value(sc_->name);
  // b720 has no pitot-static model: the indicated airspeed shown is the equivalent airspeed
  // (within about 1 kt of calibrated below 10,000 ft at these speeds).
  w.Key("ias_kt").Value(y.ve_kt).Key("ve_kt").Value(y.ve_kt).Key("tas_kt").Value(units::FpsToKt(x[kTrueAirspeedFps])).Key("mach").Value(y.mach);
  w.Key("alt_ft").Value(x[kAltitudeFt]).Key("h_gear_ft").Value(y.h_gear_ft).Key("vs_fpm").Value(y.h_dot_fps * 60.0);
  w.Key("pitch_deg").Value(RadToDeg(x[kThetaRad])).Key("bank_deg").Value(RadToDeg(x[kPhiRad]));
  w.Key("heading_deg").Value(std::fmod(RadToDeg(x[kPsiRad]) + 720.0, 360.0)).Key("track_deg").Value(std::fmod(RadToDeg(y.track_rad) + 720.0, 360.0));
  w.Key("alpha_deg").Value(RadToDeg(x[kAlphaRad])).Key("beta_deg").Value(RadToDeg(x[kBetaRad])).Key("gamma_deg").Value(RadToDeg(y.gamma_rad));
  w.Key("n_z").Value(y.n_z).Key("ground_speed_kt").Value(units::FpsToKt(y.ground_speed_fps));
  {
    const ils::IlsSignals& il = e.ils;
    static const char* const kMarker[] = {"none", "outer", "middle", "inner"};
    const double to_go = -il.along_ft, lit = tables::common::kMarkerLitHalfLengthFt;
    const bool active = std::fabs(to_go - ti::kOuterMarkerDistanceFt) < lit || std::fabs(to_go - ti::kMiddleMarkerDistanceFt) < lit ||
                        std::fabs(to_go - ti::kInnerMarkerDistanceFt) < lit;
    const char* over = std::fabs(to_go - ti::kOuterMarkerDistanceFt) < lit    ? "outer"
                       : std::fabs(to_go - ti::kMiddleMarkerDistanceFt) < lit ? "middle"
                       : std::fabs(to_go - ti::kInnerMarkerDistanceFt) < lit  ? "inner"
                                                                              : kMarker[static_cast<int>(il.last_marker_passed)];
    w.Key("ils").BeginObject().Key("loc_dots").Value(il.loc_dots).Key("gs_dots").Value(il.gs_dots).Key("along_ft").Value(il.along_ft);
    w.Key("cross_ft").Value(il.cross_ft).Key("height_ft").Value(il.height_ft).Key("marker").Value(over).Key("marker_active").Value(active);
    w.Key("glideslope_angle_deg").Value(ti::kGlideslopeAngleDeg + sc_->runway.glideslope_angle_error_deg).EndObject();
  }
  {
    const autopilot::Selection& s = ap.selection;
    w.Key("ap").BeginObject().Key("pitch_engaged").Value(ap.pitch_engaged).Key("roll_engaged").Value(ap.roll_engaged);
    w.Key("yaw_engaged").Value(ap.yaw_engaged).Key("roll_mode").Value(RollModeKey(ap.roll_mode)).Key("pitch_mode").Value(PitchModeKey(ap.pitch_mode));
    w.Key("selectors").BeginObject().Key("manual").Value(s.manual).Key("localizer").Value(s.localizer).Key("alt_hold").Value(s.alt_hold);
    w.Key("gs_auto").Value(s.gs_auto).Key("gs_man").Value(s.gs_man).EndObject();
    w.Key("theta_cmd_deg").Value(e.theta_cmd_deg).Key("phi_cmd_deg").Value(e.phi_cmd_deg).Key("speed_target_kt").Value(e.pilot_speed_cmd_kt);
    w.EndObject();
  }
  w.Key("engines").BeginArray();
  for (int k = 0; k < 4; ++k) {
    w.BeginObject().Key("throttle").Value(u.throttle[k]).Key("thrust_lbf").Value(x[kThrust1Lbf + k]).Key("failed").Value(u.engine_failed[k]).EndObject();
  }
  w.EndArray();
  w.Key("config").BeginObject().Key("flaps_deg").Value(x[kFlapDeg]).Key("flap_cmd_deg").Value(u.flap_cmd_deg).Key("gear").Value(x[kGear]);
  w.Key("gear_cmd").Value(u.gear_cmd).Key("speed_brake_deg").Value(x[kAirbrakeDeg]).Key("stabilizer_deg").Value(x[kStabilizerDeg]).EndObject();
  w.Key("controls").BeginObject().Key("column_in").Value(u.column_in).Key("wheel_deg").Value(u.wheel_deg).Key("pedal_in").Value(u.pedal_in);
  w.Key("elevator_deg").Value(y.elevator_deg).Key("aileron_deg").Value(y.aileron_deg).Key("rudder_deg").Value(y.rudder_deg);
  w.Key("stick_force_lbf").Value(y.stick_force_lbf).Key("wheel_force_lbf").Value(y.wheel_force_lbf).Key("pedal_force_lbf").Value(y.pedal_force_lbf);
  w.EndObject();
  w.Key("position").BeginObject().Key("north_ft").Value(x[kNorthFt]).Key("east_ft").Value(x[kEastFt]).EndObject();
  const ils::Runway& r = sc_->runway;
  w.Key("runway").BeginObject().Key("heading_deg").Value(r.heading_deg).Key("length_ft").Value(r.length_ft).Key("width_ft").Value(r.width_ft);
  w.Key("threshold_north_ft").Value(r.threshold_north_ft).Key("threshold_east_ft").Value(r.threshold_east_ft).Key("elevation_ft").Value(r.elevation_ft);
  w.EndObject();
  {
    // The weather in force (what the instructor changes from).
    const sim::LiveChanges::Weather wx = CurrentWeather();
    static const char* const kIntensity[] = {"light", "moderate", "severe"};
    w.Key("weather").BeginObject().Key("wind_from_deg").Value(wx.wind_from_deg).Key("wind_speed_kt").Value(wx.wind_speed_kt);
    w.Key("isa_deviation_degC").Value(wx.isa_deviation_degC).Key("turbulence");
    if (!wx.turbulence.on) w.Value("off");
    else if (wx.turbulence.w20_kt || wx.turbulence.sigma_fps) w.Value("scenario");
    else w.Value(kIntensity[static_cast<int>(wx.turbulence.intensity)]);
    w.EndObject();
  }
  w.Key("alerts").BeginArray();
  for (const Source& s : sources_) {
    if (s.stale) w.Value("stale input: " + std::string(s.name) + ", no packet for more than " + FormatNumber(opt_.stale_timeout_s) + " s");
  }
  if (fdm_errors_ > 0) w.Value("FlightGear FDM output: " + std::to_string(fdm_errors_) + " packets not sent");
  w.EndArray();
  // The last 14 lines of the log (what the panel has room for): scenario, pilot, panel and
  // autopilot events, in time order.
  {
    std::vector<const autopilot::ModeEvent*> last;
    static const std::vector<autopilot::ModeEvent> kNone;
    const auto& ae = ap.events ? *ap.events : kNone;
    for (std::size_t i = log.size() > 14 ? log.size() - 14 : 0; i < log.size(); ++i) last.push_back(&log[i]);
    for (std::size_t i = ae.size() > 14 ? ae.size() - 14 : 0; i < ae.size(); ++i) last.push_back(&ae[i]);
    std::stable_sort(last.begin(), last.end(), [](const auto* a, const auto* b) { return a->t_s < b->t_s; });
    w.Key("log").BeginArray();
    for (std::size_t i = last.size() > 14 ? last.size() - 14 : 0; i < last.size(); ++i) {
      w.BeginObject().Key("t_s").Value(last[i]->t_s).Key("what").Value(last[i]->what).EndObject();
    }
    w.EndArray();
  }
  w.Key("realtime").BeginObject().Key("frames").Value(ps.frames).Key("overruns").Value(ps.overruns).Key("slips").Value(ps.slips);
  w.Key("max_late_ms").Value(ps.max_late_ms).EndObject();
  {
    // The state without its outcome is kept as a writer, so that Hold can give the last state its
    // outcome by writing the value, not by editing the text.
    const std::lock_guard<std::mutex> lock(m_);
    state_head_ = w;
    state_ = StateWithOutcome();
    ++state_version_;
  }
  state_cv_.notify_all();
}

}  // namespace b720::realtime
