#!/usr/bin/python3
"""Plot b720 run CSVs the way a landing engineer reads them; several runs are overlaid.

    /usr/bin/python3 tools/plot_run.py A.csv [B.csv ...] -o out.png [--last-nmi N] [--last-s 60]
                                       [--summary A.json ...] [--labels A B ...] [--dpi 90]

Give the options after the CSVs (--summary and --labels take several values). Each run has its
own colour. Its summary is `--summary` (one per CSV, in the same order) or,
without that option, the `.json` beside the CSV when there is one (`b720 run ... -o X.csv
--summary X.json`). The summary gives the scenario name, the outcome, the conditions, the runway,
the touchdown and its criteria; without it (or without those keys) the runway is the default
10,000 x 150 ft one, the touchdown box 200-2,700 ft past the threshold and 27 ft either side, and
the touchdown is the first row where weight_on_wheels becomes 1 (else the last row).

Panels, top to bottom:
  approach (x: distance past the threshold, the last --last-nmi only): vertical profile against
    the glide slope; ground track against the localizer; ILS deviations in dots; headwind,
    crosswind and vertical wind at the aircraft;
  runway plan view to scale along the runway, lateral axis exaggerated (the factor is in the
    panel title), with the touchdown box and each touchdown; the touchdown figures of each run
    against its criteria (green: pass, red: fail);
  the last --last-s seconds before touchdown (x: time from touchdown; a run without one is
    aligned on its last row): main-gear height, sink rate, pitch and bank, lateral offset,
    heading and track, crab and sideslip, wind components, airspeed and ground speed;
  the whole run (x: time): autopilot modes, speed, thrust, pitch and lateral surfaces, flaps,
    speed brakes and gear.
In a panel with several quantities the line style tells the quantity (legend in black) and
the colour the run (legend in the first panel).

Errors (a missing file or column, a value that is not a number, malformed JSON) are all
reported, each naming its file, before the exit with status 1. Uses Debian's
python3-matplotlib (a plotting aid: building and testing the simulation do not need it).
"""
import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # tools/plot_common.py and plot_run_*.py beside
from plot_common import save  # noqa: E402
from plot_run_derived import Run  # noqa: E402
from plot_run_figure import draw  # noqa: E402
from plot_run_read import Errors, read_csv, read_summary  # noqa: E402


def labels_for(paths, summaries, given):
    if given:
        return list(given)
    names = [s.get("scenario") if isinstance(s, dict) and isinstance(s.get("scenario"), str) else None
             for s in summaries]
    stems = [Path(p).stem for p in paths]
    unique_names = all(names) and len(set(names)) == len(names)
    out = names if unique_names else stems
    if len(set(out)) < len(out):            # same stems in different folders
        out = [f"{o} [{k + 1}]" for k, o in enumerate(out)]
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", nargs="+", help="run CSVs (b720 run ... -o)")
    ap.add_argument("-o", "--output", required=True, help="PNG to write")
    ap.add_argument("--summary", action="extend", nargs="+", default=None, metavar="JSON",
                    help="summary of each CSV, in the same order (--summary A.json B.json, or repeated); "
                         "default: X.json beside X.csv when present")
    ap.add_argument("--labels", action="extend", nargs="+", default=None, metavar="LABEL",
                    help="legend label of each CSV (default: the scenario names when distinct, else the file stems)")
    ap.add_argument("--last-nmi", type=float, default=None,
                    help="only the final N nmi before the threshold in the approach panels")
    ap.add_argument("--last-s", type=float, default=60.0, help="seconds before touchdown in the zoom panels (default 60)")
    ap.add_argument("--dpi", type=float, default=90.0, help="resolution of the PNG (default 90: 1440 x 1980 pixels)")
    a = ap.parse_args(argv)
    errors = Errors()
    if a.summary is not None and len(a.summary) != len(a.csv):
        errors.add("plot_run.py", f"{len(a.summary)} --summary for {len(a.csv)} CSVs: give one per CSV, in the same order")
    if a.labels is not None and len(a.labels) != len(a.csv):
        errors.add("plot_run.py", f"{len(a.labels)} --labels for {len(a.csv)} CSVs: give one per CSV")
    if a.last_nmi is not None and not a.last_nmi > 0:
        errors.add("plot_run.py", f"--last-nmi must be positive (got {a.last_nmi:g})")
    inputs = {os.path.realpath(p) for p in a.csv + (a.summary or [])}
    if os.path.realpath(a.output) in inputs:
        errors.add(a.output, "-o names one of the inputs; nothing was written")
    if not a.last_s > 0:
        errors.add("plot_run.py", f"--last-s must be positive (got {a.last_s:g})")
    errors.exit_if_any()
    try:
        import numpy as np
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_run.py: error: needs matplotlib: apt-get install python3-matplotlib")

    data, summaries = [], []
    for k, path in enumerate(a.csv):
        data.append(read_csv(path, errors, np))
        if a.summary is not None:
            summaries.append(read_summary(a.summary[k], errors))
        else:
            beside = Path(path).with_suffix(".json")
            summaries.append(read_summary(beside, errors) if beside.is_file() else None)
    errors.exit_if_any()
    runs = []
    for path, cols, s, label in zip(a.csv, data, summaries, labels_for(a.csv, summaries, a.labels)):
        r = Run(path, cols, s, np)
        r.label = label
        runs.append(r)
    fig = draw(runs, a, np, plt)
    save(fig, a.output, a.dpi, 1)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
