#!/usr/bin/python3
"""Pictures of `b720 validate` (docs/validation.md): the model against the published evidence.

    /usr/bin/python3 tools/plot_validation.py [--b720 build/b720] [--out-dir docs] [--dpi 100]

Writes two PNGs into --out-dir:
  validation_ground_effect.png: the ground-effect factor K against main-gear height, b720's curve
    (`b720 coeff ground_effect_factor h_gear=H` at every foot) against the 747-100 points of
    Hanke & Nordwall (1970) and the bands at 10, 20 and 30 ft, both read from
    tables/validation/evidence.yaml (the points from the band's source text);
  validation_rows.png: every row of `b720 validate` (its --write table, in evidence.yaml's order),
    b720's value as a position in its band: 0 at the band's low end, 1 at its high end; a one-sided
    band is scaled by its bound (>= lo: 0 at lo, 1 at 2 lo; <= hi: 0 at 0, 1 at hi). Green: inside
    the band, red: outside; a value beyond the axis is drawn at its edge as an arrow.

Every number drawn is printed by the binary or read from the evidence file; none is typed here.
The gear-drop rows appear in the rows chart only: the drop's scenario is built inside
runtime/validation and not given to `b720 run`, so there is no trajectory to draw.

Errors (no binary, a failed command, output that does not parse) are all reported before the exit
with status 1. Uses Debian's python3-matplotlib and python3-yaml (plotting aids: building and
testing the simulation do not need them).
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # tools/plot_common.py beside
from plot_common import TABLES, Errors, finish, save  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
EVIDENCE = TABLES / "validation" / "evidence.yaml"
K_ID = "ground_effect_factor"              # the coefficient `b720 coeff` evaluates
K_BAND_PREFIX = "ground_effect_factor_"    # the evidence bands of K at a gear height
# "K = 1, .94, .84, .58, .33, .14, 0 at 0/5/10/20/30/40/>=60 ft" in the bands' source text.
K_POINTS = re.compile(r"K = ((?:[-\d.]+, )+[-\d.]+) at ((?:>=)?[\d.]+(?:/(?:>=)?[\d.]+)+) ft")
PASS, FAIL, BAND = "tab:green", "tab:red", "0.85"


def default_binary():
    return os.environ.get("B720") or os.environ.get("B720_BIN") or str(REPO / "build" / "b720")


def run_b720(binary, args, errors, cwd=None):
    """stdout of `b720 ARGS`, or None with the error recorded."""
    try:
        r = subprocess.run([binary, *args], capture_output=True, text=True, timeout=600, cwd=cwd)
    except OSError as e:
        errors.add(binary, f"cannot run the binary: {e.strerror}")
        return None
    if r.returncode != 0:
        errors.add(binary, f"`b720 {' '.join(args)}` exited {r.returncode}: {r.stderr.strip()}")
        return None
    return r.stdout


def read_bands(errors):
    """The evidence file's bands, in its order."""
    import yaml  # Debian python3-yaml
    try:
        entries = yaml.safe_load(EVIDENCE.read_text(encoding="utf-8"))["entries"]
    except (OSError, yaml.YAMLError, KeyError, TypeError) as e:
        errors.add(str(EVIDENCE), f"cannot read the evidence: {e}")
        return []
    return [e for e in entries if e.get("kind") == "band"]


def validate_rows(binary, errors):
    """[(band id, value cell, band cell, passed, condition cell)] of `b720 validate --write`."""
    with tempfile.TemporaryDirectory() as d:
        md_path = Path(d) / "validation.md"
        if run_b720(binary, ["validate", "--write", str(md_path)], errors) is None:
            return []
        md = md_path.read_text(encoding="utf-8")
    table = [line for line in md.splitlines() if re.match(r"^\| \d+ \|", line)]
    ids = re.findall(r"^\d+\. `([a-z0-9_]+)`:", md, re.M)
    if not table or len(table) != len(ids):
        errors.add(binary, f"validate --write: {len(table)} table rows for {len(ids)} notes; cannot pair them")
        return []
    out = []
    for line, bid in zip(table, ids):
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]]
        out.append((bid, cells[3], cells[4], cells[5] == "pass", cells[2]))
    return out


def number(cell):
    """The leading number of a cell ("10757 lbf"), NaN when there is none ("no stall in the data")."""
    m = re.match(r"^-?\d+(?:\.\d+)?(?:e[-+]?\d+)?", cell)
    return float(m.group(0)) if m else math.nan


def k_curve(binary, heights, errors):
    ks = []
    for h in heights:
        out = run_b720(binary, ["coeff", K_ID, f"h_gear={h}"], errors)
        m = re.match(rf"^{K_ID} = (\S+) \[1\]", out or "")
        if not m:
            if out is not None:
                errors.add(binary, f"`b720 coeff {K_ID} h_gear={h}` printed {out.strip()!r}, not '{K_ID} = K [1]'")
            return []
        ks.append(float(m.group(1)))
    return ks


def k_points(bands, errors):
    """(heights ft, K) of the 747-100 curve quoted in the K bands' source text."""
    for b in bands:
        m = K_POINTS.search(str(b.get("source", {}).get("text", ""))) if b["id"].startswith(K_BAND_PREFIX) else None
        if m:
            ks = [float(v) for v in m.group(1).split(", ")]
            hs = [float(v.removeprefix(">=")) for v in m.group(2).split("/")]
            if len(ks) == len(hs):
                return hs, ks
    errors.add(str(EVIDENCE), f"no {K_BAND_PREFIX}* band quotes the curve as 'K = k1, k2, ... at h1/h2/... ft'")
    return [], []


def draw_ground_effect(plt, bands, rows, heights, ks, points):
    fig, ax = plt.subplots(figsize=(8, 5.5))
    ax.plot(heights, ks, color="tab:blue", lw=2, label=f"b720 ({K_ID}, b720 coeff)")
    ax.plot(points[0], points[1], "o--", color="black", lw=1, ms=6,
            label="747-100, Hanke & Nordwall 1970 (unscaled for span)")
    values = {bid: (number(v), passed) for bid, v, _b, passed, _c in rows}
    first = True
    for b in bands:
        h = b.get("condition", {}).get("h_gear_ft")
        if not b["id"].startswith(K_BAND_PREFIX) or h is None:
            continue
        ax.errorbar([h], [(b["lo"] + b["hi"]) / 2], yerr=[[(b["hi"] - b["lo"]) / 2]], fmt="none", ecolor="tab:orange",
                    elinewidth=6, alpha=0.5, capsize=8, label="published band (evidence.yaml)" if first else None)
        v, passed = values.get(b["id"], (math.nan, False))
        if math.isfinite(v):
            ax.plot([h], [v], "D", color=PASS if passed else FAIL, ms=7,
                    label="b720 validate row (red: outside the band)" if first else None)
            ax.annotate(f"{v:.3g} vs {b['lo']:g}..{b['hi']:g}", (h, v), textcoords="offset points", xytext=(8, -4),
                        fontsize=8, color=PASS if passed else FAIL)
        first = False
    ax.set_xlim(heights[0], heights[-1])
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8, loc="upper right")
    finish(ax, "Ground-effect factor K against main-gear height: b720 against the 747-100 evidence",
           "main-gear height above the runway [ft]", "K (1 on the runway, 0 out of ground effect)")
    fig.tight_layout()
    return fig


def position(v, lo, hi):
    """v's place in its band (0 low end, 1 high end); a one-sided band scaled by its bound."""
    if lo is not None and hi is not None:
        return (v - lo) / (hi - lo)
    if lo is not None:
        return (v - lo) / abs(lo)
    return 1 + (v - hi) / abs(hi)


def row_labels(bands, rows):
    """'n. quantity', with the condition's distinguishing parts where two rows share a quantity."""
    conds = {bid: c for bid, _v, _b, _p, c in rows}
    out = []
    for n, b in enumerate(bands, 1):
        twins = [o for o in bands if o["quantity"] == b["quantity"] and o["id"] != b["id"]]
        label = f"{n}. {b['quantity']}"
        if twins:
            mine = conds.get(b["id"], "").split(", ")
            theirs = {p for o in twins for p in conds.get(o["id"], "").split(", ")}
            label += " (" + ", ".join(p for p in mine if p not in theirs) + ")"
        out.append(label)
    return out


def draw_rows(plt, bands, rows, x_lo, x_hi):
    cells = {bid: (v, bc, passed) for bid, v, bc, passed, _c in rows}
    fig, ax = plt.subplots(figsize=(13, 9))
    labels = row_labels(bands, rows)
    inside = 0
    for y, b in enumerate(bands):
        lo, hi = b.get("lo"), b.get("hi")
        left = 0 if lo is not None else x_lo
        right = 1 if hi is not None else x_hi
        ax.barh(y, right - left, left=left, height=0.6, color=BAND, zorder=1)
        shown, band_text, passed = cells.get(b["id"], ("(no row)", "", False))
        inside += passed
        colour = PASS if passed else FAIL
        v = number(shown)
        if math.isfinite(v):
            p = position(v, lo, hi)
            if p < x_lo:
                ax.plot([x_lo], [y], "<", color=colour, ms=10, zorder=3)
            elif p > x_hi:
                ax.plot([x_hi], [y], ">", color=colour, ms=10, zorder=3)
            else:
                ax.plot([p], [y], "o", color=colour, ms=9, zorder=3)
        else:
            ax.text(0.5, y, shown, ha="center", va="center", fontsize=8, color=colour, zorder=3)
        ax.text(1.01, y, f"{shown}   band {band_text}", transform=ax.get_yaxis_transform(), va="center", fontsize=8,
                color=colour)
    ax.axvline(0, color="0.4", lw=1, zorder=2)
    ax.axvline(1, color="0.4", lw=1, zorder=2)
    ax.set_yticks(range(len(bands)))
    ax.set_yticklabels(labels, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(x_lo, x_hi)
    finish(ax, f"b720 validate: each row's value as a position in its published band ({inside} of {len(bands)} inside; "
               "green pass, red fail, grey the band)",
           "position in the band: 0 low end, 1 high end (one-sided: >= lo 0 at lo, 1 at 2 lo; <= hi 1 at hi, 0 at 0)")
    ax.grid(True, axis="y", alpha=0)
    fig.tight_layout()
    return fig


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--b720", default=default_binary(), help="the binary (default: $B720, $B720_BIN, else build/b720)")
    ap.add_argument("--out-dir", default=str(REPO / "docs"), help="where the two PNGs go (default: docs/)")
    ap.add_argument("--dpi", type=float, default=100, help="resolution of the PNGs (default 100)")
    ap.add_argument("--max-height-ft", type=float, default=80, help="the K panel's last gear height (default 80 ft)")
    ap.add_argument("--rows-range", type=float, nargs=2, default=(-3, 4), metavar=("LO", "HI"),
                    help="the rows chart's x range in band positions (default -3 4)")
    a = ap.parse_args(argv)
    errors = Errors(1)
    if not os.access(a.b720, os.X_OK):
        errors.add(a.b720, "no executable b720 there (build it, or give --b720 or $B720)")
    if not os.path.isdir(a.out_dir):
        errors.add(a.out_dir, "--out-dir is not a directory")
    if not a.max_height_ft > 0:
        errors.add("plot_validation.py", f"--max-height-ft must be positive (got {a.max_height_ft:g})")
    if not (a.rows_range[0] < 0 and a.rows_range[1] > 1):
        errors.add("plot_validation.py", "--rows-range must contain the band, 0 .. 1")
    errors.exit_if_any()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_validation.py: error: needs matplotlib: apt-get install python3-matplotlib")

    bands = read_bands(errors)
    rows = validate_rows(a.b720, errors)
    heights = list(range(int(math.ceil(a.max_height_ft)) + 1))
    ks = k_curve(a.b720, heights, errors)
    points = k_points(bands, errors)
    if bands and rows and [r[0] for r in rows] != [b["id"] for b in bands]:
        errors.add(a.b720, "validate's rows are not evidence.yaml's bands in order (is the binary older than the tables?)")
    errors.exit_if_any()

    ge = Path(a.out_dir) / "validation_ground_effect.png"
    save(draw_ground_effect(plt, bands, rows, heights, ks, points), ge, a.dpi, 1)
    print(f"wrote {ge}")
    rp = Path(a.out_dir) / "validation_rows.png"
    save(draw_rows(plt, bands, rows, *a.rows_range), rp, a.dpi, 1)
    print(f"wrote {rp}")


if __name__ == "__main__":
    main()
