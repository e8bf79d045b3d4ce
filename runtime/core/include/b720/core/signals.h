// SPDX-License-Identifier: MIT
#pragma once

// The one place that takes the signals which would end the process. Every command turns them
// into a request the run loops watch, so that outputs are complete and in place when it ends:
// a run ends after its current step, a campaign finishes the runs in flight at the first signal
// and cuts them short at the second, `fly` and `replay` end their session.

#include <csignal>

namespace b720::core {

enum class StopSignalSet {
  /// b720 run and one campaign run: SIGINT, TERM, HUP, QUIT, USR1, USR2, ALRM and PIPE (a run
  /// writing into a closed pipe stops, its files kept).
  kRun,
  /// b720 campaign: the run's set but SIGPIPE, which is ignored (progress written into a closed
  /// pipe is lost, the campaign flies on; its outputs are files).
  kCampaign,
  /// b720 fly and replay: SIGINT, TERM, HUP and QUIT; SIGPIPE ignored (a browser closing its
  /// stream is not the end of the session), and a SIGINT the shell ignored is taken all the same.
  kLive,
};

/// Installs the handler for `set`. For kRun and kCampaign a signal the shell set to ignored (a
/// background job's SIGINT) stays ignored.
void InstallStopSignals(StopSignalSet set);

/// Signals taken so far (what a campaign reads to stop taking new runs).
[[nodiscard]] const volatile std::sig_atomic_t* StopSignalCount() noexcept;
/// Non-zero from the first signal on: what a run loop reads as its stop flag.
[[nodiscard]] const volatile int* StopRequested() noexcept;
/// Non-zero from the second signal on: cut short what is in flight too.
[[nodiscard]] const volatile int* StopNowRequested() noexcept;

}  // namespace b720::core
