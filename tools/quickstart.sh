#!/usr/bin/env bash
# Quick start: install what is missing, build, run the main job.
# The main job becomes the default ILS approach (scenarios/approach.yaml) once the
# flight-dynamics and autopilot work lands; until then it shows the data layer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
if [ -f scenarios/approach.yaml ] && build/b720 run --help >/dev/null 2>&1; then
  exec build/b720 run scenarios/approach.yaml -o build/approach.csv --summary build/approach.json
fi
build/b720 data
echo
echo "Example lookups (b720 coeff --list shows every id):"
build/b720 coeff cl_basic alpha=4 flap=30
build/b720 coeff cm_stabilizer mach=0.4
build/b720 coeff atmosphere_density h=20000 delta_t=0
