// SPDX-License-Identifier: MIT
#pragma once

// Subnormal numbers flushed to zero while a run integrates.
//
// Why: near an exact equilibrium some states decay geometrically toward zero and sink below
// 2.2e-308 (the hands-off cruise's elevator rate reaches 1e-320), where x86 takes a
// micro-code assist, around a hundred cycles, for every operation that touches them. Measured:
// 5,132 of 10,000 RK4 steps from the cockpit cruise trim carried a subnormal state or
// derivative. A flight quantity that small is zero, so FTZ/DAZ changes no meaningful digit;
// it is deterministic, and it is scoped: the caller's floating-point mode comes back after.

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace b720::sim {

class FlushSubnormals {
 public:
  FlushSubnormals() noexcept {
#if defined(__SSE2__)
    saved_ = _mm_getcsr();
    _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero);
#endif
  }
  ~FlushSubnormals() {
#if defined(__SSE2__)
    _mm_setcsr(saved_);
#endif
  }
  FlushSubnormals(const FlushSubnormals&) = delete;
  FlushSubnormals& operator=(const FlushSubnormals&) = delete;

 private:
#if defined(__SSE2__)
  static constexpr unsigned kFlushToZero = 0x8000, kDenormalsAreZero = 0x0040;  // MXCSR FTZ, DAZ
  unsigned saved_ = 0;
#endif
};

}  // namespace b720::sim
