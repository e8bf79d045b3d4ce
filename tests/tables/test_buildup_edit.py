"""Adding a term to a build-up changes the flying with no C++ edit (issue 14 item 1).

The build (tests/CMakeLists.txt) ran add_lift_term.py, which added the term `[buildup_edit_increment]`
(a 0.05 constant) to lift_coefficient in a copy of tables/ and generated it, and compiled the
unchanged runtime/aero/src/coefficients.cc against that generated code into buildup_edit_trim.

    test_buildup_edit.py B720 BUILDUP_EDIT_TRIM EDIT_ROOT SOURCE_ROOT
"""
import json
import subprocess
import sys

import add_lift_term

B720, EDIT_TRIM, EDIT_ROOT, ROOT = sys.argv[1:5] if len(sys.argv) >= 5 else (None,) * 4


def test_the_generated_diff_is_the_new_term_and_its_constant():
    changed, code = add_lift_term.changed_code(ROOT, EDIT_ROOT)
    assert changed == add_lift_term.CHANGED, changed
    # One summand in LiftCoefficient and the constant it names (in lift_constants.h); nothing else moves.
    assert code == add_lift_term.CODE, code


def trim(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def test_the_edited_lift_moves_the_trim():
    base = trim([B720, "trim", "--mach", "0.4", "--altitude-ft", "20000", "--json"])
    edit = trim([EDIT_TRIM])
    assert base["converged"] and edit["converged"]
    assert edit["increment"] == 0.05
    # The weight needs the same lift; 0.05 of it now comes from the new term, so alpha drops by
    # about 0.05 over the lift slope (0.089/deg basic, 0.081/deg with Table 12 at Mach 0.4).
    assert abs(edit["c_l"] - base["c_l"]) < 2e-3, (base["c_l"], edit["c_l"])
    d_alpha = base["alpha_deg"] - edit["alpha_deg"]
    assert 0.5 < d_alpha < 0.7, d_alpha


if __name__ == "__main__":
    import pytest
    sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", __file__]))
