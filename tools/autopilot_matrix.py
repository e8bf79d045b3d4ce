#!/usr/bin/python3
"""The touchdown figures of an autopilot matrix as a Markdown table.

    /usr/bin/python3 tools/autopilot_matrix.py DIR [--cases cases.yaml] [--speed auto|keas|airspeed]
                                               [--write-into docs/autopilot.md | --check docs/autopilot.md]

DIR holds one run summary per case (`b720 run case.yaml --summary DIR/case.json`); the file stem
is the case name. The optional case list (YAML or JSON) gives the order of the rows and what each
case is; without it the rows are sorted by name. Its items are a case name, or a mapping
    {name: crosswind_15_left, description: "crosswind 15 kt from 270", expect: landed}
(`description` and `expect` optional; `expect` is the outcome the case should have, and a row
whose outcome differs is marked). Cases in DIR that the list does not name follow, by name.

The table has the case, its conditions (the description, else the summary's `conditions`), the
outcome (else the summary's status, in parentheses), the touchdown figures (distance past the
threshold, lateral offset + right, sink rate, pitch, bank, crab, KEAS when the criteria judge
it or else airspeed, or as --speed says) and the criteria that failed (`touchdown.criteria`); a case without a touchdown has an em dash there.

Without --write-into or --check the table goes to stdout. --write-into replaces what lies between
the lines `<!-- matrix:begin -->` and `<!-- matrix:end -->` of the file, atomically, and only if
it changed; --check exits 1 with a diff when the file's table differs from the one made now.
Errors (unreadable or malformed summaries and case lists, missing markers) are all reported,
each as file:line:column where there is one, before the exit with status 1.
"""
import argparse
import difflib
import json
import math
import os
import sys
import tempfile
from pathlib import Path

BEGIN, END = "<!-- matrix:begin -->", "<!-- matrix:end -->"
DASH = "—"
CASE_KEYS = ("name", "description", "expect")
OUTCOMES = ("landed", "landed_outside_criteria", "no_touchdown", "crashed", "left_model", "diverged", "interrupted")

# Touchdown columns: (summary key, header, decimals).
FIGURES = [("distance_past_threshold_ft", "past threshold [ft]", 0), ("lateral_offset_ft", "lateral [ft, + right]", 1),
           ("sink_rate_fps", "sink [ft/s]", 2), ("pitch_deg", "pitch [deg]", 1), ("bank_deg", "bank [deg]", 1),
           ("crab_deg", "crab [deg]", 1)]
# --speed auto: KEAS when a summary's criteria judge ve_kt (tables/ground/landing.yaml does), else airspeed.
SPEEDS = {"airspeed": ("airspeed_kt", "airspeed [kt]"), "keas": ("ve_kt", "KEAS [kt]")}
UNIT_SUFFIXES = {"_ft": "ft", "_fps": "ft/s", "_deg": "deg", "_kt": "kt", "_s": "s", "_lbf": "lbf"}


class Errors:
    def __init__(self):
        self.lines = []

    def add(self, where, message):
        self.lines.append(f"{where}: error: {message}")

    def exit_if_any(self):
        if self.lines:
            print("\n".join(self.lines), file=sys.stderr)
            sys.exit(1)


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def number(v, decimals):
    text = f"{v:.{decimals}f}"
    return text[1:] if text.startswith("-") and float(text) == 0.0 else text   # no "-0.0"


def cell(text):
    """Text safe inside a Markdown table cell."""
    return " ".join(str(text).split()).replace("|", "\\|")


def read_summaries(folder, errors):
    d = Path(folder)
    if not d.is_dir():
        errors.add(folder, "not a directory of run summaries")
        return {}
    out, paths = {}, sorted(d.glob("*.json"))
    for p in paths:     # sorted: the same order on every machine
        try:
            s = json.loads(p.read_text(encoding="utf-8"))
        except OSError as e:
            errors.add(p, f"cannot read: {e.strerror}")
            continue
        except UnicodeDecodeError as e:
            errors.add(p, f"not UTF-8: {e}")
            continue
        except json.JSONDecodeError as e:
            errors.add(f"{p}:{e.lineno}:{e.colno}", f"not valid JSON: {e.msg}")
            continue
        if not isinstance(s, dict):
            errors.add(p, "not a JSON object (is this a `b720 run ... --summary` file?)")
            continue
        out[p.stem] = s
    if not paths:
        errors.add(folder, "no *.json run summaries in this directory")
    return out


def read_cases(path, errors):
    """The case list: [(name, description or None, expected outcome or None)], in its order."""
    import yaml

    def where(node):
        return f"{path}:{node.start_mark.line + 1}:{node.start_mark.column + 1}"

    try:
        root = yaml.compose(Path(path).read_text(encoding="utf-8"))
    except OSError as e:
        errors.add(path, f"cannot read the case list: {e.strerror}")
        return []
    except UnicodeDecodeError as e:
        errors.add(path, f"case list is not UTF-8: {e}")
        return []
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        loc = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark else str(path)
        errors.add(loc, f"case list is not valid YAML/JSON: {getattr(e, 'problem', None) or e}")
        return []
    if root is None or not isinstance(root, yaml.SequenceNode):
        errors.add(where(root) if root is not None else path, "the case list must be a list of case names or mappings")
        return []
    cases, seen = [], {}
    for item in root.value:
        if isinstance(item, yaml.ScalarNode):
            fields = {"name": item}
        elif isinstance(item, yaml.MappingNode):
            fields = {}
            for k, v in item.value:
                key = k.value if isinstance(k, yaml.ScalarNode) else None
                if key not in CASE_KEYS:
                    errors.add(where(k), f"unknown key '{key}' in a case (known: {', '.join(CASE_KEYS)})")
                elif key in fields:
                    errors.add(where(k), f"'{key}' given twice (first at {where(fields[key])})")
                elif not isinstance(v, yaml.ScalarNode) or v.value == "":
                    errors.add(where(v), f"'{key}' must be a non-empty string")
                else:
                    fields[key] = v
            if "name" not in fields:
                errors.add(where(item), "a case needs a 'name'")
                continue
        else:
            errors.add(where(item), "a case is a name or a mapping with 'name'")
            continue
        name = fields["name"].value
        if name in seen:
            errors.add(where(fields["name"]), f"case '{name}' listed twice (first at {seen[name]})")
            continue
        seen[name] = where(fields["name"])
        expect = fields["expect"].value if "expect" in fields else None
        if expect is not None and expect not in OUTCOMES:
            errors.add(where(fields["expect"]), f"unknown outcome '{expect}' (one of: {', '.join(OUTCOMES)})")
        cases.append((name, fields["description"].value if "description" in fields else None, expect))
    return cases


def criterion_text(name, c):
    """'lateral offset 147.7 > 27 ft': the failed criterion, its value and the bound it broke."""
    unit = c.get("unit") if isinstance(c.get("unit"), str) else ""
    label = name
    for suffix, u in UNIT_SUFFIXES.items():
        if name.endswith(suffix):
            label, unit = name[: -len(suffix)], unit or u
            break
    label = label.replace("_", " ")
    v, lo, hi = c.get("value"), c.get("min"), c.get("max")
    unit = f" {unit}" if unit and unit != "1" else ""
    if finite(v) and finite(hi) and v > hi:
        return f"{label} {v:.4g} > {hi:g}{unit}"
    if finite(v) and finite(lo) and v < lo:
        return f"{label} {v:.4g} < {lo:g}{unit}"
    return label


def row(name, description, expect, s, speed):
    speed_key = SPEEDS[speed][0]
    if s is None:
        return [name, description or "", "(no summary)"] + [DASH] * (len(FIGURES) + 2)
    conditions = description or (s.get("conditions") if isinstance(s.get("conditions"), str) else "")
    outcome = s.get("outcome")
    if isinstance(outcome, str) and outcome:
        shown = outcome
    else:
        status = s.get("status")
        shown = f"({status})" if isinstance(status, str) and status else DASH
    if expect is not None and outcome != expect:
        shown = f"**{shown}** (expected {expect})"
    td = s.get("touchdown") if isinstance(s.get("touchdown"), dict) else None
    if td is None:
        return [name, conditions, shown] + [DASH] * (len(FIGURES) + 2)
    figures = [number(td[k], dec) if finite(td.get(k)) else DASH for k, _, dec in FIGURES]
    figures.append(number(td[speed_key], 1) if finite(td.get(speed_key)) else DASH)
    crit = td.get("criteria")
    if not isinstance(crit, dict):
        failed = "not judged"
    else:
        # The summary's own order of criteria (JSON object order: deterministic).
        bad = [criterion_text(k, c) for k, c in crit.items() if isinstance(c, dict) and c.get("pass") is False]
        failed = "; ".join(bad) if bad else "none"
    return [name, conditions, shown] + figures + [failed]


def table(summaries, cases, speed):
    listed = [c[0] for c in cases]
    order = list(cases) + [(n, None, None) for n in sorted(summaries) if n not in listed]
    header = ["case", "conditions", "outcome"] + [h for _, h, _ in FIGURES] + [SPEEDS[speed][1], "failed criteria"]
    rows = [row(n, d, e, summaries.get(n), speed) for n, d, e in order]
    if not any(r[1] for r in rows):        # no conditions anywhere: no column for them
        header.pop(1)
        rows = [r[:1] + r[2:] for r in rows]
    n_text = 2 if header[1] != "conditions" else 3
    align = ["---"] * n_text + ["---:"] * (len(FIGURES) + 1) + ["---"]
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(align) + "|"]
    lines += ["| " + " | ".join(cell(x) for x in r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def block(tab):
    return (f"{BEGIN}\n<!-- Generated by tools/autopilot_matrix.py from the matrix's run summaries; "
            f"rerun it, do not edit. -->\n\n{tab}\n{END}")


def splice(path, text, tab, errors):
    """The file's text with the table between the markers, or None (errors recorded)."""
    lines = text.split("\n")
    begins = [i for i, l in enumerate(lines) if l.strip() == BEGIN]
    ends = [i for i, l in enumerate(lines) if l.strip() == END]
    if len(begins) != 1 or len(ends) != 1 or ends[0] < begins[0]:
        for i in begins[1:] + ends[1:]:
            errors.add(f"{path}:{i + 1}:1", "a second matrix marker")
        if not begins:
            errors.add(path, f"no '{BEGIN}' line")
        if not ends:
            errors.add(path, f"no '{END}' line")
        if len(begins) == 1 and len(ends) == 1:
            errors.add(f"{path}:{ends[0] + 1}:1", f"'{END}' comes before '{BEGIN}' (line {begins[0] + 1})")
        return None
    b, e = begins[0], ends[0]
    return "\n".join(lines[:b] + block(tab).split("\n") + lines[e + 1:])


def write_atomically(path, text):
    """Write beside the file and rename over it (through a symlink to its target), keeping its mode."""
    target = Path(os.path.realpath(path))
    mode = target.stat().st_mode & 0o7777
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException:
        os.unlink(tmp)
        raise
    dfd = os.open(target.parent, os.O_RDONLY)
    try:
        os.fsync(dfd)
    finally:
        os.close(dfd)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summaries", help="directory of run summaries, one <case>.json per case")
    ap.add_argument("--cases", help="YAML or JSON list of the cases: order, description, expected outcome")
    ap.add_argument("--speed", choices=["auto"] + sorted(SPEEDS), default="auto",
                    help="touchdown speed column: KEAS or airspeed [kt]; auto (default): KEAS when the criteria "
                         "judge it, else airspeed")
    out = ap.add_mutually_exclusive_group()
    out.add_argument("--write-into", metavar="MD", help="replace the table between the matrix markers of this file")
    out.add_argument("--check", metavar="MD", help="exit 1, with a diff, when this file's table is not the one made now")
    a = ap.parse_args(argv)
    errors = Errors()
    summaries = read_summaries(a.summaries, errors)
    cases = read_cases(a.cases, errors) if a.cases else []
    errors.exit_if_any()
    for name, _, _ in cases:
        if name not in summaries:
            print(f"{a.summaries}: warning: no summary for case '{name}' ({name}.json)", file=sys.stderr)
    speed = a.speed
    if speed == "auto":
        judged = [s["touchdown"].get("criteria") for s in summaries.values() if isinstance(s.get("touchdown"), dict)]
        speed = "keas" if any(isinstance(c, dict) and "ve_kt" in c for c in judged) else "airspeed"
    tab = table(summaries, cases, speed)
    md = a.write_into or a.check
    if not md:
        sys.stdout.write(tab)
        return 0
    try:
        old = Path(md).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        errors.add(md, f"cannot read: {getattr(e, 'strerror', None) or e}")
        errors.exit_if_any()
    new = splice(md, old, tab, errors)
    errors.exit_if_any()
    if a.check:
        if new == old:
            return 0
        sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), new.splitlines(True), md, md + " (now)"))
        print(f"{md}: error: the matrix table is stale; rerun with --write-into {md}", file=sys.stderr)
        return 1
    if new != old:
        try:
            write_atomically(md, new)
        except OSError as e:
            sys.exit(f"{md}: error: cannot write: {e.strerror}")
        print(f"wrote the matrix table ({len(summaries)} summaries) into {md}", file=sys.stderr)
    else:
        print(f"{md}: the matrix table is up to date", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
