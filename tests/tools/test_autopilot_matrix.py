"""tools/autopilot_matrix.py: the table's rows, order and formats, the splice between the markers
(atomic, only on change, through a symlink), --check, and errors with their file:line:column.
"""
import json
import os
import subprocess
import sys

TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "autopilot_matrix.py")
HEADER = ("| case | conditions | outcome | past threshold [ft] | lateral [ft, + right] | sink [ft/s] | pitch [deg] "
          "| bank [deg] | crab [deg] | airspeed [kt] | failed criteria |")


def matrix(*args, cwd):
    return subprocess.run([sys.executable, TOOL, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=60)


def summary(outcome, lateral_ft, conditions=None, touchdown=True, criteria=True):
    s = {"scenario": "approach", "status": "touchdown", "outcome": outcome}
    if conditions:
        s["conditions"] = conditions
    if touchdown:
        s["touchdown"] = {"distance_past_threshold_ft": 2043.258, "lateral_offset_ft": lateral_ft,
                          "sink_rate_fps": 1.385, "pitch_deg": 2.5367, "bank_deg": -0.01, "crab_deg": -4.407,
                          "airspeed_kt": 129.46, "ve_kt": 129.437}
        if criteria:
            s["touchdown"]["criteria"] = {
                "distance_past_threshold_ft": {"value": 2043.258, "min": 200, "max": 2700, "pass": True, "unit": "ft"},
                "lateral_offset_ft": {"value": abs(lateral_ft), "min": None, "max": 27, "pass": abs(lateral_ft) <= 27,
                                      "unit": "ft"},
                "sink_rate_fps": {"value": 1.385, "min": None, "max": 10, "pass": True, "unit": "ft/s"}}
    else:
        s["touchdown"] = None
    return s


def make_dir(tmp_path):
    d = tmp_path / "runs"
    d.mkdir()
    (d / "calm.json").write_text(json.dumps(summary("landed", 0.0, "calm; ISA+0; 185000 lbf; cg 0.25 MAC")))
    (d / "crosswind_10.json").write_text(json.dumps(summary("landed_outside_criteria", 147.704)))
    (d / "go_around.json").write_text(json.dumps(summary("no_touchdown", 0.0, touchdown=False)))
    (d / "old_format.json").write_text(json.dumps({"status": "touchdown", "touchdown": summary("", 0.0, criteria=False)["touchdown"]}))
    return d


def test_rows_sorted_by_name_with_sensible_formats(tmp_path):
    make_dir(tmp_path)
    r = matrix("runs", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines() == [
        HEADER,
        "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---|",
        "| calm | calm; ISA+0; 185000 lbf; cg 0.25 MAC | landed | 2043 | 0.0 | 1.39 | 2.5 | 0.0 | -4.4 | 129.5 | none |",
        "| crosswind_10 |  | landed_outside_criteria | 2043 | 147.7 | 1.39 | 2.5 | 0.0 | -4.4 | 129.5 "
        "| lateral offset 147.7 > 27 ft |",
        "| go_around |  | no_touchdown | — | — | — | — | — | — | — | — |",
        "| old_format |  | (touchdown) | 2043 | 0.0 | 1.39 | 2.5 | 0.0 | -4.4 | 129.5 | not judged |",
    ]


def test_case_list_orders_describes_and_flags_unexpected_outcomes(tmp_path):
    make_dir(tmp_path)
    (tmp_path / "cases.yaml").write_text(
        "- {name: go_around, description: 'go-around at 200 ft', expect: no_touchdown}\n"
        "- {name: crosswind_10, description: 'wind 270/10 kt | direct', expect: landed}\n"
        "- tailwind_10\n")
    r = matrix("runs", "--cases", "cases.yaml", "--speed", "keas", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rows = r.stdout.splitlines()
    assert rows[0] == HEADER.replace("airspeed [kt]", "KEAS [kt]")
    assert [row.split(" | ")[0] for row in rows[2:]] == ["| go_around", "| crosswind_10", "| tailwind_10", "| calm",
                                                        "| old_format"]
    assert rows[3].startswith("| crosswind_10 | wind 270/10 kt \\| direct | **landed_outside_criteria** (expected landed) |")
    assert "| 129.4 |" in rows[3]
    assert rows[4] == "| tailwind_10 |  | (no summary) | — | — | — | — | — | — | — | — |"
    assert r.stderr == "runs: warning: no summary for case 'tailwind_10' (tailwind_10.json)\n"


def test_speed_column_is_keas_when_the_criteria_judge_it(tmp_path):
    d = make_dir(tmp_path)
    s = summary("landed", 0.0, "calm")
    s["touchdown"]["criteria"]["ve_kt"] = {"value": 129.437, "min": 110, "max": 160, "pass": True, "unit": "kt"}
    (d / "calm.json").write_text(json.dumps(s))
    r = matrix("runs", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rows = r.stdout.splitlines()
    assert rows[0] == HEADER.replace("airspeed [kt]", "KEAS [kt]")
    assert rows[2].endswith("| 129.4 | none |")
    assert matrix("runs", "--speed", "airspeed", cwd=tmp_path).stdout.splitlines()[0] == HEADER


def test_write_into_replaces_only_between_the_markers(tmp_path):
    make_dir(tmp_path)
    doc = tmp_path / "autopilot.md"
    doc.write_text("# Autopilot\n\ntext before\n<!-- matrix:begin -->\nstale table\n<!-- matrix:end -->\ntext after\n")
    os.chmod(doc, 0o640)
    (tmp_path / "link.md").symlink_to("autopilot.md")
    r = matrix("runs", "--check", "autopilot.md", cwd=tmp_path)
    assert r.returncode == 1 and "-stale table" in r.stdout
    r = matrix("runs", "--write-into", "link.md", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "link.md").is_symlink() and os.stat(doc).st_mode & 0o777 == 0o640
    text = doc.read_text()
    assert text.startswith("# Autopilot\n\ntext before\n<!-- matrix:begin -->\n<!-- Generated by")
    assert text.endswith("| not judged |\n\n<!-- matrix:end -->\ntext after\n")
    assert HEADER in text
    assert sorted(os.listdir(tmp_path)) == ["autopilot.md", "link.md", "runs"]   # no temporary file left
    before = os.stat(doc).st_mtime_ns
    r = matrix("runs", "--write-into", "autopilot.md", cwd=tmp_path)
    assert r.returncode == 0 and "up to date" in r.stderr and os.stat(doc).st_mtime_ns == before
    assert matrix("runs", "--check", "autopilot.md", cwd=tmp_path).returncode == 0


def test_errors_are_all_reported_with_their_place(tmp_path):
    d = make_dir(tmp_path)
    (d / "broken.json").write_text('{"outcome": "landed",\n  "touchdown": }\n')
    (tmp_path / "cases.yaml").write_text("- {name: calm, descr: x}\n- calm\n- {name: b, expect: landing}\n")
    (tmp_path / "doc.md").write_text("no markers\n")
    r = matrix("runs", "--cases", "cases.yaml", "--write-into", "doc.md", cwd=tmp_path)
    assert r.returncode == 1
    assert r.stderr.splitlines() == [
        "runs/broken.json:2:16: error: not valid JSON: Expecting value",
        "cases.yaml:1:16: error: unknown key 'descr' in a case (known: name, description, expect)",
        "cases.yaml:2:3: error: case 'calm' listed twice (first at cases.yaml:1:10)",
        "cases.yaml:3:21: error: unknown outcome 'landing' (one of: landed, landed_outside_criteria, no_touchdown, "
        "crashed, left_model, diverged, interrupted)",
    ]
    assert (tmp_path / "doc.md").read_text() == "no markers\n"
    (d / "broken.json").unlink()
    r = matrix("runs", "--write-into", "doc.md", cwd=tmp_path)
    assert r.returncode == 1
    assert r.stderr == ("doc.md: error: no '<!-- matrix:begin -->' line\n"
                        "doc.md: error: no '<!-- matrix:end -->' line\n")
