// SPDX-License-Identifier: MIT
// libFuzzer harness: the scenario front door (LoadScenarioText) on arbitrary bytes. Any
// input must give a scenario or a located error; never a crash, UB (UBSan) or a hang.

#include <cstddef>
#include <cstdint>
#include <string>

#include "b720/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  b720::sim::ScenarioError err;
  const auto sc = b720::sim::LoadScenarioText(text, "fuzz.yaml", &err);
  if (!sc && err.message.empty()) __builtin_trap();  // a refusal must say why
  return 0;
}
