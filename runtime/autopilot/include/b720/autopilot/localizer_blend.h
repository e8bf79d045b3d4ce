// SPDX-License-Identifier: MIT
#pragma once

// The localizer's complementary path (issue 24 item 4's lateral half, an addition beyond the
// report, whose LOCALIZER law is the beam error's straight and integrated gains with the path
// damping): the cross-track offset from the beam, blended with the inertial cross-track speed
// (ground speed times the sine of the track's error from the runway course), so the offset and
// its rate are known at once when a gust moves the aircraft, and the beam's own noise and bends
// reach the law only slowly. Near the runway, where the bank is limited, the rudder steers the
// track onto the centreline with them (the flare's heading hold then holds a moving heading).
// Constants: tables/autopilot/localizer_blend.yaml.

namespace b720::autopilot {

/// The blend's share of the localizer law's input at main-gear height `h_ft`: 0 at or above
/// `top_ft`, 1 at or below `bottom_ft`, linear between; 0 everywhere when `top_ft` is 0 (the
/// blend off) or below `bottom_ft`.
[[nodiscard]] double LocalizerBlendWeight(double h_ft, double bottom_ft, double top_ft) noexcept;

class LocalizerBlend {
 public:
  void Reset() noexcept { have_ = false; }
  /// One step: `beam_ft` the offset from the course the beam gives (+ right of it),
  /// `track_error_deg` the ground track's error from the runway course (+ right), `vg_fps` the
  /// ground speed.
  void Update(double beam_ft, double track_error_deg, double vg_fps, double dt_s) noexcept;
  [[nodiscard]] double offset_ft() const noexcept { return y_ft_; }
  [[nodiscard]] double rate_fps() const noexcept { return v_fps_; }
  /// The blended offset in place of the beam's, as the beam's angular error [deg] at range
  /// `range_ft`, weighted in by the main-gear height `h_ft` (the beam's error above the blend's
  /// top height, the blend's below its bottom): the localizer law's input.
  [[nodiscard]] double LawErrorDeg(double beam_error_deg, double range_ft, double h_ft) const noexcept;
  /// The flare's heading-hold reference offset [deg, + nose right] that steers the track back
  /// onto the centreline with the rudder; moves at the blend's heading rate from 0 at the flare's
  /// start (StartFlare), so the rudder does not step.
  void StartFlare() noexcept { heading_offset_deg_ = 0.0; }
  double FlareHeadingOffsetDeg(double vg_fps, double dt_s) noexcept;

 private:
  bool have_ = false;
  double y_ft_ = 0.0;     ///< blended offset from the course, + right
  double bias_fps_ = 0.0; ///< the inertial speed's slow error against the beam (course vs runway)
  double v_fps_ = 0.0;    ///< blended cross-track speed, + right
  double heading_offset_deg_ = 0.0;
};

}  // namespace b720::autopilot
