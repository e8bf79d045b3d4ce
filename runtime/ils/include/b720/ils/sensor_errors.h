// SPDX-License-Identifier: MIT
#pragma once

// Error models of the approach sensors: the radio altimeter, the ILS receiver and the beam bends
// of the ground installation. They act on what the crew senses (the autopilot's and the scenario
// pilot's inputs), never on the aircraft's true state, the judge or the CSV's ILS columns.
//
//   radio height  h_r = (1 + scale_error) h_gear + bias_ft + n_ra(t)
//   localizer     e_loc = e_loc,true + (bias_ua + n_loc(t) + b_loc(x)) / full_scale_ua * loc_full_scale_deg
//   glide slope   e_gs  = e_gs,true  + (bias_ua + n_gs(t)  + b_gs(x))  / full_scale_ua * gs_full_scale_deg
//
// n(t): first-order Gauss-Markov noise in time (autocorrelation sigma^2 exp(-|dt|/T)), stepped
// exactly once a crew step and started from its stationary distribution. b(x): the beam bends, the
// same process in the along-track distance x (autocorrelation sigma^2 exp(-|dx|/L)), drawn once
// on a grid and interpolated linearly, so the bend at a place is a function of the place only (a
// second pass over it meets the same bend). Signs: a positive current moves the indication fly
// left (localizer: the receiver says the aircraft is right of course) and fly down (glide slope:
// above the path). Units follow the receiver: microamperes of deviation current, 150 uA at full
// scale (tables/autopilot/sensor_errors.yaml). Noise from environment::NormalStream, seeded by the
// run's turbulence seed on streams of its own (the same seed gives the same errors everywhere).

#include <cstdint>
#include <vector>

#include "b720/environment/turbulence.h"
#include "b720/ils/ils.h"

namespace b720::ils {

/// sensors.radio_altimeter (all zero: the exact main-gear height).
struct RadioAltimeterErrors {
  double bias_ft = 0.0;
  double scale_error = 0.0;         ///< fraction of the height, + reads high
  double noise_ft = 0.0;            ///< rms
  double noise_correlation_s = 0.0; ///< T; the loader puts in the table's default
};

/// sensors.ils_receiver (all zero: the exact deviations).
struct IlsReceiverErrors {
  double localizer_bias_ua = 0.0, glideslope_bias_ua = 0.0;
  double localizer_noise_ua = 0.0, glideslope_noise_ua = 0.0;  ///< rms
  double noise_correlation_s = 0.0;
};

/// environment.ils.beam_bends: rms of each beam's bends and their correlation length.
struct BeamBends {
  double localizer_ua = 0.0, glideslope_ua = 0.0;
  double correlation_length_ft = 0.0;
};

struct SensorErrorSpec {
  RadioAltimeterErrors radio_altimeter;
  IlsReceiverErrors ils_receiver;
  BeamBends beam_bends;
  std::uint64_t seed = 0;  ///< scenario sensors.seed; used when seeded, else the turbulence's seed
  bool seeded = false;
  [[nodiscard]] bool any() const noexcept;
};

/// The sensed signals of one step.
struct Sensed {
  IlsSignals ils;
  double h_radio_ft;
};

/// The errors of one run. Allocates the beam-bend grid at construction (when bends are on), never
/// after.
class SensorErrors {
 public:
  SensorErrors(const SensorErrorSpec& spec, std::uint64_t seed, double dt_s);

  /// Advances the noises one step (once a crew step; the first call draws their stationary
  /// start). No-op without noise.
  void Step() noexcept;
  /// The signals as sensed, from the true ones and the main-gear height. With no error at all it
  /// returns them unchanged, bit for bit.
  [[nodiscard]] Sensed Apply(const IlsSignals& truth, double h_gear_ft) const noexcept;

  /// The beam bends [uA] at along-track distance along_ft (distance past the threshold).
  [[nodiscard]] double LocalizerBendUa(double along_ft) const noexcept { return Bend(loc_bend_, along_ft); }
  [[nodiscard]] double GlideslopeBendUa(double along_ft) const noexcept { return Bend(gs_bend_, along_ft); }
  /// The current noise samples (radio altimeter ft; receiver uA).
  [[nodiscard]] double radio_noise_ft() const noexcept { return spec_.radio_altimeter.noise_ft * n_ra_; }
  [[nodiscard]] double localizer_noise_ua() const noexcept { return spec_.ils_receiver.localizer_noise_ua * n_loc_; }
  [[nodiscard]] double glideslope_noise_ua() const noexcept { return spec_.ils_receiver.glideslope_noise_ua * n_gs_; }

 private:
  [[nodiscard]] double Bend(const std::vector<double>& grid, double along_ft) const noexcept;

  SensorErrorSpec spec_;
  bool any_;
  bool started_ = false;
  double a_ra_ = 0.0, a_rx_ = 0.0;  // one-step decays exp(-dt/T)
  environment::NormalStream s_ra_, s_loc_, s_gs_;
  double n_ra_ = 0.0, n_loc_ = 0.0, n_gs_ = 0.0;  // unit-variance states
  std::vector<double> loc_bend_, gs_bend_;         // uA at the grid nodes (empty: no bends)
  double grid_start_ft_ = 0.0, grid_step_ft_ = 1.0;
};

}  // namespace b720::ils
