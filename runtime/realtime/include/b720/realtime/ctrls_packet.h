// SPDX-License-Identifier: MIT
#pragma once

// FlightGear's native controls packet (FGNetCtrls, protocol version 27: FlightGear 2020.3's
// src/Network/net_ctrls.hxx), what `fgfs --native-ctrls=socket,out,...` sends: the struct as
// FlightGear's compiler lays it out, each field in network byte order. On the 64-bit builds
// Debian ships (amd64, arm64) a double is 8-byte aligned, so the struct carries three 4-byte
// holes (after `version`, after `starter_power[]`, after `cross_feed`) and is 744 bytes; a
// 32-bit x86 build (doubles 4-aligned) would send 732 and is refused. Layout written from the
// header; no FlightGear code is used.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace b720::realtime {

inline constexpr std::uint32_t kFgNetCtrlsVersion = 27;  ///< FG_NET_CTRLS_VERSION of FlightGear 2020.3
inline constexpr std::size_t kCtrlsMaxEngines = 4;       ///< FGNetCtrls::FG_MAX_ENGINES
inline constexpr std::size_t kCtrlsMaxTanks = 8;         ///< FGNetCtrls::FG_MAX_TANKS
/// 101 uint32 (25 of them reserved) + 41 double + 3 x 4 bytes of alignment padding.
inline constexpr std::size_t kCtrlsPacketBytes = 101 * 4 + 41 * 8 + 3 * 4;
static_assert(kCtrlsPacketBytes == 744, "sizeof(FGNetCtrls) of FlightGear 2020.3 on a 64-bit build is 744 bytes");

using CtrlsPacket = std::array<std::uint8_t, kCtrlsPacketBytes>;

/// What b720 reads of an FGNetCtrls, in FlightGear's units and signs (its /controls properties,
/// which FlightGear clamps to these ranges before sending).
struct FgControls {
  double aileron = 0.0;   ///< -1..1, + roll right (wheel right)
  double elevator = 0.0;  ///< -1..1, + nose down (column forward; keyboard.xml "Elevator down" adds +0.05)
  double rudder = 0.0;    ///< -1..1, + yaw right (right pedal)
  double aileron_trim = 0.0, elevator_trim = 0.0, rudder_trim = 0.0;  ///< -1..1, same signs
  double flaps = 0.0;       ///< 0..1, flap lever
  double spoilers = 0.0;    ///< 0..1
  double speedbrake = 0.0;  ///< 0..1, speed-brake lever
  std::uint32_t num_engines = 0;
  std::array<double, kCtrlsMaxEngines> throttle{};  ///< 0..1
  std::array<double, kCtrlsMaxEngines> mixture{}, condition{};
  double brake_left = 0.0, brake_right = 0.0;                  ///< 0..1
  double copilot_brake_left = 0.0, copilot_brake_right = 0.0;  ///< 0..1
  double brake_parking = 0.0;                                  ///< 0..1
  bool gear_handle_down = false;
  std::uint32_t num_tanks = 0;
  // FlightGear's environment at the aircraft, sent for an external FDM to use.
  double wind_speed_kt = 0.0, wind_from_deg = 0.0, turbulence_norm = 0.0;
  double temperature_degC = 0.0, pressure_sea_level_inhg = 0.0;
  double ground_elevation_m = 0.0;     ///< FlightGear's scenery under the aircraft (hground)
  double magnetic_variation_deg = 0.0;
  bool icing = false;
  std::uint32_t speedup = 1;  ///< FlightGear's time multiplier
  std::uint32_t freeze = 0;   ///< bits: 0x01 master (paused), 0x02 position, 0x04 fuel
};

inline constexpr std::uint32_t kFreezeMaster = 0x01, kFreezePosition = 0x02, kFreezeFuel = 0x04;

/// Reads a packet FlightGear sent. Refuses, with `err` naming the field and value: a size other
/// than kCtrlsPacketBytes, another version, more engines or tanks than the header holds, and a
/// field b720 reads that is not finite or lies outside its range (a garbled packet).
[[nodiscard]] std::optional<FgControls> DecodeCtrls(std::span<const std::uint8_t> bytes, std::string* err);

/// The packet FlightGear would send for `c` (tests): version 27, what FgControls holds, every
/// other field and the padding zero. No allocation.
void EncodeCtrls(const FgControls& c, CtrlsPacket* out) noexcept;

}  // namespace b720::realtime
