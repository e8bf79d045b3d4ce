// SPDX-License-Identifier: MIT
#include "b720/ils/sensor_errors.h"

#include <cmath>

#include "b720/tables/autopilot/ils_constants.h"
#include "b720/tables/autopilot/sensor_errors_constants.h"

namespace b720::ils {
namespace {

namespace ts = b720::tables::autopilot;

// NormalStream streams of the sensor errors: apart from the turbulence's 1-4 (turbulence.cc), so
// one seed gives the run's turbulence and its sensor errors independently.
enum Stream : std::uint64_t { kStreamRadio = 101, kStreamLocalizer = 102, kStreamGlideslope = 103, kStreamLocBend = 104, kStreamGsBend = 105 };

/// One exact step of a unit-variance first-order Gauss-Markov process: x' = a x + sqrt(1 - a^2) n.
double GaussMarkov(double x, double a, double n) noexcept { return a * x + std::sqrt(1.0 - a * a) * n; }

/// The bends of one beam at nodes every `step_ft`: the Gauss-Markov process in distance, from
/// its stationary start, rms `rms_ua`.
std::vector<double> BendGrid(double rms_ua, double step_ft, double length_ft, std::size_t nodes, std::uint64_t seed, std::uint64_t stream) {
  std::vector<double> g(nodes);
  environment::NormalStream s(seed, stream);
  const double a = std::exp(-step_ft / length_ft);
  double x = s.Next();
  for (std::size_t k = 0; k < nodes; ++k) {
    if (k > 0) x = GaussMarkov(x, a, s.Next());
    g[k] = rms_ua * x;
  }
  return g;
}

}  // namespace

bool SensorErrorSpec::any() const noexcept {
  const RadioAltimeterErrors& r = radio_altimeter;
  const IlsReceiverErrors& i = ils_receiver;
  return r.bias_ft != 0.0 || r.scale_error != 0.0 || r.noise_ft != 0.0 || i.localizer_bias_ua != 0.0 || i.glideslope_bias_ua != 0.0 ||
         i.localizer_noise_ua != 0.0 || i.glideslope_noise_ua != 0.0 || beam_bends.localizer_ua != 0.0 || beam_bends.glideslope_ua != 0.0;
}

SensorErrors::SensorErrors(const SensorErrorSpec& spec, std::uint64_t seed, double dt_s)
    : spec_(spec),
      any_(spec.any()),
      s_ra_(seed, kStreamRadio),
      s_loc_(seed, kStreamLocalizer),
      s_gs_(seed, kStreamGlideslope) {
  const auto decay = [dt_s](double t_s, double fallback_s) { return std::exp(-dt_s / (t_s > 0.0 ? t_s : fallback_s)); };
  a_ra_ = decay(spec.radio_altimeter.noise_correlation_s, ts::kRadioAltimeterNoiseCorrelationS);
  a_rx_ = decay(spec.ils_receiver.noise_correlation_s, ts::kIlsReceiverNoiseCorrelationS);
  const BeamBends& b = spec.beam_bends;
  if (b.localizer_ua != 0.0 || b.glideslope_ua != 0.0) {
    const double l_ft = b.correlation_length_ft > 0.0 ? b.correlation_length_ft : ts::kBeamBendCorrelationLengthFt;
    grid_step_ft_ = l_ft / ts::kBeamBendNodesPerLength;
    grid_start_ft_ = -ts::kBeamBendGridBeforeThresholdFt;
    const auto nodes = static_cast<std::size_t>(std::ceil((ts::kBeamBendGridBeforeThresholdFt + ts::kBeamBendGridPastThresholdFt) / grid_step_ft_)) + 1;
    if (b.localizer_ua != 0.0) loc_bend_ = BendGrid(b.localizer_ua, grid_step_ft_, l_ft, nodes, seed, kStreamLocBend);
    if (b.glideslope_ua != 0.0) gs_bend_ = BendGrid(b.glideslope_ua, grid_step_ft_, l_ft, nodes, seed, kStreamGsBend);
  }
}

void SensorErrors::Step() noexcept {
  const bool ra = spec_.radio_altimeter.noise_ft != 0.0;
  const bool rx = spec_.ils_receiver.localizer_noise_ua != 0.0 || spec_.ils_receiver.glideslope_noise_ua != 0.0;
  if (!ra && !rx) return;
  if (!started_) {
    started_ = true;  // stationary start: no transient from zero
    if (ra) n_ra_ = s_ra_.Next();
    if (rx) {
      n_loc_ = s_loc_.Next();
      n_gs_ = s_gs_.Next();
    }
    return;
  }
  if (ra) n_ra_ = GaussMarkov(n_ra_, a_ra_, s_ra_.Next());
  if (rx) {
    n_loc_ = GaussMarkov(n_loc_, a_rx_, s_loc_.Next());
    n_gs_ = GaussMarkov(n_gs_, a_rx_, s_gs_.Next());
  }
}

double SensorErrors::Bend(const std::vector<double>& grid, double along_ft) const noexcept {
  if (grid.empty()) return 0.0;
  // Linear between nodes; the end nodes hold beyond the grid.
  const double u = (along_ft - grid_start_ft_) / grid_step_ft_;
  if (!(u > 0.0)) return grid.front();
  const auto k = static_cast<std::size_t>(u);
  if (k + 1 >= grid.size()) return grid.back();
  const double f = u - static_cast<double>(k);
  return grid[k] + f * (grid[k + 1] - grid[k]);
}

Sensed SensorErrors::Apply(const IlsSignals& truth, double h_gear_ft) const noexcept {
  Sensed out{truth, h_gear_ft};
  if (!any_) return out;
  const RadioAltimeterErrors& r = spec_.radio_altimeter;
  out.h_radio_ft = (1.0 + r.scale_error) * h_gear_ft + r.bias_ft + radio_noise_ft();
  const IlsReceiverErrors& i = spec_.ils_receiver;
  const double loc_ua = i.localizer_bias_ua + localizer_noise_ua() + LocalizerBendUa(truth.along_ft);
  const double gs_ua = i.glideslope_bias_ua + glideslope_noise_ua() + GlideslopeBendUa(truth.along_ft);
  if (loc_ua != 0.0 || gs_ua != 0.0) {
    // Current to angle through the receiver's full scale: full_scale_ua at full_scale_dots.
    const double per_ua = 1.0 / ts::kIlsReceiverFullScale;
    out.ils.loc_error_deg += loc_ua * per_ua * truth.loc_full_scale_deg;
    out.ils.gs_error_deg += gs_ua * per_ua * ts::kGlideslopeFullScaleDeg;
    out.ils.loc_dots = ReceiverDots(out.ils.loc_error_deg, truth.loc_full_scale_deg);
    out.ils.gs_dots = ReceiverDots(out.ils.gs_error_deg, ts::kGlideslopeFullScaleDeg);
  }
  return out;
}

}  // namespace b720::ils
