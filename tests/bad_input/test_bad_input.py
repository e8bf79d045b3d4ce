"""Hostile input through both front doors.

Scenario cases (tests/bad_input/scenario/*.yaml) run through the real b720 binary; table
cases (tests/bad_input/tables/*.yaml) are driven by codegen/tests/test_generator.py. Each
case's .expected_error is the exact first error line; a failed run must neither create nor
alter any output file.
"""
import json
import os
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SCEN = os.path.join(HERE, "scenario")
TABLES = os.path.join(HERE, "tables")
CASES = sorted(f[:-5] for f in os.listdir(SCEN) if f.endswith(".yaml"))
B720 = os.environ.get("B720_BIN", os.path.join(HERE, "..", "..", "build", "b720"))
OLD = "an earlier run's file\n"


def run_case(tmp_path, name, text=None):
    if text is None:
        shutil.copy(os.path.join(SCEN, name + ".yaml"), tmp_path / (name + ".yaml"))
    else:
        (tmp_path / (name + ".yaml")).write_bytes(text)
    (tmp_path / "out.csv").write_text(OLD)
    r = subprocess.run([B720, "run", name + ".yaml", "-o", "out.csv", "--summary", "out.json"],
                       cwd=tmp_path, capture_output=True, text=True, errors="replace", timeout=120)
    return r


def assert_nothing_written(tmp_path, name):
    assert (tmp_path / "out.csv").read_text() == OLD, "the earlier output was altered"
    assert sorted(os.listdir(tmp_path)) == sorted([name + ".yaml", "out.csv"]), "a failed run left files behind"


def test_corpus_has_at_least_forty_cases():
    tables = [f for f in os.listdir(TABLES) if f.endswith(".yaml")]
    assert len(CASES) + len(tables) >= 40
    for d, names in ((SCEN, CASES), (TABLES, [f[:-5] for f in tables])):
        for n in names:
            assert os.path.exists(os.path.join(d, n + ".expected_error")), n


@pytest.mark.parametrize("case", CASES)
def test_bad_scenario_is_refused_with_its_location(tmp_path, case):
    r = run_case(tmp_path, case)
    assert r.returncode == 2, r.stdout + r.stderr
    expected = open(os.path.join(SCEN, case + ".expected_error"), encoding="utf-8").read().strip()
    first = next(l for l in r.stderr.splitlines() if "error" in l)
    assert first == expected
    assert_nothing_written(tmp_path, case)


def test_ten_megabyte_scenario_is_refused(tmp_path):
    text = b"initial:\n  trim: {altitude_ft: 20000, mach: 0.4}\n" + b"# padding padding padding\n" * 400000
    r = run_case(tmp_path, "huge", text)
    assert r.returncode == 2
    assert "huge.yaml:1:1: error: scenario is larger than 4 MiB" in r.stderr
    assert_nothing_written(tmp_path, "huge")


def test_deeply_nested_scenario_is_refused(tmp_path):
    text = b"initial:\n  trim: " + b"[" * 100000 + b"]" * 100000 + b"\n"
    r = run_case(tmp_path, "deep", text)
    assert r.returncode == 2, r.stderr[-500:]
    assert "deep.yaml:" in r.stderr and "error" in r.stderr
    assert_nothing_written(tmp_path, "deep")


# Decimal-comma locales the binary is run under; tools/install_deps.sh generates them. A machine
# without them fails here rather than skipping: with only C/POSIX installed the comparison below
# would compare C with C and prove nothing. Every stream and file must be byte-identical to C's:
# this is what catches a setlocale(LC_ALL, "") in main() that leaves CLI11's strtold, the reports'
# printf or strerror text in the summary following the user's locale.
COMMA_LOCALES = ("de_DE.UTF-8", "fr_FR.UTF-8")
# Named: an unnamed scenario is known by its canonical path, which differs per locale directory.
LOCALE_SCENARIO = ("name: locale\ninitial:\n  trim: {altitude_ft: 20000, mach: 0.4}\nsimulation: {duration_s: 3, output_rate_hz: 100}\n"
                   "inputs:\n  - {channel: rudder_deg, shape: doublet, start_s: 0.5, duration_s: 1, amplitude: 2}\n")
# Every front door that parses or prints a number, and a failed write (its strerror text is in
# the summary). Each runs in its own directory per locale, with the same relative names.
LOCALE_COMMANDS = (
    ("run", "s.yaml", "-o", "out.csv", "--summary", "out.json"),
    ("run", "s.yaml", "-o", "/dev/full", "--summary", "full.json"),
    ("trim", "--altitude-ft", "20000", "--mach", "0.4", "--cg-mac", "0.3", "--gamma-deg", "-2.5"),
    ("linearize", "--altitude-ft", "20000", "--keas", "170.5"),  # inside the data: Mach 0.38
    ("margins", "--altitude-ft", "20000", "--mach", "0.4"),
    ("coeff", "cl_basic", "alpha=4.5", "flap=30"),
    ("validate", "--write", "validation.md"),
    ("trim", "--help"),
)


def locale_env(name):
    env = dict(os.environ, LC_ALL=name, LANG=name)
    env.pop("LANGUAGE", None)  # GNU gettext's override of LC_MESSAGES; leave the locale in charge
    return env


def outcomes_under(tmp_path, name):
    d = tmp_path / name
    d.mkdir()
    (d / "s.yaml").write_text(LOCALE_SCENARIO)
    got = []
    for cmd in LOCALE_COMMANDS:
        r = subprocess.run([B720, *cmd], cwd=d, env=locale_env(name), capture_output=True, timeout=120)
        got.append((cmd, r.returncode, r.stdout, r.stderr))
    files = {f: (d / f).read_bytes() for f in sorted(os.listdir(d))}
    return got, files


@pytest.mark.parametrize("name", COMMA_LOCALES)
def test_decimal_comma_locale_is_installed(name):
    probe = "import locale; locale.setlocale(locale.LC_ALL, ''); print(locale.localeconv()['decimal_point'])"
    r = subprocess.run(["/usr/bin/python3", "-c", probe], env=locale_env(name), capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == ",", (
        f"{name} is not installed, so the locale test would prove nothing: run tools/install_deps.sh "
        f"(it enables {name} in /etc/locale.gen and runs locale-gen)\n{r.stderr}")


def test_outputs_do_not_depend_on_the_locale(tmp_path):
    c_got, c_files = outcomes_under(tmp_path, "C")
    by_cmd = {cmd: (rc, out, err) for cmd, rc, out, err in c_got}
    assert by_cmd[LOCALE_COMMANDS[0]][0] == 0 and by_cmd[LOCALE_COMMANDS[1]][0] == 2  # flown; the write to /dev/full failed
    assert all(by_cmd[cmd][0] == 0 for cmd in LOCALE_COMMANDS[2:]), [(c, by_cmd[c][2][-300:]) for c in LOCALE_COMMANDS[2:]]
    assert sorted(c_files) == ["full.json", "out.csv", "out.json", "s.yaml", "validation.md"]
    assert b"," in c_files["out.csv"].splitlines()[1] and b"0.4" in c_files["out.csv"]  # '.' decimals, ',' separators
    assert b"No space left on device" in c_files["full.json"]
    for name in COMMA_LOCALES:
        got, files = outcomes_under(tmp_path, name)
        for (cmd, rc, out, err), (_, c_rc, c_out, c_err) in zip(got, c_got):
            where = f"b720 {' '.join(cmd)} under LC_ALL={name}"
            assert (rc, err) == (c_rc, c_err), f"{where}: exit {rc} (C: {c_rc}), stderr differs from C's:\n{err[-800:].decode(errors='replace')}"
            assert out == c_out, f"{where}: stdout differs from C's"
        assert sorted(files) == sorted(c_files), name
        for f in sorted(files):
            assert files[f] == c_files[f], f"{f} under LC_ALL={name} differs from C's"


def test_output_does_not_depend_on_the_output_path(tmp_path):
    (tmp_path / "s.yaml").write_text(LOCALE_SCENARIO)
    (tmp_path / "sub").mkdir()
    outs = []
    for out in ("a.csv", "sub/b.csv", str(tmp_path / "c.csv")):
        r = subprocess.run([B720, "run", "s.yaml", "-o", out], cwd=tmp_path, capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        outs.append((tmp_path / out).read_bytes())
    assert outs[0] == outs[1] == outs[2]


# Issue 15: times on the step grid, events at the final time, resource bounds, the summary's name.
TRIM = "initial:\n  trim: {altitude_ft: 20000, mach: 0.4}\n"


def test_an_event_at_the_final_time_fires(tmp_path):
    text = TRIM + ("simulation: {duration_s: 10}\nevents:\n  - name: last\n    when: {t_s: 10}\n    do: [{flaps_deg: 30}]\n"
                   "  - after: {event: last}\n    do: [{gear: down}]\n")
    (tmp_path / "s.yaml").write_text(text)
    r = subprocess.run([B720, "run", "s.yaml", "--summary", "s.json"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "s.json").read_text())
    assert s["status"] == "completed" and s["t_end_s"] == 10
    assert [(e["t_s"], e["event"]) for e in s["mode_events"]] == [(10, "flaps 30"), (10, "gear down")]


def test_max_output_mb_raises_the_limit(tmp_path):
    # 10 s at 100 Hz: 1001 rows, estimated at 1.1 MB.
    (tmp_path / "s.yaml").write_text(TRIM + "simulation: {duration_s: 10, output_rate_hz: 100}\n")
    r = subprocess.run([B720, "run", "s.yaml", "-o", "out.csv", "--max-output-mb", "1"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert r.stderr.splitlines()[0] == (
        "s.yaml:3:46: error: the CSV would be about 1.1 MB (1001 rows of about 1100 bytes: duration_s 10 at output_rate_hz 100), "
        "more than the 1 MB limit (tables/common/run_limits.yaml csv_output_max); lower output_rate_hz or duration_s, or raise the "
        "limit with --max-output-mb; nothing was written")
    assert sorted(os.listdir(tmp_path)) == ["s.yaml"]
    r = subprocess.run([B720, "run", "s.yaml", "-o", "out.csv", "--max-output-mb", "2"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    rows = (tmp_path / "out.csv").read_bytes().count(b"\n") - 1
    assert rows == 1001
    # The estimate's row width (csv_row_typical, 1100 bytes) is not below what this run wrote.
    assert (tmp_path / "out.csv").stat().st_size <= 1100 * rows + 2000


@pytest.mark.parametrize("what,count,entry", [
    ("events", 50001, "  - {when: {t_s: 1}, do: [{gear: up}]}\n"),
    ("inputs", 1001, "  - {channel: elevator_deg, shape: step, start_s: 1, amplitude: 0}\n"),
])
def test_too_many_entries_are_refused_with_their_location(tmp_path, what, count, entry):
    limit = {"events": "50000", "inputs": "1000"}[what]
    text = (TRIM + "simulation: {duration_s: 10}\n" + what + ":\n" + entry * count).encode()
    r = run_case(tmp_path, "many", text)
    assert r.returncode == 2, r.stderr[-500:]
    assert r.stderr.splitlines()[0] == (f"many.yaml:5:3: error: {what} lists {count} entries, more than the {limit} allowed "
                                        f"(tables/common/run_limits.yaml scenario_{what}_max) [key: {what}]")
    assert_nothing_written(tmp_path, "many")


def test_an_unnamed_scenario_is_summarised_by_its_canonical_path(tmp_path):
    (tmp_path / "d").mkdir()
    (tmp_path / "sub").mkdir()
    (tmp_path / "d" / "s.yaml").write_text(TRIM + "simulation: {duration_s: 1}\n")
    (tmp_path / "link.yaml").symlink_to(tmp_path / "d" / "s.yaml")
    (tmp_path / "n.yaml").write_text("name: cruise\n" + TRIM + "simulation: {duration_s: 1}\n")
    real = os.path.realpath(tmp_path / "d" / "s.yaml")
    for i, path in enumerate(("d/s.yaml", "./sub/../d/s.yaml", str(tmp_path / "d" / "s.yaml"), "link.yaml", "n.yaml")):
        r = subprocess.run([B720, "run", path, "--summary", f"{i}.json"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        assert json.loads((tmp_path / f"{i}.json").read_text())["scenario"] == ("cruise" if path == "n.yaml" else real), path


def test_summary_stays_json_when_the_scenario_path_is_not_utf8(tmp_path):
    # No name: the summary's `scenario` is the canonical path, whose bytes here are not UTF-8.
    text = b"initial:\n  trim: {altitude_ft: 5000, keas: 200}\nsimulation: {duration_s: 1}\n"
    d = os.fsencode(str(tmp_path))
    path = d + b"/bad\xff\xc0\xafname.yaml"
    with open(path, "wb") as f:
        f.write(text)
    r = subprocess.run([os.fsencode(B720), b"run", path, b"--summary", d + b"/out.json"], capture_output=True, timeout=60)
    assert r.returncode == 0, r.stderr
    j = json.loads((tmp_path / "out.json").read_bytes().decode("utf-8"))  # strict: must be valid UTF-8 JSON
    assert j["scenario"].endswith("bad\ufffd\ufffd\ufffdname.yaml")
