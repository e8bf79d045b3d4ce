# SPDX-License-Identifier: MIT
"""tools/dask_sweep.py on a dask.distributed LocalCluster writes b720 campaign's runs.csv, byte for byte."""
import pathlib
import subprocess
import sys

import pytest

from conftest import cli

ROOT = pathlib.Path(__file__).resolve().parents[2]
pytest.importorskip("distributed")


def test_sweep_equals_campaign(b720_bin, tmp_path):
    # The shipped crosswind sweep cut to 3 x 2 points, 2 runs each (12 runs), on seed 9001.
    src = (ROOT / "scenarios/campaigns/crosswind_sweep.yaml").read_text()
    camp = tmp_path / "sweep.yaml"
    camp.write_text(src.replace("runs_per_point: 20", "runs_per_point: 2").replace("seed: 720", "seed: 9001")
                    .replace("values: [0, 5, 10, 15, 20, 25, 30, 35]", "values: [0, 15, 30]")
                    .replace("scenario: final_approach.yaml", "scenario: %s" % (ROOT / "scenarios/campaigns/final_approach.yaml")))
    out = tmp_path / "cli"
    cli(b720_bin, "campaign", camp, "-o", out, "-j", 2, "-q")
    csv = tmp_path / "dask_runs.csv"
    p = subprocess.run([sys.executable, str(ROOT / "tools/dask_sweep.py"), str(camp), "-o", str(csv), "--local", "2", "--chunk", "3"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "12 runs" in p.stdout
    assert csv.read_bytes() == (out / "runs.csv").read_bytes()
