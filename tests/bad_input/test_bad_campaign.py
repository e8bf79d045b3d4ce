"""Hostile and mistaken campaigns through the real b720 binary (b720 campaign, issue 12).

Each case tests/bad_input/campaign/<case>.yaml runs as `b720 campaign <case>.yaml -o out` in a
temporary directory holding the case and the corpus's base scenarios (campaign/base/). Its
.expected_error is the exact first error line; the run must exit 2 and write nothing: `out` is
not created, and a pre-existing out/runs.csv is left byte-identical (and alone in out/). The
inputs themselves are left as they were.
"""
import os
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
CAMP = os.path.join(HERE, "campaign")
BASE = os.path.join(CAMP, "base")
CASES = sorted(f[:-5] for f in os.listdir(CAMP) if f.endswith(".yaml"))
B720 = os.environ.get("B720_BIN", os.path.join(HERE, "..", "..", "build", "b720"))
OLD = b"run,outcome\n0,an earlier campaign's row\n"
HEAD = "scenario: base/approach.yaml\nruns: 100\nseed: 720\n"


def tree(root):
    """Every file under root with its bytes (directories as None, a symlink as its target)."""
    out = {}
    for d, dirs, files in os.walk(root):
        for x in dirs:
            out[os.path.relpath(os.path.join(d, x), root)] = None
        for x in files:
            p = os.path.join(d, x)
            out[os.path.relpath(p, root)] = os.readlink(p) if os.path.islink(p) else open(p, "rb").read()
    return out


def place(tmp_path, name, text=None):
    if text is None:
        shutil.copy(os.path.join(CAMP, name + ".yaml"), tmp_path / (name + ".yaml"))
    else:
        (tmp_path / (name + ".yaml")).write_bytes(text)
    shutil.copytree(BASE, tmp_path / "base")


def run(tmp_path, name, *extra):
    return subprocess.run([B720, "campaign", name + ".yaml", "-o", "out", *extra], cwd=tmp_path, capture_output=True,
                          text=True, errors="replace", timeout=120)


def first_error(r):
    return next(l for l in r.stderr.splitlines() if "error" in l)


def refused(tmp_path, name):
    """Runs the case twice: without out/, and with an earlier out/runs.csv. Returns the first error line."""
    before = tree(tmp_path)
    r = run(tmp_path, name)
    assert r.returncode == 2, r.stdout + r.stderr[-2000:]
    line = first_error(r)
    assert not os.path.exists(tmp_path / "out"), "a refused campaign created its output folder"
    assert tree(tmp_path) == before, "a refused campaign created or altered a file"
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "runs.csv").write_bytes(OLD)
    r2 = run(tmp_path, name)
    assert r2.returncode == 2, r2.stdout + r2.stderr[-2000:]
    assert first_error(r2) == line
    assert os.listdir(tmp_path / "out") == ["runs.csv"], "a refused campaign left files in out/"
    assert (tmp_path / "out" / "runs.csv").read_bytes() == OLD, "a refused campaign altered out/runs.csv"
    shutil.rmtree(tmp_path / "out")
    assert tree(tmp_path) == before
    return line


def test_corpus_has_at_least_twenty_five_cases():
    assert len(CASES) >= 25
    for n in CASES:
        assert os.path.exists(os.path.join(CAMP, n + ".expected_error")), n
    assert sorted(os.listdir(BASE)) == ["approach.yaml", "broken.yaml"]


def test_the_corpus_base_scenario_flies(tmp_path):
    # The cases fail for their own mistake, not the base's: the base alone makes a good campaign.
    place(tmp_path, "good", HEAD.replace("runs: 100", "runs: 2").encode() +
          b"dispersions:\n  environment.wind_speed_kt: {uniform: [0, 25]}\n")
    r = run(tmp_path, "good", "-q")
    assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(tmp_path / "out")) == ["campaign.yaml", "runs.csv", "scenario.yaml", "summary.json"]


@pytest.mark.parametrize("case", CASES)
def test_bad_campaign_is_refused_with_its_location(tmp_path, case):
    place(tmp_path, case)
    expected = open(os.path.join(CAMP, case + ".expected_error"), encoding="utf-8").read().strip()
    assert refused(tmp_path, case) == expected


def test_five_megabyte_campaign_is_refused(tmp_path):
    place(tmp_path, "huge", HEAD.encode() + b"# padding padding padding padding padding\n" * 125000)
    assert os.path.getsize(tmp_path / "huge.yaml") > 5_000_000
    assert refused(tmp_path, "huge") == "huge.yaml:1:1: error: the campaign file is larger than 4 MiB"


def test_endless_campaign_file_is_refused_without_reading_it_all(tmp_path):
    # /dev/zero passes CLI11's ExistingFile; it must be refused after 4 MiB, not read into memory.
    os.symlink("/dev/zero", tmp_path / "zero.yaml")
    shutil.copytree(BASE, tmp_path / "base")
    assert refused(tmp_path, "zero") == "zero.yaml:1:1: error: the campaign file is larger than 4 MiB"


def test_endless_base_scenario_is_refused_without_reading_it_all(tmp_path):
    place(tmp_path, "zero_base", b"scenario: /dev/zero\nruns: 100\nseed: 720\n")
    assert refused(tmp_path, "zero_base") == "zero_base.yaml:1:11: error: the base scenario '/dev/zero' is larger than 4 MiB"


@pytest.mark.parametrize("byte", [b"\x00", b"\x07", b"\x1b", b"\x7f"])
def test_control_character_is_refused_at_its_place(tmp_path, byte):
    place(tmp_path, "ctrl", HEAD.encode() + b"name: final" + byte + b"approach\n")
    assert refused(tmp_path, "ctrl") == (f"ctrl.yaml:4:12: error: the campaign holds control character {byte[0]}, "
                                         "which YAML text does not allow")


def test_deeply_nested_campaign_is_refused(tmp_path):
    place(tmp_path, "deep", HEAD.encode() + b"dispersions: " + b"[" * 100000 + b"]" * 100000 + b"\n")
    line = refused(tmp_path, "deep")
    assert line.startswith("deep.yaml:4:")
    assert line.endswith(": error: YAML: nested too deep for the parser (a campaign is a few levels deep)")


def test_base_scenario_error_is_located_in_a_subfolder_campaign(tmp_path):
    # The base scenario is found beside the campaign; its error names it by that path.
    (tmp_path / "c").mkdir()
    shutil.copytree(BASE, tmp_path / "c" / "base")
    (tmp_path / "c" / "k.yaml").write_text("scenario: base/broken.yaml\nruns: 100\nseed: 720\n")
    r = subprocess.run([B720, "campaign", "c/k.yaml", "-o", "out"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert first_error(r).startswith("c/base/broken.yaml:4:40: error: unknown key 'flap_deg' in initial.trim")
    assert first_error(r).endswith("[key: flap_deg] (the base scenario of c/k.yaml)")
    assert not os.path.exists(tmp_path / "out")


def test_a_quoted_dispersion_path_is_the_same_path(tmp_path):
    # Quoting a key changes nothing in YAML: "events[1].when.t_s" is events[1].when.t_s.
    place(tmp_path, "quoted", HEAD.encode() + b'dispersions:\n  "environment.wind_speed_kt": {uniform: [0, 25]}\n')
    r = subprocess.run([B720, "campaign", "quoted.yaml", "--run", "0"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0].startswith("run,environment.wind_speed_kt,turbulence_seed,outcome,")


# The command line around the loader: each refused with exit 2, nothing written or replaced.
GOOD = HEAD.replace("runs: 100", "runs: 2")


def cli(tmp_path, *args):
    return subprocess.run([B720, "campaign", *args], cwd=tmp_path, capture_output=True, text=True, timeout=60)


def test_output_naming_a_regular_file_is_refused(tmp_path):
    place(tmp_path, "c", GOOD.encode())
    (tmp_path / "out").write_bytes(OLD)
    r = cli(tmp_path, "c.yaml", "-o", "out")
    assert r.returncode == 2
    assert first_error(r) == "b720 campaign: error: -o out exists and is not a folder; nothing was written"
    assert (tmp_path / "out").read_bytes() == OLD


def test_output_folder_holding_the_campaigns_scenario_is_refused(tmp_path):
    # Outputs never replace inputs: out/scenario.yaml would be the base scenario's copy.
    (tmp_path / "d").mkdir()
    shutil.copy(os.path.join(BASE, "approach.yaml"), tmp_path / "d" / "scenario.yaml")
    (tmp_path / "d" / "c.yaml").write_text("scenario: scenario.yaml\nruns: 2\nseed: 720\n")
    before = tree(tmp_path)
    r = cli(tmp_path, "d/c.yaml", "-o", "d")
    assert r.returncode == 2
    assert first_error(r) == ("b720 campaign: error: -o d: its scenario.yaml 'd/scenario.yaml' is the input 'd/scenario.yaml': "
                              "it would be overwritten; nothing was written")
    assert tree(tmp_path) == before


def test_output_folder_holding_the_campaign_itself_is_refused(tmp_path):
    (tmp_path / "d").mkdir()
    shutil.copytree(BASE, tmp_path / "d" / "base")
    (tmp_path / "d" / "campaign.yaml").write_text(GOOD)
    before = tree(tmp_path)
    r = cli(tmp_path, "d/campaign.yaml", "-o", "d")
    assert r.returncode == 2
    assert first_error(r) == ("b720 campaign: error: -o d: its campaign.yaml 'd/campaign.yaml' is the input 'd/campaign.yaml': "
                              "it would be overwritten; nothing was written")
    assert tree(tmp_path) == before


@pytest.mark.parametrize("flag", ["--summary", "--scenario-out"])
def test_run_options_without_run_are_refused(tmp_path, flag):
    place(tmp_path, "c", GOOD.encode())
    before = tree(tmp_path)
    r = cli(tmp_path, "c.yaml", "-o", "out", flag, "s.json")
    assert r.returncode == 2
    assert first_error(r) == "b720 campaign: error: --summary and --scenario-out belong to --run (a campaign writes DIR/summary.json)"
    assert tree(tmp_path) == before


def test_missing_output_folder_is_asked_for(tmp_path):
    place(tmp_path, "c", GOOD.encode())
    r = cli(tmp_path, "c.yaml")
    assert r.returncode == 2
    assert first_error(r) == "b720 campaign: error: give the output folder, -o DIR"


def test_missing_campaign_file_is_refused_by_the_command_line(tmp_path):
    r = cli(tmp_path, "nothere.yaml", "-o", "out")
    assert r.returncode == 2
    assert first_error(r) == "b720: error: campaign: File does not exist: nothere.yaml"
    assert os.listdir(tmp_path) == []


def test_run_beyond_the_campaign_is_refused(tmp_path):
    place(tmp_path, "c", GOOD.encode())
    before = tree(tmp_path)
    r = cli(tmp_path, "c.yaml", "--run", "2", "-o", "run.csv")
    assert r.returncode == 2
    assert first_error(r) == "b720 campaign: error: --run 2: the campaign has runs 0 to 1"
    assert tree(tmp_path) == before


@pytest.mark.parametrize("option,value", [("--run", "0x1"), ("--run", "0o1"), ("--run", "1e0"), ("--jobs", "0x2")])
def test_a_number_not_in_decimal_digits_is_refused(tmp_path, option, value):
    # CLI11 reads 0x1 as 1: a run number or a thread count is written in decimal.
    place(tmp_path, "c", GOOD.encode())
    before = tree(tmp_path)
    extra = [] if option == "--run" else ["--run", "0"]
    r = cli(tmp_path, "c.yaml", option, value, *extra)
    assert r.returncode == 2
    assert first_error(r) == f"b720: error: {option}: value {value} is not a whole number in decimal digits"
    assert tree(tmp_path) == before


def test_output_naming_a_dangling_symlink_is_refused_clearly(tmp_path):
    place(tmp_path, "c", GOOD.encode())
    os.symlink("gone/out", tmp_path / "out")
    before = tree(tmp_path)
    r = cli(tmp_path, "c.yaml", "-o", "out")
    assert r.returncode == 2
    assert first_error(r) == ("b720 campaign: error: -o out is a symbolic link to 'gone/out', which does not exist: "
                              "make that folder, or give another; nothing was written")
    assert tree(tmp_path) == before


def test_output_folder_holding_other_files_is_refused(tmp_path):
    # A campaign replaces its folder whole (never mixed with an earlier one's files): a folder
    # holding anything but a campaign's outputs is not one to replace.
    place(tmp_path, "c", GOOD.encode())
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "runs.csv").write_bytes(OLD)
    (tmp_path / "out" / "notes.txt").write_text("mine\n")
    before = tree(tmp_path)
    r = cli(tmp_path, "c.yaml", "-o", "out")
    assert r.returncode == 2
    assert first_error(r) == ("b720 campaign: error: -o out holds 'notes.txt', which no campaign writes: a campaign replaces its folder "
                              "whole; give a new or empty folder, or an earlier campaign's; nothing was written")
    assert tree(tmp_path) == before
