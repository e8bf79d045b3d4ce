// SPDX-License-Identifier: MIT
#pragma once

// The run's side of the live link (b720 fly), once a step: before it, a person's inputs and an
// instructor's weather taken (the crew applies the inputs, the link hears the refusals); after
// it, the state handed back, and the link may end the run.

#include "b720/run/crew.h"
#include "b720/run/live_link.h"
#include "b720/run/run_state.h"
#include "b720/run/runner.h"

namespace b720::sim {

class LiveExchange {
 public:
  /// The buffers keep their capacity from step to step: a step allocates nothing.
  LiveExchange();
  /// Before the step at t.
  void Before(double t, LiveLink* live, RunState* rs, Crew* crew);
  /// After the step to t1 (`stop`: the run's stop signal, to say who ended it).
  void After(double t1, const volatile int* stop, LiveLink* live, RunState* rs, Crew* crew, RunOutcome* out);

 private:
  LiveChanges changes_;
  LiveReply reply_;
};

}  // namespace b720::sim
