"""b720_bench's stdout is the reporter's alone: JSON that a JSON tool reads, CSV that starts with its header.

Usage: check_machine_readable.py BENCH_BINARY. Runs one quick lookup benchmark per format; the
machine header must still be printed, on stderr.
"""
import json
import subprocess
import sys

FILTER = "^BM_Generated1D_GroundEffect$"


def run(bench, fmt):
    r = subprocess.run([bench, f"--benchmark_format={fmt}", f"--benchmark_filter={FILTER}", "--benchmark_min_time=0.01"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stderr}"
    return r.stdout, r.stderr


def check_stderr(err):
    assert err.startswith("machine: "), f"the machine header is missing from stderr:\n{err}"
    assert "peak resident memory" in err, err


def main():
    bench = sys.argv[1]
    out, err = run(bench, "json")
    doc = json.loads(out)  # the whole of stdout, nothing before or after
    check_stderr(err)
    names = [b["name"] for b in doc["benchmarks"]]
    assert names == ["BM_Generated1D_GroundEffect"], names
    assert doc["benchmarks"][0]["iterations"] > 0
    out, err = run(bench, "csv")
    check_stderr(err)
    lines = out.splitlines()
    assert lines[0].startswith("name,iterations,"), lines[:2]
    assert lines[1].startswith('"BM_Generated1D_GroundEffect",'), lines[:2]
    assert len(lines) == 2, lines
    print("json and csv stdout are clean")


if __name__ == "__main__":
    main()
