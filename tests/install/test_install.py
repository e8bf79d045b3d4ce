# SPDX-License-Identifier: MIT
"""cmake --install and its package config from outside the project; the Debian package unpacked and flown."""
import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("B720_BUILD_DIR", ROOT / "build"))
B720 = os.environ.get("B720_BIN", str(BUILD / "b720"))


def sh(*args, **kw):
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True, **kw)
    assert p.returncode == 0, "%s: exit %d\n%s\n%s" % (" ".join(map(str, args)), p.returncode, p.stdout, p.stderr)
    return p.stdout


def fly_default(b720_bin, scenario, tmp, env=None):
    out = sh(b720_bin, "run", scenario, "-o", tmp / "run.csv", "--summary", tmp / "run.json", env=env)
    return out, (tmp / "run.csv").read_bytes(), json.loads((tmp / "run.json").read_text())


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ref")
    return fly_default(B720, ROOT / "scenarios/approach.yaml", tmp)


def test_install_and_find_package(tmp_path):
    prefix = tmp_path / "prefix"
    sh("cmake", "--install", BUILD, "--prefix", prefix)
    for f in ("bin/b720", "lib/cmake/b720/b720Config.cmake", "lib/cmake/b720/b720Targets.cmake", "include/b720/model/aircraft_model.h",
              "include/b720/tables/registry.h", "share/b720/scenarios/approach.yaml", "lib/python3/dist-packages/b720/__init__.py"):
        assert (prefix / f).exists(), f
    cbuild = tmp_path / "consumer"
    sh("cmake", "-S", ROOT / "tests/install/consumer", "-B", cbuild, "-DCMAKE_PREFIX_PATH=%s" % prefix, "-DCMAKE_BUILD_TYPE=Release")
    sh("cmake", "--build", cbuild, "-j2")
    app = cbuild / "app"
    # The library's lookup is the command's.
    got = float(sh(app, "coeff", "cl_basic", "4", "30"))
    want = sh(B720, "coeff", "cl_basic", "alpha=4", "flap=30")
    assert got == float(want.split("=")[1].split("[")[0])
    out = sh(app, "model", "20000", "600", "3")
    assert out.startswith("mach 0.5")
    # The installed Python package imports from elsewhere and flies.
    env = dict(os.environ, PYTHONPATH=str(prefix / "lib/python3/dist-packages"))
    code = "import b720, sys; r = b720.run(sys.argv[1]); print(b720.__file__); print(r.outcome)"
    lines = sh(sys.executable, "-c", code, prefix / "share/b720/scenarios/approach.yaml", cwd=tmp_path, env=env).split()
    assert lines[0].startswith(str(prefix)) and lines[1] == "landed"


def test_debian_package(tmp_path, reference):
    sh("cpack", "-G", "DEB", "--config", BUILD / "CPackConfig.cmake", "-B", tmp_path / "pkg")
    debs = list((tmp_path / "pkg").glob("*.deb"))
    assert len(debs) == 1, debs
    info = sh("dpkg-deb", "-f", debs[0], "Package", "Depends")
    assert "Package: b720" in info and "python3-numpy" in info
    root = tmp_path / "root"
    sh("dpkg", "-x", debs[0], root)
    usr = root / "usr"
    for f in ("bin/b720", "share/b720/scenarios/approach.yaml", "share/doc/b720/README.md", "lib/python3/dist-packages/b720/__init__.py",
              "lib/cmake/b720/b720Config.cmake"):
        assert (usr / f).exists(), f
    run_dir = tmp_path / "fly"
    run_dir.mkdir()
    report, csv, summary = fly_default(usr / "bin/b720", usr / "share/b720/scenarios/approach.yaml", run_dir)
    ref_report, ref_csv, ref_summary = reference
    assert report == ref_report and csv == ref_csv
    assert {k: v for k, v in summary.items() if k != "scenario"} == {k: v for k, v in ref_summary.items() if k != "scenario"}
    env = dict(os.environ, PYTHONPATH=str(usr / "lib/python3/dist-packages"))
    code = "import b720, sys, json; print(json.dumps(b720.run(sys.argv[1]).summary['touchdown']))"
    td = json.loads(sh(sys.executable, "-c", code, usr / "share/b720/scenarios/approach.yaml", cwd=run_dir, env=env))
    assert td == ref_summary["touchdown"]


def test_pip_install_in_venv(tmp_path):
    """pip install --no-build-isolation . offline in a --system-site-packages venv (setup.py builds with CMake)."""
    venv = tmp_path / "venv"
    sh(sys.executable, "-m", "venv", "--system-site-packages", venv)
    env = dict(os.environ, B720_BUILD_DIR=str(BUILD), PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1")
    env.pop("PYTHONPATH", None)
    sh(venv / "bin/pip", "install", "--no-build-isolation", "--no-index", ROOT, env=env, cwd=tmp_path)
    code = "import b720, sys; print(b720.__file__); print(b720.run(sys.argv[1]).outcome)"
    lines = sh(venv / "bin/python", "-c", code, ROOT / "scenarios/approach.yaml", cwd=tmp_path, env=env).split()
    assert lines[0].startswith(str(venv)) and lines[1] == "landed"
