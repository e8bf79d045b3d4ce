#!/usr/bin/env bash
# Quick start: install what is missing, build, run the main job.
# The main job is the default ILS approach (scenarios/approach.yaml) once the autopilot
# lands; until then it trims at cruise and flies the open-loop approach configuration.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
if [ -f scenarios/approach.yaml ] && build/b720 run --help >/dev/null 2>&1; then
  exec build/b720 run scenarios/approach.yaml -o build/approach.csv --summary build/approach.json
fi
build/b720 data
echo
build/b720 trim --altitude-ft 20000 --mach 0.4 --flaps 0 --gear up
echo
build/b720 run tests/golden/approach_config.yaml -o build/approach_config.csv --summary build/approach_config.json
echo "trajectory: build/approach_config.csv   summary: build/approach_config.json"
