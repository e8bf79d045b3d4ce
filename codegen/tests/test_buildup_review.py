"""Build-up cases the bad-input corpus cannot hold: good input whose generated C++ must compile,
and an include cycle (two files)."""
import os
import shutil
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
CODEGEN = os.path.dirname(HERE)
DATA = os.path.join(HERE, "data")


def run(root, *args):
    return subprocess.run([sys.executable, "-B", "-m", "b720gen", "--root", str(root), *args], cwd=CODEGEN, capture_output=True, text=True)


def write_one(tmp_path, case):
    root = tmp_path / "repo"
    (root / "tables" / "aero").mkdir(parents=True)
    shutil.copy(os.path.join(DATA, case + ".yaml"), root / "tables" / "aero" / (case + ".yaml"))
    r = run(root, "--write")
    assert r.returncode == 0, r.stderr
    return root


def syntax_ok(root, path):
    cxx = shutil.which("c++")
    if cxx is None:
        pytest.skip("no c++")
    r = subprocess.run([cxx, "-std=c++20", "-fsyntax-only", "-I", str(root / "generated" / "include"), str(path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]


def test_nan_check_point_of_a_buildup_is_expected_nan(tmp_path):
    # A term on a table with extrapolation: error, its field beyond the table: NaN is the policy.
    root = write_one(tmp_path, "buildup_nan_check_point")
    t = (root / "generated" / "tests" / "aero" / "buildup_nan_check_point_check_points_test.cc").read_text()
    assert "None" not in t
    assert "EXPECT_TRUE(std::isnan(Total(c)));" in t


def test_entries_are_emitted_after_what_they_name(tmp_path):
    # buildup_inputs before its shared axis, a build-up before its constant, in file order.
    root = write_one(tmp_path, "buildup_forward_reference")
    h = (root / "generated" / "include" / "b720" / "tables" / "aero" / "buildup_forward_reference.h").read_text()
    assert h.index("struct FlapAxisIndex") < h.index("struct Cond")
    # The constant lives in the file's constants header, which the header includes first.
    c = (root / "generated" / "include" / "b720" / "tables" / "aero" / "buildup_forward_reference_constants.h").read_text()
    assert "kGainPerDeg =" in c and "kGainPerDeg =" not in h
    assert h.index('#include "b720/tables/aero/buildup_forward_reference_constants.h"') < h.index("inline double Total")
    with open(tmp_path / "tu.cc", "w") as f:
        f.write('#include "b720/tables/aero/buildup_forward_reference.h"\n')
    syntax_ok(root, tmp_path / "tu.cc")


def test_include_cycle_between_files_is_refused(tmp_path):
    root = tmp_path / "repo"
    head = "concern: {c}\ndoc: Two files.\nentries:\n"
    common = "    source: {{document: b720b-model-report, table: 4}}\n    provenance: report\n"
    table = ("  - id: {t}\n    kind: table\n    doc: A table.\n" + common + "    output: {{name: c_l, unit: \"1\"}}\n"
             "    axes:\n      - {{name: alpha, unit: deg, breakpoints: [0.0, 10.0], extrapolation: clamp}}\n    data: [0.1, 0.5]\n")
    inputs = ("  - id: {i}\n    kind: buildup_inputs\n    doc: Inputs.\n" + common +
              "    fields:\n      - {{name: alpha, unit: deg, range: [0.0, 10.0]}}\n")
    bu = ("  - id: {b}\n    kind: buildup\n    doc: A build-up.\n" + common + "    output: {{name: c_l, unit: \"1\"}}\n"
          "    inputs: {i}\n    terms:\n      - [{u}]\n")
    for area, c, t, i, b, u in (("aero", "xa", "ta", "ia", "ba", "tb"), ("controls", "xb", "tb", "ib", "bb", "ta")):
        (root / "tables" / area).mkdir(parents=True)
        (root / "tables" / area / (c + ".yaml")).write_text(head.format(c=c) + table.format(t=t) + inputs.format(i=i) + bu.format(b=b, i=i, u=u))
    r = run(root, "--write")
    assert r.returncode == 1
    first = next(l for l in r.stderr.splitlines() if ": error: " in l)
    assert first == ("tables/aero/xa.yaml:20:5: error: 'ba' uses 'tb' of tables/controls/xb.yaml, whose generated header already needs this file's: "
                     "b720/tables/aero/xa.h -> b720/tables/controls/xb.h -> b720/tables/aero/xa.h")
    assert not (root / "generated").exists()
