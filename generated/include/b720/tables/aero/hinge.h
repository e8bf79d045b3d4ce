// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/aero/hinge.yaml   Template: concern.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Hinge-moment derivatives of the spring-tab elevator and ailerons and of the rudder (report HINGE MOMENT EQUATIONS: 'This information was not available'). All estimated; rate derivatives are per deg/s.

#include <cmath>

#include "b720/tables/support.h"
#include "b720/tables/aero/hinge_constants.h"

static_assert(B720_TABLES_ABI == 1, "Regenerate: python3 -m b720gen --write");

namespace b720::tables::aero {

namespace detail_hinge {
}  // namespace detail_hinge

/// What the surface hinge-moment build-ups read.
/// Section HINGE MOMENT EQUATIONS (report)
/// What the build-ups on 'hinge_condition' read. The caller fills the scalars, then locates each
/// position from the scalar it names (once per evaluation: every table on that axis shares it).
struct HingeCondition {
  double alpha_deg;  ///< [deg], check points on [-5.0, 16.0]
  double beta_deg;  ///< [deg], check points on [-20.0, 20.0]
  double p_degps;  ///< [degps], check points on [-10.0, 10.0]
  double elevator_deg;  ///< [deg], check points on [-23.5, 15.0]
  double elevator_tab_deg;  ///< [deg], check points on [-20.0, 20.0]
  double elevator_rate_degps;  ///< [degps], check points on [-40.0, 40.0]
  double aileron_deg;  ///< [deg], check points on [-17.0, 17.0]
  double aileron_tab_deg;  ///< [deg], check points on [-20.0, 20.0]
  double aileron_rate_degps;  ///< [degps], check points on [-40.0, 40.0]
};

/// Elevator hinge-moment coefficient of the report's HINGE MOMENT EQUATIONS: Ch_e = Ch_alpha alpha + Ch_de de + Ch_dt dt + Ch_de-dot de-dot.
/// Section HINGE MOMENT EQUATIONS (report)
/// @return ch_e [1], the sum of 4 terms in this order:
///   ch_elevator_alpha * alpha
///   ch_elevator_delta * elevator
///   ch_elevator_tab * elevator_tab
///   ch_elevator_rate * elevator_rate
[[nodiscard]] inline double ElevatorHingeMoment(const HingeCondition& c) noexcept {
  return kChElevatorAlphaPerDeg * c.alpha_deg
         + kChElevatorDeltaPerDeg * c.elevator_deg
         + kChElevatorTabPerDeg * c.elevator_tab_deg
         + kChElevatorRateSPerDeg * c.elevator_rate_degps;
}

/// Inboard-aileron hinge-moment coefficient of the report's HINGE MOMENT EQUATIONS: Ch_a = Ch_beta beta + Ch_p p + Ch_da da + Ch_dt dt + Ch_da-dot da-dot.
/// Section HINGE MOMENT EQUATIONS (report)
/// @return ch_a [1], the sum of 5 terms in this order:
///   ch_aileron_beta * beta
///   ch_aileron_roll_rate * p
///   ch_aileron_delta * aileron
///   ch_aileron_tab * aileron_tab
///   ch_aileron_rate * aileron_rate
[[nodiscard]] inline double AileronHingeMoment(const HingeCondition& c) noexcept {
  return kChAileronBetaPerDeg * c.beta_deg
         + kChAileronRollRateSPerDeg * c.p_degps
         + kChAileronDeltaPerDeg * c.aileron_deg
         + kChAileronTabPerDeg * c.aileron_tab_deg
         + kChAileronRateSPerDeg * c.aileron_rate_degps;
}

}  // namespace b720::tables::aero
