// SPDX-License-Identifier: MIT
#include "b720/sim/envelope.h"

#include <cmath>

#include "b720/tables/aircraft/envelope.h"
#include "b720/units.h"

namespace b720::sim {

bool EnvelopeMonitor::Check(double t_s, const eom::StateVector& x, const eom::Outputs& y) {
  namespace te = b720::tables::aircraft;
  using namespace b720::eom;
  using units::RadToDeg;
  struct Item {
    const char* name;
    double value, lo, hi;
  };
  const Item items[kVariables] = {
      {"h_ft", x[kH], te::kEnvelopeAltitudeMinFt, te::kEnvelopeAltitudeMaxFt},
      {"mach", y.mach, te::kEnvelopeMachMin, te::kEnvelopeMachMax},
      {"alpha_deg", RadToDeg(x[kAlpha]), te::kEnvelopeAlphaMinDeg, te::kEnvelopeAlphaMaxDeg},
      {"beta_deg", RadToDeg(x[kBeta]), te::kEnvelopeBetaMinDeg, te::kEnvelopeBetaMaxDeg},
      {"aileron_deg", y.aileron_deg, te::kEnvelopeAileronMinDeg, te::kEnvelopeAileronMaxDeg},
      {"airbrake_deg", x[kAirbrake], te::kEnvelopeSpeedBrakeMinDeg, te::kEnvelopeSpeedBrakeMaxDeg},
      {"rudder_deg", y.rudder_deg, te::kEnvelopeRudderMinDeg, te::kEnvelopeRudderMaxDeg},
      {"elevator_deg", y.elevator_deg, te::kEnvelopeElevatorMinDeg, te::kEnvelopeElevatorMaxDeg},
      {"stabilizer_deg", x[kStabilizer], te::kEnvelopeStabilizerMinDeg, te::kEnvelopeStabilizerMaxDeg},
      {"phi_deg", RadToDeg(x[kPhi]), te::kEnvelopeRollMinDeg, te::kEnvelopeRollMaxDeg},
      {"theta_deg", RadToDeg(x[kTheta]), te::kEnvelopePitchMinDeg, te::kEnvelopePitchMaxDeg},
      {"flap_deg", x[kFlap], te::kEnvelopeFlapMinDeg, te::kEnvelopeFlapMaxDeg},
  };
  bool any = false;
  for (int i = 0; i < kVariables; ++i) {
    const Item& it = items[i];
    const bool out = !(it.value >= it.lo && it.value <= it.hi);
    if (out != outside_[i]) {
      // The boundary crossed: the nearer end of the range.
      const double limit = std::fabs(it.value - it.lo) < std::fabs(it.value - it.hi) ? it.lo : it.hi;
      events_.push_back(EnvelopeEvent{t_s, it.name, it.value, limit, out});
      outside_[i] = out;
    }
    any = any || out;
  }
  return any;
}

}  // namespace b720::sim
