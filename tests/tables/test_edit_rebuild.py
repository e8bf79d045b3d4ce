#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The YAML edit loop, counted: which of b720's objects one table edit, and one autopilot
constant edit, recompile.

    test_edit_rebuild.py SOURCE_DIR BUILD_DIR

A copy of tables/ gets one value of cl_basic (tables/aero/lift.yaml) changed, edited as YAML data
(load, change, dump: any formatting of the file works), and is generated beside a copy of
generated/. The generated files whose bytes change are what make sees change; the compiler's
dependency files (*.o.d) of the built b720 say which objects include them. Those are the objects
the rebuild compiles: the ones that read lift's tables, and none that needs only a constant
(a constant lives in <concern>_constants.h, which a table edit does not touch).
"""
import pathlib
import shutil
import subprocess
import sys
import tempfile

import yaml

# What reads lift's tables: their own registry, the registries of the files whose build-ups use
# a lift table (drag, pitch), the aero floor's coefficients (the lift build-up), and trim
# (cl_basic's alpha range). Anything more is an include of a table header where a constants
# header would do. The sixth: the flare's thrust-pitch compensation (autopilot/src/thrust_pitch.cc)
# reads pitch.h's dcm_thrust and dcm_elevator formulas, which share that header with the pitch
# build-ups that use lift tables (a formula-only header would take it out again).
EXPECTED = 6


def b720_depfiles(build):
    """The dependency files of every object linked into b720 (not the tests'): those of the
    generated tables and the runtime's floors, in the target directories the build system lists
    now (a folder left from an earlier layout is not a target any more)."""
    listed = (build / "CMakeFiles" / "TargetDirectories.txt").read_text().split()
    dirs = [pathlib.Path(d) for d in listed
            if pathlib.Path(d).name.startswith("b720_") and "/tests/" not in d]
    return sorted(p for d in dirs for p in d.glob("**/*.o.d"))


def deps_of(depfile):
    """The files an object was compiled from. A relative path (ccache with base_dir rewrites them)
    is from the directory the compiler ran in: the one holding the object's CMakeFiles/."""
    text = depfile.read_text().replace("\\\n", " ")
    _, _, rest = text.partition(":")
    ran_in = next(d.parent for d in depfile.parents if d.name == "CMakeFiles")
    return {(ran_in / p).resolve() for p in rest.split()}


def rebuilt_by(src, build, depfiles, yaml_path, entry_id, edit):
    """The generated files one edit of entry_id (in a copy of tables/) changes, and the b720
    objects that include them."""
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        shutil.copytree(src / "tables", root / "tables")
        shutil.copytree(src / "generated", root / "generated")
        path = root / yaml_path
        doc = yaml.safe_load(path.read_text())
        edit(next(e for e in doc["entries"] if e["id"] == entry_id))
        path.write_text(yaml.safe_dump(doc, sort_keys=False))
        r = subprocess.run([sys.executable, "-B", "-m", "b720gen", "--write", "--root", str(root)],
                           cwd=src / "codegen", capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(r.stderr)
        changed = {src / p.relative_to(root) for p in (root / "generated").rglob("*")
                   if p.is_file() and p.read_bytes() != (src / p.relative_to(root)).read_bytes()}
    headers = {p.resolve() for p in changed if p.suffix == ".h"}
    sources = {p.resolve() for p in changed if p.suffix == ".cc"}
    rebuilt = [d for d in depfiles if deps_of(d) & (headers | sources)]
    names = [str(d.relative_to(build))[:-2] for d in rebuilt]
    print(f"{entry_id} edited: {len(changed)} generated files change, {len(rebuilt)} of {len(depfiles)} b720 objects recompile:")
    for n in names:
        print("  " + n)
    return headers, names


def main():
    src, build = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    depfiles = b720_depfiles(build)
    if len(depfiles) < 40:
        sys.exit(f"only {len(depfiles)} dependency files under {build}: is b720 built?")

    def nudge_table(e):
        e["data"][0][2] += 0.001

    headers, names = rebuilt_by(src, build, depfiles, "tables/aero/lift.yaml", "cl_basic", nudge_table)
    assert src / "generated/include/b720/tables/aero/lift.h" in headers, sorted(headers)
    assert not any(p.name.endswith("_constants.h") for p in headers), sorted(headers)
    assert len(names) == EXPECTED, f"expected {EXPECTED} objects to recompile, got {len(names)}: {names}"

    # The autopilot's tuning loop: a flare constant recompiles its registry and the two files of
    # the autopilot that fly it, nothing else (the eighth session's margins rows had put
    # flare_constants.h into the CLI's flight_commands.cc: 4.7 -> 14.7 s a loop).
    def nudge_constant(e):
        e["value"] = float(e["value"]) + 0.1

    _, names = rebuilt_by(src, build, depfiles, "tables/autopilot/flare.yaml",
                          "flare_touchdown_attitude_min", nudge_constant)
    expected = sorted(["CMakeFiles/b720_tables.dir/generated/src/autopilot/flare_registry.cc.o",
                       "runtime/autopilot/CMakeFiles/b720_autopilot.dir/src/autopilot.cc.o",
                       "runtime/autopilot/CMakeFiles/b720_autopilot.dir/src/flare_law.cc.o"])
    assert sorted(names) == expected, f"expected {expected}, got {names}"


if __name__ == "__main__":
    main()
