"""tools/plot_run.py and its parts (tools/plot_run_*.py) on small synthetic runs: one run, overlaid runs
with summaries old and new, and the errors that name their file. Skipped when matplotlib is missing
(apt-get install python3-matplotlib).
"""
import importlib.util
import json
import math
import os
import struct
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib")

TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "plot_run.py")
_spec = importlib.util.spec_from_file_location("plot_run", TOOL)
plot_run = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(plot_run)
# Its parts, importable once plot_run.py has put tools/ on sys.path.
import plot_run_derived  # noqa: E402
import plot_run_read  # noqa: E402

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def synthetic_run(path, cross_wind_kt=0.0, touch_down=True, drop=(), path_columns=False):
    """A 3 deg final at 10 Hz from 2 nmi, touching down at the glide-slope antenna, rolling 10 s;
    with path_columns, the CSV's ground_speed_kt, track_deg and crab_deg (else computed)."""
    extra = ["V_aero_fps", "turb_u_fps", "weight_lbf", "cg_mac"]
    extra += ["ground_speed_kt", "track_deg", "crab_deg"] if path_columns else []
    columns = [c for c in plot_run_read.REQUIRED + extra if c not in drop]
    v_fps, tan_gs = 230.0, math.tan(math.radians(3.0))
    t_end = 70.0 if touch_down else 40.0
    lines = [",".join(columns)]
    for k in range(int(t_end * 10) + 1):
        t = k / 10.0
        along = -11000.0 + v_fps * t
        h = max(0.0, (1000.0 - along) * tan_gs)
        on_ground = h == 0.0
        crab = -math.degrees(math.atan2(cross_wind_kt * plot_run_derived.FPS_PER_KT, v_fps))
        values = dict(t_s=t, north_ft=along, east_ft=5.0 * math.sin(t / 10.0), h_ft=h + 8.0, h_gear_ft=h,
                      V_fps=v_fps, V_aero_fps=v_fps, ve_kt=v_fps / plot_run_derived.FPS_PER_KT, along_runway_ft=along,
                      cross_runway_ft=5.0 * math.sin(t / 10.0), h_dot_fps=0.0 if on_ground else -v_fps * tan_gs,
                      theta_deg=2.5, psi_deg=crab, gamma_deg=0.0 if on_ground else -3.0, flap_deg=50.0, gear=1.0,
                      ap_roll_mode=3, ap_pitch_mode=3 if h < 50.0 else 2,
                      pilot_speed_cmd_kt=140.0 if t <= 60.0 else "",   # "not applicable" is an empty field
                      wind_east_fps=cross_wind_kt * plot_run_derived.FPS_PER_KT, weight_on_wheels=1.0 if on_ground else 0.0,
                      thrust1_lbf=3000.0, thrust2_lbf=3000.0, thrust3_lbf=3000.0, thrust4_lbf=3000.0,
                      weight_lbf=185000.0, cg_mac=0.25, turb_u_fps=0.5 * math.sin(3.0 * t),
                      ground_speed_kt=v_fps / plot_run_derived.FPS_PER_KT, track_deg=0.0, crab_deg=crab)
        row = {c: values.get(c, 0.0) for c in columns}
        lines.append(",".join(str(row[c]) for c in columns))
    path.write_text("\n".join(lines) + "\n")
    return path


def new_summary(name, lateral_ft):
    """A summary with the keys issue 11 adds: outcome, conditions, runway, touchdown.criteria."""
    def crit(v, lo, hi, unit):
        return {"value": v, "min": lo, "max": hi, "pass": (lo is None or v >= lo) and (hi is None or v <= hi),
                "unit": unit}
    ok = abs(lateral_ft) <= 27.0
    return {"scenario": name, "status": "touchdown", "outcome": "landed" if ok else "landed_outside_criteria",
            "conditions": "wind 270/10 kt; ISA+0; 185000 lbf; cg 0.25 MAC",
            "runway": {"threshold_north_ft": 0, "threshold_east_ft": 0, "heading_deg": 0, "length_ft": 9000,
                       "width_ft": 150, "elevation_ft": 0},
            "touchdown": {"t_s": 52.17, "distance_past_threshold_ft": 1000.0, "lateral_offset_ft": lateral_ft,
                          "sink_rate_fps": 2.1, "pitch_deg": 2.5, "bank_deg": 0.0, "airspeed_kt": 136.3,
                          "crab_deg": -4.2,
                          "criteria": {"distance_past_threshold_ft": crit(1000.0, 200, 2700, "ft"),
                                       "lateral_offset_ft": crit(abs(lateral_ft), None, 27, "ft"),
                                       "sink_rate_fps": crit(2.1, None, 10, "ft/s"),
                                       "bank_deg": crit(0.0, -5, 5, "deg"),
                                       "ve_kt": crit(136.3, 110, 160, "kt")}}}


def plot(*args, cwd):
    return subprocess.run([sys.executable, TOOL, *map(str, args)], cwd=cwd, capture_output=True, text=True,
                          timeout=300)


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == PNG_MAGIC
    return struct.unpack(">II", data[16:24])


def test_one_run_without_summary_writes_a_png(tmp_path):
    synthetic_run(tmp_path / "calm.csv")
    r = plot("calm.csv", "-o", "calm.png", "--dpi", "40", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout == "wrote calm.png\n"
    assert png_size(tmp_path / "calm.png") == (16 * 40, 22 * 40)
    assert sorted(os.listdir(tmp_path)) == ["calm.csv", "calm.png"]   # no temporary file left


def test_runs_overlaid_with_summaries_beside_and_given(tmp_path):
    synthetic_run(tmp_path / "calm.csv")
    synthetic_run(tmp_path / "xwind.csv", cross_wind_kt=10.0, path_columns=True)
    synthetic_run(tmp_path / "short.csv", touch_down=False)
    (tmp_path / "xwind.json").write_text(json.dumps(new_summary("approach_xwind10", 147.7)))
    (tmp_path / "short.json").write_text(json.dumps({"scenario": "short", "status": "completed", "touchdown": None}))
    # Summaries found beside the CSVs (calm.csv has none: its figures come from the CSV).
    r = plot("calm.csv", "xwind.csv", "short.csv", "-o", "three.png", "--dpi", "40", "--last-nmi", "1.5", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert png_size(tmp_path / "three.png") == (640, 880)
    # Given in order, with labels; a summary without the new keys next to one with them.
    (tmp_path / "old.json").write_text(json.dumps({"scenario": "calm", "status": "touchdown",
                                                   "touchdown": {"t_s": 52.17, "distance_past_threshold_ft": 1000.0,
                                                                 "lateral_offset_ft": 0.0}}))
    r = plot("calm.csv", "xwind.csv", "-o", "two.png", "--summary", "old.json", "xwind.json", "--labels", "A", "B",
             "--dpi", "40", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert png_size(tmp_path / "two.png") == (640, 880)


def test_touchdown_falls_back_to_weight_on_wheels_then_to_the_last_row(tmp_path):
    np = pytest.importorskip("numpy")
    errors = plot_run_read.Errors()
    cols = plot_run_read.read_csv(synthetic_run(tmp_path / "a.csv"), errors, np)
    run = plot_run_derived.Run(tmp_path / "a.csv", cols, None, np)
    assert run.td_kind == "weight on wheels"
    assert run.td_x == pytest.approx(1000.0, abs=230.0 * 0.1)
    assert run.box() == plot_run_derived.DEFAULT_BOX_FT
    assert run.runway["width_ft"] == 150.0 and run.runway["heading_deg"] == pytest.approx(0.0, abs=0.5)
    cols = plot_run_read.read_csv(synthetic_run(tmp_path / "b.csv", touch_down=False), errors, np)
    run = plot_run_derived.Run(tmp_path / "b.csv", cols, None, np)
    assert run.td_kind == "end of run" and run.td_t == 40.0
    assert run.touchdown_value("sink_rate_fps") is None
    assert not errors.lines


def test_summary_criteria_set_the_box_and_the_wind_components(tmp_path):
    np = pytest.importorskip("numpy")
    errors = plot_run_read.Errors()
    cols = plot_run_read.read_csv(synthetic_run(tmp_path / "x.csv", cross_wind_kt=10.0), errors, np)
    run = plot_run_derived.Run(tmp_path / "x.csv", cols, new_summary("x", 30.0), np)
    assert run.td_kind == "summary" and (run.td_x, run.td_y) == (1000.0, 30.0)
    assert run.box() == (200.0, 2700.0, -27.0, 27.0)
    assert run.runway["length_ft"] == 9000.0
    assert run.cross_kt[0] == pytest.approx(10.0)      # from 270 onto runway 0: from the left
    assert run.head_kt[0] == pytest.approx(0.0, abs=1e-9)
    assert run.crab_deg[100] == pytest.approx(-math.degrees(math.atan2(10.0 * plot_run_derived.FPS_PER_KT, 230.0)), abs=0.2)


def test_missing_file_column_and_bad_value_are_all_reported(tmp_path):
    synthetic_run(tmp_path / "nogear.csv", drop=("h_gear_ft", "beta_deg"))
    bad = synthetic_run(tmp_path / "bad.csv")
    text = bad.read_text().splitlines()
    text[3] = "x" + text[3][1:]
    bad.write_text("\n".join(text) + "\n")
    r = plot("missing.csv", "nogear.csv", "bad.csv", "-o", "out.png", cwd=tmp_path)
    assert r.returncode == 1
    err = r.stderr.splitlines()
    assert err[0] == "missing.csv: error: cannot read the run CSV: No such file or directory"
    assert err[1] == "nogear.csv: error: missing columns 'beta_deg', 'h_gear_ft'"
    assert err[3].startswith("bad.csv:4:1: error: column 't_s': 'x")
    assert not (tmp_path / "out.png").exists()


def test_summary_errors_name_their_file(tmp_path):
    synthetic_run(tmp_path / "a.csv")
    (tmp_path / "a.json").write_text('{"scenario": "a",\n "status": }\n')
    r = plot("a.csv", "-o", "out.png", cwd=tmp_path)
    assert r.returncode == 1
    assert r.stderr.startswith("a.json:2:12: error: summary is not valid JSON")
    r = plot("a.csv", "-o", "out.png", "--summary", "a.json", "b.json", cwd=tmp_path)
    assert r.returncode == 1
    assert "2 --summary for 1 CSVs" in r.stderr
    r = plot("a.csv", "-o", "a.csv", cwd=tmp_path)
    assert r.returncode == 1
    assert r.stderr == "a.csv: error: -o names one of the inputs; nothing was written\n"
