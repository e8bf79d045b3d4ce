"""Writes a copy of tables/ with one more lift term and generates it, for the build-up edit test.

    add_lift_term.py SOURCE_ROOT EDIT_ROOT

EDIT_ROOT gets tables/ (lift.yaml with a constant `buildup_edit_increment` of 0.05 appended to
its entries and `[buildup_edit_increment]` added to lift_coefficient's terms after
`[dcl_ground_effect]`: exactly what a user adding a Boeing increment writes), codegen's output in
EDIT_ROOT/generated, and nothing else. The C++ under runtime/ is not touched: tests/CMakeLists.txt
compiles runtime/aero/src/coefficients.cc against EDIT_ROOT/generated/include.

The edit is made on lift.yaml's structure (yaml.safe_load, change, yaml.safe_dump), not on its
text, so it works however lift.yaml is formatted (tests/tables/test_add_lift_term.py round-trips
it first). The term goes in after the ground-effect term rather than last: the last summand of
the generated sum carries the `;`, so a term appended at the end would rewrite that line too.

changed_code() is what the edit must change in generated/, for test_buildup_edit.py and
test_add_lift_term.py.
"""
import difflib
import os
import shutil
import subprocess
import sys

import yaml

BUILDUP = "lift_coefficient"
AFTER = ["dcl_ground_effect"]  # the term the new one follows
INCREMENT = {
    "id": "buildup_edit_increment",
    "kind": "constant",
    "doc": "A lift increment added by the build-up edit test (tests/tables/add_lift_term.py).",
    "source": {"document": "b720b-model-report", "table": 4},
    "provenance": "estimated",
    "basis": "A round number, large enough to move the trim by about half a degree of alpha.",
    "reference": "tests/tables/test_buildup_edit.py",
    "value": 0.05,
    "unit": "1",
}

# What the edit changes under generated/: the new summand in lift.h, the constant in
# lift_constants.h, their registry rows and check points, and the manifest.
CHANGED = ["MANIFEST.txt", "include/b720/tables/aero/lift.h", "include/b720/tables/aero/lift_constants.h", "src/aero/lift_registry.cc",
           "src/registry.cc", "tests/aero/lift_check_points_test.cc"]
# The code lines (not comments) the two headers gain; they lose none.
CODE = {"include/b720/tables/aero/lift.h": ["+         + kBuildupEditIncrement"],
        "include/b720/tables/aero/lift_constants.h": ["+inline constexpr double kBuildupEditIncrement = 0.05;"]}


def _factors(term):
    """A term's factors, whether written [f, ...] or {factors: [f, ...]} (None when conditional)."""
    if isinstance(term, list):
        return term
    if isinstance(term, dict) and set(term) == {"factors"}:
        return term["factors"]
    return None


def edit(doc):
    """Adds the term and the constant to lift.yaml's loaded document, in place."""
    entries = doc["entries"]
    bu = [e for e in entries if isinstance(e, dict) and e.get("id") == BUILDUP and e.get("kind") == "buildup"]
    if len(bu) != 1:
        raise SystemExit(f"add_lift_term.py: tables/aero/lift.yaml has {len(bu)} build-ups '{BUILDUP}', not one")
    terms = bu[0]["terms"]
    at = [k for k, t in enumerate(terms) if _factors(t) == AFTER]
    if len(at) != 1:
        raise SystemExit(f"add_lift_term.py: '{BUILDUP}' has {len(at)} unconditional terms {AFTER}, not one")
    terms.insert(at[0] + 1, [INCREMENT["id"]])
    entries.append(dict(INCREMENT))


def main(src, dst):
    tmp = dst + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    shutil.copytree(os.path.join(src, "tables"), os.path.join(tmp, "tables"))
    lift = os.path.join(tmp, "tables", "aero", "lift.yaml")
    with open(lift, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    edit(doc)
    with open(lift, "w", encoding="utf-8") as f:
        yaml.safe_dump(doc, f, sort_keys=False, allow_unicode=True)
    r = subprocess.run([sys.executable, "-B", "-m", "b720gen", "--write", "--root", tmp], cwd=os.path.join(src, "codegen"),
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stdout + r.stderr)
        return 1
    shutil.rmtree(dst, ignore_errors=True)
    os.replace(tmp, dst)
    return 0


def _generated(root):
    out = {}
    base = os.path.join(root, "generated")
    for d, _dirs, files in os.walk(base):
        for fn in files:
            p = os.path.join(d, fn)
            with open(p, encoding="utf-8") as f:
                out[os.path.relpath(p, base)] = f.read()
    return out


def changed_code(old_root, new_root):
    """(the files under generated/ that differ, {header: its added and removed code lines}) between two roots."""
    old, new = _generated(old_root), _generated(new_root)
    changed = sorted(p for p in set(old) | set(new) if old.get(p) != new.get(p))
    code = {}
    for p in CODE:
        diff = [l for l in difflib.unified_diff(old.get(p, "").splitlines(), new.get(p, "").splitlines(), lineterm="", n=0)
                if l[:1] in "+-" and not l.startswith(("+++", "---"))]
        code[p] = sorted(l for l in diff if l[1:].strip() and not l[1:].lstrip().startswith("//"))
    return changed, code


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
