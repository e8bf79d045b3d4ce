// SPDX-License-Identifier: MIT
#include "b720/autopilot/glideslope_damper.h"

#include <cmath>

#include "b720/core/units.h"
#include "b720/tables/autopilot/glideslope_damper_constants.h"
#include "b720/tables/autopilot/ils_constants.h"

namespace b720::autopilot {
namespace {
namespace t = b720::tables::autopilot;
}  // namespace

double GlideslopeDamper::CommandDeg(double h_dot_fps, double vg_fps, double dt_s) noexcept {
  // The inertial rate at which the aircraft goes below the path: the glide path's sink at this
  // ground speed less the sink it has. Washed out, so that only its fast part acts: a gust's
  // (seconds); the slow part (the beam's true angle, the wind's change of ground speed, a
  // convergence back onto the beam) is the beam loop's, which a damper would only slow.
  const double inertial_fps = -vg_fps * std::tan(units::DegToRad(t::kGlideslopeAngleDeg)) - h_dot_fps;
  if (!have_) {
    have_ = true;
    slow_fps_ = inertial_fps;
  }
  slow_fps_ += (inertial_fps - slow_fps_) * std::fmin(1.0, dt_s / t::kGlideslopeDamperWashoutS);
  return t::kGlideslopeDamperGainDegPerFps * (inertial_fps - slow_fps_);
}

}  // namespace b720::autopilot
