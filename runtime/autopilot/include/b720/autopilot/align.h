// SPDX-License-Identifier: MIT
#pragma once

// The flare's runway align (decrab) and the bank envelope of the localizer modes: additions
// beyond the report (tables/autopilot/align.yaml). Sign conventions as autopilot.cc: + aileron
// servo rolls right, + rudder servo yaws the nose left.

namespace b720::autopilot {

/// How far the bank led by its rate, phi + lead p, is beyond +-limit_deg (signed, + right; 0
/// inside the limit).
[[nodiscard]] double BankExcessDeg(double phi_deg, double p_degps, double limit_deg) noexcept;

/// Aileron servo that opposes the bank once the led bank is beyond +-limit_deg (0 inside it):
/// the limit holds on the aircraft's bank, not only on the command.
[[nodiscard]] double BankEnvelopeAileronDeg(double phi_deg, double p_degps, double limit_deg) noexcept;
/// The roll channel's aileron demand (before its clamp) beyond align_aileron_relax_fraction of
/// the servo's travel, as a led bank beyond the limit (signed + right, the side it is rolled to;
/// 0 inside the margin): the aileron's travel left, not only the bank, stops the decrab.
[[nodiscard]] double AileronExcessBankDeg(double aileron_demand_deg) noexcept;
/// The align's bank command bias for the crab left (+ nose right of the runway: + right wing
/// down, the upwind wing): the tyres' side force at the contact rolls the aircraft downwind.
[[nodiscard]] double UpwindBankDeg(double course_error_deg) noexcept;

/// The runway align's yaw: the heading command moves from the crab at engagement to the runway
/// heading at the align's rate, and the rudder servo holds the nose on it.
class RunwayAlign {
 public:
  /// Engages with the heading error from the runway course at that moment (the crab).
  void Engage(double course_error_deg) noexcept;
  void Disengage() noexcept { on_ = false; }
  [[nodiscard]] bool on() const noexcept { return on_; }
  /// The rudder servo command for the heading error from the runway course, the yaw rate and
  /// the led bank's excess beyond the align's bank limit (BankExcessDeg): the slip's rolling
  /// moment is what the ailerons cannot hold, so a bank beyond the limit gives back crab.
  [[nodiscard]] double RudderServoDeg(double course_error_deg, double r_degps, double bank_excess_deg, double dt) noexcept;
  /// The roll channel's aileron demand beyond the margin (AileronExcessBankDeg), only of the sign
  /// that gives crab back (the wheel held against the slip's roll; 0 otherwise): a demand the other
  /// way (mostly a gust's roll rate through the rate gain) would speed the decrab past the crab kept.
  [[nodiscard]] double GivingBackExcessDeg(double aileron_demand_deg) const noexcept;

 private:
  bool on_ = false;
  double crab0_deg_ = 0.0;        ///< the heading error at engagement
  double heading_cmd_deg_ = 0.0;  ///< the heading command, from the runway course
};

}  // namespace b720::autopilot
