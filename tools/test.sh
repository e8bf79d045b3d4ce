#!/usr/bin/env bash
# Builds b720 and runs every test: generated check points, hand-typed report values,
# CLI tests, the generator's own tests and the generated/ freshness check.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
cd build
ctest --output-on-failure -j2
