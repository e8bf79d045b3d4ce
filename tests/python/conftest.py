# SPDX-License-Identifier: MIT
"""Shared helpers of the Python module's tests: the b720 command and its CSV read back."""
import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def b720_bin():
    return os.environ.get("B720_BIN", str(ROOT / "build" / "b720"))


def cli(b720_bin, *args, check=True):
    p = subprocess.run([b720_bin, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode not in (0, 4):
        raise AssertionError("b720 %s: exit %d\n%s" % (" ".join(map(str, args)), p.returncode, p.stderr))
    return p


def read_csv(path):
    """The CSV's header and its columns as float arrays (an empty field is NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    cols = {h: np.array([float(r[i]) if r[i] != "" else np.nan for r in rows[1:]]) for i, h in enumerate(header)}
    return header, cols


def assert_same_columns(a, b):
    assert list(a) == list(b)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)  # NaN == NaN here, every other value exactly


def cli_run(b720_bin, scenario, tmp_path):
    csv_path, summary_path = tmp_path / "run.csv", tmp_path / "run.json"
    p = cli(b720_bin, "run", scenario, "-o", csv_path, "--summary", summary_path, check=False)
    header, cols = read_csv(csv_path)
    return p, header, cols, json.loads(summary_path.read_text())
