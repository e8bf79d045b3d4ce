#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The approach-capture set (issue 24 items 6 and 7): writes its scenarios into scenarios/captures/
from scenarios/campaigns/final_approach.yaml, flies each with `b720 run`, and prints the table of
docs/autoland.md "Captures, alerts and shear" from the CSVs and summaries.

    tools/approach_captures.py --b720 build/b720 --out out/captures [--write-scenarios] [--only NAME]

Cases: localizer intercepts of 30/45/60/90 deg from either side, joining the centreline at 8 and
15 nmi; the glide slope from 1, 2 and 3 dots above with GS AUTO and with GS MAN; a microburst
centred 4, 2 and 1 nmi before the threshold; go-arounds commanded at 30, 50, 100 and 200 ft.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NMI_FT = 6076.12


def table_value(path, entry):
    with open(os.path.join(ROOT, path)) as f:
        for e in yaml.safe_load(f)["entries"]:
            if e["id"] == entry:
                return float(e["value"])
    raise KeyError(entry)


GS_DEG = table_value("tables/autopilot/ils.yaml", "glideslope_angle")
GS_ANTENNA_FT = table_value("tables/autopilot/ils.yaml", "glideslope_antenna_past_threshold")
GS_RELEASE_DOTS = table_value("tables/autopilot/approach_guard.yaml", "gs_limit_release")  # "on the beam"
GS_DOT_DEG = table_value("tables/autopilot/ils.yaml", "glideslope_full_scale") / table_value("tables/autopilot/ils.yaml", "receiver_full_scale_dots")


def base():
    with open(os.path.join(ROOT, "scenarios/campaigns/final_approach.yaml")) as f:
        s = yaml.safe_load(f)
    # Gear down from the start (the cases start inside the base's 72,000 ft gear event).
    s["events"] = [e for e in s["events"] if "range_to_threshold_below_ft" not in e.get("when", {})]
    s["events"][0]["do"].append({"gear": "down"})
    s["simulation"]["duration_s"] = 900
    return s


def intercept(angle, side, rng_nmi):
    s = base()
    lead_ft = 4 * NMI_FT  # straight in along the intercept track for 4 nmi before it meets the centreline
    sign = -1.0 if side == "left" else 1.0
    s["initial"]["trim"]["heading_deg"] = (angle if side == "left" else -angle) % 360
    s["initial"]["trim"]["altitude_ft"] = 2000 if rng_nmi <= 8 else 3000  # below the glide slope at the join
    s["initial"]["north_ft"] = round(-rng_nmi * NMI_FT - lead_ft * math.cos(math.radians(angle)), 1)
    s["initial"]["east_ft"] = round(sign * lead_ft * math.sin(math.radians(angle)), 1)
    s["description"] = f"{angle} deg localizer intercept from the {side}, joining the centreline {rng_nmi} nmi out (issue 24 item 6)"
    return s


def glideslope_above(dots, selector):
    s = base()
    north = -10 * NMI_FT
    s["initial"]["north_ft"] = north
    s["initial"]["trim"]["altitude_ft"] = round((GS_ANTENNA_FT - north) * math.tan(math.radians(GS_DEG + dots * GS_DOT_DEG)))
    sel = [{"select": "localizer"}, {"select": "alt_hold"}, {"select": "gs_auto"}] if selector == "gs_auto" else [{"select": "localizer"}, {"select": "gs_man"}]
    s["events"][0]["do"] = [{"engage": ["pitch", "roll", "yaw"]}] + sel + [{"gear": "down"}]
    # Landing configuration from the start (flaps 50, gear down, 140 KEAS): the capture from above
    # is judged alone, not with the deceleration and flap transient the base adds at the capture.
    s["initial"]["trim"].update({"keas": 140, "flaps_deg": 50, "gear": "down"})
    s["pilot"]["speed_hold_keas"] = 140
    s["events"] = [e for e in s["events"] if e.get("when", {}).get("mode_engaged") != "glideslope"]
    s["description"] = f"glide slope from {dots} dot(s) above at 10 nmi with {selector.upper().replace('_', ' ')} (issue 24 item 6)"
    return s


def microburst(at_nmi):
    s = base()
    s["environment"]["microburst"] = {"center_north_ft": round(-at_nmi * NMI_FT, 1), "center_east_ft": 0.0}
    s["description"] = f"a microburst (the model's default: R 3,000 ft, 30 kt outflow at 250 ft) centred {at_nmi} nmi before the threshold (issue 24 item 7)"
    return s


def go_around(h_ft):
    s = base()
    s["events"].append({"name": "ga", "when": {"altitude_below_ft": h_ft}, "do": [{"go_around": True}]})
    s["events"].append({"after": {"event": "ga", "delay_s": 8}, "do": [{"gear": "up"}]})
    s["events"].append({"after": "ga", "when": {"altitude_above_ft": 1000}, "do": [{"flaps_deg": 30}, {"speed_keas": 160}]})
    s["events"].append({"after": "ga", "when": {"altitude_above_ft": 2500}, "do": [{"select": "alt_hold"}, {"speed_keas": 180}]})
    s["description"] = f"go-around commanded at {h_ft} ft (issue 24 item 6: height loss)"
    return s


def cases():
    c = {}
    for rng in (8, 15):
        for angle in (30, 45, 60, 90):
            for side in ("left", "right"):
                c[f"intercept_{angle}_{side}_{rng}nmi"] = ("intercept", intercept(angle, side, rng))
    for sel in ("gs_auto", "gs_man"):
        for dots in (1, 2, 3):
            c[f"above_{dots}dot_{sel}"] = ("glideslope", glideslope_above(dots, sel))
    for at in (4, 2, 1):
        c[f"microburst_{at}nmi"] = ("shear", microburst(at))
    for h in (30, 50, 100, 200):
        c[f"go_around_{h}ft"] = ("go_around", go_around(h))
    for name, (_, s) in c.items():
        s["name"] = name
    return c


def read_csv(path):
    with open(path) as f:
        r = csv.DictReader(f)
        return [{k: float(v) for k, v in row.items() if v not in ("", None) and k in KEEP} for row in r]


KEEP = {"t_s", "h_ft", "h_gear_ft", "theta_deg", "h_dot_fps", "n_z", "loc_dots", "gs_dots", "cross_runway_ft", "alpha_deg", "ve_kt", "ap_theta_cmd_deg"}


def measure(kind, name, rows, summ):
    m = {"case": name, "outcome": summ["outcome"]}
    alerts = summ.get("alerts", [])
    m["alerts"] = "; ".join(f"{a['what']} at {a['t_s']:.0f} s" for a in alerts) or "none"
    m["go_around"] = summ.get("go_around_reason") or "-"
    lost = sum(1 for a in alerts if a["what"] == "localizer lost")
    m["loc_lost"] = lost
    td = summ.get("touchdown")
    m["touchdown"] = (f"{td['distance_past_threshold_ft']:.0f} ft, {td['lateral_offset_ft']:.1f} ft, {td['sink_rate_fps']:.1f} ft/s" if td else "-")
    if kind == "intercept":
        y0 = rows[0]["cross_runway_ft"]
        crossed = False
        over = 0.0
        for r in rows:
            if r["h_gear_ft"] < 1000:
                break
            if not crossed and (r["cross_runway_ft"] > 0) != (y0 > 0):
                crossed = True
            if crossed and (r["cross_runway_ft"] > 0) != (y0 > 0):
                over = max(over, abs(r["loc_dots"]))
        m["overshoot_dots"] = f"{over:.2f}"
        t_loc = summ["mode_engaged_t_s"].get("localizer")
        m["t_loc_s"] = f"{t_loc:.1f}" if t_loc is not None else "never"
    if kind == "glideslope":
        t_gs = summ["mode_engaged_t_s"].get("glideslope")
        seg = [r for r in rows if r["h_gear_ft"] > 1000]
        m["theta_min_deg"] = f"{min(r['theta_deg'] for r in seg):.1f}"
        m["sink_max_fps"] = f"{max(-r['h_dot_fps'] for r in seg):.1f}"
        m["n_z_min"] = f"{min(r['n_z'] for r in seg):.2f}"
        m["n_z_max"] = f"{max(r['n_z'] for r in seg):.2f}"
        cmd = [(r["t_s"], r["ap_theta_cmd_deg"]) for r in rows if r["t_s"] <= 60]
        m["theta_cmd_rate_max_degps"] = f"{max(abs(b[1] - a[1]) / (b[0] - a[0]) for a, b in zip(cmd, cmd[1:])):.2f}"
        on = next((r["t_s"] for r in rows if abs(r["gs_dots"]) < GS_RELEASE_DOTS and r["t_s"] > 5), None)
        m["on_beam_s"] = f"{on:.0f}" if on is not None else "never"
    if kind in ("go_around", "shear"):
        t_ga = summ["mode_engaged_t_s"].get("go_around")
        if t_ga is not None:
            h0 = next(r["h_gear_ft"] for r in rows if r["t_s"] >= t_ga)
            hmin = min(r["h_gear_ft"] for r in rows if r["t_s"] >= t_ga)
            m["height_loss_ft"] = f"{h0 - hmin:.0f} (from {h0:.0f} to {hmin:.0f})"
            m["alpha_max_deg"] = f"{max(r['alpha_deg'] for r in rows if r['t_s'] >= t_ga):.1f}"
        else:
            m["height_loss_ft"] = "-"
    return m


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--b720", default=os.path.join(ROOT, "build/b720"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build/captures"))
    ap.add_argument("--write-scenarios", action="store_true", help="(re)write scenarios/captures/*.yaml")
    ap.add_argument("--only", default="", help="fly only the cases whose name contains this")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    sdir = os.path.join(ROOT, "scenarios/captures")
    results = []
    for name, (kind, s) in cases().items():
        if a.only and a.only not in name:
            continue
        path = os.path.join(sdir, name + ".yaml")
        if a.write_scenarios:
            os.makedirs(sdir, exist_ok=True)
            with open(path, "w") as f:
                f.write("# Generated by tools/approach_captures.py --write-scenarios from scenarios/campaigns/final_approach.yaml.\n")
                yaml.safe_dump(s, f, sort_keys=False, width=120)
        csv_path, js = os.path.join(a.out, name + ".csv"), os.path.join(a.out, name + ".json")
        subprocess.run([a.b720, "run", path, "-o", csv_path, "--summary", js], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(js) as f:
            summ = json.load(f)
        m = measure(kind, name, read_csv(csv_path), summ)
        results.append((kind, m))
        print(json.dumps(m), file=sys.stderr)
    for kind in ("intercept", "glideslope", "shear", "go_around"):
        rows = [m for k, m in results if k == kind]
        if not rows:
            continue
        keys = list(rows[0].keys())
        print("\n| " + " | ".join(keys) + " |")
        print("|" + "---|" * len(keys))
        for m in rows:
            print("| " + " | ".join(str(m[k]) for k in keys) + " |")


if __name__ == "__main__":
    main()
