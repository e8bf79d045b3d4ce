// SPDX-License-Identifier: MIT
// libFuzzer harness: every generated table and formula (through the registry) at arbitrary
// inputs, NaN, infinities and huge values included; plus the locate helpers. Checks that no
// lookup reads out of bounds (ASan), hits UB (UBSan) or returns a non-finite value for
// finite in-range inputs.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "b720/tables/registry.h"
#include "b720/tables/support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<double> args(8, 0.0);
  for (std::size_t i = 0; i < args.size() && (i + 1) * sizeof(double) <= size; ++i) std::memcpy(&args[i], data + i * sizeof(double), sizeof(double));
  const std::size_t pick = size > 0 ? data[size - 1] : 0;
  const auto all = b720::tables::AllEntries();
  const auto& e = all[pick % all.size()];
  const double v = e.eval(args.data());
  bool inside = true;
  for (std::size_t k = 0; k < e.inputs.size(); ++k) {
    inside = inside && std::isfinite(args[k]) && args[k] >= e.inputs[k].lo && args[k] <= e.inputs[k].hi;
  }
  if (inside && !std::isfinite(v)) __builtin_trap();
  static constexpr double kBp[5] = {0.0, 1.0, 2.5, 4.0, 7.0};
  const b720::tables::Index ib = b720::tables::LocateBinary<5>(args[0], kBp);
  const b720::tables::Index iu = b720::tables::LocateUnrolled<5>(args[0], kBp);
  static constexpr double kUni[4] = {0.0, 1.0, 2.0, 3.0};
  const b720::tables::Index iq = b720::tables::LocateUniform<4>(args[0], kUni, 0.0, 1.0);
  if (ib.i < 0 || ib.i > 3 || iu.i < 0 || iu.i > 3 || iq.i < 0 || iq.i > 2) __builtin_trap();
  return 0;
}
