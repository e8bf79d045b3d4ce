"""Generator tests: the bad-input corpus, determinism, --check, edit-to-diff locality and file modes."""
import os
import shutil
import stat
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
CODEGEN = os.path.dirname(HERE)
REPO = os.path.dirname(CODEGEN)
BAD = os.path.join(REPO, "tests", "bad_input", "tables")
CASES = sorted(f[:-5] for f in os.listdir(BAD) if f.endswith(".yaml"))


def run(root, *args):
    return subprocess.run([sys.executable, "-B", "-m", "b720gen", "--root", str(root), *args],
                          cwd=CODEGEN, capture_output=True, text=True)


def make_root(tmp_path, case):
    root = tmp_path / "repo"
    (root / "tables" / "aero").mkdir(parents=True)
    shutil.copy(os.path.join(BAD, case + ".yaml"), root / "tables" / "aero" / (case + ".yaml"))
    # A generated tree that must survive the failed run byte for byte.
    g = root / "generated" / "include"
    g.mkdir(parents=True)
    (g / "sentinel.h").write_text("// must not change\n")
    (root / "docs").mkdir()
    (root / "docs" / "data-sheet.md").write_text("old sheet\n")
    return root


def snapshot(root):
    out = {}
    for d in ("generated", "docs"):
        for dp, _dn, fns in os.walk(root / d):
            for fn in fns:
                p = os.path.join(dp, fn)
                out[os.path.relpath(p, root)] = open(p, "rb").read()
    return out


def test_corpus_is_large_enough():
    assert len(CASES) >= 15


@pytest.mark.parametrize("case", CASES)
def test_bad_input_is_refused_with_exact_location(tmp_path, case):
    root = make_root(tmp_path, case)
    before = snapshot(root)
    r = run(root, "--write")
    assert r.returncode == 1, r.stdout + r.stderr
    expected = open(os.path.join(BAD, case + ".expected_error"), encoding="utf-8").read().strip()
    first_error = next(l for l in r.stderr.splitlines() if ": error: " in l)
    assert first_error == expected
    assert "nothing was written" in r.stderr
    assert snapshot(root) == before, "a failed run must leave generated/ and docs/ untouched"


def test_output_is_deterministic(tmp_path):
    roots = []
    for name in ("a", "b"):
        root = tmp_path / name
        shutil.copytree(os.path.join(REPO, "tables"), root / "tables")
        assert run(root, "--write").returncode == 0
        roots.append(root)
    assert snapshot(roots[0]) == snapshot(roots[1])


def test_committed_generated_tree_is_current():
    r = run(REPO, "--check")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr


def test_check_reports_hand_edit_and_stale_file(tmp_path):
    root = tmp_path / "repo"
    shutil.copytree(os.path.join(REPO, "tables"), root / "tables")
    assert run(root, "--write").returncode == 0
    h = root / "generated/include/b720/tables/aero/lift_constants.h"
    h.write_text(h.read_text().replace("0.0042", "0.0043"))
    (root / "generated" / "orphan.h").write_text("x\n")
    r = run(root, "--check")
    assert r.returncode == 1
    assert "+inline constexpr double kClElevatorPerDeg = 0.0042;" in r.stdout
    assert "stale file nobody generates: generated/orphan.h" in r.stdout
    assert run(root, "--write").returncode == 0
    assert not (root / "generated" / "orphan.h").exists()
    assert run(root, "--check").returncode == 0


def test_one_value_edit_changes_only_matching_lines(tmp_path):
    root = tmp_path / "repo"
    shutil.copytree(os.path.join(REPO, "tables"), root / "tables")
    assert run(root, "--write").returncode == 0
    before = snapshot(root)
    y = root / "tables/aero/lift.yaml"
    y.write_text(y.read_text().replace("value: .0042", "value: .0044"))
    r = run(root, "--write")
    assert r.returncode == 0
    after = snapshot(root)
    changed = sorted(p for p in after if after[p] != before.get(p))
    # A constant lives in the file's constants header: the tables' header is untouched.
    assert changed == ["docs/data-sheet.md", "generated/MANIFEST.txt", "generated/include/b720/tables/aero/lift_constants.h",
                       "generated/tests/aero/lift_check_points_test.cc"]
    import difflib
    old = before["generated/include/b720/tables/aero/lift_constants.h"].decode().splitlines()
    new = after["generated/include/b720/tables/aero/lift_constants.h"].decode().splitlines()
    diff = [l for l in difflib.unified_diff(old, new, lineterm="", n=0) if l[:1] in "+-" and not l.startswith(("+++", "---"))]
    assert diff == ["-inline constexpr double kClElevatorPerDeg = 0.0042;", "+inline constexpr double kClElevatorPerDeg = 0.0044;"]


def test_table_value_edit_leaves_the_constants_header(tmp_path):
    # Code that needs only a constant includes <concern>_constants.h, so a table edit must not touch it.
    root = tmp_path / "repo"
    shutil.copytree(os.path.join(REPO, "tables"), root / "tables")
    assert run(root, "--write").returncode == 0
    before = snapshot(root)
    y = root / "tables/aero/lift.yaml"
    import yaml
    doc = yaml.safe_load(y.read_text())
    cl = next(e for e in doc["entries"] if e["id"] == "cl_basic")
    cl["data"][0][0] += 0.01
    y.write_text(yaml.safe_dump(doc, sort_keys=False))
    assert run(root, "--write").returncode == 0
    after = snapshot(root)
    changed = sorted(p for p in after if after[p] != before.get(p))
    assert "generated/include/b720/tables/aero/lift.h" in changed
    assert not any(p.endswith("_constants.h") for p in changed), changed


def test_every_error_is_collected_before_exit(tmp_path):
    root = tmp_path / "repo"
    (root / "tables" / "aero").mkdir(parents=True)
    for case in ("unknown_unit", "nan_value", "keyword_id"):
        shutil.copy(os.path.join(BAD, case + ".yaml"), root / "tables" / "aero" / (case + ".yaml"))
    r = run(root, "--write")
    assert r.returncode == 1
    assert r.stderr.count(": error: ") >= 3


def test_ten_megabyte_table_file_is_refused(tmp_path):
    root = tmp_path / "repo"
    (root / "tables" / "aero").mkdir(parents=True)
    (root / "tables" / "aero" / "huge.yaml").write_text("concern: huge\ndoc: x\nentries: []\n" + "# pad\n" * 2_000_000)
    (root / "generated").mkdir()
    r = run(root, "--write")
    assert r.returncode == 1
    assert "tables/aero/huge.yaml:1:1: error: file is" in r.stderr and "limited to" in r.stderr
    assert os.listdir(root / "generated") == []


# A FIFO and a device cannot be committed as corpus files (git stores neither, and the corpus
# test copies its input), so these two build their special file in place.
def special_file_root(tmp_path, make):
    root = tmp_path / "repo"
    (root / "tables" / "aero").mkdir(parents=True)
    make(root / "tables" / "aero" / "x.yaml")
    (root / "generated").mkdir()
    return root


def test_fifo_table_file_is_refused_without_blocking(tmp_path):
    root = special_file_root(tmp_path, os.mkfifo)
    r = subprocess.run([sys.executable, "-B", "-m", "b720gen", "--root", str(root), "--write"],
                       cwd=CODEGEN, capture_output=True, text=True, timeout=60)
    assert r.returncode == 1
    assert "tables/aero/x.yaml:1:1: error: not a regular file (a FIFO); only regular files are read from tables/" in r.stderr
    assert os.listdir(root / "generated") == []


def test_symlink_to_dev_zero_is_refused_without_reading_it(tmp_path):
    root = special_file_root(tmp_path, lambda p: os.symlink("/dev/zero", p))
    # Bounded memory: reading /dev/zero to the end would hit this limit and fail differently.
    limit = "import resource; resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))"
    r = subprocess.run([sys.executable, "-B", "-c", f"{limit}; import runpy, sys; sys.argv = ['b720gen', '--root', {str(root)!r}, '--write']; "
                        "runpy.run_module('b720gen', run_name='__main__')"],
                       cwd=CODEGEN, capture_output=True, text=True, timeout=60)
    assert r.returncode == 1, r.stderr[-2000:]
    assert "tables/aero/x.yaml:1:1: error: not a regular file (a character device); only regular files are read from tables/" in r.stderr
    assert os.listdir(root / "generated") == []


def modes(root):
    out = {}
    for d in ("generated", "docs"):
        for dp, _dn, fns in os.walk(root / d):
            for fn in fns:
                p = os.path.join(dp, fn)
                out[os.path.relpath(p, root)] = stat.S_IMODE(os.stat(p).st_mode)
    return out


@pytest.mark.parametrize("umask,mode", [(0o022, 0o644), (0o027, 0o640), (0o077, 0o600)], ids=["022", "027", "077"])
def test_new_files_honour_the_umask(tmp_path, umask, mode):
    root = tmp_path / "repo"
    shutil.copytree(os.path.join(REPO, "tables"), root / "tables")
    old = os.umask(umask)
    try:
        assert run(root, "--write").returncode == 0
    finally:
        os.umask(old)
    got = modes(root)
    assert len(got) > 10
    assert {p: m for p, m in got.items() if m != mode} == {}, f"expected every file {mode:o} under umask {umask:03o}"


def test_a_rewritten_file_keeps_its_mode(tmp_path):
    root = tmp_path / "repo"
    shutil.copytree(os.path.join(REPO, "tables"), root / "tables")
    assert run(root, "--write").returncode == 0
    h = root / "generated/include/b720/tables/aero/lift.h"
    h.write_text("// hand edit, to be overwritten\n")
    os.chmod(h, 0o444)
    r = run(root, "--write")
    assert r.returncode == 0, r.stderr
    assert "hand edit" not in h.read_text()
    assert stat.S_IMODE(os.stat(h).st_mode) == 0o444


def test_the_thrust_pitch_speed_floor_cannot_reach_zero_knots(tmp_path):
    # thrust_pitch.cc divides by the elevator power at max(floor, Ve): its domain's min (30 kt)
    # keeps a floor of 0 kt, a divide by zero on the ground, out of the tables.
    root = tmp_path / "repo"
    shutil.copytree(os.path.join(REPO, "tables"), root / "tables")
    y = root / "tables/autopilot/thrust_pitch.yaml"
    text = y.read_text()
    assert text.count("value: 60.0") == 1
    y.write_text(text.replace("value: 60.0", "value: 0.0"))
    r = run(root, "--write")
    assert r.returncode == 1, r.stdout + r.stderr
    assert "value 0.0 of 'thrust_pitch_speed_min' is outside its declared domain [30.0, 200.0]" in r.stderr
