// SPDX-License-Identifier: MIT
#include "b720/core/signals.h"

#include <initializer_list>

namespace b720::core {
namespace {

volatile std::sig_atomic_t g_count = 0;
volatile int g_first = 0;
volatile int g_second = 0;

extern "C" void OnStopSignal(int) {
  g_count = g_count + 1;
  g_first = 1;
  if (g_count >= 2) g_second = 1;
}

void Take(std::initializer_list<int> sigs, bool keep_ignored) {
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  for (int sig : sigs) {
    struct sigaction old {};
    if (keep_ignored && sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN && sig != SIGPIPE) continue;
    sigaction(sig, &sa, nullptr);
  }
}

}  // namespace

void InstallStopSignals(StopSignalSet set) {
  switch (set) {
    case StopSignalSet::kRun:
      Take({SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM, SIGPIPE}, true);
      break;
    case StopSignalSet::kCampaign:
      // The run's set but SIGPIPE: a campaign writes its outputs to files, and only its progress
      // to a pipe that may close (`2>&1 | head -1`); that must not stop the work.
      Take({SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM}, true);
      std::signal(SIGPIPE, SIG_IGN);
      break;
    case StopSignalSet::kLive:
      Take({SIGINT, SIGTERM, SIGHUP, SIGQUIT}, false);
      std::signal(SIGPIPE, SIG_IGN);
      break;
  }
}

const volatile std::sig_atomic_t* StopSignalCount() noexcept { return &g_count; }
const volatile int* StopRequested() noexcept { return &g_first; }
const volatile int* StopNowRequested() noexcept { return &g_second; }

}  // namespace b720::core
