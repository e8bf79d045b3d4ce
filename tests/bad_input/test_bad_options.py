"""Every floating-point option finite and in its range, and every scenario read bounded (issue 26,
part 3), through the real binary.

CLI11 reads nan, inf and "" as numbers (CLI::Range lets NaN through; "" is 0): `fly --time-scale
nan` flew unpaced, `replay --time-scale nan` never ended, `replay --fdm-rate-hz nan` sent some 87k
packets a second, `trim --altitude-ft 1e308` printed 309 digits. One check (runtime/cli/src/
option_checks.cc FiniteIn) now guards them; the walk below reads every subcommand's --help, so an
option added without the check fails here.
"""
import os
import re
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
B720 = os.environ.get("B720_BIN", os.path.join(ROOT, "build", "b720"))
SHORT = "name: short\ninitial:\n  trim: {altitude_ft: 1500, keas: 160}\nsimulation: {duration_s: 1, output_rate_hz: 10}\n"
TRIM = ["--altitude-ft", "20000", "--mach", "0.4"]
# What each subcommand needs beside the option under test, so that only the option can be refused.
# A new subcommand is added here (the walk fails until it is).
BASE = {"coeff": [], "data": [], "trim": TRIM, "linearize": TRIM, "margins": TRIM, "run": ["s.yaml"], "fly": ["s.yaml"],
        "replay": ["r.csv"], "campaign": ["c.yaml"], "validate": []}
NOT_FINITE = ["nan", "inf", "-inf", "NaN", ""]


def b720(*args, cwd=None):
    return subprocess.run([B720, *args], cwd=cwd, capture_output=True, text=True, errors="replace", timeout=30)


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    d = tmp_path_factory.mktemp("inputs")
    (d / "s.yaml").write_text(SHORT)
    (d / "c.yaml").write_text("scenario: s.yaml\nruns: 2\nseed: 1\ndispersions:\n  initial.trim.keas: {uniform: [150, 170]}\n")
    assert b720("run", "s.yaml", "-o", "r.csv", cwd=d).returncode == 0
    return d


def subcommands():
    text = b720("--help").stdout
    section = text.split("Subcommands:", 1)[1]
    return [m.group(1) for m in re.finditer(r"^  (\w+)\s", section, re.M)]


def options_of(sub, kind):
    """The long options of `sub` whose value is of CLI11's type `kind` (FLOAT for a double)."""
    text = b720(sub, "--help").stdout
    return re.findall(r"^\s+(?:-\w,)?(--[\w-]+) " + kind + r"\b", text, re.M)


def test_the_walk_sees_every_subcommand_and_the_known_float_options():
    subs = subcommands()
    assert set(subs) == set(BASE), f"add the new subcommand's required arguments to BASE: {sorted(set(subs) - set(BASE))}"
    floats = {(s, o) for s in subs for o in options_of(s, "FLOAT")}
    for known in (("trim", "--altitude-ft"), ("trim", "--bank-deg"), ("linearize", "--keas"), ("margins", "--cg-mac"),
                  ("run", "--max-output-mb"), ("fly", "--time-scale"), ("fly", "--fdm-rate-hz"), ("replay", "--time-scale"),
                  ("replay", "--fdm-rate-hz")):
        assert known in floats, known


def float_options():
    return [(s, o) for s in subcommands() for o in options_of(s, "FLOAT")]


@pytest.mark.parametrize("sub,option", float_options())
def test_every_float_option_refuses_what_is_not_a_finite_number(inputs, sub, option):
    for value in NOT_FINITE + ["1e308", "-1e308"]:
        r = b720(sub, *BASE[sub], option, value, cwd=inputs)
        assert r.returncode == 2, (sub, option, value, r.returncode, r.stdout[-300:], r.stderr[-300:])
        first = r.stderr.splitlines()[0]
        want = f"b720: error: {option}: value " + (f"'{value}' is not a number" if value == "" else f"{value} is outside [")
        assert first.startswith(want), (sub, option, value, first)
        assert r.stdout == "", (sub, option, value)


def test_fly_time_scale_nan_is_refused(inputs):
    # Flew unpaced: a 915 s approach in 4 s, 0 overruns reported.
    r = b720("fly", "s.yaml", "--time-scale", "nan", cwd=inputs)
    assert r.returncode == 2
    assert r.stderr.splitlines()[0] == ("b720: error: --time-scale: value nan is outside [0.01, 100], simulated seconds per wall "
                                        "second (tables/common/realtime.yaml time_scale_min, time_scale_max)")


@pytest.mark.parametrize("option,want", [
    ("--time-scale", "[0.01, 100], simulated seconds per wall second (tables/common/realtime.yaml time_scale_min, time_scale_max)"),
    ("--fdm-rate-hz", "[1, 1000] Hz, FDM packets per second (tables/common/realtime.yaml fdm_rate_min, fdm_rate_max)"),
])
def test_replay_rates_nan_are_refused(inputs, option, want):
    # --time-scale nan never ended; --fdm-rate-hz nan sent about 87k packets a second forever.
    r = b720("replay", "r.csv", option, "nan", "--fdm-out", "127.0.0.1:9", cwd=inputs)
    assert r.returncode == 2
    assert r.stderr.splitlines()[0] == f"b720: error: {option}: value nan is outside {want}"


def test_trim_altitude_1e308_is_refused_before_a_digit_is_printed():
    r = b720("trim", "--altitude-ft", "1e308", "--keas", "140")
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.splitlines()[0] == ("b720: error: --altitude-ft: value 1e308 is outside [-1000, 40000] ft, the scenario "
                                        "loader's range (tables/common/scenario_limits.yaml)")


def test_coeff_inputs_refuse_what_is_not_a_finite_number():
    for value in ("nan", "inf", "-inf", ""):
        r = b720("coeff", "cl_basic", f"alpha={value}", "flap=0")
        assert r.returncode == 2 and r.stdout == "", (value, r.stderr)


def test_an_empty_site_is_refused_wherever_a_site_is_taken(inputs):
    # '' meant KACY.
    takers = [s for s in subcommands() if "--site" in options_of(s, "TEXT")]
    assert set(takers) == {"fly", "replay"}
    for sub in takers:
        r = b720(sub, *BASE[sub], "--site", "", cwd=inputs)
        assert r.returncode == 2, (sub, r.stderr)
        assert r.stderr.splitlines()[0] == ("b720: error: --site: give LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG "
                                            "(leave it out for the default runway, KACY 13)")
        r = b720(sub, *BASE[sub], "--site", "nan,0,0,0", cwd=inputs)
        assert r.returncode == 2 and r.stderr.splitlines()[0] == "b720: error: --site: 'nan' is not a finite number", (sub, r.stderr)


@pytest.mark.parametrize("args,want", [
    (["run", "/dev/zero"], "/dev/zero:1:1: error: scenario is larger than 4 MiB"),
    (["fly", "/dev/zero"], "/dev/zero:1:1: error: scenario is larger than 4 MiB"),
    (["replay", "r.csv", "--scenario", "/dev/zero"], "/dev/zero:1:1: error: scenario is larger than 4 MiB"),
    (["campaign", "/dev/zero", "-o", "out"], "/dev/zero:1:1: error: the campaign file is larger than 4 MiB"),
    (["campaign", "zero_base.yaml", "-o", "out"], "zero_base.yaml:1:11: error: the base scenario '/dev/zero' is larger than 4 MiB"),
    (["replay", "/dev/zero"],
     "/dev/zero:1:1: error: line is longer than 65536 bytes (tables/common/input_limits.yaml replay_line_max): not a b720 record"),
])
def test_every_subcommand_that_reads_a_scenario_bounds_it(inputs, args, want):
    # fly read /dev/zero whole (1 GB, then std::bad_alloc); trim, linearize and margins read none.
    (inputs / "zero_base.yaml").write_text("scenario: /dev/zero\nruns: 2\nseed: 1\ndispersions: {}\n")
    r = b720(*args, cwd=inputs)
    assert r.returncode == 2, (args, r.stderr[-300:])
    assert r.stderr.splitlines()[0] == want
    assert not (inputs / "out").exists()
