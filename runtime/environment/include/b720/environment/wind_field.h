// SPDX-License-Identifier: MIT
#pragma once

// Mean wind field: a steady wind, its wind-shear profile with height (MIL-F-8785C 3.7.3 log
// profile, or a power law) and an Oseguera-Bowles downburst (NASA TM-100632, 1988). Constants
// come from tables/environment/wind.yaml; docs/environment.md gives the equations.
//
// Frames and signs: every vector is the velocity of the air over the ground in the local NED
// frame (north, east, down), ft/s. Positions are north and east of the runway origin, ft, and
// height above the runway, ft (positive up); the NED down coordinate is x_down = -height.

#include "b720/tables/environment/wind_constants.h"

namespace b720::environment {

/// Variation of the steady horizontal wind with height.
struct WindShear {
  enum class Model {
    kNone,      ///< the steady wind at every height
    kLog,       ///< u(h) = W_ref ln(h/z0) / ln(h_ref/z0), MIL-F-8785C 3.7.3
    kPowerLaw,  ///< u(h) = W_ref (h/h_ref)^n
  } model = Model::kNone;
  /// Height h_ref at which the steady wind is given (W20). Must lie in [3, 1000] ft and above z0.
  double reference_height_ft = tables::environment::kShearReferenceHeightFt;
  /// Roughness length z0 of the log profile: kShearZ0CategoryCFt (0.15 ft, Category C) or
  /// kShearZ0OtherFt (2.0 ft). Must be positive and below 3 ft.
  double z0_ft = tables::environment::kShearZ0CategoryCFt;
  /// Power-law exponent n (default 1/7).
  double exponent = tables::environment::kShearPowerLawExponent;
};

/// Oseguera-Bowles axisymmetric downburst, set by three numbers: the downdraft radius R, the
/// maximum radial outflow and its altitude. The outflow peaks at r = 1.121 R
/// (tables::environment::kMicroburstRadialPeak); the boundary-layer heights z* and epsilon are the
/// reference pair of wind.yaml scaled so the peak sits at altitude_of_max_ft.
struct Microburst {
  bool on = false;
  double center_north_ft = 0.0;
  double center_east_ft = 0.0;
  double radius_ft = tables::environment::kMicroburstDefaultRadiusFt;          ///< R, > 0
  double max_outflow_kt = tables::environment::kMicroburstDefaultMaxOutflowKt;  ///< horizontal, at r = 1.121 R
  double altitude_of_max_ft = tables::environment::kMicroburstDefaultAltitudeOfMaxFt;  ///< > 0
};

struct WindField {
  /// The steady wind (velocity of the air over the ground, NED). With shear on, its horizontal
  /// part is the wind AT shear.reference_height_ft; its vertical part is not sheared.
  double steady_north_fps = 0.0;
  double steady_east_fps = 0.0;
  double steady_down_fps = 0.0;
  WindShear shear;
  Microburst microburst;
};

/// The steady horizontal wind as the equations hold it: the air's velocity over the ground, NED
/// [ft/s]. Knots and the direction it blows from are the interfaces' form (scenario YAML, the
/// panel, the log), converted here and only here.
struct SteadyWind {
  double north_fps = 0.0, east_fps = 0.0;
};

/// The wind blowing from `from_deg` at `speed_kt`: the air moves toward from + 180 deg. A calm
/// wind is +0 in both axes whatever its direction (prints as 0).
[[nodiscard]] SteadyWind SteadyWindFrom(double from_deg, double speed_kt) noexcept;
/// Its speed [kt].
[[nodiscard]] double WindSpeedKt(const SteadyWind& w) noexcept;
/// The direction it blows from, 0 .. 360 deg (0 when calm).
[[nodiscard]] double WindFromDeg(const SteadyWind& w) noexcept;

struct WindSample {
  double north_fps, east_fps, down_fps;  ///< air velocity over the ground, NED
  /// d wind_i / d x_j, i, j in (north, east, down), 1/s; x_down = -height. The equations of
  /// motion use it as dW/dt = gradient_ps * v_ground_ned.
  double gradient_ps[3][3];
};

/// The microburst's shape parameters, derived from Microburst (exposed for tests and docs).
struct MicroburstShape {
  double zstar_ft;      ///< z*, characteristic height out of the boundary layer
  double epsilon_ft;    ///< epsilon, characteristic height into the boundary layer
  double lambda_ps;     ///< lambda, the scale factor, 1/s
};
[[nodiscard]] MicroburstShape MicroburstShapeOf(const Microburst& m) noexcept;

/// Mean wind at a point: steady (times the shear profile factor when shear is on) plus the
/// microburst field. With shear off and no microburst it returns the steady values exactly and a
/// zero gradient. Heights below 0 are taken as 0 for the microburst (no wind at the ground).
[[nodiscard]] WindSample MeanWindAt(const WindField& f, double north_ft, double east_ft,
                                    double height_agl_ft) noexcept;

/// No shear and no microburst: the field is the steady wind, its gradient zero everywhere.
[[nodiscard]] inline bool IsUniform(const WindField& f) noexcept {
  return f.shear.model == WindShear::Model::kNone && !f.microburst.on;
}

}  // namespace b720::environment
