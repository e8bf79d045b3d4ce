// SPDX-License-Identifier: MIT
#pragma once

// Stability margins of the autopilot loops on the linearised airplane: each loop is broken
// at its servo command (other loops open), the servo lag and linkage gearing included, and
// gain and phase margins are read from the loop frequency response. Closed-loop damping
// comes from the eigenvalues with the loop (and its inner loop) closed. The spring-tab
// surface modes (20-30 rad/s) are left out: the servo to surface path is the static gearing.

#include <string>
#include <vector>

#include "b720/analysis/linearize.h"

namespace b720::sim {

struct LoopMargins {
  std::string loop;
  double gain_margin_db;        ///< infinity when the phase never reaches -180 deg
  double phase_crossover_radps;
  double phase_margin_deg;
  double gain_crossover_radps;
  double min_closed_loop_zeta;  ///< least damping ratio among oscillatory closed-loop roots
  double max_closed_loop_re;    ///< largest real part (negative: stable)
  double gain_reduction_margin_db;  ///< for conditionally stable loops (integrators); infinity if none
};

/// Margins of pitch attitude, ALT HOLD (outer), roll attitude, heading hold (outer) and the yaw damper.
[[nodiscard]] std::vector<LoopMargins> AutopilotMargins(const Linearization& lin);

/// The LOCALIZER track loop above the flare around the roll loop, broken at the aileron servo, on
/// the 3 deg path at height h_ft of the default runway, at the given ground speed (the track's
/// error is the cross-track speed over it: a tailwind takes the path damping down).
[[nodiscard]] LoopMargins LocalizerTrackMargins(const Linearization& lin, double h_ft, double ground_speed_fps);

/// The same LOCALIZER law with the roll loop flown below the flare's engagement (align.yaml
/// align_roll_gain / align_roll_rate_gain), and, at or below the align's height (align_height),
/// that loop with the align's sideslip and yaw-rate aileron feed-forward and its rudder law
/// closed (the heading held to a fixed command): linear, so the servos' travel and rate limits,
/// the decrab's rate-limited command and the bank envelope are not in them, nor the align's
/// steering of the rudder's command by the lateral offset and its rate (FlareHeadingOffsetDeg,
/// localizer_blend.cc), a slower outer path. h_ft is the point's altitude, taken as the main
/// gear's height the align is engaged at (the trim has no runway under it).
[[nodiscard]] std::vector<LoopMargins> FlareLocalizerMargins(const Linearization& lin, double h_ft, double ground_speed_fps);

}  // namespace b720::sim
