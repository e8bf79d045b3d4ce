"""Mistaken `b720 campaign report` and `compare` arguments through the real binary (issue 23).

Each case tests/bad_input/campaign/report/<case>.args is one command line after `b720 campaign`,
run in a temporary directory holding the case folders of campaign/report/ and `good` (a copy of
tests/campaign/report_fixture/a). Its .expected_error is the exact first error line; the command
must exit 2 and write nothing (the directory's files are as they were).
"""
import os
import shlex
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
CASES_DIR = os.path.join(HERE, "campaign", "report")
GOOD = os.path.join(HERE, "..", "campaign", "report_fixture", "a")
CASES = sorted(f[:-5] for f in os.listdir(CASES_DIR) if f.endswith(".args"))
B720 = os.environ.get("B720_BIN", os.path.join(HERE, "..", "..", "build", "b720"))


def tree(root):
    out = {}
    for d, _, files in os.walk(root):
        for x in files:
            p = os.path.join(d, x)
            out[os.path.relpath(p, root)] = open(p, "rb").read()
    return out


def test_corpus_has_its_cases():
    assert len(CASES) >= 15
    for n in CASES:
        assert os.path.exists(os.path.join(CASES_DIR, n + ".expected_error")), n


@pytest.mark.parametrize("case", CASES)
def test_bad_report_argument(tmp_path, case):
    for d in os.listdir(CASES_DIR):
        if os.path.isdir(os.path.join(CASES_DIR, d)):
            shutil.copytree(os.path.join(CASES_DIR, d), tmp_path / d)
    shutil.copytree(GOOD, tmp_path / "good")
    before = tree(tmp_path)
    args = shlex.split(open(os.path.join(CASES_DIR, case + ".args")).read())
    r = subprocess.run([B720, "campaign", *args], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stdout + r.stderr
    line = next(l for l in r.stderr.splitlines() if "error" in l)
    assert line == open(os.path.join(CASES_DIR, case + ".expected_error")).read().rstrip("\n")
    assert tree(tmp_path) == before, "a refused report wrote or altered a file"
