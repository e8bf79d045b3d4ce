"""tools/plot_validation.py against the binary: both PNGs are written into a fresh folder and are real
pictures, the 747-100 points are read from the evidence's source text, the band positions put the
band at 0 .. 1, and a missing binary is an error that names it. Skipped when matplotlib is missing
(apt-get install python3-matplotlib) or when there is no binary ($B720 as ctest tools_pytest sets
it, else $B720_BIN, else build/b720).
"""
import importlib.util
import os
import struct
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib")
pytest.importorskip("yaml")

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
TOOL = os.path.join(ROOT, "tools", "plot_validation.py")
B720 = os.environ.get("B720") or os.environ.get("B720_BIN") or os.path.join(ROOT, "build", "b720")
_spec = importlib.util.spec_from_file_location("plot_validation", TOOL)
plot_validation = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(plot_validation)

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
NAMES = ("validation_ground_effect.png", "validation_rows.png")


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == PNG_MAGIC, f"{path} is not a PNG"
    return struct.unpack(">II", data[16:24]), len(data)


@pytest.mark.skipif(not os.access(B720, os.X_OK), reason=f"no b720 binary at {B720}")
def test_writes_both_pictures(tmp_path):
    r = subprocess.run([sys.executable, "-B", TOOL, "--b720", B720, "--out-dir", str(tmp_path), "--dpi", "60"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    for name in NAMES:
        (w, h), size = png_size(tmp_path / name)
        assert w > 300 and h > 200, f"{name}: {w} x {h}"
        assert size > 20000, f"{name}: only {size} bytes"   # drawn, not an empty canvas
        assert f"wrote {tmp_path / name}" in r.stdout


def test_the_747_points_come_from_the_evidence():
    errors = plot_validation.Errors(1)
    bands = plot_validation.read_bands(errors)
    hs, ks = plot_validation.k_points(bands, errors)
    assert not errors.lines
    assert len(hs) == len(ks) >= 4
    assert hs == sorted(hs) and ks == sorted(ks, reverse=True)
    assert ks[0] == 1 and ks[-1] == 0


def test_positions_put_the_band_at_zero_to_one():
    pos = plot_validation.position
    assert pos(6, 6, 8) == 0 and pos(8, 6, 8) == 1 and pos(7, 6, 8) == 0.5
    assert pos(4, 4, None) == 0 and pos(8, 4, None) == 1       # >= lo: 1 at 2 lo
    assert pos(3, None, 3) == 1 and pos(0, None, 3) == 0       # <= hi: 0 at 0
    assert pos(-4, -4, None) == 0 and pos(-2, None, -2) == 1   # negative bounds scale by their size


def test_a_missing_binary_is_named(tmp_path):
    missing = str(tmp_path / "no-b720")
    r = subprocess.run([sys.executable, "-B", TOOL, "--b720", missing, "--out-dir", str(tmp_path)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1
    assert f"{missing}: error: no executable b720" in r.stderr
    assert not any((tmp_path / n).exists() for n in NAMES)
