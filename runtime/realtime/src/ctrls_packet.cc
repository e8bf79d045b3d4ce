// SPDX-License-Identifier: MIT
// FGNetCtrls version 27. The decoder reads each field at its byte offset; the encoder walks the
// header's field order and pads each double to an 8-byte boundary, the compiler's rule. The two
// statements of the layout meet in the round-trip tests.
#include "b720/realtime/ctrls_packet.h"

#include "b720/core/format.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>

namespace b720::realtime {
namespace {

// Byte offsets of FGNetCtrls (version 27) on a 64-bit build, from net_ctrls.hxx: uint32 4 bytes,
// double 8 bytes on an 8-byte boundary. Fields b720 does not read are named for the record.
namespace off {
// clang-format off
constexpr std::size_t
    kVersion = 0,  // then 4 bytes of padding
    kAileron = 8, kElevator = 16, kRudder = 24, kAileronTrim = 32, kElevatorTrim = 40, kRudderTrim = 48,
    kFlaps = 56, kSpoilers = 64, kSpeedbrake = 72,
    kFlapsPower = 80, kFlapMotorOk = 84,
    kNumEngines = 88, kMasterBat = 92, kMasterAlt = 108, kMagnetos = 124, kStarterPower = 140,  // then 4 bytes of padding
    kThrottle = 160, kMixture = 192, kCondition = 224, kFuelPumpPower = 256, kPropAdvance = 272,
    kFeedTankTo = 304, kReverse = 320,
    kEngineOk = 336, kMagLeftOk = 352, kMagRightOk = 368, kSparkPlugsOk = 384, kOilPressStatus = 400, kFuelPumpOk = 416,
    kNumTanks = 432, kFuelSelector = 436, kXferPump = 468, kCrossFeed = 488,  // then 4 bytes of padding
    kBrakeLeft = 496, kBrakeRight = 504, kCopilotBrakeLeft = 512, kCopilotBrakeRight = 520, kBrakeParking = 528,
    kGearHandle = 536, kMasterAvionics = 540,
    kComm1 = 544, kComm2 = 552, kNav1 = 560, kNav2 = 568,
    kWindSpeedKt = 576, kWindDirDeg = 584, kTurbulenceNorm = 592, kTempC = 600, kPressInhg = 608,
    kHground = 616, kMagvar = 624, kIcing = 632, kSpeedup = 636, kFreeze = 640,
    kReserved = 644, kEnd = 744;
// clang-format on
}  // namespace off
static_assert(off::kEnd == kCtrlsPacketBytes);
// Each field ends where the next begins (4-byte holes where a double needs an 8-byte boundary):
// a slip in the table above fails here.
namespace off {
constexpr std::size_t kU = 4, kD = 8, kE = kCtrlsMaxEngines;
static_assert(kAileron == kVersion + kU + 4 && kElevator == kAileron + kD && kRudder == kElevator + kD &&
              kAileronTrim == kRudder + kD && kElevatorTrim == kAileronTrim + kD && kRudderTrim == kElevatorTrim + kD &&
              kFlaps == kRudderTrim + kD && kSpoilers == kFlaps + kD && kSpeedbrake == kSpoilers + kD);
static_assert(kFlapsPower == kSpeedbrake + kD && kFlapMotorOk == kFlapsPower + kU && kNumEngines == kFlapMotorOk + kU &&
              kMasterBat == kNumEngines + kU && kMasterAlt == kMasterBat + kE * kU && kMagnetos == kMasterAlt + kE * kU &&
              kStarterPower == kMagnetos + kE * kU && kThrottle == kStarterPower + kE * kU + 4);
static_assert(kMixture == kThrottle + kE * kD && kCondition == kMixture + kE * kD &&
              kFuelPumpPower == kCondition + kE * kD && kPropAdvance == kFuelPumpPower + kE * kU &&
              kFeedTankTo == kPropAdvance + kE * kD && kReverse == kFeedTankTo + 4 * kU && kEngineOk == kReverse + 4 * kU &&
              kMagLeftOk == kEngineOk + kE * kU && kMagRightOk == kMagLeftOk + kE * kU &&
              kSparkPlugsOk == kMagRightOk + kE * kU && kOilPressStatus == kSparkPlugsOk + kE * kU &&
              kFuelPumpOk == kOilPressStatus + kE * kU && kNumTanks == kFuelPumpOk + kE * kU);
static_assert(kFuelSelector == kNumTanks + kU && kXferPump == kFuelSelector + kCtrlsMaxTanks * kU &&
              kCrossFeed == kXferPump + 5 * kU && kBrakeLeft == kCrossFeed + kU + 4 && kBrakeRight == kBrakeLeft + kD &&
              kCopilotBrakeLeft == kBrakeRight + kD && kCopilotBrakeRight == kCopilotBrakeLeft + kD &&
              kBrakeParking == kCopilotBrakeRight + kD && kGearHandle == kBrakeParking + kD &&
              kMasterAvionics == kGearHandle + kU && kComm1 == kMasterAvionics + kU);
static_assert(kComm2 == kComm1 + kD && kNav1 == kComm2 + kD && kNav2 == kNav1 + kD && kWindSpeedKt == kNav2 + kD &&
              kWindDirDeg == kWindSpeedKt + kD && kTurbulenceNorm == kWindDirDeg + kD && kTempC == kTurbulenceNorm + kD &&
              kPressInhg == kTempC + kD && kHground == kPressInhg + kD && kMagvar == kHground + kD &&
              kIcing == kMagvar + kD && kSpeedup == kIcing + kU && kFreeze == kSpeedup + kU &&
              kReserved == kFreeze + kU && kEnd == kReserved + 25 * kU, "RESERVED_SPACE is 25 uint32");
}  // namespace off

constexpr const char* kThrottleNames[] = {"throttle[0]", "throttle[1]", "throttle[2]", "throttle[3]"};
constexpr const char* kMixtureNames[] = {"mixture[0]", "mixture[1]", "mixture[2]", "mixture[3]"};
constexpr const char* kConditionNames[] = {"condition[0]", "condition[1]", "condition[2]", "condition[3]"};

std::uint32_t LoadU32(const std::uint8_t* b, std::size_t at) noexcept {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) | (std::uint32_t{b[at + 2]} << 8) |
         std::uint32_t{b[at + 3]};
}
double LoadF64(const std::uint8_t* b, std::size_t at) noexcept {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) v = (v << 8) | b[at + i];
  return std::bit_cast<double>(v);
}

/// The encoder's cursor: big-endian words, doubles on 8-byte boundaries (zero-filled holes).
class Writer {
 public:
  explicit Writer(std::uint8_t* p) noexcept : base_(p), at_(0) {}
  void U32(std::uint32_t v) noexcept {
    for (int i = 0; i < 4; ++i) base_[at_ + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
    at_ += 4;
  }
  void U32s(std::size_t n, const std::uint32_t* v = nullptr) noexcept {
    for (std::size_t i = 0; i < n; ++i) U32(v != nullptr ? v[i] : 0u);
  }
  void F64(double v) noexcept {
    while (at_ % 8 != 0) base_[at_++] = 0;
    const std::uint64_t b = std::bit_cast<std::uint64_t>(v);
    for (int i = 0; i < 8; ++i) base_[at_ + i] = static_cast<std::uint8_t>(b >> (56 - 8 * i));
    at_ += 8;
  }
  template <std::size_t N>
  void F64s(const std::array<double, N>& a) noexcept {
    for (double v : a) F64(v);
  }
  std::size_t at() const noexcept { return at_; }

 private:
  std::uint8_t* base_;
  std::size_t at_;
};


/// Reads one double and checks it: finite and within [lo, hi] (FlightGear clamps its controls
/// there, so anything else is a garbled packet). False with `err` naming the field.
bool Read(const std::uint8_t* b, std::size_t at, const char* name, double lo, double hi, double* out,
          std::string* err) {
  const double v = LoadF64(b, at);
  if (!std::isfinite(v)) {
    *err = std::string("FGNetCtrls ") + name + " = " + core::FormatShortest(v) + " is not a finite number (garbled packet?)";
    return false;
  }
  // A hair of slack for a sender that rounds.
  if (v < lo - 1e-9 || v > hi + 1e-9) {
    *err = std::string("FGNetCtrls ") + name + " = " + core::FormatShortest(v) + " outside [" + core::FormatShortest(lo) + ", " + core::FormatShortest(hi) +
           "] (garbled packet?)";
    return false;
  }
  *out = v;
  return true;
}

}  // namespace

std::optional<FgControls> DecodeCtrls(std::span<const std::uint8_t> bytes, std::string* err) {
  if (bytes.size() != kCtrlsPacketBytes) {
    *err = "FGNetCtrls packet of " + std::to_string(bytes.size()) + " bytes; version " +
           std::to_string(kFgNetCtrlsVersion) + " from a 64-bit FlightGear 2020.3 is exactly " +
           std::to_string(kCtrlsPacketBytes) + " bytes";
    return std::nullopt;
  }
  const std::uint8_t* b = bytes.data();
  const std::uint32_t version = LoadU32(b, off::kVersion);
  if (version != kFgNetCtrlsVersion) {
    *err = "FGNetCtrls version " + std::to_string(version) + "; expected " + std::to_string(kFgNetCtrlsVersion) +
           " (FlightGear 2020.3)";
    return std::nullopt;
  }
  FgControls c;
  c.num_engines = LoadU32(b, off::kNumEngines);
  c.num_tanks = LoadU32(b, off::kNumTanks);
  if (c.num_engines > kCtrlsMaxEngines || c.num_tanks > kCtrlsMaxTanks) {
    *err = "FGNetCtrls counts out of range: num_engines " + std::to_string(c.num_engines) + " (max 4), num_tanks " +
           std::to_string(c.num_tanks) + " (max 8)";
    return std::nullopt;
  }
  constexpr double kInf = std::numeric_limits<double>::max();  // any finite value
  bool ok = Read(b, off::kAileron, "aileron", -1.0, 1.0, &c.aileron, err) &&
            Read(b, off::kElevator, "elevator", -1.0, 1.0, &c.elevator, err) &&
            Read(b, off::kRudder, "rudder", -1.0, 1.0, &c.rudder, err) &&
            Read(b, off::kAileronTrim, "aileron_trim", -1.0, 1.0, &c.aileron_trim, err) &&
            Read(b, off::kElevatorTrim, "elevator_trim", -1.0, 1.0, &c.elevator_trim, err) &&
            Read(b, off::kRudderTrim, "rudder_trim", -1.0, 1.0, &c.rudder_trim, err) &&
            Read(b, off::kFlaps, "flaps", 0.0, 1.0, &c.flaps, err) &&
            Read(b, off::kSpoilers, "spoilers", 0.0, 1.0, &c.spoilers, err) &&
            Read(b, off::kSpeedbrake, "speedbrake", 0.0, 1.0, &c.speedbrake, err) &&
            Read(b, off::kBrakeLeft, "brake_left", 0.0, 1.0, &c.brake_left, err) &&
            Read(b, off::kBrakeRight, "brake_right", 0.0, 1.0, &c.brake_right, err) &&
            Read(b, off::kCopilotBrakeLeft, "copilot_brake_left", 0.0, 1.0, &c.copilot_brake_left, err) &&
            Read(b, off::kCopilotBrakeRight, "copilot_brake_right", 0.0, 1.0, &c.copilot_brake_right, err) &&
            Read(b, off::kBrakeParking, "brake_parking", 0.0, 1.0, &c.brake_parking, err) &&
            // The environment fields only need to be numbers.
            Read(b, off::kWindSpeedKt, "wind_speed_kt", -kInf, kInf, &c.wind_speed_kt, err) &&
            Read(b, off::kWindDirDeg, "wind_dir_deg", -kInf, kInf, &c.wind_from_deg, err) &&
            Read(b, off::kTurbulenceNorm, "turbulence_norm", -kInf, kInf, &c.turbulence_norm, err) &&
            Read(b, off::kTempC, "temp_c", -kInf, kInf, &c.temperature_degC, err) &&
            Read(b, off::kPressInhg, "press_inhg", -kInf, kInf, &c.pressure_sea_level_inhg, err) &&
            Read(b, off::kHground, "hground", -kInf, kInf, &c.ground_elevation_m, err) &&
            Read(b, off::kMagvar, "magvar", -kInf, kInf, &c.magnetic_variation_deg, err);
  for (std::size_t i = 0; ok && i < kCtrlsMaxEngines; ++i) {
    // Only the valid engines' levers are held to 0..1; FlightGear sends all four.
    const double lo = i < c.num_engines ? 0.0 : -kInf, hi = i < c.num_engines ? 1.0 : kInf;
    ok = Read(b, off::kThrottle + 8 * i, kThrottleNames[i], lo, hi, &c.throttle[i], err) &&
         Read(b, off::kMixture + 8 * i, kMixtureNames[i], lo, hi, &c.mixture[i], err) &&
         Read(b, off::kCondition + 8 * i, kConditionNames[i], lo, hi, &c.condition[i], err);
  }
  if (!ok) return std::nullopt;
  c.gear_handle_down = LoadU32(b, off::kGearHandle) != 0;
  c.icing = LoadU32(b, off::kIcing) != 0;
  c.speedup = LoadU32(b, off::kSpeedup);
  c.freeze = LoadU32(b, off::kFreeze);
  return c;
}

void EncodeCtrls(const FgControls& c, CtrlsPacket* out) noexcept {
  Writer w(out->data());
  w.U32(kFgNetCtrlsVersion);
  w.F64(c.aileron);
  w.F64(c.elevator);
  w.F64(c.rudder);
  w.F64(c.aileron_trim);
  w.F64(c.elevator_trim);
  w.F64(c.rudder_trim);
  w.F64(c.flaps);
  w.F64(c.spoilers);
  w.F64(c.speedbrake);
  w.U32s(2);  // flaps_power, flap_motor_ok
  w.U32(c.num_engines);
  w.U32s(4 * kCtrlsMaxEngines);  // master_bat, master_alt, magnetos, starter_power
  w.F64s(c.throttle);
  w.F64s(c.mixture);
  w.F64s(c.condition);
  w.U32s(kCtrlsMaxEngines);  // fuel_pump_power
  w.F64s(std::array<double, kCtrlsMaxEngines>{});  // prop_advance
  w.U32s(4 + 4);                                   // feed_tank_to[4], reverse[4]
  w.U32s(6 * kCtrlsMaxEngines);  // engine_ok, mag_left_ok, mag_right_ok, spark_plugs_ok, oil_press_status, fuel_pump_ok
  w.U32(c.num_tanks);
  w.U32s(kCtrlsMaxTanks);  // fuel_selector
  w.U32s(5);               // xfer_pump
  w.U32(0);                // cross_feed
  w.F64(c.brake_left);
  w.F64(c.brake_right);
  w.F64(c.copilot_brake_left);
  w.F64(c.copilot_brake_right);
  w.F64(c.brake_parking);
  w.U32(c.gear_handle_down ? 1u : 0u);
  w.U32(0);  // master_avionics
  for (int i = 0; i < 4; ++i) w.F64(0.0);  // comm_1, comm_2, nav_1, nav_2
  w.F64(c.wind_speed_kt);
  w.F64(c.wind_from_deg);
  w.F64(c.turbulence_norm);
  w.F64(c.temperature_degC);
  w.F64(c.pressure_sea_level_inhg);
  w.F64(c.ground_elevation_m);
  w.F64(c.magnetic_variation_deg);
  w.U32(c.icing ? 1u : 0u);
  w.U32(c.speedup);
  w.U32(c.freeze);
  w.U32s(25);  // reserved
}

}  // namespace b720::realtime
