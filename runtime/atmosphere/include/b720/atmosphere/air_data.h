// SPDX-License-Identifier: MIT
#pragma once

// Air data from the US 1976 atmosphere of tables/atmosphere/atmosphere.yaml:
// density, speed of sound, dynamic pressure, Mach and equivalent airspeed.

namespace b720::atmosphere {

struct AirData {
  double temperature_degR;
  double pressure_psf;
  double density_slugpft3;
  double sound_speed_fps;
  double qbar_psf;
  double mach;
  double ve_kt;  ///< equivalent airspeed, V sqrt(rho/rho0) (report GENERAL DISCUSSION)
};

/// Air data at geopotential altitude h_ft, temperature offset delta_t_degR and true airspeed v_fps.
[[nodiscard]] AirData ComputeAirData(double h_ft, double delta_t_degR, double v_fps) noexcept;
/// The same with the static pressure at h_ft already known (`pressure_psf`, what
/// ComputeAirData works out there: its one `pow`), bit for bit.
[[nodiscard]] AirData ComputeAirDataAtPressure(double h_ft, double delta_t_degR, double v_fps, double pressure_psf) noexcept;

}  // namespace b720::atmosphere
