#!/usr/bin/python3
"""Plot the weather, the engines and the ground phase of a b720 run CSV.

  /usr/bin/python3 tools/plot_weather.py run.csv -o weather.png [--last-s 120]

Six panels: mean wind at the aircraft; turbulence and gusts (body axes, air velocity); thrust per
engine with failures marked; the path over the runway (plan view with its edges); gear loads;
ground speed and airspeed. The ground panels cover the last --last-s seconds of the run.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # tools/plot_common.py beside
import plot_common  # noqa: E402

FPS_PER_KT = 1852.0 / 3600.0 / 0.3048


def load(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    cols = {h: [] for h in head}
    for r in rows[1:]:
        for h, v in zip(head, r):
            cols[h].append(float(v) if v != "" else math.nan)
    return cols


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--last-s", type=float, default=120.0, help="seconds at the end shown in the ground panels")
    length_ft, width_ft = plot_common.default_runway_ft()   # a scenario's default runway
    ap.add_argument("--runway-length-ft", type=float, default=length_ft)
    ap.add_argument("--runway-width-ft", type=float, default=width_ft)
    a = ap.parse_args()
    c = load(a.csv)
    t = c["t_s"]
    fig, ax = plt.subplots(3, 2, figsize=(15, 12))

    p = ax[0][0]
    p.plot(t, [v / FPS_PER_KT for v in c["wind_north_fps"]], label="north [kt]")
    p.plot(t, [v / FPS_PER_KT for v in c["wind_east_fps"]], label="east [kt]")
    p.plot(t, [v / FPS_PER_KT for v in c["wind_down_fps"]], label="down [kt]")
    p.set_title("Mean wind at the aircraft (air over the ground)")
    p.set_xlabel("t [s]")
    p.legend(loc="best", fontsize=8)
    p.grid(alpha=0.3)

    p = ax[0][1]
    for k, lab in (("turb_u_fps", "turbulence u"), ("turb_v_fps", "turbulence v"), ("turb_w_fps", "turbulence w")):
        p.plot(t, c[k], lw=0.6, label=lab + " [ft/s]")
    for k, lab in (("gust_u_fps", "gust u"), ("gust_v_fps", "gust v"), ("gust_w_fps", "gust w")):
        if any(v != 0.0 for v in c[k]):
            p.plot(t, c[k], lw=1.5, label=lab + " [ft/s]")
    p.set_title("Turbulence and discrete gusts (body axes, air velocity)")
    p.set_xlabel("t [s]")
    p.legend(loc="best", fontsize=8)
    p.grid(alpha=0.3)

    p = ax[1][0]
    for i in range(1, 5):
        line, = p.plot(t, c[f"thrust{i}_lbf"], label=f"engine {i}")
        failed = [tt for tt, f in zip(t, c[f"engine{i}_failed"]) if f > 0.5]
        if failed:
            p.axvline(failed[0], color=line.get_color(), ls="--", lw=1)
            p.annotate(f"engine {i} fails", (failed[0], 0), textcoords="offset points", xytext=(4, 10), fontsize=8,
                       color=line.get_color())
    p.set_title("Thrust per engine [lbf] (negative: windmilling drag)")
    p.set_xlabel("t [s]")
    p.legend(loc="best", fontsize=8)
    p.grid(alpha=0.3)

    t_end = t[-1]
    sel = [i for i, tt in enumerate(t) if tt >= t_end - a.last_s]
    p = ax[1][1]
    along = [c["along_runway_ft"][i] for i in sel]
    cross = [c["cross_runway_ft"][i] for i in sel]
    wow = [c["weight_on_wheels"][i] > 0.5 for i in sel]
    half = a.runway_width_ft / 2.0
    p.fill_between([0, a.runway_length_ft], [-half, -half], [half, half], color="0.85", label="runway")
    p.plot([0, a.runway_length_ft], [0, 0], "w--", lw=1)
    p.plot(along, cross, "b", lw=1, label="in the air")
    p.plot([x for x, w in zip(along, wow) if w], [y for y, w in zip(cross, wow) if w], "r.", ms=2, label="weight on wheels")
    p.set_title(f"Path over the runway, last {a.last_s:.0f} s (plan view)")
    p.set_xlabel("past the threshold [ft]")
    p.set_ylabel("right of the centreline [ft]")
    p.set_ylim(-max(3 * half, max(abs(v) for v in cross) * 1.2), max(3 * half, max(abs(v) for v in cross) * 1.2))
    p.legend(loc="best", fontsize=8)
    p.grid(alpha=0.3)

    ts = [t[i] for i in sel]
    p = ax[2][0]
    p.plot(ts, [c["gear_nose_lbf"][i] for i in sel], label="nose")
    p.plot(ts, [c["gear_left_lbf"][i] for i in sel], label="left main")
    p.plot(ts, [c["gear_right_lbf"][i] for i in sel], label="right main")
    p2 = p.twinx()
    p2.plot(ts, [c["n_z"][i] for i in sel], "k", lw=0.8, label="n_z")
    p2.set_ylabel("n_z")
    p.set_title("Gear normal loads [lbf] and load factor")
    p.set_xlabel("t [s]")
    p.legend(loc="upper left", fontsize=8)
    p2.legend(loc="upper right", fontsize=8)
    p.grid(alpha=0.3)

    p = ax[2][1]
    p.plot(ts, [c["V_aero_fps"][i] / FPS_PER_KT for i in sel], label="airspeed the aerodynamics see [kt]")
    p.plot(ts, [c["ve_kt"][i] for i in sel], label="Ve [kt]")
    p.plot(ts, [c["psi_deg"][i] for i in sel], label="heading [deg]")
    p.plot(ts, [c["h_gear_ft"][i] for i in sel], label="main-gear height [ft]")
    p.set_title("Speed, heading and gear height")
    p.set_xlabel("t [s]")
    p.legend(loc="best", fontsize=8)
    p.grid(alpha=0.3)

    fig.tight_layout()
    fig.savefig(a.output, dpi=90)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
