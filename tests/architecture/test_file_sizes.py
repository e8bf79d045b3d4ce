# SPDX-License-Identifier: MIT
"""No source file over 600 lines outside generated/: a file that grows past it holds more than one
concern and is split by concern (docs/architecture.md)."""
import pathlib
import subprocess

REPO = pathlib.Path(__file__).resolve().parents[2]
MAX_LINES = 600
SOURCES = (".cc", ".h", ".py", ".js", ".sh", ".cmake", ".css", ".html", ".jinja")


def test_no_source_file_is_over_600_lines():
    files = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True, check=True).stdout.split()
    long = []
    for f in files:
        if f.startswith("generated/") or not f.endswith(SOURCES):
            continue
        p = REPO / f
        if p.is_file():
            n = p.read_text(encoding="utf-8", errors="replace").count("\n")
            if n > MAX_LINES:
                long.append(f"{f}: {n} lines")
    assert not long, f"source files over {MAX_LINES} lines (split them by concern):\n  " + "\n  ".join(long)
