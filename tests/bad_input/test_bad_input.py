"""Hostile input through both front doors.

Scenario cases (tests/bad_input/scenario/*.yaml) run through the real b720 binary; table
cases (tests/bad_input/tables/*.yaml) are driven by codegen/tests/test_generator.py. Each
case's .expected_error is the exact first error line; a failed run must neither create nor
alter any output file.
"""
import os
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SCEN = os.path.join(HERE, "scenario")
TABLES = os.path.join(HERE, "tables")
CASES = sorted(f[:-5] for f in os.listdir(SCEN) if f.endswith(".yaml"))
B720 = os.environ.get("B720_BIN", os.path.join(HERE, "..", "..", "build", "b720"))
OLD = "an earlier run's file\n"


def run_case(tmp_path, name, text=None):
    if text is None:
        shutil.copy(os.path.join(SCEN, name + ".yaml"), tmp_path / (name + ".yaml"))
    else:
        (tmp_path / (name + ".yaml")).write_bytes(text)
    (tmp_path / "out.csv").write_text(OLD)
    r = subprocess.run([B720, "run", name + ".yaml", "-o", "out.csv", "--summary", "out.json"],
                       cwd=tmp_path, capture_output=True, text=True, errors="replace", timeout=120)
    return r


def assert_nothing_written(tmp_path, name):
    assert (tmp_path / "out.csv").read_text() == OLD, "the earlier output was altered"
    assert sorted(os.listdir(tmp_path)) == sorted([name + ".yaml", "out.csv"]), "a failed run left files behind"


def test_corpus_has_at_least_forty_cases():
    tables = [f for f in os.listdir(TABLES) if f.endswith(".yaml")]
    assert len(CASES) + len(tables) >= 40
    for d, names in ((SCEN, CASES), (TABLES, [f[:-5] for f in tables])):
        for n in names:
            assert os.path.exists(os.path.join(d, n + ".expected_error")), n


@pytest.mark.parametrize("case", CASES)
def test_bad_scenario_is_refused_with_its_location(tmp_path, case):
    r = run_case(tmp_path, case)
    assert r.returncode == 2, r.stdout + r.stderr
    expected = open(os.path.join(SCEN, case + ".expected_error"), encoding="utf-8").read().strip()
    first = next(l for l in r.stderr.splitlines() if "error" in l)
    assert first == expected
    assert_nothing_written(tmp_path, case)


def test_ten_megabyte_scenario_is_refused(tmp_path):
    text = b"initial:\n  trim: {altitude_ft: 20000, mach: 0.4}\n" + b"# padding padding padding\n" * 400000
    r = run_case(tmp_path, "huge", text)
    assert r.returncode == 2
    assert "huge.yaml:1:1: error: scenario is larger than 4 MiB" in r.stderr
    assert_nothing_written(tmp_path, "huge")


def test_deeply_nested_scenario_is_refused(tmp_path):
    text = b"initial:\n  trim: " + b"[" * 100000 + b"]" * 100000 + b"\n"
    r = run_case(tmp_path, "deep", text)
    assert r.returncode == 2, r.stderr[-500:]
    assert "deep.yaml:" in r.stderr and "error" in r.stderr
    assert_nothing_written(tmp_path, "deep")


def test_output_does_not_depend_on_locale_environment_or_path(tmp_path):
    (tmp_path / "s.yaml").write_text(
        "initial:\n  trim: {altitude_ft: 20000, mach: 0.4}\nsimulation: {duration_s: 3, output_rate_hz: 100}\n"
        "inputs:\n  - {channel: rudder_deg, shape: doublet, start_s: 0.5, duration_s: 1, amplitude: 2}\n")
    outs = []
    for env_locale, out in (("C", "a.csv"), ("de_DE.UTF-8", "sub_b.csv"), ("fr_FR.UTF-8", "c.csv")):
        env = dict(os.environ, LC_ALL=env_locale, LANG=env_locale, LC_NUMERIC=env_locale)
        r = subprocess.run([B720, "run", "s.yaml", "-o", out], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        outs.append((tmp_path / out).read_bytes())
    assert outs[0] == outs[1] == outs[2]
    assert b"," in outs[0].splitlines()[1] and b"0.4" in outs[0]  # '.' decimals, ',' separators
