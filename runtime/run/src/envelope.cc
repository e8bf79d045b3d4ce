// SPDX-License-Identifier: MIT
#include "b720/run/envelope.h"

#include <cmath>

#include "b720/tables/aircraft/envelope_constants.h"
#include "b720/core/units.h"

namespace b720::sim {

namespace {

namespace te = b720::tables::aircraft;
// Names and limits are fixed: built once, not per step (only the values change).
constexpr const char* kNames[EnvelopeMonitor::kVariables] = {"h_ft",       "mach",           "alpha_deg",   "beta_deg",
                                                             "aileron_deg", "airbrake_deg", "rudder_deg", "elevator_deg",
                                                             "stabilizer_deg", "phi_deg", "theta_deg", "flap_deg"};
constexpr double kLo[EnvelopeMonitor::kVariables] = {te::kEnvelopeAltitudeMinFt,  te::kEnvelopeMachMin,        te::kEnvelopeAlphaMinDeg,
                                                     te::kEnvelopeBetaMinDeg,     te::kEnvelopeAileronMinDeg,  te::kEnvelopeSpeedBrakeMinDeg,
                                                     te::kEnvelopeRudderMinDeg,   te::kEnvelopeElevatorMinDeg, te::kEnvelopeStabilizerMinDeg,
                                                     te::kEnvelopeRollMinDeg,     te::kEnvelopePitchMinDeg,    te::kEnvelopeFlapMinDeg};
constexpr double kHi[EnvelopeMonitor::kVariables] = {te::kEnvelopeAltitudeMaxFt,  te::kEnvelopeMachMax,        te::kEnvelopeAlphaMaxDeg,
                                                     te::kEnvelopeBetaMaxDeg,     te::kEnvelopeAileronMaxDeg,  te::kEnvelopeSpeedBrakeMaxDeg,
                                                     te::kEnvelopeRudderMaxDeg,   te::kEnvelopeElevatorMaxDeg, te::kEnvelopeStabilizerMaxDeg,
                                                     te::kEnvelopeRollMaxDeg,     te::kEnvelopePitchMaxDeg,    te::kEnvelopeFlapMaxDeg};

// The monitored values of one sample, in kNames order.
void Values(const eom::StateVector& x, const eom::Outputs& y, double (&v)[EnvelopeMonitor::kVariables]) {
  using namespace b720::eom;
  using units::RadToDeg;
  v[0] = x[kAltitudeFt], v[1] = y.mach, v[2] = RadToDeg(x[kAlphaRad]), v[3] = RadToDeg(x[kBetaRad]);
  v[4] = y.aileron_deg, v[5] = x[kAirbrakeDeg], v[6] = y.rudder_deg, v[7] = y.elevator_deg;
  v[8] = x[kStabilizerDeg], v[9] = RadToDeg(x[kPhiRad]), v[10] = RadToDeg(x[kThetaRad]), v[11] = x[kFlapDeg];
}

bool Outside(int i, double v) { return !(v >= kLo[i] && v <= kHi[i]); }

// Every value inside its range, the tests combined without a branch (the monitor's quick path).
bool InsideAll(const eom::StateVector& x, const eom::Outputs& y) {
  double v[EnvelopeMonitor::kVariables];
  Values(x, y, v);
  bool inside = true;
  for (int i = 0; i < EnvelopeMonitor::kVariables; ++i) inside &= (v[i] >= kLo[i]) & (v[i] <= kHi[i]);
  return inside;
}

// The boundary crossed: the nearer end of the range.
double NearerLimit(int i, double v) { return std::fabs(v - kLo[i]) < std::fabs(v - kHi[i]) ? kLo[i] : kHi[i]; }

}  // namespace

std::vector<EnvelopeViolation> EnvelopeViolations(const eom::StateVector& x, const eom::Outputs& y) {
  double values[EnvelopeMonitor::kVariables];
  Values(x, y, values);
  std::vector<EnvelopeViolation> out;
  for (int i = 0; i < EnvelopeMonitor::kVariables; ++i) {
    if (Outside(i, values[i])) out.push_back(EnvelopeViolation{kNames[i], values[i], kLo[i], kHi[i], NearerLimit(i, values[i])});
  }
  return out;
}

bool EnvelopeMonitor::Check(double t_s, const eom::StateVector& x, const eom::Outputs& y) {
  // Inside everywhere now and before (almost every sample): no crossing to record. The twelve
  // range tests combined with & (no branch, nothing stored for the loop), then the loop below
  // only when something is or was outside.
  if (!any_outside_ && InsideAll(x, y)) return false;
  double values[kVariables];
  Values(x, y, values);
  bool any = false;
  for (int i = 0; i < kVariables; ++i) {
    const double v = values[i];
    const bool out = Outside(i, v);
    if (out != outside_[i]) {
      events_.push_back(EnvelopeEvent{t_s, kNames[i], v, NearerLimit(i, v), out});
      outside_[i] = out;
    }
    any = any || out;
  }
  any_outside_ = any;
  return any;
}

}  // namespace b720::sim
