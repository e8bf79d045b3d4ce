# SPDX-License-Identifier: MIT
"""The README's quick-start example output is what the build prints: the lines shown under
"prints the mode log and the touchdown report" come out of `b720 run scenarios/approach.yaml`,
in that order, word for word."""
import os
import re
import subprocess

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
B720 = os.path.abspath(os.environ.get("B720_BIN", os.path.join(ROOT, "build", "b720")))


def readme_example():
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    m = re.search(r"prints the mode log and the touchdown report:\n\n```\n(.*?)```", text, re.S)
    assert m, "README.md: no example output after 'prints the mode log and the touchdown report:'"
    lines = [l for l in m.group(1).splitlines() if l.strip()]
    assert lines, "README.md: the example output is empty"
    return lines


def test_the_readme_example_is_what_the_default_approach_prints(tmp_path):
    shown = readme_example()
    r = subprocess.run([B720, "run", os.path.join(ROOT, "scenarios", "approach.yaml"), "-o", str(tmp_path / "a.csv"),
                        "--summary", str(tmp_path / "a.json")], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    printed = r.stdout.splitlines()
    at = 0
    for line in shown:
        assert line in printed[at:], f"README.md shows\n  {line}\nbut b720 run scenarios/approach.yaml prints\n  " + "\n  ".join(printed)
        at = printed.index(line, at) + 1
