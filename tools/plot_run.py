#!/usr/bin/python3
"""Plot a b720 run CSV: vertical profile against the glide slope, ground track against the
localizer, ILS deviations, attitudes, surfaces, thrust and autopilot modes.

    /usr/bin/python3 tools/plot_run.py build/approach.csv -o docs/approach.png [--last-nmi 12]

Uses Debian's python3-matplotlib (a plotting aid only; building and testing do not need it).
"""
import argparse
import csv
import math
import sys

GS_ANGLE_DEG = 3.0        # tables/autopilot/ils.yaml glideslope_angle
GS_ANTENNA_FT = 1000.0    # tables/autopilot/ils.yaml glideslope_antenna_past_threshold
FT_PER_NMI = 6076.12
PITCH_MODES = ["attitude", "alt hold", "GS track", "flare"]
ROLL_MODES = ["attitude", "heading", "LOC armed", "LOC track"]


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no data rows")
    cols = {}
    for k in rows[0]:
        cols[k] = [float(r[k]) if r[k] != "" else math.nan for r in rows]
    return cols


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("-o", "--output", required=True, help="PNG to write")
    ap.add_argument("--last-nmi", type=float, default=None, help="only the final N nmi before the threshold in the profile and track")
    a = ap.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_run.py needs matplotlib: apt-get install python3-matplotlib")
    c = load(a.csv)
    t = c["t_s"]
    x_nmi = [v / FT_PER_NMI for v in c["along_runway_ft"]]
    sel = [i for i, v in enumerate(x_nmi) if a.last_nmi is None or v >= -a.last_nmi]

    fig, ax = plt.subplots(4, 2, figsize=(15, 15))
    fig.suptitle(f"b720 run: {a.csv}", fontsize=13)

    p = ax[0][0]
    xs = [x_nmi[i] for i in sel]
    p.plot(xs, [c["h_ft"][i] for i in sel], label="altitude (cg)")
    gs = [max(0.0, (GS_ANTENNA_FT - x * FT_PER_NMI) * math.tan(math.radians(GS_ANGLE_DEG))) for x in xs]
    p.plot(xs, gs, "--", label=f"{GS_ANGLE_DEG:g} deg glide slope")
    p.set_xlabel("distance past threshold [nmi]")
    p.set_ylabel("h [ft]")
    p.set_title("vertical profile")
    p.legend()
    p.grid(True)

    p = ax[0][1]
    p.plot(xs, [c["cross_runway_ft"][i] for i in sel], label="aircraft")
    p.axhline(0.0, color="k", lw=0.8, label="localizer course")
    p.set_xlabel("distance past threshold [nmi]")
    p.set_ylabel("right of centreline [ft]")
    p.set_title("ground track")
    p.legend()
    p.grid(True)

    p = ax[1][0]
    p.plot(t, c["loc_dots"], label="localizer [dots]")
    p.plot(t, c["gs_dots"], label="glide slope [dots]")
    p.set_ylim(-2.2, 2.2)
    p.set_ylabel("deviation [dots, + fly left / fly down]")
    p.set_title("ILS deviations")
    p.legend()
    p.grid(True)

    p = ax[1][1]
    for k in ("theta_deg", "phi_deg", "alpha_deg", "gamma_deg"):
        p.plot(t, c[k], label=k)
    p.set_ylabel("deg")
    p.set_title("attitudes")
    p.legend()
    p.grid(True)

    p = ax[2][0]
    for k in ("elevator_deg", "stabilizer_deg", "aileron_deg", "rudder_deg", "spoiler_right_deg", "airbrake_deg"):
        p.plot(t, c[k], label=k)
    p.set_ylabel("deg")
    p.set_title("surfaces")
    p.legend(fontsize=8)
    p.grid(True)

    p = ax[2][1]
    p.plot(t, c["ve_kt"], label="Ve [kt]")
    p.plot(t, c["pilot_speed_cmd_kt"], "--", label="scenario pilot's speed target [kt]")
    p2 = p.twinx()
    p2.plot(t, c["thrust1_lbf"], "r", lw=0.8, label="thrust per engine [lbf]")
    p.set_title("speed and thrust (throttles: scenario pilot)")
    p.legend(loc="upper left")
    p2.legend(loc="upper right")
    p.grid(True)

    p = ax[3][0]
    p.step(t, c["ap_pitch_mode"], where="post", label="pitch mode")
    p.step(t, [v + 0.05 for v in c["ap_roll_mode"]], where="post", label="roll mode")
    p.set_yticks(range(4))
    p.set_yticklabels([f"{a} / {b}" for a, b in zip(PITCH_MODES, ROLL_MODES)], fontsize=8)
    p.set_xlabel("t [s]")
    p.set_title("autopilot modes (pitch / roll)")
    p.legend()
    p.grid(True)

    p = ax[3][1]
    p.plot(t, c["h_gear_ft"], label="main-gear height [ft]")
    p.plot(t, [-v for v in c["h_dot_fps"]], label="sink rate [ft/s]")
    p.plot(t, c["flap_deg"], label="flaps [deg]")
    p.plot(t, [50 * v for v in c["gear"]], label="gear (50 = down)")
    p.set_ylim(-5, 160)
    p.set_xlabel("t [s]")
    p.set_title("final approach, configuration")
    p.legend(fontsize=8)
    p.grid(True)

    fig.tight_layout()
    fig.savefig(a.output, dpi=80)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
