"""python3 -m b720gen [--write | --check | --list-outputs] [--root DIR] [--werror]

--write   validate tables/, then rewrite the generated files that changed.
--check   validate and compare with what is committed; print a unified diff and exit 1 on any difference.
Errors are printed gcc-style and nothing is written when any file has an error.
"""
import argparse
import difflib
import os
import sys

from . import emit, schema


def main(argv=None):
    ap = argparse.ArgumentParser(prog="b720gen", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true", help="regenerate generated/ and docs/data-sheet.md")
    mode.add_argument("--check", action="store_true", help="fail with a diff when generated/ is stale or hand-edited")
    mode.add_argument("--validate", action="store_true", help="only validate tables/")
    ap.add_argument("--root", default=None, help="repository root (default: the parent of codegen/)")
    ap.add_argument("--werror", action="store_true", help="accepted for CI symmetry: the generator has no warnings, only errors")
    args = ap.parse_args(argv)
    root = os.path.abspath(args.root or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    tables = os.path.join(root, "tables")
    if not os.path.isdir(tables):
        print(f"b720gen: error: no tables/ directory under {root}", file=sys.stderr)
        return 1
    ds, errors = schema.load(tables)
    if errors:
        print(errors.render(), file=sys.stderr)
        n = len(errors)
        print(f"b720gen: {n} error{'s' if n != 1 else ''}; nothing was written", file=sys.stderr)
        return 1
    if args.validate:
        return 0
    files = emit.render_all(ds, root)
    if args.check:
        changed, stale = emit.diff(root, files)
        for p in changed:
            full = os.path.join(root, p)
            old = open(full, encoding="utf-8").read().splitlines(True) if os.path.exists(full) else []
            sys.stdout.writelines(difflib.unified_diff(old, files[p].splitlines(True), f"a/{p}", f"b/{p}"))
        for p in stale:
            print(f"stale file nobody generates: {p}")
        if changed or stale:
            print(f"b720gen: generated files differ from tables/ ({len(changed)} changed, {len(stale)} stale).\n"
                  "Regenerate with: python3 -m b720gen --write   (run from codegen/), then commit tables/ and generated/ together.",
                  file=sys.stderr)
            return 1
        return 0
    changed, stale = emit.write(root, files)
    for p in changed:
        print(f"b720gen: wrote {p}")
    for p in stale:
        print(f"b720gen: removed {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
