#!/usr/bin/env bash
# Installs, from Debian's packages, whatever b720 needs that this machine lacks, and generates
# the decimal-comma locales the locale test runs the binary under.
set -euo pipefail
pkgs=(cmake make g++ libeigen3-dev libyaml-cpp-dev libgtest-dev libbenchmark-dev libcli11-dev
      python3 python3-jinja2 python3-yaml python3-pytest
      python3-matplotlib   # plots only (tools/plot_run.py); the build and tests do not need it
      clang clang-14 libclang-rt-14-dev   # libFuzzer and the sanitizer runtime for tools/fuzz.sh
      locales              # de_DE.UTF-8 and fr_FR.UTF-8 for tests/bad_input (locale independence)
      libopenmpi-dev openmpi-bin   # b720 campaign on MPI ranks (-DB720_MPI=ON, tools/build.sh)
      slurm-wlm munge              # the sbatch script's test through a one-node Slurm (tests/campaign)
      libcpp-httplib-dev nlohmann-json3-dev   # b720 fly's panel server and its JSON commands
      valgrind             # the bench target's callgrind instructions per step (tests/bench/callgrind_steps.py)
      pybind11-dev python3-pybind11 python3-numpy   # the Python module `import b720` (python/)
      python3-pandas               # b720.Result.to_pandas, campaign(as_pandas=True) and their tests
      jupyter-nbconvert python3-nbformat python3-ipykernel   # docs/notebooks/approach.ipynb, executed by tests/python
      python3-distributed          # tools/dask_sweep.py on a dask.distributed cluster (a LocalCluster in tests/python)
      chromium)                    # the panel's test in a real browser (tests/realtime)
locales=(de_DE.UTF-8 fr_FR.UTF-8)
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install_deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# `locale -a` spells de_DE.UTF-8 as de_DE.utf8. Enable each missing one in /etc/locale.gen
# (uncomment its line, or add it) and rebuild; nothing is done when all are present.
have=$(locale -a 2>/dev/null | tr '[:upper:]' '[:lower:]' | sed 's/utf-8$/utf8/')
gen=()
for l in "${locales[@]}"; do
  want=$(echo "$l" | tr '[:upper:]' '[:lower:]' | sed 's/utf-8$/utf8/')
  grep -qx "$want" <<<"$have" || gen+=("$l")
done
if [ ${#gen[@]} -gt 0 ]; then
  echo "install_deps: generating locales ${gen[*]}"
  for l in "${gen[@]}"; do
    if grep -Eq "^[# ]*${l//./\\.} UTF-8\$" /etc/locale.gen; then
      $sudo sed -i -E "s/^[# ]*(${l//./\\.} UTF-8)\$/\\1/" /etc/locale.gen
    else
      echo "$l UTF-8" | $sudo tee -a /etc/locale.gen >/dev/null
    fi
  done
  $sudo locale-gen >/dev/null
fi
