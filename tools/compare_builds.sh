#!/usr/bin/env bash
# Compares what two b720 binaries write, byte for byte: a refactor that must not move the flying
# (issue 14's build-ups) is checked by running the old build and the new one on the same inputs.
#
#   tools/compare_builds.sh OLD_B720 NEW_B720 [EXTRA_SCENARIO.yaml ...]
#
# Flies scenarios/approach.yaml, tests/golden/*.yaml, tests/closed_loop/*.yaml, tests/compare/*.yaml
# (off-nominal cases: airbrakes and spoilers, the rudder past its boost limit, the wheel past its
# tab stop, flaps moving with the brakes out, crosswinds from both sides, engine failures, the cg
# at both ends) and the extra scenarios (CSV, summary and exit status each), the 40-run campaign
# tests/campaign/forty.yaml, a b720 fly record of tests/golden/elevator_doublet.yaml and its replay,
# and trim, linearize and margins at cruise and on the approach. Prints each output that differs
# and exits 1 if any does; `b720 data` is compared too but only reported (its entry counts move
# whenever a YAML entry is added).
set -uo pipefail
if [[ $# -lt 2 ]]; then sed -n '2,14p' "$0" >&2; exit 2; fi
old=$(realpath "$1") new=$(realpath "$2"); shift 2
cd "$(dirname "$0")/.."
extra=()
for s in "$@"; do extra+=("$(realpath "$s")"); done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

outputs() {  # outputs B720 DIR
  local b=$1 out=$2 s n
  mkdir -p "$out"
  for s in scenarios/approach.yaml tests/golden/*.yaml tests/closed_loop/*.yaml tests/compare/*.yaml "${extra[@]}"; do
    n=$(basename "$(dirname "$s")")_$(basename "$s" .yaml)
    "$b" run "$s" -o "$out/$n.csv" --summary "$out/$n.json" >"$out/$n.stdout" 2>"$out/$n.stderr"
    echo "exit $?" >"$out/$n.exit"
  done
  # b720 fly at the top time scale: the record and the summary but its wall-clock "realtime"
  # figures; then that record replayed (its stdout but the frame count, which follows the clock).
  "$b" fly tests/golden/elevator_doublet.yaml --time-scale 100 -o "$out/fly.csv" --summary "$work/fly_$(basename "$out").json" \
    >/dev/null 2>"$out/fly.stderr"
  echo "exit $?" >"$out/fly.exit"
  /usr/bin/python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); d.pop("realtime", None); print(json.dumps(d))' \
    "$work/fly_$(basename "$out").json" >"$out/fly_summary.json" 2>&1
  "$b" replay "$out/fly.csv" --time-scale 100 2>&1 | sed -E "s|^.*: replayed [0-9]+ frames|replayed N frames|" >"$out/replay.stdout"
  echo "exit ${PIPESTATUS[0]}" >"$out/replay.exit"
  "$b" campaign tests/campaign/forty.yaml -o "$out/forty" -j 2 -q >/dev/null 2>&1
  echo "exit $?" >"$out/forty.exit"
  "$b" trim --mach 0.4 --altitude-ft 20000 --json >"$out/trim_cruise.json" 2>&1
  "$b" trim --keas 160 --altitude-ft 1500 --flaps 50 --gear down --gamma-deg -2.5 >"$out/trim_approach.txt" 2>&1
  "$b" trim --keas 200 --altitude-ft 5000 --bank-deg 25 --weight-lbf 150000 --cg-mac 0.15 --failed-engine 1 >"$out/trim_turn.txt" 2>&1
  "$b" linearize --mach 0.4 --altitude-ft 20000 >"$out/linearize_cruise.txt" 2>&1
  "$b" linearize --keas 150 --altitude-ft 1500 --flaps 50 --gear down >"$out/linearize_approach.txt" 2>&1
  "$b" margins --keas 150 --altitude-ft 1500 --flaps 50 --gear down >"$out/margins_approach.txt" 2>&1
  "$b" data >"$work/data_$(basename "$out").txt" 2>&1
}

outputs "$old" "$work/old"
outputs "$new" "$work/new"
status=0
n=$(find "$work/old" -type f | wc -l)
if diff -rq "$work/old" "$work/new" >"$work/diff.txt"; then
  echo "byte-identical: $n files"
else
  echo "differ ($(wc -l <"$work/diff.txt") of $n files):"
  sed "s|$work/||g" "$work/diff.txt"
  status=1
fi
cmp -s "$work/data_old.txt" "$work/data_new.txt" || { echo "b720 data (reported only):"; diff "$work/data_old.txt" "$work/data_new.txt"; }
exit $status
