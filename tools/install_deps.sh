#!/usr/bin/env bash
# Installs, from Debian's packages, whatever b720 needs that this machine lacks.
set -euo pipefail
pkgs=(cmake make g++ libeigen3-dev libyaml-cpp-dev libgtest-dev libbenchmark-dev libcli11-dev
      python3 python3-jinja2 python3-yaml python3-pytest
      python3-matplotlib   # plots only (tools/plot_run.py); the build and tests do not need it
      clang clang-14 libclang-rt-14-dev)  # libFuzzer and the sanitizer runtime for tools/fuzz.sh
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
