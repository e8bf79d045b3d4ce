// SPDX-License-Identifier: MIT
#pragma once

// Glide-slope track's vertical-speed path (issue 24 item 2, an addition beyond the report, whose
// law is the beam deviation's straight and integrated gains only): the inertial vertical speed
// against the glide path's sink, washed out, meets a vertical gust as soon as it moves the
// aircraft, before it has become a beam error; the beam loop keeps the slow part.
// Constants: tables/autopilot/glideslope_damper.yaml.

namespace b720::autopilot {

class GlideslopeDamper {
 public:
  void Reset() noexcept { have_ = false; }
  /// Pitch command increment [deg] from the inertial vertical speed `h_dot_fps` (+ up) and the
  /// ground speed `vg_fps`; called every step of glide-slope track.
  double CommandDeg(double h_dot_fps, double vg_fps, double dt_s) noexcept;

 private:
  bool have_ = false;
  double slow_fps_ = 0.0;
};

}  // namespace b720::autopilot
