#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The runtime's floors, read from the build and checked against the sources.

    layers.py [REPO]     prints each violation as file:line: message; exit 1 if any

runtime/CMakeLists.txt lists the floors lowest first; runtime/<floor>/CMakeLists.txt declares what
the floor's library may see (`b720_floor(NAME ... DEPENDS ...)`). A floor may depend only on floors
listed before it (so the floors form no cycle), and a file in runtime/<floor>/ may include only its
own floor's headers, the generated tables' and those of the floors it depends on (directly or
through them). docs/architecture.md lists the same floors in the same order.
"""
import pathlib
import re
import sys

# Libraries a floor's CMakeLists.txt defines besides b720_<floor> (named after what they hold).
EXTRA_LIBRARIES = {"b720_cluster": "campaign"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"b720/([^/"]+)/[^"]*"', re.M)


def floor_order(repo):
    text = (repo / "runtime" / "CMakeLists.txt").read_text()
    m = re.search(r"foreach\(floor\s+([^)]*)\)", text)
    if not m:
        raise SystemExit("runtime/CMakeLists.txt: no foreach(floor ...) list of the floors")
    return m.group(1).split()


def declared_depends(repo, floor):
    """The b720 floors runtime/<floor>/CMakeLists.txt lets b720_<floor> see, with their lines."""
    path = repo / "runtime" / floor / "CMakeLists.txt"
    text = path.read_text()
    m = re.search(r"b720_floor\(\s*" + re.escape(floor) + r"\b(.*?)\)", text, re.S)
    if not m:
        return None, path
    out = []
    body_start = m.start(1)
    dm = re.search(r"\bDEPENDS\b(.*)", m.group(1), re.S)
    if dm:
        for t in re.finditer(r"\S+", dm.group(1)):
            name = t.group(0)
            if not name.startswith("b720_"):
                continue
            line = text.count("\n", 0, body_start + dm.start(1) + t.start()) + 1
            dep = EXTRA_LIBRARIES.get(name, name[len("b720_"):])
            out.append((dep, line))
    return out, path


def check(repo):
    repo = pathlib.Path(repo).resolve()
    problems = []
    order = floor_order(repo)
    rank = {f: i for i, f in enumerate(order)}
    folders = sorted(p.name for p in (repo / "runtime").iterdir() if p.is_dir())
    for f in folders:
        if f not in rank:
            problems.append(f"runtime/{f}/: a folder that runtime/CMakeLists.txt does not list as a floor")
    deps = {}
    for f in order:
        d, path = declared_depends(repo, f)
        rel = path.relative_to(repo)
        if d is None:
            problems.append(f"{rel}: no b720_floor({f} ...)")
            deps[f] = []
            continue
        deps[f] = []
        text = path.read_text()
        sm = re.search(r"b720_floor\(\s*" + re.escape(f) + r"\b.*?\bSOURCES\b(.*?)(?:\bDEPENDS\b|\))", text, re.S)
        for src in (sm.group(1).split() if sm else []):
            # Its own src/, or a file the build generates into its binary directory.
            if not (src.startswith("src/") and ".." not in src) and not src.startswith("${CMAKE_CURRENT_BINARY_DIR}") and not src.startswith("${B720_"):
                problems.append(f"{rel}: b720_{f} compiles {src}, which is not in runtime/{f}/src/")
        for dep, line in d:
            if dep == "tables":
                continue
            if dep not in rank:
                problems.append(f"{rel}:{line}: b720_{f} depends on b720_{dep}, which is not a floor")
            elif rank[dep] >= rank[f]:
                problems.append(f"{rel}:{line}: b720_{f} depends on b720_{dep}, a floor listed at or above it "
                                f"(floors may only look down: {' -> '.join(order)})")
            else:
                deps[f].append(dep)
    # Transitive closure, lowest first (every declared edge points down, so one pass suffices).
    sees = {}
    for f in order:
        s = set()
        for dep in deps[f]:
            s |= {dep} | sees.get(dep, set())
        sees[f] = s
    for f in order:
        base = repo / "runtime" / f
        for p in sorted(base.rglob("*")):
            if p.suffix not in (".h", ".cc") or not p.is_file():
                continue
            rel = p.relative_to(repo)
            if p.suffix == ".h" and p.parent != base / "include" / "b720" / f:
                problems.append(f"{rel}: a header of floor '{f}' outside runtime/{f}/include/b720/{f}/")
            text = p.read_text(encoding="utf-8")
            for m in INCLUDE.finditer(text):
                inc = m.group(1)
                line = text.count("\n", 0, m.start()) + 1
                if inc in (f, "tables") or inc in sees[f]:
                    continue
                where = ("above it" if inc in rank and rank[inc] > rank[f] else
                         "not a floor" if inc not in rank else "not one it depends on")
                problems.append(f"{rel}:{line}: floor '{f}' includes b720/{inc}/, {where} "
                                f"(runtime/{f}/CMakeLists.txt lets it see: {', '.join(sorted(sees[f])) or 'only the tables'})")
    doc = repo / "docs" / "architecture.md"
    if doc.exists():
        listed = re.findall(r"^\|\s*\d+\s*\|\s*`([a-z_]+)`", doc.read_text(), re.M)
        if listed != order:
            problems.append(f"docs/architecture.md: its floor table lists {listed}, the build {order}")
    else:
        problems.append("docs/architecture.md: missing")
    return problems


def main():
    repo = sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2]
    problems = check(repo)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} layering problem(s)", file=sys.stderr)
        return 1
    print("floors: every include looks down, no cycle")
    return 0


if __name__ == "__main__":
    sys.exit(main())
