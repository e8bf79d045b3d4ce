# SPDX-License-Identifier: MIT
"""The README's "From Python" example runs as pasted (its campaign on a 3-run copy)."""
import os
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_from_python_example(tmp_path, monkeypatch):
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## From Python", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    camp = tmp_path / "autoland.yaml"
    src = (ROOT / "scenarios/campaigns/autoland.yaml").read_text()
    camp.write_text(src.replace("runs: 1000", "runs: 3").replace("scenario: final_approach.yaml",
                                                                 "scenario: %s" % (ROOT / "scenarios/campaigns/final_approach.yaml")))
    assert '"scenarios/campaigns/autoland.yaml"' in code
    code = code.replace('"scenarios/campaigns/autoland.yaml"', repr(str(camp)))
    monkeypatch.chdir(ROOT)
    env = {}
    exec(compile(code, "README.md", "exec"), env)
    assert env["r"].outcome == "landed"
    assert len(env["runs"]["run"]) == 3 and env["summary"]["runs"] == 3
