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
import csv
import json
import math
import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # tools/plot_common.py beside
import plot_common  # noqa: E402
from plot_common import finish, finite, read_json_object, save  # noqa: E402

FT_PER_NMI = 6076.12
FPS_PER_KT = 1852.0 / 3600.0 / 0.3048
ROOT = Path(__file__).resolve().parent.parent
ILS_YAML = ROOT / "tables" / "autopilot" / "ils.yaml"

# A scenario's default runway (environment.runway: tables/common/scenario_limits.yaml) and the
# touchdown box of issue 11 (tables/ground/landing.yaml), used when a summary does not carry
# "runway" or "touchdown.criteria".
_LENGTH_FT, _WIDTH_FT = plot_common.default_runway_ft()
DEFAULT_RUNWAY = {"threshold_north_ft": 0.0, "threshold_east_ft": 0.0, "heading_deg": 0.0,
                  "length_ft": _LENGTH_FT, "width_ft": _WIDTH_FT, "elevation_ft": 0.0}
DEFAULT_BOX_FT = plot_common.default_touchdown_box_ft()   # along min, max; lateral min, max

PITCH_MODES = ["attitude", "alt hold", "GS track", "flare", "go-around"]   # ap_pitch_mode 0..4
ROLL_MODES = ["attitude", "heading", "LOC armed", "LOC track"]             # ap_roll_mode 0..3
ROLL_MODE_BASE = len(PITCH_MODES) + 1   # roll modes drawn above the pitch modes in one panel

REQUIRED = ["t_s", "north_ft", "east_ft", "h_ft", "V_fps", "alpha_deg", "beta_deg", "phi_deg", "theta_deg",
            "psi_deg", "ve_kt", "thrust1_lbf", "thrust2_lbf", "thrust3_lbf", "thrust4_lbf", "elevator_deg",
            "stabilizer_deg", "aileron_deg", "rudder_deg", "spoiler_deg", "airbrake_deg", "flap_deg", "gear",
            "h_dot_fps", "gamma_deg", "h_gear_ft", "along_runway_ft", "cross_runway_ft", "loc_dots", "gs_dots",
            "ap_roll_mode", "ap_pitch_mode", "pilot_speed_cmd_kt", "wind_north_fps", "wind_east_fps",
            "wind_down_fps", "weight_on_wheels"]
# Used when present: ground speed, track and crab are computed from the positions without them,
# turbulence and gusts count as zero, the rest is left out.
OPTIONAL = ["ground_speed_kt", "track_deg", "crab_deg", "V_aero_fps", "turb_u_fps", "turb_v_fps", "turb_w_fps", "gust_u_fps",
            "gust_v_fps", "gust_w_fps", "weight_lbf", "cg_mac", "engine1_failed", "engine2_failed",
            "engine3_failed", "engine4_failed"]
MAX_ERRORS_PER_FILE = 10

# Touchdown figures shown for every run, in this order: (criterion / summary key, heading, decimals).
# The speed is KEAS when the criteria judge it (tables/ground/landing.yaml does), else airspeed.
TOUCHDOWN_COLUMNS = [("distance_past_threshold_ft", "past\nthr. [ft]", 0), ("lateral_offset_ft", "right\n[ft]", 1),
                     ("sink_rate_fps", "sink\n[ft/s]", 2), ("pitch_deg", "pitch\n[deg]", 1),
                     ("bank_deg", "bank\n[deg]", 1), ("crab_deg", "crab\n[deg]", 1)]
SPEED_COLUMNS = {"ve_kt": ("ve_kt", "KEAS\n[kt]", 1), "airspeed_kt": ("airspeed_kt", "airspeed\n[kt]", 1)}
PASS_COLOUR, FAIL_COLOUR = "#cdeccd", "#f5c2c2"



class Errors(plot_common.Errors):
    """Every input error, printed together before exiting 1."""

    def __init__(self):
        super().__init__(1)

def wrap180(a):
    return (a + 180.0) % 360.0 - 180.0


def read_csv(path, errors, np):
    """The needed columns of one run CSV as float arrays (an empty field is NaN), or None."""
    try:
        f = open(path, newline="", encoding="utf-8")
    except OSError as e:
        errors.add(path, f"cannot read the run CSV: {e.strerror}")
        return None
    with f:
        try:
            reader = csv.reader(f)
            header = next(reader, None)
            rows = list(reader)
        except (UnicodeDecodeError, csv.Error) as e:
            errors.add(path, f"not a readable CSV: {e}")
            return None
    if not header:
        errors.add(path, "empty file: no header line (is this a `b720 run ... -o` CSV?)")
        return None
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        names = ", ".join(f"'{c}'" for c in missing)
        errors.add(path, f"missing column{'s' if len(missing) > 1 else ''} {names}")
        errors.note(path, "plot_run.py reads the CSV of `b720 run scenario.yaml -o run.csv`")
        return None
    if not rows:
        errors.add(path, "no data rows after the header")
        return None
    wanted = [c for c in REQUIRED + OPTIONAL if c in header]
    index = {c: header.index(c) for c in wanted}
    data = {c: [] for c in wanted}
    count = 0
    for line, r in enumerate(rows, start=2):
        if len(r) != len(header):
            count += 1
            if count <= MAX_ERRORS_PER_FILE:
                errors.add(f"{path}:{line}:1", f"{len(r)} fields, the header has {len(header)}")
            continue
        for c, j in index.items():
            s = r[j]
            if s == "":
                data[c].append(math.nan)
                continue
            try:
                data[c].append(float(s))
            except ValueError:
                data[c].append(math.nan)
                count += 1
                if count <= MAX_ERRORS_PER_FILE:
                    col = sum(len(x) + 1 for x in r[:j]) + 1
                    errors.add(f"{path}:{line}:{col}", f"column '{c}': '{s}' is not a number")
    if count > MAX_ERRORS_PER_FILE:
        errors.note(path, f"{count - MAX_ERRORS_PER_FILE} more errors in this file not shown")
    if count:
        return None
    return {c: np.asarray(v, dtype=float) for c, v in data.items()}


def read_summary(path, errors):
    return read_json_object(path, errors, "the summary", "a `b720 run ... --summary` file")


def read_ils_geometry():
    """Glide-slope angle and antenna position from tables/autopilot/ils.yaml (their one home)."""
    try:
        import yaml
        entries = {e["id"]: e for e in yaml.safe_load(ILS_YAML.read_text(encoding="utf-8"))["entries"]}
        return float(entries["glideslope_angle"]["value"]), float(entries["glideslope_antenna_past_threshold"]["value"])
    except Exception as e:  # noqa: BLE001 - a plotting aid: say so and draw without the glide slope
        print(f"plot_run.py: note: no glide-slope line ({ILS_YAML}: {e})", file=sys.stderr)
        return None


class Run:
    """One run: its columns, its summary and what the panels derive from them."""

    def __init__(self, csv_path, cols, summary, np):
        self.path = Path(csv_path)
        self.c = cols
        self.s = summary or {}
        self.t = cols["t_s"]
        self.runway = self._runway(np)
        self._kinematics(np)
        self._wind(np)
        self._touchdown(np)
        self.criteria = self._criteria()

    def _runway(self, np):
        rw = dict(DEFAULT_RUNWAY)
        given = self.s.get("runway") if isinstance(self.s.get("runway"), dict) else {}
        for k in rw:
            if finite(given.get(k)):
                rw[k] = float(given[k])
        if not finite(given.get("heading_deg")):
            # The CSV's runway axes fix the heading: the track's angle in north/east less its angle
            # in along/cross, between the two rows farthest apart.
            c = self.c
            dn, de = c["north_ft"][-1] - c["north_ft"][0], c["east_ft"][-1] - c["east_ft"][0]
            da, dc = c["along_runway_ft"][-1] - c["along_runway_ft"][0], c["cross_runway_ft"][-1] - c["cross_runway_ft"][0]
            if math.hypot(dn, de) > 100.0 and all(map(math.isfinite, (dn, de, da, dc))):
                rw["heading_deg"] = wrap180(math.degrees(math.atan2(de, dn) - math.atan2(dc, da))) % 360.0
        return rw

    def _kinematics(self, np):
        c, t = self.c, self.t
        with np.errstate(all="ignore"):
            if len(t) > 1:
                vn, ve = np.gradient(c["north_ft"], t), np.gradient(c["east_ft"], t)
            else:
                vn = ve = np.full_like(t, math.nan)
            self.gs_kt = np.hypot(vn, ve) / FPS_PER_KT
            track = np.degrees(np.arctan2(ve, vn))
            track[~(self.gs_kt > 1.0)] = math.nan      # no track when (nearly) at rest
        if "ground_speed_kt" in c and np.isfinite(c["ground_speed_kt"]).any():
            self.gs_kt = c["ground_speed_kt"]
        if "track_deg" in c and np.isfinite(c["track_deg"]).any():
            track = c["track_deg"]
        self.track_deg = track
        if "crab_deg" in c and np.isfinite(c["crab_deg"]).any():
            self.crab_deg = c["crab_deg"]
        else:
            self.crab_deg = wrap180(c["psi_deg"] - track)
        h = self.runway["heading_deg"]
        self.psi_rel_deg = wrap180(c["psi_deg"] - h)
        self.track_rel_deg = wrap180(track - h)
        self.sink_fps = -c["h_dot_fps"]
        self.tas_kt = (c["V_aero_fps"] if "V_aero_fps" in c else c["V_fps"]) / FPS_PER_KT

    def _wind(self, np):
        """Wind at the aircraft in runway axes [kt]: mean, and mean plus turbulence and gusts."""
        c = self.c
        zero = np.zeros_like(self.t)
        u, v, w = ((np.nan_to_num(c.get(f"turb_{a}_fps", zero)) + np.nan_to_num(c.get(f"gust_{a}_fps", zero)))
                   for a in "uvw")
        ph, th, ps = (np.radians(c[k]) for k in ("phi_deg", "theta_deg", "psi_deg"))
        sf, cf, st, ct, sp, cp = np.sin(ph), np.cos(ph), np.sin(th), np.cos(th), np.sin(ps), np.cos(ps)
        # ned_R_b, 3-2-1 Euler angles: the body-axis turbulence as air velocity over the ground.
        tn = ct * cp * u + (sf * st * cp - cf * sp) * v + (cf * st * cp + sf * sp) * w
        te = ct * sp * u + (sf * st * sp + cf * cp) * v + (cf * st * sp - sf * cp) * w
        td = -st * u + sf * ct * v + cf * ct * w
        h = math.radians(self.runway["heading_deg"])
        ch, sh = math.cos(h), math.sin(h)

        def components(n, e, d):
            # headwind: air against the landing direction; crosswind: + blowing left to right
            # (a wind from the left); vertical: + up.
            return (-(n * ch + e * sh) / FPS_PER_KT, (-n * sh + e * ch) / FPS_PER_KT, -d / FPS_PER_KT)

        wn, we, wd = c["wind_north_fps"], c["wind_east_fps"], c["wind_down_fps"]
        self.head_kt, self.cross_kt, self.up_kt = components(wn, we, wd)
        self.head_tot_kt, self.cross_tot_kt, self.up_tot_kt = components(wn + tn, we + te, wd + td)
        self.has_turbulence = bool(np.any(np.abs(np.stack([u, v, w])) > 1e-9))
        self.wind_speed_kt = np.hypot(wn, we) / FPS_PER_KT
        self.wind_from_deg = np.degrees(np.arctan2(-we, -wn)) % 360.0

    def _touchdown(self, np):
        """t, along, cross of the touchdown, its row, and where it came from."""
        c, t = self.c, self.t
        td = self.s.get("touchdown")
        self.td_summary = td if isinstance(td, dict) else None
        if self.td_summary and finite(td.get("t_s")):
            self.td_t = float(td["t_s"])
            self.td_i = int(min(np.searchsorted(t, self.td_t), len(t) - 1))
            x, y = td.get("distance_past_threshold_ft"), td.get("lateral_offset_ft")
            self.td_x = float(x) if finite(x) else float(np.interp(self.td_t, t, c["along_runway_ft"]))
            self.td_y = float(y) if finite(y) else float(np.interp(self.td_t, t, c["cross_runway_ft"]))
            self.td_kind = "summary"
            return
        wow = c["weight_on_wheels"] > 0.5
        rise = np.flatnonzero(wow[1:] & ~wow[:-1]) + 1
        if self.s and "touchdown" in self.s and td is None:
            rise = rise[:0]                       # the summary says there was none
        if len(rise):
            i, self.td_kind = int(rise[0]), "weight on wheels"
        else:
            i, self.td_kind = len(t) - 1, "end of run"
        self.td_i, self.td_t = i, float(t[i])
        self.td_x, self.td_y = float(c["along_runway_ft"][i]), float(c["cross_runway_ft"][i])

    def _criteria(self):
        td = self.td_summary or {}
        crit = td.get("criteria")
        return {k: v for k, v in crit.items() if isinstance(v, dict)} if isinstance(crit, dict) else {}

    @property
    def touched_down(self):
        return self.td_kind != "end of run"

    def box(self):
        """The touchdown box (along min, max; lateral min, max) from the criteria, else the default."""
        a0, a1, l0, l1 = DEFAULT_BOX_FT
        d = self.criteria.get("distance_past_threshold_ft", {})
        lat = self.criteria.get("lateral_offset_ft", {})
        a0 = float(d["min"]) if finite(d.get("min")) else a0
        a1 = float(d["max"]) if finite(d.get("max")) else a1
        if finite(lat.get("max")) and not finite(lat.get("min")):
            l0, l1 = -abs(float(lat["max"])), abs(float(lat["max"]))   # a limit on |lateral|
        else:
            l0 = float(lat["min"]) if finite(lat.get("min")) else l0
            l1 = float(lat["max"]) if finite(lat.get("max")) else l1
        return a0, a1, l0, l1

    def touchdown_value(self, key):
        """A touchdown figure: the summary's (signed), else its criterion's, else the CSV's row."""
        if not self.touched_down:
            return None
        v = (self.td_summary or {}).get(key)
        if finite(v):
            return float(v)
        v = self.criteria.get(key, {}).get("value")
        if finite(v):
            return float(v)
        i = self.td_i
        row = {"distance_past_threshold_ft": self.td_x, "lateral_offset_ft": self.td_y,
               "sink_rate_fps": self.sink_fps[i], "pitch_deg": self.c["theta_deg"][i],
               "bank_deg": self.c["phi_deg"][i], "crab_deg": self.crab_deg[i], "airspeed_kt": self.tas_kt[i],
               "ve_kt": self.c["ve_kt"][i]}
        v = row.get(key)
        return float(v) if v is not None and math.isfinite(v) else None

    def scenario(self):
        s = self.s.get("scenario")
        return s if isinstance(s, str) and s else None

    def outcome(self):
        o = self.s.get("outcome")
        if isinstance(o, str) and o:
            return o
        st, msg = self.s.get("status"), self.s.get("message")
        if isinstance(st, str) and st:
            return f"status {st}" + (f" ({msg})" if isinstance(msg, str) and msg and msg != st else "")
        return None

    def conditions(self):
        cond = self.s.get("conditions")
        if isinstance(cond, str) and cond:
            return cond
        # Not in the summary: what the CSV says, marked as such.
        i, c, parts = self.td_i, self.c, []
        if math.isfinite(self.wind_speed_kt[i]) and self.wind_speed_kt[i] < 0.5:
            parts.append(f"calm at {'touchdown' if self.touched_down else 'the end'}")
        elif math.isfinite(self.wind_speed_kt[i]):
            parts.append(f"wind {self.wind_from_deg[i]:03.0f}/{self.wind_speed_kt[i]:.0f} kt at "
                         f"{'touchdown' if self.touched_down else 'the end'}")
        if "weight_lbf" in c and math.isfinite(c["weight_lbf"][0]):
            parts.append(f"{c['weight_lbf'][0]:.0f} lbf")
        if "cg_mac" in c and math.isfinite(c["cg_mac"][0]):
            parts.append(f"cg {c['cg_mac'][0]:.2f} MAC")
        return "; ".join(parts) + " (from the CSV)" if parts else ""

    def first_time(self, mask, np):
        idx = np.flatnonzero(mask)
        return float(self.t[idx[0]]) if len(idx) else None


# --- drawing ----------------------------------------------------------------------------------

STYLES = ["-", "--", ":", "-."]


def quantity_legend(ax, entries, **kw):
    """A legend of line styles in black: which quantity is which, whatever the run's colour."""
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color="k", ls=e[1], lw=e[2], marker=e[3] if len(e) > 3 else None,
                      mfc="w" if len(e) > 3 else None, label=e[0]) for e in entries]
    kw.setdefault("fontsize", 8)
    kw.setdefault("loc", "best")
    ax.legend(handles=handles, **kw)


def draw(runs, a, np, plt):
    from matplotlib.patches import Rectangle
    from matplotlib.lines import Line2D

    cmap = plt.get_cmap("tab10" if len(runs) <= 10 else "tab20")
    for k, r in enumerate(runs):
        r.colour = cmap(k % cmap.N)
        # Earlier runs drawn wider, so that identical stretches of two runs both show.
        r.widen = 1.0 + 0.8 * (len(runs) - 1 - k) / (len(runs) - 1) if 1 < len(runs) <= 4 else 1.0
    ils = read_ils_geometry()

    fig = plt.figure(figsize=(16, 22), layout="constrained")
    # Nested grids, one per block: constrained layout cannot place spans that do not line up.
    blocks = fig.add_gridspec(4, 1, height_ratios=[1.95, 1.1, 1.8, 1.7])
    g_app, g_rwy = blocks[0].subgridspec(2, 2), blocks[1].subgridspec(1, 2, width_ratios=[2, 1])
    g_zoom, g_full = blocks[2].subgridspec(2, 4), blocks[3].subgridspec(2, 3)
    ax_prof, ax_track, ax_ils, ax_wind = (fig.add_subplot(g_app[i, j]) for i in range(2) for j in range(2))
    ax_rwy, ax_tab = fig.add_subplot(g_rwy[0, 0]), fig.add_subplot(g_rwy[0, 1])
    zoom = [fig.add_subplot(g_zoom[i, j]) for i in range(2) for j in range(4)]
    full = [fig.add_subplot(g_full[i, j]) for i in range(2) for j in range(3)]

    # Title: scenario, outcome and conditions of each run.
    lines = []
    for r in runs[:4]:
        head = r.label + (f" ({r.scenario()})" if r.scenario() and r.scenario() != r.label else "")
        lines.append(" — ".join(x for x in (head, r.outcome(), r.conditions()) if x))
    if len(runs) > 4:
        lines.append(f"... and {len(runs) - 4} more runs (see the touchdown table)")
    fig.suptitle("b720 run" + ("s" if len(runs) > 1 else "") + ":  " + "\n".join(lines), fontsize=12,
                 fontweight="bold" if len(runs) == 1 else "normal")

    # --- approach, on distance past the threshold -------------------------------------------
    def sel(r):
        x = r.c["along_runway_ft"] / FT_PER_NMI
        m = np.isfinite(x) if a.last_nmi is None else (x >= -a.last_nmi)
        return x, m

    for r in runs:
        x, m = sel(r)
        ax_prof.plot(x[m], r.c["h_ft"][m], color=r.colour, lw=1.3 * r.widen, label=r.label)
        ax_track.plot(x[m], r.c["cross_runway_ft"][m], color=r.colour, lw=1.3 * r.widen)
        ax_ils.plot(x[m], r.c["loc_dots"][m], color=r.colour, lw=1.2 * r.widen, ls="-")
        ax_ils.plot(x[m], r.c["gs_dots"][m], color=r.colour, lw=1.2 * r.widen, ls="--")
        ax_wind.plot(x[m], r.head_kt[m], color=r.colour, lw=1.4 * r.widen, ls="-")
        ax_wind.plot(x[m], r.cross_kt[m], color=r.colour, lw=1.4 * r.widen, ls="--")
        if r.has_turbulence:
            ax_wind.plot(x[m], r.head_tot_kt[m], color=r.colour, lw=0.5 * r.widen, ls="-", alpha=0.45)
            ax_wind.plot(x[m], r.cross_tot_kt[m], color=r.colour, lw=0.5 * r.widen, ls="--", alpha=0.45)
        if np.any(np.abs(r.up_tot_kt[m]) > 1e-6):
            ax_wind.plot(x[m], r.up_tot_kt[m], color=r.colour, lw=0.8 * r.widen, ls=":")
        for ax, y in ((ax_prof, r.c["h_ft"][r.td_i]), (ax_track, r.td_y)):
            ax.plot([r.td_x / FT_PER_NMI], [y], "X" if r.touched_down else "o", color=r.colour, mec="k", ms=8)
    shown = [x[m] for x, m in map(sel, runs) if m.any()]
    xlo = min(float(np.nanmin(x)) for x in shown) if shown else -1.0
    xhi = max(float(np.nanmax(x)) for x in shown) if shown else 1.0
    if not xhi > xlo:
        xlo, xhi = xlo - 0.5, xhi + 0.5
    if ils:
        gs_deg, antenna_ft = ils
        elev = runs[0].runway["elevation_ft"]
        xs = np.linspace(xlo, xhi, 400)
        ax_prof.plot(xs, elev + np.maximum(0.0, (antenna_ft - xs * FT_PER_NMI) * math.tan(math.radians(gs_deg))),
                     "k--", lw=0.9, label=f"{gs_deg:g} deg glide slope")
    ax_prof.legend(fontsize=8 if len(runs) <= 6 else 7, ncol=1 if len(runs) <= 6 else 2 if len(runs) <= 12 else 3,
                   loc="upper right", title="runs (X: touchdown, o: end of run)", title_fontsize=8)
    finish(ax_prof, "Vertical profile against the glide slope", "distance past threshold [nmi]", "altitude of the cg [ft]")
    ax_track.axhline(0.0, color="k", lw=0.9)
    finish(ax_track, "Ground track against the localizer (black: course)", "distance past threshold [nmi]",
           "right of centreline [ft]")
    ax_ils.set_ylim(-2.3, 2.3)
    quantity_legend(ax_ils, [("localizer", "-", 1.2), ("glide slope", "--", 1.2)], loc="lower left")
    finish(ax_ils, "ILS deviations", "distance past threshold [nmi]", "dots (+ fly left / + fly down)")
    went = [("headwind", "-", 1.4), ("crosswind, + from the left", "--", 1.4)]
    if any(r.has_turbulence for r in runs):
        went.append(("thin: with turbulence and gusts", "-", 0.5))
    if any(np.any(np.abs(r.up_tot_kt) > 1e-6) for r in runs):
        went.append(("vertical, + up", ":", 0.8))
    quantity_legend(ax_wind, went)
    finish(ax_wind, "Wind at the aircraft, runway axes", "distance past threshold [nmi]", "kt")
    for ax in (ax_prof, ax_track, ax_ils, ax_wind):
        ax.set_xlim(xlo, xhi + 0.02 * (xhi - xlo))

    # --- runway plan view ---------------------------------------------------------------------
    rw = runs[0].runway
    length, width = rw["length_ft"], rw["width_ft"]
    # The runway, the box and what comes near them, within bounds: half a runway length beyond
    # either end and a runway width either side, so the 27 ft of the box stay visible. A touchdown
    # further off is drawn at the edge, pointing outwards, its figures in the legend.
    boxes = []
    for r in runs:
        if r.box() not in boxes:
            boxes.append(r.box())
    x_cap, half_cap = (-0.5 * length, 1.5 * length), 2.0 * width
    x0 = max(x_cap[0], min([-1500.0] + [r.td_x - 500.0 for r in runs]))
    x1 = min(x_cap[1], max([length + 500.0] + [r.td_x + 500.0 for r in runs]))
    half = max([0.75 * width] + [1.4 * max(abs(b[2]), abs(b[3])) for b in boxes] +
               [min(1.15 * abs(r.td_y), half_cap) for r in runs])
    for r in runs:
        x, y = r.c["along_runway_ft"], r.c["cross_runway_ft"]
        m = (x >= x0) & (x <= x1) & np.isfinite(y)
        if m.any():
            half = max(half, min(1.1 * float(np.max(np.abs(y[m]))), half_cap))
    seen = set()
    for r in runs:
        key = (r.runway["length_ft"], r.runway["width_ft"])
        if key in seen:
            continue
        seen.add(key)
        L, W = key
        ax_rwy.add_patch(Rectangle((0.0, -W / 2), L, W, fc="0.85", ec="k", lw=1.0, zorder=0))
        ax_rwy.plot([0.0, L], [0.0, 0.0], color="w", lw=1.2, ls=(0, (8, 6)), zorder=1)
        ax_rwy.plot([0.0, 0.0], [-W / 2, W / 2], color="k", lw=2.5, zorder=1)
    for k, (a0, a1, l0, l1) in enumerate(boxes):
        ax_rwy.add_patch(Rectangle((a0, l0), a1 - a0, l1 - l0, fc="#4caf50", alpha=0.30, ec="#1b5e20", lw=1.2,
                                   zorder=2, label=f"touchdown box {a0:.0f}-{a1:.0f} ft, {l0:+.0f}..{l1:+.0f} ft"
                                   if k < 3 else None))
    if ils:
        ax_rwy.axvline(ils[1], color="0.4", lw=0.8, ls=":", zorder=1)
        ax_rwy.annotate("glide-slope antenna", (ils[1], half), fontsize=7, color="0.3", ha="left",
                        xytext=(3, -3), textcoords="offset points", va="top")
    for k, r in enumerate(runs):
        x, y = r.c["along_runway_ft"], r.c["cross_runway_ft"]
        before = r.t <= r.td_t
        ax_rwy.plot(np.where(before, x, np.nan), np.where(before, y, np.nan), color=r.colour, lw=1.4 * r.widen, zorder=3)
        ax_rwy.plot(np.where(~before, x, np.nan), np.where(~before, y, np.nan), color=r.colour, lw=1.0 * r.widen, ls=":",
                    zorder=3)
        what = "touchdown" if r.touched_down else "end of run, no touchdown"
        px, py = min(max(r.td_x, x0 + 0.01 * (x1 - x0)), x1 - 0.01 * (x1 - x0)), min(max(r.td_y, -0.96 * half), 0.96 * half)
        off = "" if (px, py) == (r.td_x, r.td_y) else " (off the plot)"
        mk = ("X" if r.touched_down else "o") if not off else \
            (">" if r.td_x > px else "<" if r.td_x < px else "^" if r.td_y > py else "v")
        ax_rwy.plot([px], [py], mk, color=r.colour, mec="k", ms=11, zorder=4, clip_on=False,
                    label=f"{r.label}: {what} {number(r.td_x, 0)} ft past, {signed(r.td_y, 1)} ft{off}" if len(runs) <= 6 else None)
    ax_rwy.set_xlim(x0, x1)
    ax_rwy.set_ylim(-half, half)
    handles, _ = ax_rwy.get_legend_handles_labels()
    if len(runs) > 6:
        handles.append(Line2D([], [], marker="X", ls="", color="0.5", mec="k", ms=9, label="touchdown"))
    handles.append(Line2D([], [], color="0.5", ls=":", label="after touchdown"))
    ax_rwy.legend(handles=handles, fontsize=8, loc="lower right", framealpha=0.9)
    finish(ax_rwy, "Runway plan view", "distance past threshold [ft]", "right of centreline [ft]")

    # Touchdown figures against the criteria.
    draw_table(ax_tab, runs)

    # --- last seconds before touchdown ---------------------------------------------------------
    after_s = max(2.0, min(10.0, max(float(r.t[-1]) - r.td_t for r in runs)))
    zoom_specs = [
        ("Main-gear height", "ft", [("h_gear_ft", "-")]),
        ("Sink rate", "ft/s", [("sink", "-")]),
        ("Pitch and bank", "deg", [("theta_deg", "-"), ("phi_deg", "--")]),
        ("Lateral offset", "right of centreline [ft]", [("cross_runway_ft", "-")]),
        ("Heading and track, from runway heading", "deg", [("psi_rel", "-"), ("track_rel", "--")]),
        ("Crab and sideslip", "deg", [("crab", "-"), ("beta_deg", "--")]),
        ("Wind at the aircraft, runway axes", "kt", [("head", "-"), ("cross", "--")]),
        ("Speeds", "kt", [("ve_kt", "-"), ("gs", "--")]),
    ]
    series = {"sink": lambda r: r.sink_fps, "psi_rel": lambda r: r.psi_rel_deg, "track_rel": lambda r: r.track_rel_deg,
              "crab": lambda r: r.crab_deg, "head": lambda r: r.head_kt, "cross": lambda r: r.cross_kt,
              "gs": lambda r: r.gs_kt}
    for ax, (title, unit, keys) in zip(zoom, zoom_specs):
        lo, hi = math.inf, -math.inf
        for r in runs:
            tt = r.t - r.td_t
            m = (tt >= -a.last_s - 1.0) & (tt <= after_s + 1.0)
            for key, ls in keys:
                y = series[key](r) if key in series else r.c[key]
                ax.plot(tt[m], y[m], color=r.colour, ls=ls, lw=1.3 * r.widen)
                if key in ("head", "cross") and r.has_turbulence:
                    yt = r.head_tot_kt if key == "head" else r.cross_tot_kt
                    ax.plot(tt[m], yt[m], color=r.colour, ls=ls, lw=0.5 * r.widen, alpha=0.45)
                w = y[m & (tt >= -a.last_s) & (tt <= after_s)]
                w = w[np.isfinite(w)]
                if len(w):
                    lo, hi = min(lo, float(w.min())), max(hi, float(w.max()))
        ax.axvline(0.0, color="k", lw=0.8, alpha=0.6)
        ax.set_xlim(-a.last_s, after_s)
        if math.isfinite(lo):
            pad = max(0.08 * (hi - lo), 0.5)
            ax.set_ylim(lo - pad, hi + pad)
        finish(ax, title, "t from touchdown [s]", unit)
    z_gear, z_sink, z_att, z_lat, z_hdg, z_crab, z_wind, z_spd = zoom
    # Flare and go-around engagement on the gear height.
    for r in runs:
        for mode, mk in ((3, "v"), (4, "^")):
            t_on = r.first_time(r.c["ap_pitch_mode"] == mode, np)
            if t_on is not None:
                z_gear.plot([t_on - r.td_t], [np.interp(t_on, r.t, r.c["h_gear_ft"])], mk, color=r.colour, mec="k", ms=8)
    quantity_legend(z_gear, [("flare engaged", "", 1.0, "v"), ("go-around engaged", "", 1.0, "^")], loc="upper right")
    sink_max = [r.criteria.get("sink_rate_fps", {}).get("max") for r in runs]
    sink_max = sorted({float(v) for v in sink_max if finite(v)})
    for v in sink_max:
        z_sink.axhline(v, color="#c62828", lw=1.0, ls="-.")
        z_sink.annotate(f"touchdown limit {v:g} ft/s", (-a.last_s, v), xytext=(4, 3), textcoords="offset points",
                        fontsize=7, color="#c62828")
    quantity_legend(z_att, [("pitch", "-", 1.3), ("bank", "--", 1.3)])
    a0, a1, l0, l1 = boxes[0]
    lo, hi = z_lat.get_ylim()
    z_lat.set_ylim(min(lo, 1.25 * l0), max(hi, 1.25 * l1))   # the box's sides always in view
    for v in (l0, l1):
        z_lat.axhline(v, color="#1b5e20", lw=1.0, ls="-.")
    for v in (-width / 2, width / 2):
        z_lat.axhline(v, color="k", lw=0.9, ls=":")
    quantity_legend(z_lat, [("touchdown box", "-.", 1.0), ("runway edge", ":", 0.9)])
    z_lat.get_legend().get_lines()[0].set_color("#1b5e20")
    if max(abs(v) for v in z_lat.get_ylim()) > 2.0 * width:
        # A run far off would flatten the others: linear across the runway, logarithmic beyond.
        from matplotlib.ticker import FuncFormatter
        z_lat.set_yscale("symlog", linthresh=width / 2, linscale=1.5)
        top = max(abs(v) for v in z_lat.get_ylim())
        ticks = sorted({0.0, l0, l1, -width / 2, width / 2} |
                       {sg * 10.0 ** k for k in range(2, 7) for sg in (-1, 1) if width < 10.0 ** k <= top})
        z_lat.set_yticks(ticks)
        z_lat.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        z_lat.set_title(f"Lateral offset (logarithmic beyond ±{width / 2:g} ft)", fontsize=10, loc="left")
    quantity_legend(z_hdg, [("heading", "-", 1.3), ("ground track", "--", 1.3)])
    quantity_legend(z_crab, [("crab (heading - track, + nose right)", "-", 1.3), ("sideslip beta", "--", 1.3)])
    went = [("headwind", "-", 1.3), ("crosswind, + from the left", "--", 1.3)]
    if any(r.has_turbulence for r in runs):
        went.append(("thin: with turbulence", "-", 0.5))
    quantity_legend(z_wind, went)
    quantity_legend(z_spd, [("equivalent airspeed", "-", 1.3), ("ground speed", "--", 1.3)])

    # --- whole run, on time --------------------------------------------------------------------
    f_modes, f_speed, f_thrust, f_pitch, f_lat, f_conf = full
    f_gear = f_conf.twinx()   # the gear on its own scale: 50 would sit on flaps 50
    for k, r in enumerate(runs):
        off = 0.12 * k / max(1, len(runs) - 1) if len(runs) > 1 else 0.0
        f_modes.step(r.t, r.c["ap_pitch_mode"] + off, where="post", color=r.colour, lw=1.3 * r.widen)
        f_modes.step(r.t, r.c["ap_roll_mode"] + ROLL_MODE_BASE + off, where="post", color=r.colour, lw=1.3 * r.widen)
        f_speed.plot(r.t, r.c["ve_kt"], color=r.colour, lw=1.3 * r.widen)
        f_speed.plot(r.t, r.c["pilot_speed_cmd_kt"], color=r.colour, lw=1.0 * r.widen, ls="--")
        thrusts = [r.c[f"thrust{e}_lbf"] for e in range(1, 5)]
        r.thrust_split = any(not np.allclose(th, thrusts[0], equal_nan=True) for th in thrusts[1:])
        for e, th in enumerate(thrusts if r.thrust_split else thrusts[:1]):
            f_thrust.plot(r.t, th / 1000.0, color=r.colour, lw=1.2 * r.widen, ls=STYLES[e])
        for e in range(1, 5):
            col = r.c.get(f"engine{e}_failed")
            t_f = r.first_time(col > 0.5, np) if col is not None else None
            if t_f is not None:
                f_thrust.axvline(t_f, color=r.colour, lw=0.8 * r.widen, ls=":")
                f_thrust.annotate(f"engine {e} fails", (t_f, 1.0), xycoords=("data", "axes fraction"),
                                  xytext=(3, -12), textcoords="offset points", fontsize=7, color=r.colour)
        f_pitch.plot(r.t, r.c["elevator_deg"], color=r.colour, lw=1.2 * r.widen, ls="-")
        f_pitch.plot(r.t, r.c["stabilizer_deg"], color=r.colour, lw=1.2 * r.widen, ls="--")
        f_lat.plot(r.t, r.c["aileron_deg"], color=r.colour, lw=1.2 * r.widen, ls="-")
        f_lat.plot(r.t, r.c["rudder_deg"], color=r.colour, lw=1.2 * r.widen, ls="--")
        f_lat.plot(r.t, r.c["spoiler_deg"], color=r.colour, lw=1.0 * r.widen, ls=":")
        f_conf.plot(r.t, r.c["flap_deg"], color=r.colour, lw=1.3 * r.widen, ls="-")
        f_conf.plot(r.t, r.c["airbrake_deg"], color=r.colour, lw=1.2 * r.widen, ls="--")
        f_gear.plot(r.t, r.c["gear"], color=r.colour, lw=1.0 * r.widen, ls=":")
    ticks = list(range(len(PITCH_MODES))) + [ROLL_MODE_BASE + k for k in range(len(ROLL_MODES))]
    f_modes.set_yticks(ticks)
    f_modes.set_yticklabels([f"pitch: {m}" for m in PITCH_MODES] + [f"roll: {m}" for m in ROLL_MODES], fontsize=8)
    f_modes.set_ylim(-0.5, ROLL_MODE_BASE + len(ROLL_MODES) - 0.5)
    f_modes.axhline(len(PITCH_MODES), color="k", lw=0.6)
    finish(f_modes, "Autopilot modes", "t [s]")
    quantity_legend(f_speed, [("equivalent airspeed", "-", 1.3), ("scenario pilot's speed target", "--", 1.0)])
    finish(f_speed, "Speed (throttles: scenario pilot)", "t [s]", "kt")
    if any(r.thrust_split for r in runs):
        quantity_legend(f_thrust, [(f"engine {e}", STYLES[e - 1], 1.2) for e in range(1, 5)], ncol=2)
        finish(f_thrust, "Thrust per engine", "t [s]", "1000 lbf")
    else:
        finish(f_thrust, "Thrust per engine (all four alike)", "t [s]", "1000 lbf")
    quantity_legend(f_pitch, [("elevator", "-", 1.2), ("stabilizer", "--", 1.2)])
    finish(f_pitch, "Pitch surfaces", "t [s]", "deg")
    quantity_legend(f_lat, [("aileron", "-", 1.2), ("rudder", "--", 1.2), ("spoilers, + right wing up", ":", 1.0)])
    finish(f_lat, "Lateral-directional surfaces", "t [s]", "deg")
    quantity_legend(f_conf, [("flaps [deg]", "-", 1.3), ("speed brakes [deg]", "--", 1.2), ("gear (right axis)", ":", 1.0)])
    finish(f_conf, "Configuration", "t [s]", "deg")
    f_gear.set_ylim(-0.05, 1.6)
    f_gear.set_yticks([0.0, 1.0])
    f_gear.set_yticklabels(["up", "down"], fontsize=8)
    f_gear.set_ylabel("gear", fontsize=9)

    # The lateral exaggeration, now that the layout fixes the panel's size.
    fig.canvas.draw()
    bb = ax_rwy.get_window_extent()
    if bb.width > 0 and bb.height > 0:
        exaggeration = ((x1 - x0) / bb.width) / ((2 * half) / bb.height)   # ft per pixel, along over across
        ax_rwy.set_title(f"Runway plan view (lateral scale x{exaggeration:.0f}; X: touchdown)", fontsize=10, loc="left")
    return fig


def number(v, decimals):
    text = f"{v:.{decimals}f}"
    return text[1:] if text.startswith("-") and float(text) == 0.0 else text   # no "-0.00"


def signed(v, decimals):
    text = number(v, decimals)
    return text if text.startswith("-") else "+" + text


def limits_text(c):
    lo, hi = c.get("min"), c.get("max")
    if finite(lo) and finite(hi):
        return f"±{hi:g}" if lo == -hi else f"{lo:g}–{hi:g}"
    if finite(hi):
        return f"≤ {hi:g}"
    if finite(lo):
        return f"≥ {lo:g}"
    return ""


def wrap_words(text, width):
    out, line = [], ""
    for w in text.split():
        if line and len(line) + 1 + len(w) > width:
            out.append(line)
            line = w
        else:
            line = f"{line} {w}" if line else w
    return "\n".join(out + [line])


def draw_table(ax, runs):
    """The touchdown figures of each run, coloured by its criteria; a first row gives the limits."""
    ax.axis("off")
    speed = SPEED_COLUMNS["ve_kt" if any("ve_kt" in r.criteria for r in runs) else "airspeed_kt"]
    shown = list(TOUCHDOWN_COLUMNS) + [speed]
    extra = sorted({k for r in runs for k in r.criteria} - {k for k, _, _ in shown})
    cols = shown + [(k, wrap_words(k.replace("_", " "), 9), 2) for k in extra]
    header = [h for _, h, _ in cols] + ["outcome"]
    judged = [r for r in runs if r.criteria]
    cells, colours, labels = [], [], []
    if judged:
        crit = judged[0].criteria
        cells.append([limits_text(crit.get(k, {})) for k, _, _ in cols] + [""])
        colours.append(["0.95"] * len(header))
        differ = any({k: limits_text(v) for k, v in r.criteria.items()} != {k: limits_text(v) for k, v in crit.items()}
                     for r in judged)
        labels.append("limits" + (f" ({judged[0].label})" if differ else ""))
    for r in runs:
        row, rc = [], []
        for key, _, dec in cols:
            v = r.touchdown_value(key)
            row.append("—" if v is None else number(v, dec))
            ok = r.criteria.get(key, {}).get("pass")
            rc.append(PASS_COLOUR if ok is True else FAIL_COLOUR if ok is False else "white")
        o = r.s.get("outcome")
        if isinstance(o, str) and o:
            row.append(wrap_words(o.replace("_", " "), 15))
            rc.append(PASS_COLOUR if o == "landed" else FAIL_COLOUR)
        else:   # no judged outcome: the status, uncoloured
            st = r.s.get("status")
            row.append(f"({st})" if isinstance(st, str) and st else "—")
            rc.append("white")
        cells.append(row)
        colours.append(rc)
        labels.append(r.label)
    # Inside the axes (bbox), so that the layout keeps it in its slot; the run labels and the
    # outcome wider than the figures.
    height = min(1.0, 0.13 * (len(cells) + 1))
    t = ax.table(cellText=cells, cellColours=colours, colLabels=header, rowLabels=labels,
                 cellLoc="center", bbox=[0.0, 1.0 - height, 1.0, height])
    t.auto_set_font_size(False)
    t.set_fontsize(8 if len(cells) <= 9 else 6)
    widths = {-1: 2.4, 0: 1.3, len(header) - 1: 1.9}
    first_run_row = 2 if judged else 1
    for (i, j), cell in t.get_celld().items():
        cell.set_width(widths.get(j, 1.0))
        if i == 0:
            cell.get_text().set_fontweight("bold")
        elif i < first_run_row:
            cell.get_text().set_fontstyle("italic")
        elif j == -1:
            cell.get_text().set_color(runs[i - first_run_row].colour)
            cell.get_text().set_fontweight("bold")
    ax.set_title("Touchdown" + (" against the criteria (green pass, red fail)" if judged
                                else " (the summary has no criteria)"), fontsize=10, loc="left")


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
