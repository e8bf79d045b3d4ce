// SPDX-License-Identifier: MIT
#pragma once

// Discrete "1-cosine" gusts, MIL-F-8785C 3.7.4. Body axes (x forward, y right, z down), ft/s;
// a gust is a velocity of the air, added to the mean wind by the caller.
//
// Shape: v(x) = (A/2) (1 - cos(pi x / d_m)) for 0 <= x <= 2 d_m, zero elsewhere. d_m (length_ft)
// is the distance over which the gust builds up to its peak A, as the standard's gust length is
// defined; the pulse then decays symmetrically over a second d_m (docs/environment.md).

#include <array>
#include <cstddef>
#include <vector>

#include "b720/tables/common/run_limits_constants.h"

namespace b720::environment {

struct DiscreteGust {
  enum class Trigger {
    kTime,           ///< starts at the first step with t >= t_s
    kAltitudeBelow,  ///< starts at the first step with the cg altitude below altitude_ft (as events do)
  } trigger = Trigger::kTime;
  double t_s = 0.0;
  double altitude_ft = 0.0;  ///< cg altitude [ft above sea level], the events' altitude_below_ft datum
  int axis = 2;              ///< 0 u (x body), 1 v (y), 2 w (z); any other value contributes nothing
  double amplitude_fps = 0.0;
  double length_ft = 0.0;    ///< d_m, distance to the peak (> 0)
  /// kRamp: MIL-F-8785C 3.7.4's discrete gust, 1-cosine up to v_m over d_m and held there;
  /// kPulse: the 1-cosine pulse of 14 CFR 25.341(a), up over d_m (its gradient distance H) and
  /// back to zero at 2 d_m.
  enum class Shape { kRamp, kPulse } shape = Shape::kRamp;
};

/// Up to kMaxGusts gusts in fixed storage: Update never allocates.
class GustSet {
 public:
  /// tables/common/run_limits.yaml scenario_gusts_max: the loader refuses more.
  static constexpr std::size_t kMaxGusts = static_cast<std::size_t>(tables::common::kScenarioGustsMax);

  /// Copies the gusts into fixed storage. More than kMaxGusts is the caller's error to check
  /// first (a scenario loader should refuse it); any beyond kMaxGusts are ignored.
  explicit GustSet(const std::vector<DiscreteGust>& gusts);

  struct Body {
    double u_fps, v_fps, w_fps;
  };

  /// Per step: time, height above the runway, distance flown through the air since t = 0
  /// (integral of V dt). A gust starts the first step its trigger holds; its penetration x is the
  /// air distance flown since then. Returns the sum of all gusts, body axes.
  Body Update(double t_s, double altitude_ft, double air_distance_ft) noexcept;

  [[nodiscard]] std::size_t size() const noexcept { return count_; }

 private:
  struct Slot {
    DiscreteGust gust;
    bool started;
    double start_air_distance_ft;
  };
  std::array<Slot, kMaxGusts> slots_{};
  std::size_t count_ = 0;
};

/// The 1-cosine pulse: (amplitude/2)(1 - cos(pi x / length_ft)) on [0, 2 length_ft], else 0.
/// Peak `amplitude` at x = length_ft.
[[nodiscard]] double OneMinusCosine(double x_ft, double amplitude, double length_ft) noexcept;
/// The MIL-F-8785C ramp: the same rise, then amplitude from x = length on.
[[nodiscard]] double OneMinusCosineRamp(double x_ft, double amplitude, double length_ft) noexcept;

}  // namespace b720::environment
