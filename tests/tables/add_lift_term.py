"""Writes a copy of tables/ with one more lift term and generates it, for the build-up edit test.

    add_lift_term.py SOURCE_ROOT EDIT_ROOT

EDIT_ROOT gets tables/ (lift.yaml with a constant `buildup_edit_increment` of 0.05 appended
and `- [buildup_edit_increment]` added to lift_coefficient's terms: exactly what a user adding
a Boeing increment writes), codegen's output in EDIT_ROOT/generated, and nothing else. The
C++ under runtime/ is not touched: tests/CMakeLists.txt compiles runtime/aero/src/coefficients.cc
against EDIT_ROOT/generated/include.
"""
import os
import shutil
import subprocess
import sys

INCREMENT = """
  - id: buildup_edit_increment
    kind: constant
    doc: A lift increment added by the build-up edit test (tests/tables/add_lift_term.py).
    source: {document: b720b-model-report, table: 4}
    provenance: estimated
    basis: A round number, large enough to move the trim by about half a degree of alpha.
    reference: tests/tables/test_buildup_edit.py
    value: 0.05
    unit: "1"
"""
TERM_AFTER = "      - [dcl_ground_effect]\n"


def main(src, dst):
    tmp = dst + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    shutil.copytree(os.path.join(src, "tables"), os.path.join(tmp, "tables"))
    lift = os.path.join(tmp, "tables", "aero", "lift.yaml")
    with open(lift) as f:
        text = f.read()
    start = text.index("  - id: lift_coefficient\n")
    at = text.index(TERM_AFTER, start) + len(TERM_AFTER)
    text = text[:at] + "      - [buildup_edit_increment]\n" + text[at:] + INCREMENT
    with open(lift, "w") as f:
        f.write(text)
    r = subprocess.run([sys.executable, "-B", "-m", "b720gen", "--write", "--root", tmp], cwd=os.path.join(src, "codegen"),
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stdout + r.stderr)
        return 1
    shutil.rmtree(dst, ignore_errors=True)
    os.replace(tmp, dst)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
