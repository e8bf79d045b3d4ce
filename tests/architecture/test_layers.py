# SPDX-License-Identifier: MIT
"""The floors hold (layers.py), and the check fails on an upward include or a cycle."""
import pathlib
import shutil

import layers

REPO = pathlib.Path(__file__).resolve().parents[2]


def copy_repo(tmp_path):
    root = tmp_path / "repo"
    shutil.copytree(REPO / "runtime", root / "runtime")
    (root / "docs").mkdir(parents=True)
    shutil.copy(REPO / "docs" / "architecture.md", root / "docs" / "architecture.md")
    return root


def test_the_repository_holds_its_floors():
    assert layers.check(REPO) == []


def test_an_upward_include_is_refused(tmp_path):
    root = copy_repo(tmp_path)
    h = root / "runtime" / "state" / "include" / "b720" / "state" / "state.h"
    text = h.read_text()
    h.write_text(text.replace("#include <array>\n", '#include <array>\n#include "b720/model/aircraft_model.h"\n', 1))
    line = h.read_text().splitlines().index('#include "b720/model/aircraft_model.h"') + 1
    problems = layers.check(root)
    assert problems == [f"runtime/state/include/b720/state/state.h:{line}: floor 'state' includes b720/model/, above it "
                        "(runtime/state/CMakeLists.txt lets it see: core)"], problems


def test_an_include_of_a_floor_not_depended_on_is_refused(tmp_path):
    # ils and aero are both physics floors; ils does not name aero, so it cannot see it.
    root = copy_repo(tmp_path)
    c = root / "runtime" / "ils" / "src" / "ils.cc"
    c.write_text('#include "b720/aero/coefficients.h"\n' + c.read_text())
    problems = layers.check(root)
    assert len(problems) == 1 and problems[0].startswith("runtime/ils/src/ils.cc:1: floor 'ils' includes b720/aero/, "), problems


def test_a_floor_depending_on_one_above_is_a_cycle_refused(tmp_path):
    root = copy_repo(tmp_path)
    cm = root / "runtime" / "state" / "CMakeLists.txt"
    cm.write_text(cm.read_text().replace("DEPENDS b720_core", "DEPENDS b720_model b720_core"))
    problems = layers.check(root)
    assert any("b720_state depends on b720_model, a floor listed at or above it" in p for p in problems), problems


def test_a_floor_compiling_another_floors_source_is_refused(tmp_path):
    root = copy_repo(tmp_path)
    cm = root / "runtime" / "ils" / "CMakeLists.txt"
    cm.write_text(cm.read_text().replace("SOURCES src/ils.cc", "SOURCES src/ils.cc ../aero/src/coefficients.cc"))
    assert "runtime/ils/CMakeLists.txt: b720_ils compiles ../aero/src/coefficients.cc, which is not in runtime/ils/src/" in layers.check(root)


def test_a_folder_that_is_no_floor_is_refused(tmp_path):
    root = copy_repo(tmp_path)
    (root / "runtime" / "misc" / "src").mkdir(parents=True)
    assert "runtime/misc/: a folder that runtime/CMakeLists.txt does not list as a floor" in layers.check(root)


def test_the_document_lists_the_floors_of_the_build(tmp_path):
    root = copy_repo(tmp_path)
    doc = root / "docs" / "architecture.md"
    doc.write_text(doc.read_text().replace("| `run` |", "| `loop` |"))
    assert any(p.startswith("docs/architecture.md: its floor table lists") for p in layers.check(root))
