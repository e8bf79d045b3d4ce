// SPDX-License-Identifier: MIT
#pragma once

// Real-time pacing of a run (b720 fly): step k is due at start + k dt / time_scale on
// std::chrono::steady_clock, an absolute deadline, so waiting errors never accumulate (after ten
// minutes the simulated and the wall time agree within one step). A step that ends after the
// next one is due is an overrun, counted, never absorbed silently: the run catches up by
// flying the late steps back to back, at most max_catchup_steps behind; further behind it slips
// (the schedule restarts from now) and the slip is counted and its lost time reported.
// Freezing stops the schedule; resuming restarts it from the frozen step.

#include <array>
#include <chrono>
#include <cstdint>

namespace b720::realtime {

struct PacingStats {
  long frames = 0;          ///< steps paced
  long overruns = 0;        ///< steps that finished after the next step was due
  long slips = 0;           ///< times the schedule restarted, more than max_catchup_steps behind
  double slipped_s = 0.0;   ///< wall time given up by the slips
  double max_late_ms = 0.0; ///< worst lateness of a step's end past its deadline
  double frame_p50_ms = 0.0, frame_p99_ms = 0.0;      ///< wall interval between step ends
  double compute_p50_ms = 0.0, compute_p99_ms = 0.0;  ///< a step's own work (before its wait)
  double sim_minus_wall_s = 0.0;  ///< simulated time flown less wall time (scaled), slips and freezes excluded
};

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;
  Pacer(double step_s, double time_scale, int max_catchup_steps);

  /// Call once before the first step.
  void Start();
  /// A new run segment (a reset, a reposition): the schedule restarts from now, the statistics
  /// go on (the gap between the segments is no frame).
  void Restart();
  /// After step k's work (k from 1): records it and waits until step k + 1 is due (or returns at
  /// once when late, catching up or slipping as above).
  void EndStep();
  /// Freeze: the schedule stops here; Resume restarts it from this step, now.
  void Freeze();
  void Resume();
  void SetTimeScale(double s);
  double time_scale() const { return scale_; }

  [[nodiscard]] PacingStats Stats() const;

 private:
  Clock::time_point Deadline(long k) const;
  void Rebase(long k);

  double step_s_, scale_;
  int max_catchup_;
  Clock::time_point base_time_{};  ///< step base_step_ was due then
  long base_step_ = 0;
  long k_ = 0;                      ///< steps done
  Clock::time_point last_end_{}, work_start_{};
  bool started_ = false, frozen_ = false;
  long frames_ = 0, overruns_ = 0, slips_ = 0;
  double slipped_s_ = 0.0, max_late_s_ = 0.0;
  double paced_sim_s_ = 0.0, paced_wall_s_ = 0.0;  ///< for the drift, since the last rebase
  double drift_s_ = 0.0;
  /// Histograms in 10 us bins up to 100 ms (and one above): percentiles without storing frames.
  static constexpr int kBins = 10001;
  std::array<std::uint32_t, kBins> frame_hist_{}, compute_hist_{};
};

}  // namespace b720::realtime
