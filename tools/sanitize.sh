#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (preset `asan`,
# build-asan/). Any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
cmake --preset asan >/dev/null
cmake --build build-asan -j2
cd build-asan
ctest --output-on-failure -j2
