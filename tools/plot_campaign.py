#!/usr/bin/python3
"""Plot a b720 campaign's touchdowns the way a landing-systems engineer reads them.

    /usr/bin/python3 tools/plot_campaign.py DIR -o campaign.png [--title T] [--dpi 100]

DIR is the folder of `b720 campaign CAMPAIGN.yaml -o DIR`: runs.csv (a row per run flown) and
summary.json are read; the base scenario beside them (the `scenario:` that DIR/campaign.yaml
names, else DIR/scenario.yaml) gives the runway when present (environment.runway; otherwise
the default 10,000 x 150 ft one).

Panels:
  touchdown footprint on the runway, to scale along it and with the lateral axis stretched (the
    factor is on the axis label): the runway outline, threshold and centreline, the touchdown
    box of the summary's criteria (distance_past_threshold_ft, lateral_offset_ft), each
    touchdown coloured by its outcome, and the 2-sigma ellipse of (distance, lateral) from the
    touchdowns' sample covariance (Mahalanobis distance 2 about their mean: a bivariate normal
    puts 86.5 % inside it; the legend gives the fraction of touchdowns inside). A touchdown
    beyond the plot's bounds (max(2,000 ft, a fifth of the runway) before the threshold, a fifth of
    the runway beyond its end, a runway width either side) is drawn at the edge, pointing outwards;
  histograms of the distance past the threshold, the lateral offset and the sink rate, stacked by
    outcome, with the criterion's limits, the mean and the mean +- 2 sd (and the structural sink
    limit of tables/ground/landing.yaml, beyond which a contact is a crash);
  outcome counts; the criteria's fractions outside with their Wilson 95 % intervals and the
    normal-tail estimates of summary.json.
The title gives the campaign, the runs done of the runs asked (and that the campaign was
interrupted, when it was) and the landed fraction. Runs without a touchdown (empty fields in
runs.csv) are counted in the outcomes only.

A missing DIR file, a malformed one (not CSV or JSON, a missing column or key, a value that is
not a number, an unknown outcome) or an output that cannot be written is reported naming its
file, with exit status 2 and nothing written; every error is reported before the exit. The PNG
is written beside its target and renamed over it. Uses Debian's python3-matplotlib (a plotting
aid: building and testing the simulation do not need it).
"""
import argparse
import csv
import json
import math
import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # tools/plot_common.py beside
import plot_common  # noqa: E402
from plot_common import finish, finite, read_json_object, save  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
LANDING_YAML = ROOT / "tables" / "ground" / "landing.yaml"
ILS_YAML = ROOT / "tables" / "autopilot" / "ils.yaml"
EXIT_ERROR = 2      # b720's usage error: a missing or malformed input, an output that cannot be written

OUTCOMES = ["landed", "landed_outside_criteria", "no_touchdown", "crashed", "left_model", "diverged", "interrupted",
            "scenario_refused"]
OUTCOME_COLOURS = {"landed": "#2e7d32", "landed_outside_criteria": "#ef8f00", "no_touchdown": "#1e88e5",
                   "crashed": "#c62828", "left_model": "#8e24aa", "diverged": "#6d4c41", "interrupted": "#9e9e9e",
                   "scenario_refused": "#263238"}
# The defaults of a scenario's runway (tables/common/scenario_limits.yaml) and the touchdown box
# (tables/ground/landing.yaml), used when the scenario or the summary does not give them.
DEFAULT_RUNWAY = dict(zip(("length_ft", "width_ft"), plot_common.default_runway_ft()))
DEFAULT_BOX_FT = plot_common.default_touchdown_box_ft()   # along min, max; lateral min, max
REQUIRED_COLUMNS = ["run", "outcome", "distance_past_threshold_ft", "lateral_offset_ft", "sink_rate_fps"]
NUMERIC_COLUMNS = ["distance_past_threshold_ft", "lateral_offset_ft", "sink_rate_fps"]
HISTOGRAMS = [("distance_past_threshold_ft", "Distance past the threshold", "ft", 0),   # key, title, unit, decimals
              ("lateral_offset_ft", "Lateral offset, + right of the centreline", "ft", 1),
              ("sink_rate_fps", "Sink rate at touchdown", "ft/s", 2)]
# Markers as well as colours, so that the footprint reads without them.
OUTCOME_MARKERS = {"crashed": "X", "left_model": "s", "diverged": "D", "interrupted": "v"}
MAX_ERRORS_PER_FILE = 10
ELLIPSE_SIGMA = 2.0



class Errors(plot_common.Errors):
    """Every input error, printed together before exiting 2."""

    def __init__(self):
        super().__init__(EXIT_ERROR)

def count(x):
    return isinstance(x, int) and not isinstance(x, bool) and x >= 0


# --- statistics -------------------------------------------------------------------------------

def covariance_ellipse(x, y, k=ELLIPSE_SIGMA):
    """The k-sigma ellipse of the points (x, y): the curve at Mahalanobis distance k from their mean
    under their sample covariance S (n - 1). Returns (mean, semi_axes, angle, cov): mean (mx, my);
    semi_axes (major, minor) = k sqrt(eigenvalues of S); angle [rad] of the major axis from the x
    axis, in (-pi/2, pi/2]. None with fewer than 3 points or a singular S (points on a line)."""
    import numpy as np
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    m = np.isfinite(x) & np.isfinite(y)
    x, y = x[m], y[m]
    if len(x) < 3:
        return None
    cov = np.cov(np.vstack([x, y]), ddof=1)
    values, vectors = np.linalg.eigh(cov)            # ascending eigenvalues, orthonormal eigenvectors
    if not values[0] > 1e-12 * max(values[1], 1e-300):
        return None
    major = vectors[:, 1]
    angle = math.atan2(major[1], major[0])
    if angle <= -math.pi / 2:
        angle += math.pi
    elif angle > math.pi / 2:
        angle -= math.pi
    return ((float(x.mean()), float(y.mean())), (k * math.sqrt(values[1]), k * math.sqrt(values[0])), angle, cov)


def ellipse_points(mean, semi_axes, angle, n=361):
    """n points around the ellipse in data coordinates (closed: the last repeats the first). Drawn
    as a line in data coordinates it stays right however the axes stretch either direction."""
    import numpy as np
    t = np.linspace(0.0, 2.0 * math.pi, n)
    a, b = semi_axes
    ca, sa = math.cos(angle), math.sin(angle)
    u, v = a * np.cos(t), b * np.sin(t)
    return mean[0] + ca * u - sa * v, mean[1] + sa * u + ca * v


def fraction_inside(x, y, mean, cov, k=ELLIPSE_SIGMA):
    """The fraction of the finite points within Mahalanobis distance k of mean under cov."""
    import numpy as np
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    m = np.isfinite(x) & np.isfinite(y)
    if not m.any():
        return math.nan
    d = np.vstack([x[m] - mean[0], y[m] - mean[1]])
    r2 = np.einsum("ij,ij->j", d, np.linalg.solve(cov, d))
    return float(np.mean(r2 <= k * k))


def normal_fraction_inside(k=ELLIPSE_SIGMA):
    """P(Mahalanobis distance <= k) for a bivariate normal: 1 - exp(-k^2 / 2) (chi-square, 2 dof)."""
    return 1.0 - math.exp(-k * k / 2.0)


def wilson95(k, n):
    if n <= 0:
        return math.nan, math.nan
    z, p = 1.959963984540054, k / n
    centre, half = p + z * z / (2 * n), z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (centre - half) / (1 + z * z / n), (centre + half) / (1 + z * z / n)


# --- reading -----------------------------------------------------------------------------------

def read_runs(path, errors):
    """runs.csv as {column: list of str} plus float arrays of NUMERIC_COLUMNS (empty field NaN), or None."""
    import numpy as np
    try:
        f = open(path, newline="", encoding="utf-8")
    except OSError as e:
        errors.add(path, f"cannot read the campaign's runs: {e.strerror}")
        return None
    with f:
        try:
            reader = csv.reader(f)
            header = next(reader, None)
            rows = [(reader.line_num, r) for r in reader]
        except (UnicodeDecodeError, csv.Error) as e:
            errors.add(path, f"not a readable CSV: {e}")
            return None
    if not header:
        errors.add(path, "empty file: no header line (is this the runs.csv of `b720 campaign ... -o DIR`?)")
        return None
    missing = [c for c in REQUIRED_COLUMNS if c not in header]
    if missing:
        names = ", ".join(f"'{c}'" for c in missing)
        errors.add(path, f"missing column{'s' if len(missing) > 1 else ''} {names}")
        errors.note(path, "plot_campaign.py reads the runs.csv of `b720 campaign CAMPAIGN.yaml -o DIR`")
        return None
    index = {c: header.index(c) for c in header}
    cols = {c: [] for c in header}
    bad = 0

    def complain(where, message):
        nonlocal bad
        bad += 1
        if bad <= MAX_ERRORS_PER_FILE:
            errors.add(where, message)

    for line, r in rows:
        if len(r) != len(header):
            complain(f"{path}:{line}", f"{len(r)} fields, the header has {len(header)}")
            continue
        for c, j in index.items():
            cols[c].append(r[j])
        o = r[index["outcome"]]
        if o not in OUTCOMES:
            complain(f"{path}:{line}", f"unknown outcome '{o}' (one of: {', '.join(OUTCOMES)})")
        for c in NUMERIC_COLUMNS:
            s = r[index[c]]
            try:
                if s != "" and not math.isfinite(float(s)):
                    raise ValueError
            except ValueError:
                complain(f"{path}:{line}", f"column '{c}': '{s}' is not a number")
    if bad > MAX_ERRORS_PER_FILE:
        errors.note(path, f"{bad - MAX_ERRORS_PER_FILE} more errors in this file not shown")
    if bad:
        return None
    data = {c: np.asarray([float(s) if s != "" else math.nan for s in cols[c]], dtype=float) for c in NUMERIC_COLUMNS}
    data["outcome"] = cols["outcome"]
    data["n"] = len(cols["outcome"])
    return data


def read_summary(path, errors):
    s = read_json_object(path, errors, "the campaign's summary", "the summary.json of `b720 campaign ... -o DIR`")
    if s is None:
        return None
    ok = True
    for key in ("runs", "runs_done"):
        if not count(s.get(key)):
            errors.add(path, f"'{key}' is {'missing' if key not in s else 'not a count'}")
            ok = False
    if not isinstance(s.get("interrupted", False), bool):
        errors.add(path, "'interrupted' is not true or false")
        ok = False
    outcomes = s.get("outcomes")
    if not isinstance(outcomes, dict) or not all(count(v) for v in outcomes.values()):
        errors.add(path, "'outcomes' is " + ("missing" if outcomes is None else "not an object of counts"))
        ok = False
    if not isinstance(s.get("criteria", {}), dict):
        errors.add(path, "'criteria' is not an object")
        ok = False
    return s if ok else None


def read_yaml(path, errors, what):
    """A YAML mapping, or None: absent (a note), malformed (an error) or without PyYAML (a note)."""
    if not path.is_file():
        print(f"plot_campaign.py: note: no {what} ({path}): the default runway", file=sys.stderr)
        return None
    try:
        import yaml
    except ImportError:
        print("plot_campaign.py: note: no PyYAML (apt-get install python3-yaml): the default runway", file=sys.stderr)
        return None
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as e:
        errors.add(path, f"cannot read the {what}: {e.strerror}")
        return None
    except (UnicodeDecodeError, yaml.YAMLError) as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark is not None else str(path)
        errors.add(where, f"{what} is not valid YAML: {getattr(e, 'problem', None) or e}")
        return None
    if not isinstance(doc, dict):
        errors.add(path, f"{what} is not a YAML mapping")
        return None
    return doc


def read_runway(d, errors):
    """Runway length and width from the campaign's base scenario (environment.runway)."""
    rw = dict(DEFAULT_RUNWAY)
    campaign = read_yaml(d / "campaign.yaml", errors, "resolved campaign") if (d / "campaign.yaml").is_file() else None
    name = campaign.get("scenario") if campaign else None
    scenario_path = d / (name if isinstance(name, str) and name else "scenario.yaml")
    scenario = read_yaml(scenario_path, errors, "base scenario")
    env = scenario.get("environment") if scenario else None
    given = env.get("runway") if isinstance(env, dict) else None
    if isinstance(given, dict):
        for k in rw:
            v = given.get(k)
            if finite(v) and v > 0:
                rw[k] = float(v)
    return rw


def criteria_box(criteria):
    """The touchdown box (along min, max; lateral min, max) from the summary's criteria, else the default."""
    a0, a1, l0, l1 = DEFAULT_BOX_FT
    d = criteria.get("distance_past_threshold_ft") or {}
    lat = criteria.get("lateral_offset_ft") or {}
    a0 = float(d["min"]) if finite(d.get("min")) else a0
    a1 = float(d["max"]) if finite(d.get("max")) else a1
    if finite(lat.get("max")) and not finite(lat.get("min")):
        l0, l1 = -abs(float(lat["max"])), abs(float(lat["max"]))   # a limit on |lateral|
    else:
        l0 = float(lat["min"]) if finite(lat.get("min")) else l0
        l1 = float(lat["max"]) if finite(lat.get("max")) else l1
    return a0, a1, l0, l1


def table_value(path, key):
    """An entry's value from a tables/ YAML file, or None (a plotting aid: drawn without it)."""
    try:
        import yaml
        entries = {e["id"]: e for e in yaml.safe_load(path.read_text(encoding="utf-8"))["entries"]}
        return float(entries[key]["value"])
    except Exception as e:  # noqa: BLE001
        print(f"plot_campaign.py: note: no {key} ({path}: {e})", file=sys.stderr)
        return None


# --- drawing -----------------------------------------------------------------------------------

def pct(x):
    return f"{100.0 * x:.1f} %" if math.isfinite(x) else "—"


def limits_text(c, unit):
    lo, hi = c.get("min"), c.get("max")
    if finite(lo) and finite(hi):
        return f"±{hi:g} {unit}" if lo == -hi else f"{lo:g} – {hi:g} {unit}"
    if finite(hi):
        return f"≤ {hi:g} {unit}"
    if finite(lo):
        return f"≥ {lo:g} {unit}"
    return "—"


def present_outcomes(data, summary):
    seen = set(data["outcome"]) | {k for k, v in summary["outcomes"].items() if v}
    return [o for o in OUTCOMES if o in seen] + sorted(seen - set(OUTCOMES))


def title_text(summary, d, given):
    name = given or (f"b720 campaign {summary['campaign']}" if isinstance(summary.get("campaign"), str)
                     and summary["campaign"] else f"b720 campaign {d.name}")
    runs, done = summary["runs"], summary["runs_done"]
    landed = summary["outcomes"].get("landed", 0)
    frac = landed / done if done else math.nan
    lo, hi = wilson95(landed, done)
    parts = [f"{done:,} of {runs:,} runs done" + (" — INTERRUPTED" if summary.get("interrupted") else ""),
             f"landed {landed:,} ({pct(frac)}" + (f", Wilson 95 % {pct(lo)} – {pct(hi)})" if done else ")")]
    if finite(summary.get("seed")):
        parts.append(f"seed {summary['seed']}")
    return name + "\n" + ";  ".join(parts)


def draw(data, summary, runway, title, np, plt):
    from matplotlib.patches import Rectangle
    from matplotlib.ticker import MaxNLocator

    criteria = summary.get("criteria") or {}
    box = criteria_box(criteria)
    length, width = runway["length_ft"], runway["width_ft"]
    x, y = data["distance_past_threshold_ft"], data["lateral_offset_ft"]
    outcome = np.asarray(data["outcome"], dtype=object)
    td = np.isfinite(x) & np.isfinite(y)
    n_td = int(td.sum())
    shown_outcomes = present_outcomes(data, summary)
    colour = {o: OUTCOME_COLOURS.get(o, "k") for o in shown_outcomes}
    antenna_ft = table_value(ILS_YAML, "glideslope_antenna_past_threshold")
    sink_structural = table_value(LANDING_YAML, "touchdown_sink_structural")

    fig = plt.figure(figsize=(16, 13.5), layout="constrained")
    rows = fig.add_gridspec(3, 1, height_ratios=[1.25, 1.0, 0.95])
    ax_fp = fig.add_subplot(rows[0])
    g_hist, g_low = rows[1].subgridspec(1, 3), rows[2].subgridspec(1, 2, width_ratios=[1.0, 1.25])
    ax_h = [fig.add_subplot(g_hist[0, j]) for j in range(3)]
    ax_out, ax_tab = fig.add_subplot(g_low[0, 0]), fig.add_subplot(g_low[0, 1])
    fig.suptitle(title, fontsize=13)

    # --- footprint ---------------------------------------------------------------------------
    a0, a1, l0, l1 = box
    xs, ys = x[td], y[td]
    # The view holds the runway's first part, the box and the touchdowns, within bounds: from
    # max(2,000 ft, a fifth of the runway) before the threshold to a fifth of it beyond its end,
    # one runway width either side of the centreline.
    x_cap, half_cap = (-max(2000.0, 0.2 * length), 1.2 * length), width
    x0 = max(x_cap[0], min([-1000.0] + ([float(xs.min()) - 300.0] if n_td else [])))
    x1 = min(x_cap[1], max([a1 + 1000.0] + ([float(xs.max()) + 500.0] if n_td else [])))
    half = max(0.62 * width, 1.4 * max(abs(l0), abs(l1)), min(1.12 * float(np.abs(ys).max()), half_cap) if n_td else 0.0)
    ax_fp.add_patch(Rectangle((0.0, -width / 2), length, width, fc="0.88", ec="k", lw=1.2, zorder=0,
                              label=f"runway {length:,.0f} x {width:.0f} ft"))
    ax_fp.plot([0.0, length], [0.0, 0.0], color="w", lw=1.5, ls=(0, (10, 6)), zorder=1)
    ax_fp.plot([0.0, 0.0], [-width / 2, width / 2], color="k", lw=3.0, zorder=1)
    ax_fp.annotate("threshold", (0.0, width / 2), xytext=(3, 2), textcoords="offset points", ha="left",
                   va="bottom", fontsize=8)
    if length > x1:
        ax_fp.annotate(f"runway continues to {length:,.0f} ft →", (x1, -width / 2), xytext=(-4, 4),
                       textcoords="offset points", ha="right", va="bottom", fontsize=8, color="0.25")
    ax_fp.add_patch(Rectangle((a0, l0), a1 - a0, l1 - l0, fc="#4caf50", alpha=0.16, ec="#1b5e20", lw=1.6, zorder=1,
                              label=f"touchdown box {a0:,.0f} – {a1:,.0f} ft, {l0:+.0f} … {l1:+.0f} ft"))
    ax_fp.add_patch(Rectangle((a0, l0), a1 - a0, l1 - l0, fc="none", ec="#1b5e20", lw=1.6, zorder=5))
    if antenna_ft is not None:
        ax_fp.axvline(antenna_ft, color="0.35", lw=0.8, ls=":", zorder=1)
        ax_fp.annotate("glide-slope antenna", (antenna_ft, -half), xytext=(3, 3), textcoords="offset points",
                       fontsize=7, color="0.3", va="bottom")
    off_plot = 0
    for o in sorted(shown_outcomes, key=lambda o: -int(np.sum(outcome[td] == o))):   # the rarer drawn on top
        m = td & (outcome == o)
        k = int(m.sum())
        if not k:
            continue
        px = np.clip(x[m], x0 + 0.004 * (x1 - x0), x1 - 0.004 * (x1 - x0))
        py = np.clip(y[m], -0.985 * half, 0.985 * half)
        inside = (px == x[m]) & (py == y[m])
        off_plot += int((~inside).sum())
        z = 3 if o == "landed" else 4
        mk = OUTCOME_MARKERS.get(o, "o")
        ax_fp.scatter(px[inside], py[inside], s=13 if mk == "o" else 30, color=colour[o], marker=mk,
                      alpha=0.75 if o == "landed" else 0.9, edgecolors="none" if mk == "o" else "k", linewidths=0.4,
                      zorder=z, label=f"{o.replace('_', ' ')} ({k:,})")
        for j in np.flatnonzero(~inside):
            arrow = ">" if x[m][j] > px[j] else "<" if x[m][j] < px[j] else "^" if y[m][j] > py[j] else "v"
            ax_fp.plot([px[j]], [py[j]], arrow, color=colour[o], mec="k", ms=8, zorder=6, clip_on=False)
    ell = covariance_ellipse(xs, ys)
    if ell is not None:
        mean, axes, angle, cov = ell
        ex, ey = ellipse_points(mean, axes, angle)
        inside = fraction_inside(xs, ys, mean, cov)
        sd_x, sd_y, rho = math.sqrt(cov[0, 0]), math.sqrt(cov[1, 1]), cov[0, 1] / math.sqrt(cov[0, 0] * cov[1, 1])
        ax_fp.plot(ex, ey, color="k", lw=1.8, zorder=7,
                   label=f"2σ ellipse of the {n_td:,} touchdowns ({pct(inside)} inside; "
                         f"{pct(normal_fraction_inside())} if normal)")
        ax_fp.plot([mean[0]], [mean[1]], "+", color="k", ms=14, mew=2.0, zorder=7,
                   label=f"mean {mean[0]:,.0f} ft past, {mean[1]:+.1f} ft; sd {sd_x:,.0f} ft, {sd_y:.1f} ft; "
                         f"ρ {rho:+.2f}")
    elif n_td:
        ax_fp.plot([], [], " ", label=f"no 2σ ellipse: {n_td} touchdown{'s' if n_td > 1 else ''}, too few or in a line")
    no_td = data["n"] - n_td
    if no_td:
        ax_fp.plot([], [], " ", label=f"{no_td:,} run{'s' if no_td > 1 else ''} without a touchdown (not shown)")
    if off_plot:
        ax_fp.plot([], [], ">", color="0.5", mec="k", label=f"{off_plot} beyond the plot, drawn at its edge")
    if not n_td:
        ax_fp.text(0.5, 0.5, "no touchdowns", transform=ax_fp.transAxes, ha="center", va="center", fontsize=16,
                   color="0.3", zorder=8)
    ax_fp.set_xlim(x0, x1)
    ax_fp.set_ylim(-half, half)
    ax_fp.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.005, 1.0), borderaxespad=0.0, framealpha=0.95,
                 title="outcome (touchdowns)", title_fontsize=8)
    finish(ax_fp, "Touchdown footprint (main-gear contact)", "distance past the threshold [ft]",
           "right of centreline [ft]\n(lateral scale ×00)")

    # --- histograms ----------------------------------------------------------------------------
    stack = [o for o in shown_outcomes if np.any(td & (outcome == o))]
    for ax, (key, name, unit, dec) in zip(ax_h, HISTOGRAMS):
        v = data[key]
        have = np.isfinite(v)
        c = criteria.get(key) if isinstance(criteria.get(key), dict) else {}
        limits = [float(c[b]) for b in ("min", "max") if finite(c.get(b))]
        if not have.any():
            ax.text(0.5, 0.5, "no touchdowns", transform=ax.transAxes, ha="center", va="center", fontsize=12, color="0.3")
            for k, lim in enumerate(limits):
                ax.axvline(lim, color="#b71c1c", lw=1.8, label=f"criterion {limits_text(c, unit)}" if k == 0 else None)
            if limits:
                lo, hi = min(limits + [0.0]), max(limits + [0.0])
                pad = 0.15 * (hi - lo) if hi > lo else 1.0
                ax.set_xlim(lo - pad, hi + pad)
                ax.legend(fontsize=7, loc="upper left")
            finish(ax, f"{name} (no touchdowns)", unit, "runs")
            continue
        vals = v[have]
        lo, hi = float(vals.min()), float(vals.max())
        span_lo, span_hi = min([lo] + limits), max([hi] + limits)
        if not span_hi > span_lo:
            span_lo, span_hi = span_lo - 1.0, span_hi + 1.0
        edges = np.histogram_bin_edges(vals, bins="auto", range=(lo, hi) if hi > lo else (lo - 0.5, hi + 0.5))
        if len(edges) > 61:
            edges = np.linspace(edges[0], edges[-1], 61)
        ax.hist([v[have & (outcome == o)] for o in stack], bins=edges, stacked=True, color=[colour[o] for o in stack],
                label=[o.replace("_", " ") for o in stack], edgecolor="white", linewidth=0.3)
        frac = c.get("fraction_outside")
        outside = f" ({pct(frac)} outside)" if finite(frac) else ""
        for k, lim in enumerate(limits):
            ax.axvline(lim, color="#b71c1c", lw=1.8, label=f"criterion {limits_text(c, unit)}{outside}" if k == 0 else None)
        if sink_structural is not None and key == "sink_rate_fps":
            ax.axvline(sink_structural, color="#b71c1c", lw=1.4, ls=(0, (1, 1)),
                       label=f"structural {sink_structural:g} {unit} (crash)")
        mean = float(vals.mean())
        ax.axvline(mean, color="k", lw=1.4, label=f"mean {mean:,.{dec}f} {unit}")
        extra = ""
        if len(vals) >= 2:
            sd = float(vals.std(ddof=1))
            for k, s in enumerate((-2.0, 2.0)):
                ax.axvline(mean + s * sd, color="k", lw=1.2, ls="--",
                           label=f"mean ± 2 sd ({mean - 2 * sd:,.{dec}f} … {mean + 2 * sd:,.{dec}f})" if k == 0 else None)
            span_lo, span_hi = min(span_lo, mean - 2 * sd), max(span_hi, mean + 2 * sd)
            extra = f", sd {sd:,.{dec}f} {unit}"
        pad = 0.04 * (span_hi - span_lo)
        ax.set_xlim(span_lo - pad, span_hi + pad)
        ax.set_ylim(0.0, ax.get_ylim()[1] * 1.5)    # headroom for the legend
        ax.legend(fontsize=7, loc="upper left", ncol=2, framealpha=0.9)
        finish(ax, f"{name} (n {len(vals):,}{extra})", unit, "runs")

    # --- outcomes ------------------------------------------------------------------------------
    counts = summary["outcomes"]
    names = [o for o in OUTCOMES] + sorted(set(counts) - set(OUTCOMES))
    values = [int(counts.get(o, 0)) for o in names]
    done = summary["runs_done"]
    bars = ax_out.bar(range(len(names)), values, color=[OUTCOME_COLOURS.get(o, "k") for o in names])
    top = max(values + [1])
    for b, val in zip(bars, values):
        ax_out.annotate(f"{val:,}" + (f"\n{pct(val / done)}" if done and val else ""),
                        (b.get_x() + b.get_width() / 2, val), xytext=(0, 3), textcoords="offset points",
                        ha="center", va="bottom", fontsize=8)
    ax_out.set_xticks(range(len(names)))
    ax_out.set_xticklabels([o.replace("_", "\n") for o in names], fontsize=8)
    ax_out.set_ylim(0, top * 1.25)
    ax_out.yaxis.set_major_locator(MaxNLocator(integer=True, steps=[1, 2, 2.5, 5, 10]))
    finish(ax_out, f"Outcomes of the {done:,} runs done" + (f" (of {summary['runs']:,})" if done != summary["runs"] else ""),
           None, "runs")
    ax_out.grid(False, axis="x")

    # --- criteria ------------------------------------------------------------------------------
    draw_criteria(ax_tab, criteria)

    # The lateral stretch, now that the layout fixes the panel's size.
    fig.canvas.draw()
    bb = ax_fp.get_window_extent()
    if bb.width > 0 and bb.height > 0:
        stretch = ((x1 - x0) / bb.width) / ((2 * half) / bb.height)   # ft per pixel, along over across
        ax_fp.set_ylabel(f"right of centreline [ft]\n(lateral scale ×{stretch:.0f} the along-runway scale)", fontsize=9)
    return fig


def draw_criteria(ax, criteria):
    ax.axis("off")
    rows = [(k, c) for k, c in criteria.items() if isinstance(c, dict)]
    if not rows:
        ax.set_title("Touchdown criteria (the summary has none)", fontsize=10, loc="left")
        return
    header = ["criterion", "limits", "outside /\ntouchdowns", "fraction\noutside", "Wilson 95 %", "normal-tail\nestimate"]
    cells, colours = [], []
    for k, c in rows:
        unit = c.get("unit") if isinstance(c.get("unit"), str) else ""
        n, out = c.get("touchdowns"), c.get("outside")
        f = c.get("fraction_outside")
        w = c.get("fraction_outside_wilson95")
        nt = c.get("normal_tail_probability_outside")
        wtxt = f"{pct(w[0])} – {pct(w[1])}" if isinstance(w, list) and len(w) == 2 and all(map(finite, w)) else "—"
        cells.append([k, limits_text(c, unit), f"{out:,} / {n:,}" if count(out) and count(n) else "—",
                      pct(f) if finite(f) else "—", wtxt, pct(nt) if finite(nt) else "—"])
        colours.append(["white"] * 2 + [("#f5c2c2" if finite(f) and f > 0.05 else "#fff3c4" if finite(f) and f > 0
                                         else "#cdeccd" if finite(f) else "white")] * 2 + ["white"] * 2)
    height = min(1.0, 0.11 * (len(cells) + 1.5))
    t = ax.table(cellText=cells, cellColours=colours, colLabels=header, cellLoc="center",
                 bbox=[0.0, 1.0 - height, 1.0, height])
    t.auto_set_font_size(False)
    t.set_fontsize(8.5)
    widths = {0: 2.3, 1: 1.4, 2: 1.2, 3: 0.9, 4: 1.4, 5: 1.1}
    for (i, j), cell in t.get_celld().items():
        cell.set_width(widths.get(j, 1.0))
        if i == 0:
            cell.get_text().set_fontweight("bold")
    ax.set_title("Touchdown criteria (summary.json; fraction shaded red above 5 %)", fontsize=10, loc="left")
    ax.text(0.0, 1.0 - height - 0.04, "normal-tail estimate: P(outside) if the value were normal with the touchdowns' "
            "mean and sd —\nan estimate, optimistic when the tails are heavier than normal",
            transform=ax.transAxes, fontsize=7.5, va="top", color="0.25")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", help="output folder of `b720 campaign CAMPAIGN.yaml -o DIR`")
    ap.add_argument("-o", "--output", required=True, help="PNG to write")
    ap.add_argument("--title", default=None, help="first title line (default: b720 campaign NAME)")
    ap.add_argument("--dpi", type=float, default=100.0, help="resolution of the PNG (default 100: 1600 x 1350 pixels)")
    a = ap.parse_args(argv)
    errors = Errors()
    d = Path(a.dir)
    if not d.is_dir():
        errors.add(a.dir, "not a folder (give the -o DIR of `b720 campaign`)" if not d.exists() else "not a folder")
    if not a.dpi > 0:
        errors.add("plot_campaign.py", f"--dpi must be positive (got {a.dpi:g})")
    if d.is_dir() and os.path.realpath(a.output) in {os.path.realpath(d / f) for f in ("runs.csv", "summary.json",
                                                                                          "campaign.yaml", "scenario.yaml")}:
        errors.add(a.output, "-o names one of the inputs; nothing was written")
    errors.exit_if_any()
    np, plt = plot_common.pyplot("plot_campaign.py", EXIT_ERROR)

    data = read_runs(d / "runs.csv", errors)
    summary = read_summary(d / "summary.json", errors)
    runway = read_runway(d, errors)
    errors.exit_if_any()
    if summary["runs_done"] != data["n"]:
        print(f"{d / 'summary.json'}: warning: runs_done {summary['runs_done']} but runs.csv has {data['n']} rows",
              file=sys.stderr)
    fig = draw(data, summary, runway, title_text(summary, d, a.title), np, plt)
    save(fig, a.output, a.dpi, EXIT_ERROR, fmt="png")
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
