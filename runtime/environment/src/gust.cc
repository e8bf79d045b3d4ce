// SPDX-License-Identifier: MIT
#include "b720/environment/gust.h"

#include <algorithm>
#include <cmath>
#include <numbers>

// Body axes (x forward, y right, z down); gust velocities in ft/s, distances in ft.

namespace b720::environment {

double OneMinusCosine(double x_ft, double amplitude, double length_ft) noexcept {
  // 14 CFR 25.341(a): U = (U_ds/2)(1 - cos(pi s / H)) for 0 <= s <= 2H, peak U_ds at s = H and
  // back to zero at 2H. Outside [0, 2 d_m] it is zero.
  if (!(x_ft > 0.0) || !(x_ft < 2.0 * length_ft)) return 0.0;
  return 0.5 * amplitude * (1.0 - std::cos(std::numbers::pi * x_ft / length_ft));
}

double OneMinusCosineRamp(double x_ft, double amplitude, double length_ft) noexcept {
  // MIL-F-8785C 3.7.4: v = (v_m/2)(1 - cos(pi x / d_m)) for 0 <= x <= d_m, v_m beyond.
  if (!(x_ft > 0.0)) return 0.0;
  if (!(x_ft < length_ft)) return amplitude;
  return 0.5 * amplitude * (1.0 - std::cos(std::numbers::pi * x_ft / length_ft));
}

GustSet::GustSet(const std::vector<DiscreteGust>& gusts) : count_(std::min(gusts.size(), kMaxGusts)) {
  for (std::size_t i = 0; i < count_; ++i) slots_[i] = Slot{gusts[i], false, 0.0};
}

GustSet::Body GustSet::Update(double t_s, double altitude_ft, double air_distance_ft) noexcept {
  double sum[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < count_; ++i) {
    Slot& s = slots_[i];
    if (!s.started) {
      const bool fires = s.gust.trigger == DiscreteGust::Trigger::kTime ? t_s >= s.gust.t_s
                                                                        : altitude_ft < s.gust.altitude_ft;
      if (!fires) continue;
      s.started = true;
      s.start_air_distance_ft = air_distance_ft;
    }
    if (s.gust.axis < 0 || s.gust.axis > 2) continue;
    const double x_ft = air_distance_ft - s.start_air_distance_ft;
    sum[s.gust.axis] += s.gust.shape == DiscreteGust::Shape::kRamp ? OneMinusCosineRamp(x_ft, s.gust.amplitude_fps, s.gust.length_ft)
                                                                   : OneMinusCosine(x_ft, s.gust.amplitude_fps, s.gust.length_ft);
  }
  return Body{sum[0], sum[1], sum[2]};
}

}  // namespace b720::environment
