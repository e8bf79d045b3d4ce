"""Reading the inputs of tools/plot_run.py: a run CSV's columns as float arrays, its JSON summary and
the ILS geometry, every error located and collected (house style, section 4)."""
import csv
import math
import sys
from pathlib import Path

import plot_common
from plot_common import read_json_object

ROOT = Path(__file__).resolve().parent.parent
ILS_YAML = ROOT / "tables" / "autopilot" / "ils.yaml"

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


class Errors(plot_common.Errors):
    """Every input error, printed together before exiting 1."""

    def __init__(self):
        super().__init__(1)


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
