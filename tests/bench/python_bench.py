#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The Python module's speed against the command and the C++ lookup (issue 25; docs/performance.md):

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_bench.py [--b720 build/b720] [--bench build/tests/b720_bench]

1. b720.run of the default approach against `b720 run` with its CSV and summary (a process each,
   interleaved, the median of N), 2. Simulation.step(1) overhead per call (the whole approach in
   single steps against one step(n) call), 3. b720.coeff on 10^6 points against
   b720_bench's BM_Generated2D_ClBasic (the generated lookup, ns per point).
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import b720

ROOT = pathlib.Path(__file__).resolve().parents[2]


def median_time(f, n):
    ts = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts), ts


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--b720", default=str(ROOT / "build/b720"))
    ap.add_argument("--bench", default=str(ROOT / "build/tests/b720_bench"))
    ap.add_argument("-n", type=int, default=9)
    a = ap.parse_args()
    scenario = str(ROOT / "scenarios/approach.yaml")
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        cli_cmd = [a.b720, "run", scenario, "-o", tmp + "/run.csv", "--summary", tmp + "/run.json"]
        cli_ts, py_ts = [], []
        for _ in range(a.n):  # interleaved: the same sitting, the same machine load
            t = time.perf_counter()
            subprocess.run(cli_cmd, check=True, stdout=subprocess.DEVNULL)
            cli_ts.append(time.perf_counter() - t)
            t = time.perf_counter()
            b720.run(scenario)
            py_ts.append(time.perf_counter() - t)
    cli_s, py_s = statistics.median(cli_ts), statistics.median(py_ts)
    out["run_cli_s"], out["run_py_s"], out["run_py_over_cli"] = cli_s, py_s, py_s / cli_s

    sim = b720.Simulation(scenario)
    bulk_s, _ = median_time(lambda: (sim.reset(), sim.step(10**7)), 5)
    steps = sim.steps

    def single():
        sim.reset()
        step = sim.step
        while step(1):
            pass
    single_s, _ = median_time(single, 5)
    reset_s, _ = median_time(sim.reset, 5)
    out["steps"] = steps
    out["step1_overhead_us"] = (single_s - bulk_s) / steps * 1e6
    out["step_bulk_us"] = (bulk_s - reset_s) / steps * 1e6

    rng = np.random.default_rng(9001)
    alpha = rng.uniform(0, 16, 10**6)
    flap = rng.choice([0.0, 30.0, 50.0], 10**6)
    b720.coeff("cl_basic", alpha=alpha[:1000], flap=flap[:1000])
    coeff_s, _ = median_time(lambda: b720.coeff("cl_basic", alpha=alpha, flap=flap), 7)
    out["coeff_ns_per_point"] = coeff_s / 1e6 * 1e9
    p = subprocess.run([a.bench, "--benchmark_filter=BM_Generated2D_ClBasic$", "--benchmark_format=json"], capture_output=True, text=True)
    if p.returncode == 0:
        bm = json.loads(p.stdout)["benchmarks"][0]
        out["cpp_lookup_ns"] = bm["cpu_time"] if bm["time_unit"] == "ns" else float("nan")
        out["coeff_over_cpp"] = out["coeff_ns_per_point"] / out["cpp_lookup_ns"]
    json.dump(out, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
