// SPDX-License-Identifier: MIT
#pragma once

namespace b720::autopilot {

/// v held within [-lim, lim]: the autopilot's limits on bank, pitch and heading offsets are
/// symmetric (one expression for the autopilot, the align and the localizer blend).
[[nodiscard]] inline double Clamp(double v, double lim) noexcept { return v > lim ? lim : (v < -lim ? -lim : v); }

}  // namespace b720::autopilot
