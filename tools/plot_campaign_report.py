#!/usr/bin/python3
"""Pictures of a campaign's breakdown, of the comparison of two campaigns, and the funnel.

    /usr/bin/python3 tools/plot_campaign_report.py breakdown REPORT.json -o breakdown.png [--outcome O]
    /usr/bin/python3 tools/plot_campaign_report.py compare COMPARE.json -o compare.png [--metric M]
    /usr/bin/python3 tools/plot_campaign_report.py funnel DIR -o funnel.png [--max-height-ft 200] [--log]

breakdown: the JSON of `b720 campaign report DIR --by PATH -o REPORT` (the arithmetic is the
  report's: this draws it). One binning: each outcome's fraction per bin with its Wilson 95 %
  interval as a bar, and each metric's mean per bin with the 95 % interval of the mean
  (1.96 sd / sqrt(n)); two binnings: the fraction of one outcome (--outcome, default landed)
  per bin of the first, a line per bin of the second.
compare: the JSON of `b720 campaign compare A B -o COMPARE` and its CSV beside it (one row per
  paired run): the outcome transition matrix (rows A, columns B; counts, shaded by the fraction
  of A's row), and the histogram of the paired differences B - A of a metric (default the first)
  with their mean and its t interval.
funnel: the kept trajectories DIR/runs/run-NNNNNN.csv (`b720 run`'s CSV: h_gear_ft, h_dot_fps,
  theta_deg, ve_kt, thrust1..4_lbf), each drawn against its main-gear height from --max-height-ft
  down to the contact and coloured by its outcome in DIR/runs.csv: sink rate, pitch, equivalent
  airspeed and total thrust. --log puts the height on a log axis (the flare and the last feet
  spread out).

Errors (a missing or malformed file, a missing column or key) name their file and exit 2, all
reported before the exit, nothing written. Uses Debian's python3-matplotlib.
"""
import argparse
import csv
import math
import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # tools/plot_common.py beside
import plot_common  # noqa: E402
from plot_common import finish, finite, read_json_object, save  # noqa: E402
from plot_campaign import OUTCOME_COLOURS, OUTCOMES  # noqa: E402

EXIT_ERROR = 2
Z95 = 1.959963984540054   # the normal's 97.5th percentile
TRAJECTORY_COLUMNS = ["h_gear_ft", "h_dot_fps", "theta_deg", "ve_kt", "thrust1_lbf", "thrust2_lbf", "thrust3_lbf", "thrust4_lbf"]
FUNNEL_PANELS = [("sink_fps", "Sink rate", "ft/s"), ("theta_deg", "Pitch attitude", "deg"),
                 ("ve_kt", "Equivalent airspeed", "KEAS"), ("thrust_klbf", "Total thrust", "1,000 lbf")]
LOG_FLOOR_FT = 0.5        # the log axis' bottom: the last half foot before the contact


class Errors(plot_common.Errors):
    def __init__(self):
        super().__init__(EXIT_ERROR)


def colour(outcome):
    return OUTCOME_COLOURS.get(outcome, "#616161")


def outcome_order(names):
    return sorted(names, key=lambda o: (OUTCOMES.index(o) if o in OUTCOMES else len(OUTCOMES), o))


# --- breakdown ------------------------------------------------------------------------------------

def check_report(r, path, errors):
    for key in ("by", "outcomes", "metrics", "rows", "campaign", "runs"):
        if key not in r:
            errors.add(path, f"no '{key}': not the JSON of b720 campaign report")
    if errors.lines:
        return False
    if not 1 <= len(r["by"]) <= 2:
        errors.add(path, f"{len(r['by'])} binnings; the picture draws one or two")
    return not errors.lines


def draw_breakdown(r, outcome, title, plt):
    rows = r["rows"]
    by = r["by"]
    if len(by) == 1:
        labels = [f"{x['bins'][0]['label']}\n{x['n']} runs" for x in rows]
        metrics = r["metrics"]
        fig, axes = plt.subplots(1 + len(metrics), 1, figsize=(11, 4.2 + 2.4 * len(metrics)),
                                 gridspec_kw={"height_ratios": [2.2] + [1] * len(metrics)}, sharex=True, squeeze=False)
        axes = axes[:, 0]
        ax = axes[0]
        outs = r["outcomes"]
        width = 0.8 / max(1, len(outs))
        for k, o in enumerate(outs):
            xs, ys, lo, hi = [], [], [], []
            for i, row in enumerate(rows):
                v = row["outcomes"][o]
                if row["n"] == 0:
                    continue
                xs.append(i - 0.4 + width * (k + 0.5))
                ys.append(v["fraction"])
                lo.append(v["fraction"] - v["wilson95"][0])
                hi.append(v["wilson95"][1] - v["fraction"])
            ax.bar(xs, ys, width=width * 0.9, color=colour(o), alpha=0.75, label=o)
            ax.errorbar(xs, ys, yerr=[lo, hi], fmt="none", ecolor="black", elinewidth=1, capsize=3)
        ax.set_ylim(0, 1)
        ax.legend(fontsize=8, loc="upper right", ncol=min(4, len(outs)))
        finish(ax, f"Outcome fractions per bin of {by[0]['column']}, bars: Wilson 95 % intervals", ylabel="fraction of the bin's runs")
        for ax, m in zip(axes[1:], metrics):
            xs, ys, err = [], [], []
            for i, row in enumerate(rows):
                s = row["metrics"][m]
                if finite(s["mean"]):
                    xs.append(i)
                    ys.append(s["mean"])
                    err.append(Z95 * s["sd"] / math.sqrt(s["n"]) if finite(s["sd"]) and s["n"] > 1 else 0.0)
            ax.errorbar(xs, ys, yerr=err, fmt="o-", color="#37474f", capsize=3)
            finish(ax, f"{m}: mean per bin, bars: 95 % interval of the mean", ylabel=m)
        axes[-1].set_xticks(range(len(rows)))
        axes[-1].set_xticklabels(labels, fontsize=8)
        axes[-1].set_xlabel(by[0]["column"], fontsize=9)
    else:
        if outcome not in r["outcomes"]:
            return None, f"outcome '{outcome}' does not occur (outcomes: {', '.join(r['outcomes'])})"
        first = []
        for row in rows:
            if row["bins"][0]["label"] not in first:
                first.append(row["bins"][0]["label"])
        second = []
        for row in rows:
            if row["bins"][1]["label"] not in second:
                second.append(row["bins"][1]["label"])
        fig, ax = plt.subplots(figsize=(11, 5.5))
        cmap = plt.get_cmap("viridis")
        for j, lab in enumerate(second):
            pts = [(first.index(row["bins"][0]["label"]), row["outcomes"][outcome]) for row in rows if row["bins"][1]["label"] == lab and row["n"] > 0]
            off = (j - (len(second) - 1) / 2) * 0.06
            xs = [p[0] + off for p in pts]
            ys = [p[1]["fraction"] for p in pts]
            ax.errorbar(xs, ys, yerr=[[y - p[1]["wilson95"][0] for y, p in zip(ys, pts)], [p[1]["wilson95"][1] - y for y, p in zip(ys, pts)]],
                        fmt="o-", capsize=3, color=cmap(j / max(1, len(second) - 1)), label=f"{by[1]['column']} {lab}")
        ax.set_xticks(range(len(first)))
        ax.set_xticklabels(first, fontsize=8)
        ax.set_ylim(0, 1)
        ax.legend(fontsize=8)
        finish(ax, f"Fraction {outcome} per bin, bars: Wilson 95 % intervals", by[0]["column"], f"fraction {outcome}")
    fig.suptitle(title or f"b720 campaign {r['campaign']}: {r['runs']} runs by {' x '.join(b['column'] for b in by)}", fontsize=12)
    fig.tight_layout()
    return fig, None


# --- compare --------------------------------------------------------------------------------------

def read_compare_csv(path, metric, errors):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        errors.add(path, f"cannot read the paired runs: {e.strerror}")
        return None
    col = metric + ":b_minus_a"
    if rows and col not in rows[0]:
        errors.add(path, f"no column '{col}' (its columns: {', '.join(rows[0])})")
        return None
    out = []
    for k, row in enumerate(rows, start=2):
        if row[col] == "":
            continue
        try:
            out.append(float(row[col]))
        except ValueError:
            errors.add(f"{path}:{k}", f"{col} '{row[col]}' is not a number")
    return out


def draw_compare(c, diffs, metric, title, np, plt):
    outs = c["outcomes"]
    t = np.array(c["transitions"], dtype=float)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(15, 6.2), gridspec_kw={"width_ratios": [1.1, 1]})
    share = t / np.maximum(t.sum(axis=1, keepdims=True), 1)
    ax.imshow(share, cmap="Blues", vmin=0, vmax=1)
    for i in range(len(outs)):
        for j in range(len(outs)):
            n = int(t[i, j])
            ax.text(j, i, str(n), ha="center", va="center", fontsize=11, color="white" if share[i, j] > 0.55 else "black",
                    fontweight="bold" if i == j else "normal")
    short = [o.replace("landed_outside_criteria", "landed outside\ncriteria").replace("_", " ") for o in outs]
    ax.set_xticks(range(len(outs)))
    ax.set_xticklabels(short, fontsize=8)
    ax.set_yticks(range(len(outs)))
    ax.set_yticklabels([f"{s} ({int(t[i].sum())})" for i, s in enumerate(short)], fontsize=8)
    ax.set_xlabel(f"B: {c['b']['campaign']} (column totals {', '.join(str(int(x)) for x in t.sum(axis=0))})", fontsize=9)
    ax.set_ylabel(f"A: {c['a']['campaign']} (row totals)", fontsize=9)
    ax.set_title("Outcome transitions, run by run (shade: share of A's row)", fontsize=10, loc="left")
    d = c["differences"][metric]
    x = np.array(diffs)
    if len(x):
        lo, hi = np.percentile(x, [0.5, 99.5])
        span = max(hi - lo, 1e-9)
        bins = np.linspace(lo - 0.05 * span, hi + 0.05 * span, 51)
        bx.hist(np.clip(x, bins[0], bins[-1]), bins=bins, color="#546e7a", alpha=0.85)
    bx.axvline(0, color="black", lw=1)
    bx.axvline(d["mean"], color="#c62828", lw=2, label=f"mean {d['mean']:.4g}, t 95 % [{d['t95'][0]:.4g}, {d['t95'][1]:.4g}]")
    bx.axvspan(d["t95"][0], d["t95"][1], color="#c62828", alpha=0.2)
    bx.legend(fontsize=8, loc="upper right")
    finish(bx, f"Paired difference B - A of {metric}\n{d['n']} runs with a value in both, sd {d['sd']:.4g} "
           "(the outer 1 % drawn at the edges)", f"{metric}, B - A", "runs")
    fig.suptitle(title or f"b720 campaign compare: A {c['a']['campaign']} against B {c['b']['campaign']}, "
                 f"{c['paired_runs']} paired runs, seed {c['seed']}", fontsize=12)
    fig.tight_layout()
    return fig


# --- funnel ---------------------------------------------------------------------------------------

def read_outcomes(path, errors):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        errors.add(path, f"cannot read the runs' outcomes: {e.strerror}")
        return None
    if rows and ("run" not in rows[0] or "outcome" not in rows[0]):
        errors.add(path, "no run or outcome column: not a campaign's runs.csv")
        return None
    return {int(r["run"]): r["outcome"] for r in rows}


def read_trajectory(path, max_height_ft, errors):
    """The run's samples from the first time its gear is below max_height_ft to its contact."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            head = next(reader, [])
            missing = [c for c in TRAJECTORY_COLUMNS if c not in head]
            if missing:
                errors.add(path, f"no column {', '.join(missing)}: not b720 run's trajectory CSV")
                return None
            ix = {c: head.index(c) for c in TRAJECTORY_COLUMNS}
            out = {k: [] for k in ["h_gear_ft"] + [p[0] for p in FUNNEL_PANELS]}
            below = False
            for k, row in enumerate(reader, start=2):
                try:
                    h = float(row[ix["h_gear_ft"]])
                    if not below and h > max_height_ft:
                        continue
                    below = True
                    out["h_gear_ft"].append(h)
                    out["sink_fps"].append(-float(row[ix["h_dot_fps"]]))
                    out["theta_deg"].append(float(row[ix["theta_deg"]]))
                    out["ve_kt"].append(float(row[ix["ve_kt"]]))
                    out["thrust_klbf"].append(sum(float(row[ix[f"thrust{e}_lbf"]]) for e in range(1, 5)) / 1000)
                except (ValueError, IndexError):
                    errors.add(f"{path}:{k}", "a sample that is not numbers")
                    return None
                if h <= 0:
                    break  # the contact: the rollout is not the funnel's
    except OSError as e:
        errors.add(path, f"cannot read the trajectory: {e.strerror}")
        return None
    return out


def draw_funnel(runs, max_height_ft, log, title, plt):
    fig, axes = plt.subplots(2, 2, figsize=(14, 9.5), sharex=True)
    seen = {}
    for run, outcome, tr in runs:
        h = [max(x, LOG_FLOOR_FT) for x in tr["h_gear_ft"]] if log else tr["h_gear_ft"]
        for ax, (key, _, _) in zip(axes.flat, FUNNEL_PANELS):
            ax.plot(h, tr[key], color=colour(outcome), lw=0.8, alpha=0.6 if outcome == "landed" else 0.9,
                    zorder=1 if outcome == "landed" else 2)
        seen[outcome] = seen.get(outcome, 0) + 1
    for ax, (_, name, unit) in zip(axes.flat, FUNNEL_PANELS):
        if log:
            ax.set_xscale("log")
            ax.set_xlim(max_height_ft, LOG_FLOOR_FT)
        else:
            ax.set_xlim(max_height_ft, 0)
        finish(ax, name, None, unit)
    for ax in axes[1]:
        ax.set_xlabel("main-gear height, ft" + (" (log; the last half foot at 0.5)" if log else ""), fontsize=9)
    handles = [plt.Line2D([], [], color=colour(o), lw=2, label=f"{o} ({seen[o]})") for o in outcome_order(seen)]
    fig.legend(handles=handles, loc="upper right", fontsize=9, ncol=len(handles))
    fig.suptitle(title or f"The funnel: {len(runs)} kept runs from {max_height_ft:g} ft of gear height to the contact", fontsize=12, x=0.01, ha="left")
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return fig


# --- main -----------------------------------------------------------------------------------------

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    b = sub.add_parser("breakdown", help="outcome fractions per bin (b720 campaign report's JSON)")
    b.add_argument("report")
    b.add_argument("--outcome", default="landed", help="with two binnings: the outcome drawn (default landed)")
    c = sub.add_parser("compare", help="transition matrix and paired differences (b720 campaign compare's JSON, its CSV beside)")
    c.add_argument("compare")
    c.add_argument("--metric", default=None, help="the paired difference drawn (default: the first the comparison has)")
    f = sub.add_parser("funnel", help="kept trajectories against the main-gear height")
    f.add_argument("dir")
    f.add_argument("--max-height-ft", type=float, default=200.0, help="the top of the height axis (default 200 ft)")
    f.add_argument("--log", action="store_true", help="a log height axis")
    for p in (b, c, f):
        p.add_argument("-o", "--output", required=True, help="PNG to write")
        p.add_argument("--title", default=None)
        p.add_argument("--dpi", type=float, default=100.0)
    a = ap.parse_args(argv)
    errors = Errors()
    if a.what == "breakdown":
        r = read_json_object(a.report, errors, "the report", "the JSON of b720 campaign report")
        errors.exit_if_any()
        check_report(r, a.report, errors)
        errors.exit_if_any()
    elif a.what == "compare":
        r = read_json_object(a.compare, errors, "the comparison", "the JSON of b720 campaign compare")
        errors.exit_if_any()
        metric = a.metric or next(iter(r.get("differences", {})), None)
        if "transitions" not in r or "differences" not in r or metric not in r["differences"]:
            errors.add(a.compare, f"no transitions or no paired difference of '{metric}': not the JSON of b720 campaign compare"
                       + (f" (its metrics: {', '.join(r['differences'])})" if "differences" in r else ""))
        errors.exit_if_any()
        diffs = read_compare_csv(str(Path(a.compare).with_suffix(".csv")), metric, errors)
        errors.exit_if_any()
    else:
        if not a.max_height_ft > LOG_FLOOR_FT:
            errors.add("--max-height-ft", f"{a.max_height_ft:g} is not above {LOG_FLOOR_FT} ft")
        outcomes = read_outcomes(os.path.join(a.dir, "runs.csv"), errors)
        folder = Path(a.dir) / "runs"
        files = sorted(folder.glob("run-*.csv")) if folder.is_dir() else []
        if not files:
            errors.add(str(folder), "no kept trajectories (run-NNNNNN.csv): keep runs in the campaign, or write them with "
                       "b720 campaign CAMPAIGN.yaml --run I -o DIR/runs/run-NNNNNN.csv")
        errors.exit_if_any()
        runs = []
        for p in files:
            try:
                run = int(p.stem.split("-", 1)[1])
            except ValueError:
                errors.add(str(p), "not named run-NNNNNN.csv")
                continue
            if run not in outcomes:
                errors.add(str(p), f"run {run} is not in {a.dir}/runs.csv")
                continue
            tr = read_trajectory(str(p), a.max_height_ft, errors)
            if tr is not None and tr["h_gear_ft"]:
                runs.append((run, outcomes[run], tr))
        errors.exit_if_any()
    inputs = {a.what: getattr(a, {"breakdown": "report", "compare": "compare", "funnel": "dir"}[a.what])}
    named = [os.path.realpath(v) for v in inputs.values()]
    if a.what == "compare":
        named.append(os.path.realpath(str(Path(a.compare).with_suffix(".csv"))))
    if os.path.realpath(a.output) in named:
        errors.add(a.output, "-o names one of the inputs; nothing was written")
    errors.exit_if_any()
    np, plt = plot_common.pyplot("plot_campaign_report.py", EXIT_ERROR)
    if a.what == "breakdown":
        fig, why = draw_breakdown(r, a.outcome, a.title, plt)
        if fig is None:
            errors.add("--outcome", why)
            errors.exit_if_any()
    elif a.what == "compare":
        fig = draw_compare(r, diffs, metric, a.title, np, plt)
    else:
        fig = draw_funnel(runs, a.max_height_ft, a.log, a.title, plt)
    save(fig, a.output, a.dpi, EXIT_ERROR)
    print(f"wrote {a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
