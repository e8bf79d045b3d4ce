// SPDX-License-Identifier: MIT
// The session's live inputs: the JSON controls message (--controls-in) and the sockets polled each
// step, FlightGear's controls packet among them.
#include "b720/realtime/session.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "b720/core/format.h"
#include "b720/core/units.h"
#include "b720/realtime/controls_mapping.h"
#include "b720/tables/common/realtime_constants.h"

namespace b720::realtime {
namespace {

using core::FormatNumber;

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

}  // namespace

std::optional<ControlInput> ParseControlInput(const std::string& text, std::string* err) {
  // nlohmann's lexer ends the input at a NUL: "{...}\0garbage" was taken as "{...}".
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    *err = "not JSON: a NUL byte at offset " + std::to_string(nul);
    return std::nullopt;
  }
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

template <class Take>
void Session::Drain(UdpReceiver& in, Source& src, Take take) {
  namespace tr = tables::common;
  const std::size_t keep = packets_.size();
  std::size_t n = 0;
  for (; n < static_cast<std::size_t>(tr::kLivePacketsDrainedPerStep); ++n) {
    Packet& p = packets_[n % keep];
    const UdpReceiver::Received r = in.Receive(p.bytes);
    if (r.status != UdpReceiver::Status::kDatagram) break;
    p.size = r.bytes;
    p.truncated = r.truncated;
  }
  // A flood parsed whole made steps seconds late: only the newest few are taken.
  const std::size_t first = n > keep ? n - keep : 0;
  src.dropped += static_cast<long>(first);
  for (std::size_t i = first; i < n; ++i) take(packets_[i % keep]);
}

void Session::LogLimited(Source& s, double now_s) {
  if ((s.refused == 0 && s.dropped == 0) || now_s - s.logged_s < tables::common::kLiveLogIntervalS) return;
  if (s.refused > 0) {
    notes_.push_back(std::string(s.name) + ": " + std::to_string(s.refused) + (s.refused == 1 ? " packet" : " packets") + " refused (the last: " +
                     s.last_refusal + ")");
  }
  if (s.dropped > 0) {
    notes_.push_back(std::string(s.name) + ": " + std::to_string(s.dropped) + " packets not taken (more than " +
                     FormatNumber(tables::common::kLivePacketsPerStep) + " a step: the newest are)");
  }
  s.refused = s.dropped = 0;
  s.logged_s = now_s;
}

void Session::TakeFgControls(const Packet& p, Source& src) {
  std::string err;
  const std::optional<FgControls> fg = p.truncated ? std::nullopt : DecodeCtrls(std::span<const std::uint8_t>(p.bytes.data(), p.size), &err);
  if (!fg) {
    ++src.refused;
    src.last_refusal = p.truncated ? "too long" : err;
    return;
  }
  if (src.stale) notes_.push_back(std::string(src.name) + ": input again");
  src.seen = true;
  src.stale = false;
  src.last_t_s = WallSeconds();
  // Through the cockpit's inputs only: column, wheel, pedals, throttles, flaps, gear, brakes.
  const std::lock_guard<std::mutex> lock(m_);
  eom::Controls u;
  u.cockpit = true;
  // FlightGear's throttle levers are the pilot's hand only when they move: every packet carries
  // them, and taking each cancelled the pilot's speed hold. The first packet says where they are;
  // a move of a lever FlightGear counts sets those it counts, the others left where the cockpit
  // has them (a packet with two engines set the other two to a default 0.5).
  u.throttle = pending_.throttle ? *pending_.throttle : cockpit_throttle_;
  ApplyFgControls(*fg, &u);
  pending_.column_in = u.column_in;
  pending_.wheel_deg = u.wheel_deg;
  pending_.pedal_in = u.pedal_in;
  const std::size_t counted = std::min<std::size_t>(fg->num_engines, 4);
  bool moved = false;
  for (std::size_t e = 0; e < counted; ++e) moved = moved || (last_fg_throttle_ && std::fabs(fg->throttle[e] - (*last_fg_throttle_)[e]) > 1e-9);
  if (counted > 0) {
    if (moved) pending_.throttle = u.throttle;
    last_fg_throttle_ = fg->throttle;
  }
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
    pending_wheel_stab_deg_ = stab;
  }
}

void Session::TakeJsonControls(const Packet& p, Source& src) {
  std::string err = p.truncated ? "longer than 2,048 bytes" : "";
  const std::optional<ControlInput> c =
      p.truncated ? std::nullopt : ParseControlInput(std::string(reinterpret_cast<const char*>(p.bytes.data()), p.size), &err);
  if (!c) {
    ++src.refused;
    src.last_refusal = err;
    return;
  }
  if (src.stale) notes_.push_back(std::string(src.name) + ": input again");
  src.seen = true;
  src.stale = false;
  src.last_t_s = WallSeconds();
  const std::lock_guard<std::mutex> lock(m_);
  MergeControls(*c);
}

void Session::PollSockets(double) {
  if (ctrls_in_) Drain(*ctrls_in_, sources_[0], [&](const Packet& p) { TakeFgControls(p, sources_[0]); });
  if (controls_in_) Drain(*controls_in_, sources_[1], [&](const Packet& p) { TakeJsonControls(p, sources_[1]); });
  const double now_s = WallSeconds();
  for (Source& s : sources_) {
    LogLimited(s, now_s);
    if (s.seen && !s.stale && now_s - s.last_t_s > opt_.stale_timeout_s) {
      s.stale = true;
      notes_.push_back("stale input: " + std::string(s.name) + ", no packet for " + FormatNumber(opt_.stale_timeout_s) + " s; its last values are held");
    }
  }
}

}  // namespace b720::realtime
