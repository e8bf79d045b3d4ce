"""add_lift_term.py edits lift.yaml by its structure, so a user's reformatting of lift.yaml (a YAML
round trip) does not break the build-up edit test: the edit still changes exactly what
test_buildup_edit.py checks, one summand and its constant.

Run: /usr/bin/python3 -B -m pytest -q tests/tables/test_add_lift_term.py (ctest: buildup_edit_any_format).
"""
import os
import shutil
import subprocess
import sys

import pytest
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import add_lift_term  # noqa: E402

DUMPS = {
    "sorted_block": {},  # yaml.safe_dump's defaults: keys sorted, block style
    "block": {"sort_keys": False},
    "flow": {"sort_keys": False, "default_flow_style": True, "width": 1 << 20},
}


@pytest.mark.parametrize("style", sorted(DUMPS))
def test_a_round_tripped_lift_yaml_takes_the_same_edit(tmp_path, style):
    src = tmp_path / "src"
    shutil.copytree(os.path.join(REPO, "tables"), src / "tables")
    os.symlink(os.path.join(REPO, "codegen"), src / "codegen")
    lift = src / "tables" / "aero" / "lift.yaml"
    text = lift.read_text(encoding="utf-8")
    lift.write_text(yaml.safe_dump(yaml.safe_load(text), **DUMPS[style]), encoding="utf-8")
    # The text the script once searched for is gone (it failed with 'substring not found').
    assert "  - id: lift_coefficient\n" not in lift.read_text(encoding="utf-8")
    r = subprocess.run([sys.executable, "-B", os.path.join(HERE, "add_lift_term.py"), str(src), str(tmp_path / "edit")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    changed, code = add_lift_term.changed_code(REPO, tmp_path / "edit")
    assert changed == add_lift_term.CHANGED, changed
    assert code == add_lift_term.CODE, code


def test_the_term_follows_the_ground_effect_term_in_either_spelling():
    doc = {"entries": [{"id": "lift_coefficient", "kind": "buildup",
                        "terms": [["cl_basic"], {"factors": ["dcl_ground_effect"]}, {"factors": ["x"], "when": ["a > 0"]}]}]}
    add_lift_term.edit(doc)
    assert doc["entries"][0]["terms"][2] == ["buildup_edit_increment"]
    assert doc["entries"][-1]["id"] == "buildup_edit_increment"


def test_a_lift_yaml_without_the_build_up_is_refused_by_name():
    with pytest.raises(SystemExit, match="has 0 build-ups 'lift_coefficient'"):
        add_lift_term.edit({"entries": [{"id": "cl_basic", "kind": "table"}]})
