// SPDX-License-Identifier: MIT
#pragma once

// Dryden continuous random turbulence after MIL-F-8785C (5 November 1980), section 3.7.
//
// Conventions. Outputs are the air's velocity (the wind) and the air's rotation in body axes:
// u along x forward, v along y right (starboard), w along z down, in ft/s; p, q, r about x, y, z
// in rad/s, signed as a rotation of the air, so that the aerodynamic rates are the body rates
// LESS (p, q, r). A frozen field w_g(x) met by a point x ahead of the cg gives it a relative
// vertical velocity w - w_g - x (q + dw_g/dx): the air "rotates" at -dw_g/dx about y; likewise
// v - v_g + x (r - dv_g/dx) makes it +dv_g/dx about z. So q_g = -dw_g/dx and r_g = +dv_g/dx
// (MIL-HDBK-1797 / Etkin's signs; MIL-F-8785C 3.7.1.1 writes q_g = dw_g/dx, r_g = -dv_g/dx and
// adds them, the same physics). p_g = dw_g/dy. Taylor's frozen field (3.7.1): the aircraft flies
// at the true airspeed V through a field that does not change in time, so a spatial frequency
// Omega (rad/ft) is met at omega = V Omega (rad/s) and d/dx = (1/V) d/dt along the flight path;
// hence q_g = -(s/V) w_g and r_g = +(s/V) v_g before the span lags below. The spectra do not
// depend on these signs; the coupling with w and v in the equations of motion does.
//
// Approximation stated honestly: below 1000 ft MIL-F-8785C 3.7.3 defines u_g along the mean
// wind, v_g across it and w_g vertical; this module has no mean-wind direction and hands those
// components out as body-axis x, y, z. That is exact only for flight straight into the mean wind
// at small attitude angles; elsewhere the intensities of u and v are exchanged partly. Above
// 2000 ft the field is isotropic (sigma_u = sigma_v = sigma_w) and the question does not arise.
//
// Spectra (MIL-F-8785C 3.7.1.1, Dryden form; temporal, one-sided, Phi(omega) = Phi(Omega)/V):
//   Phi_u = sigma_u^2 (2 L_u / (pi V)) / (1 + (L_u omega / V)^2)                    H_u first order
//   Phi_v = sigma_v^2 (L_v / (pi V)) (1 + 3 (L_v omega/V)^2) / (1 + (L_v omega/V)^2)^2  H_v = K (1 + sqrt3 T s)/(1 + T s)^2
//   Phi_w = same with L_w, sigma_w
//   Phi_p = sigma_w^2 / (V L_w) 0.8 (pi L_w / (4 b))^(1/3) / (1 + (4 b omega / (pi V))^2)   (own noise)
//   q_g = -(s/V) / (1 + (4 b / (pi V)) s) w_g,  r_g = +(s/V) / (1 + (3 b / (pi V)) s) v_g
// (the MIL-F-8785C forms with L, not MIL-HDBK-1797's 2L variant). Intensities and scale lengths:
// 3.7.3.1 below 1000 ft (L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2, sigma_w = 0.1 W20,
// sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4); 3.7.2.1 above 2000 ft (all L = 1750 ft,
// sigma from the probability-of-exceedance chart, Figure 7); linear interpolation of sigma and L
// in between. Every number is in tables/environment/turbulence.yaml.
//
// Discretisation: exact for the step (see turbulence.cc). Noise: one counter-based SplitMix64
// stream per component and Marsaglia's polar method with a log built from frexp and a series,
// so a seed gives the same noise bits with every compiler and platform.

#include <cstdint>
#include <optional>

namespace b720::environment {

/// What turbulence to fly in; resolved from the scenario at load.
struct TurbulenceSpec {
  bool on = false;
  /// Low altitude: W20 from the YAML (15 / 30 / 45 kt); above 2000 ft: the 1e-2 / 1e-3 / 1e-5
  /// probability-of-exceedance row.
  enum class Intensity { kLight, kModerate, kSevere } intensity = Intensity::kModerate;
  /// Explicit W20: overrides the intensity's W20 at low altitude (and at the 1000 ft end of the
  /// transition); the POE row still applies above 2000 ft.
  std::optional<double> w20_kt;
  /// Explicit intensity: every linear component has this sigma at every height (scale lengths
  /// still follow the height).
  std::optional<double> sigma_fps;
  std::uint64_t seed = 1;
};

/// One step's turbulence, held over the step.
struct TurbulenceSample {
  double u_fps = 0.0, v_fps = 0.0, w_fps = 0.0;        ///< air velocity, body axes (x fwd, y right, z down)
  double p_radps = 0.0, q_radps = 0.0, r_radps = 0.0;  ///< rotational turbulence (MIL-F-8785C 3.7.1.1)
};

/// Intensities and scale lengths in effect at one height.
struct TurbulenceParameters {
  double sigma_u_fps = 0.0, sigma_v_fps = 0.0, sigma_w_fps = 0.0;
  double l_u_ft = 0.0, l_v_ft = 0.0, l_w_ft = 0.0;
};

/// Natural log from exact frexp plus correctly rounded + - * / only (no libm), so that it gives
/// the same bits everywhere; within about 1 ulp of the true log. For finite x > 0 (normal or
/// subnormal); NaN for x <= 0 or NaN; +inf for +inf.
[[nodiscard]] double DeterministicLog(double x) noexcept;

/// A counter-based stream of standard normal deviates: bits k = SplitMix64(key + (k+1) gamma),
/// key from (seed, stream), uniforms on a 2^-52 grid in [-1, 1), Marsaglia's polar method.
class NormalStream {
 public:
  NormalStream() noexcept : NormalStream(1, 0) {}
  NormalStream(std::uint64_t seed, std::uint64_t stream) noexcept;
  /// The next raw 64 bits (advances the counter).
  [[nodiscard]] std::uint64_t NextBits() noexcept;
  /// The next N(0, 1) deviate.
  [[nodiscard]] double Next() noexcept;

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// One step of a unit-variance second-order Dryden filter, lh = V h/L: the transition
/// exp(-lh) [[1, lh], [0, 1]] and the Cholesky factor (l11, l21, l22) of its noise covariance.
struct DrydenSecondOrderStep {
  double lh = 0.0, e = 0.0, l11 = 0.0, l21 = 0.0, l22 = 0.0;
};

/// Dryden turbulence generator (MIL-F-8785C); no heap allocation after construction.
class DrydenTurbulence {
 public:
  /// wing_span_ft: b of the rotational spectra; dt_s: the fixed step.
  DrydenTurbulence(const TurbulenceSpec& spec, double wing_span_ft, double dt_s);

  /// Advances the filters one step at this height above ground and true airspeed; the sample is
  /// held over the step. The first call draws the linear and roll states from their stationary
  /// distribution (no start-up transient); q and r start from zero and settle within a few
  /// 4b/(pi V). Height is clamped below to kTurbulenceMinimumHeightFt (10 ft), airspeed to
  /// kTurbulenceMinimumAirspeedFps (10 ft/s). All zero when the spec is off.
  [[nodiscard]] TurbulenceSample Next(double h_agl_ft, double v_fps) noexcept;

  /// sigma and scale lengths in effect at this height (for CSV/docs/tests).
  [[nodiscard]] TurbulenceParameters ParametersAt(double h_agl_ft) const noexcept;
  /// rms of p_g at this height: the integral of Phi_p, sigma_w sqrt(0.8 (pi L_w/(4b))^(1/3) pi^2/(8 b L_w)),
  /// independent of V.
  [[nodiscard]] double SigmaPRadpsAt(double h_agl_ft) const noexcept;

  [[nodiscard]] const TurbulenceSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] double wing_span_ft() const noexcept { return wing_span_ft_; }
  [[nodiscard]] double dt_s() const noexcept { return dt_s_; }

 private:
  /// Unit-variance states of one second-order Dryden filter (see turbulence.cc).
  struct SecondOrder {
    double x1 = 0.0, x2 = 0.0;
  };
  void Start() noexcept;
  [[nodiscard]] double SigmaP(const TurbulenceParameters& prm) const noexcept;
  [[nodiscard]] double SigmaPPerSigmaW(double l_w_ft) const noexcept;
  [[nodiscard]] TurbulenceParameters LowAt(double h_ft) const noexcept;   // below 1000 ft
  [[nodiscard]] TurbulenceParameters HighAt(double h_ft) const noexcept;  // above 2000 ft

  /// One step's filter coefficients and laws at (h_ft, v_fps), kept over the steps whose V and h
  /// stay within turbulence_coefficient_tolerance of these (turbulence.cc).
  struct Coefficients {
    double h_ft = -1.0, v_fps = -1.0;  // none yet: every step differs from -1
    TurbulenceParameters prm;
    DrydenSecondOrderStep v, w;
    double a_u = 0.0, b_u = 0.0, a_p = 0.0, b_p = 0.0;
    double lag_q_one_minus_e = 0.0, lag_q_ramp = 0.0, lag_r_one_minus_e = 0.0, lag_r_ramp = 0.0;
    double v_t_q_ft = 0.0, v_t_r_ft = 0.0, sigma_p_per_sigma_w = 0.0;  // V T of the span lags
  };
  [[nodiscard]] Coefficients CoefficientsAt(double h_ft, double v_fps) const noexcept;

  TurbulenceSpec spec_;
  double wing_span_ft_;
  double dt_s_;
  double w20_kt_;          // low-altitude W20 in effect
  double poe_exponent_;    // -log10(probability of exceedance) of the intensity
  NormalStream noise_u_, noise_v_, noise_w_, noise_p_;
  TurbulenceParameters low_end_, high_end_;  // the two laws at the ends of the 1000-2000 ft blend
  Coefficients held_;                        // the coefficients in use (CoefficientsAt)
  bool started_ = false;
  double x_u_ = 0.0, x_p_ = 0.0;  // unit-variance first-order states
  SecondOrder x_v_, x_w_;
  double z_q_fps_ = 0.0, z_r_fps_ = 0.0;  // span-lag states of q and r (lagged w and v)
  double w_prev_fps_ = 0.0, v_prev_fps_ = 0.0;
};

}  // namespace b720::environment
