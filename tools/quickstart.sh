#!/usr/bin/env bash
# Quick start: install what is missing, build, and fly the main job: the default ILS
# approach (scenarios/approach.yaml) from 20,000 ft to touchdown, with its plot.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
build/b720 run scenarios/approach.yaml -o build/approach.csv --summary build/approach.json
/usr/bin/python3 tools/plot_run.py build/approach.csv -o build/approach.png
echo "trajectory: build/approach.csv   summary: build/approach.json   plot: build/approach.png"
