// SPDX-License-Identifier: MIT
#include "b720/atmosphere/air_data.h"

#include <cmath>

#include "b720/tables/atmosphere/atmosphere.h"
#include "b720/core/units.h"

namespace b720::atmosphere {

namespace {

// Inlined in both entry points (a call between them cost the calm step 30 instructions).
[[gnu::always_inline]] inline AirData AirDataAt(double h_ft, double delta_t_degR, double v_fps, double pressure_psf) noexcept {
  namespace t = b720::tables::atmosphere;
  AirData a{};
  a.temperature_degR = t::AtmosphereTemperature(h_ft, delta_t_degR);
  a.pressure_psf = pressure_psf;
  // rho = p / (R T) with the offset temperature; written here rather than calling
  // AtmosphereDensity so pressure is evaluated once per derivative.
  a.density_slugpft3 = a.pressure_psf / (t::kGasConstantFt2PerS2DegR * a.temperature_degR);
  a.sound_speed_fps = std::sqrt(t::kHeatCapacityRatio * t::kGasConstantFt2PerS2DegR * a.temperature_degR);
  a.qbar_psf = 0.5 * a.density_slugpft3 * v_fps * v_fps;
  a.mach = v_fps / a.sound_speed_fps;
  a.ve_kt = units::FpsToKt(v_fps * std::sqrt(a.density_slugpft3 / t::kSeaLevelDensitySlugpft3));
  return a;
}

}  // namespace

AirData ComputeAirData(double h_ft, double delta_t_degR, double v_fps) noexcept {
  return AirDataAt(h_ft, delta_t_degR, v_fps, tables::atmosphere::AtmospherePressure(h_ft));
}

AirData ComputeAirDataAtPressure(double h_ft, double delta_t_degR, double v_fps, double pressure_psf) noexcept {
  return AirDataAt(h_ft, delta_t_degR, v_fps, pressure_psf);
}

}  // namespace b720::atmosphere
