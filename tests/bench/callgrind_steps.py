#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Instructions per step from callgrind (issue 27): the load-independent figures of the bench target.

    callgrind_steps.py B720_STEP_INSTRUCTIONS [--steps N] [--campaign-run I]

Counts, under valgrind --tool=callgrind with collection on only around the work, N calm RK4
steps and N turbulent ones at the approach trim, and one run of the default campaign; prints
instructions per step for each and the ratios the issue's targets are stated in. Skipped with a
message (exit 0) when valgrind is not installed (tools/install_deps.sh installs it).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile


def count(binary, args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cg.out")
        r = subprocess.run(["valgrind", "--tool=callgrind", "--collect-atstart=no", f"--callgrind-out-file={out}",
                            binary, *args], capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"callgrind_steps: {' '.join(args)} failed:\n{r.stderr}")
        steps = int(re.search(r"^steps (\d+)", r.stdout, re.M).group(1))
        with open(out) as f:
            totals = re.search(r"^(?:totals|summary): (\d+)", f.read(), re.M)
        return int(totals.group(1)), steps


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--campaign-run", type=int, default=0)
    a = ap.parse_args()
    if shutil.which("valgrind") is None:
        print("callgrind instructions per step: skipped, valgrind is not installed (tools/install_deps.sh)")
        return 0
    rows = []
    for mode, arg in (("calm", a.steps), ("turbulent", a.steps), ("campaign", a.campaign_run)):
        ir, steps = count(a.binary, [mode, str(arg)])
        rows.append((mode, ir / steps, steps))
    calm = rows[0][1]
    print("callgrind instructions per step (load-independent):")
    labels = {"calm": "calm RK4 step, approach trim", "turbulent": "RK4 step, moderate Dryden turbulence",
              "campaign": f"default campaign, run {a.campaign_run}, whole run per step"}
    for mode, per, steps in rows:
        print(f"  {labels[mode]:<45} {per:10,.0f}  ({per / calm:.2f}x calm; {steps} steps)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
