// SPDX-License-Identifier: MIT
#include "b720/aircraft/model_domain.h"

#include <cmath>
#include <cstdio>

#include "b720/tables/aircraft/domain_constants.h"
#include "b720/core/units.h"

namespace b720::aircraft {

std::string OutsideModelDomain(const eom::StateVector& x, const eom::Outputs& y, bool loads_known) {
  namespace t = b720::tables::aircraft;
  using units::RadToDeg;
  const auto out = [](const char* name, double v, double bound) {
    char b[96];
    std::snprintf(b, sizeof(b), "%s = %.6g (bound %.6g)", name, v, bound);
    return std::string(b);
  };
  const double alpha_deg = RadToDeg(x[eom::kAlphaRad]), beta_deg = RadToDeg(x[eom::kBetaRad]);
  const double phi_deg = RadToDeg(x[eom::kPhiRad]), theta_deg = RadToDeg(x[eom::kThetaRad]);
  const double v_kt = units::FpsToKt(x[eom::kTrueAirspeedFps]);
  if (alpha_deg < t::kDomainAlphaMinDeg) return out("alpha_deg", alpha_deg, t::kDomainAlphaMinDeg);
  if (alpha_deg > t::kDomainAlphaMaxDeg) return out("alpha_deg", alpha_deg, t::kDomainAlphaMaxDeg);
  if (std::fabs(beta_deg) > t::kDomainBetaMaxDeg) return out("beta_deg", beta_deg, std::copysign(t::kDomainBetaMaxDeg, beta_deg));
  if (v_kt < t::kDomainAirspeedMinKt) return out("airspeed_kt", v_kt, t::kDomainAirspeedMinKt);
  if (v_kt > t::kDomainAirspeedMaxKt) return out("airspeed_kt", v_kt, t::kDomainAirspeedMaxKt);
  if (std::fabs(phi_deg) > t::kDomainBankMaxDeg) return out("phi_deg", phi_deg, std::copysign(t::kDomainBankMaxDeg, phi_deg));
  if (std::fabs(theta_deg) > t::kDomainPitchMaxDeg) return out("theta_deg", theta_deg, std::copysign(t::kDomainPitchMaxDeg, theta_deg));
  if (loads_known && y.n_z < t::kDomainLoadFactorMin) return out("n_z", y.n_z, t::kDomainLoadFactorMin);
  if (loads_known && y.n_z > t::kDomainLoadFactorMax) return out("n_z", y.n_z, t::kDomainLoadFactorMax);
  return {};
}

}  // namespace b720::aircraft
