#!/usr/bin/env bash
# Configures and builds b720 in build/ (Release, -j2, with MPI for campaigns on a cluster).
# Regenerates generated/ from tables/ as needed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DB720_MPI=ON >/dev/null
cmake --build build -j2
bash tools/link_python.sh
