# SPDX-License-Identifier: MIT
"""docs/notebooks/approach.ipynb executes, draws its pictures, and is kept in git without outputs."""
import base64
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
NOTEBOOK = ROOT / "docs/notebooks/approach.ipynb"
nbformat = pytest.importorskip("nbformat")
preprocessors = pytest.importorskip("nbconvert.preprocessors")


def test_committed_without_outputs():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None


def test_executes_and_draws(tmp_path):
    nb = nbformat.read(NOTEBOOK, as_version=4)
    os.environ.pop("MPLBACKEND", None)  # the kernel draws inline (PNG outputs)
    os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    ep = preprocessors.ExecutePreprocessor(timeout=600, kernel_name="python3")
    ep.preprocess(nb, {"metadata": {"path": str(NOTEBOOK.parent)}})
    # Its pictures as PNG files (B720_NOTEBOOK_PNG names a folder to keep them in).
    out = pathlib.Path(os.environ.get("B720_NOTEBOOK_PNG", tmp_path))
    out.mkdir(parents=True, exist_ok=True)
    pngs = []
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            assert o.get("output_type") != "error", o
            if "image/png" in o.get("data", {}):
                p = out / ("approach_%d.png" % len(pngs))
                p.write_bytes(base64.b64decode(o["data"]["image/png"]))
                pngs.append(p)
    assert len(pngs) == 4  # the approach, the flare, the eigenvalues, the sweep
    text = "".join(o.get("text", "") for c in nb.cells for o in c.get("outputs", []))
    # The notebook flies the README's default approach: the same touchdown line (readme_quickstart
    # ties the README's line to `b720 run`).
    readme = (ROOT / "README.md").read_text()
    line = next(l for l in readme.splitlines() if l.startswith("approach: touchdown at t = "))
    assert line.split(" (")[0].removeprefix("approach: ") in text
