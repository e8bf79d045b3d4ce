// SPDX-License-Identifier: MIT
#include "b720/realtime/pacer.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace b720::realtime {
namespace {

int Bin(double s) { return static_cast<int>(std::min(10000.0, std::max(0.0, std::floor(s * 1e5)))); }

double Percentile(const std::array<std::uint32_t, 10001>& h, long n, double q) {
  if (n <= 0) return 0.0;
  const double want = q * static_cast<double>(n);
  double seen = 0.0;
  for (int b = 0; b < static_cast<int>(h.size()); ++b) {
    seen += h[b];
    if (seen >= want) return (b + 0.5) * 0.01;  // ms, the bin's centre
  }
  return 100.0;
}

}  // namespace

Pacer::Pacer(double step_s, double time_scale, int max_catchup_steps) : step_s_(step_s), scale_(time_scale), max_catchup_(max_catchup_steps) {}

Pacer::Clock::time_point Pacer::Deadline(long k) const {
  const double s = static_cast<double>(k - base_step_) * step_s_ / scale_;
  return base_time_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

void Pacer::Rebase(long k) {
  base_time_ = Clock::now();
  base_step_ = k;
}

void Pacer::Start() {
  started_ = true;
  Rebase(0);
  last_end_ = work_start_ = base_time_;
}

void Pacer::Restart() {
  drift_s_ += paced_sim_s_ / scale_ - paced_wall_s_;
  paced_sim_s_ = paced_wall_s_ = 0.0;
  frozen_ = false;
  Rebase(k_);
  last_end_ = work_start_ = base_time_;
}

void Pacer::EndStep() {
  const Clock::time_point end = Clock::now();
  ++k_;
  ++frames_;
  compute_hist_[Bin(std::chrono::duration<double>(end - work_start_).count())]++;
  frame_hist_[Bin(std::chrono::duration<double>(end - last_end_).count())]++;
  last_end_ = end;
  if (frozen_) {
    work_start_ = Clock::now();
    return;
  }
  const Clock::time_point due = Deadline(k_);  // when step k_ + 1 may start
  const double late_s = std::chrono::duration<double>(end - due).count();
  if (late_s > 0.0) {
    ++overruns_;
    max_late_s_ = std::max(max_late_s_, late_s);
    if (late_s > max_catchup_ * step_s_ / scale_) {
      // Too far behind to catch up: give the time up, say so, and go on from now.
      ++slips_;
      slipped_s_ += late_s;
      drift_s_ += paced_sim_s_ / scale_ - paced_wall_s_;  // the slip's own time is slipped_s, not drift
      paced_sim_s_ = paced_wall_s_ = 0.0;
      Rebase(k_);
    }
  } else {
    std::this_thread::sleep_until(due);
  }
  work_start_ = Clock::now();
  paced_sim_s_ = static_cast<double>(k_ - base_step_) * step_s_;
  paced_wall_s_ = std::chrono::duration<double>(work_start_ - base_time_).count();
}

void Pacer::Freeze() {
  if (frozen_) return;
  frozen_ = true;
  drift_s_ += paced_sim_s_ / scale_ - paced_wall_s_;
  paced_sim_s_ = paced_wall_s_ = 0.0;
}

void Pacer::Resume() {
  if (!frozen_) return;
  frozen_ = false;
  Rebase(k_);
  work_start_ = last_end_ = base_time_;
}

void Pacer::SetTimeScale(double s) {
  drift_s_ += paced_sim_s_ / scale_ - paced_wall_s_;
  paced_sim_s_ = paced_wall_s_ = 0.0;
  scale_ = s;
  Rebase(k_);
}

PacingStats Pacer::Stats() const {
  PacingStats s;
  s.frames = frames_;
  s.overruns = overruns_;
  s.slips = slips_;
  s.slipped_s = slipped_s_;
  s.max_late_ms = max_late_s_ * 1e3;
  s.frame_p50_ms = Percentile(frame_hist_, frames_, 0.50);
  s.frame_p99_ms = Percentile(frame_hist_, frames_, 0.99);
  s.compute_p50_ms = Percentile(compute_hist_, frames_, 0.50);
  s.compute_p99_ms = Percentile(compute_hist_, frames_, 0.99);
  s.sim_minus_wall_s = drift_s_ + paced_sim_s_ / scale_ - paced_wall_s_;
  return s;
}

}  // namespace b720::realtime
