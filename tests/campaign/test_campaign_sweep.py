"""Sweeps and kept runs (issue 23, items 1 and 6) through the binary.

sweep_small.yaml flies a 2 x 2 grid, 3 runs per point: runs.csv carries each run's point and
swept values (row-major, the first axis outermost; run i is replicate i % 3 of point i // 3);
summary.json's per-point outcome counts agree with the rows; --run I reproduces row I; the run's
dispersion draws are those of run I without the sweep; -j 1, -j 2 and two MPI ranks give the
same bytes, kept runs included; a kept run's CSV is what b720 run writes from --scenario-out of
that run; the resolved campaign.yaml re-runs to the same rows; a folder with runs/ is replaced,
one whose runs/ holds a stranger is not.
"""
import csv
import io
import json
import os
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SWEEP = os.path.join(HERE, "sweep_small.yaml")
B720 = os.environ.get("B720_BIN", os.path.join(HERE, "..", "..", "build", "b720"))
OUTPUTS = ("runs.csv", "summary.json", "campaign.yaml", "scenario.yaml")
SPEEDS, DIRS, PER_POINT = ["0", "20"], ["270", "90"], 3
SWEPT = ["environment.wind_speed_kt", "environment.wind_from_deg"]


def campaign(args, cwd=None, timeout=300, **kw):
    return subprocess.run([B720, "campaign", *args], cwd=cwd, capture_output=True, text=True, timeout=timeout, **kw)


def tree(d):
    out = {}
    for root, _, files in os.walk(d):
        for f in files:
            p = os.path.join(root, f)
            out[os.path.relpath(p, d)] = open(p, "rb").read()
    return out


def rows(d):
    return list(csv.DictReader(io.StringIO((d / "runs.csv").read_text())))


@pytest.fixture(scope="module")
def j1(tmp_path_factory):
    d = tmp_path_factory.mktemp("j1") / "out"
    r = campaign([SWEEP, "-o", str(d), "-j", "1", "-q"])
    assert r.returncode == 0, r.stderr
    return d


def test_runs_csv_carries_the_point_and_its_values(j1):
    header = (j1 / "runs.csv").read_text().splitlines()[0].split(",")
    assert header[:4] == ["run", "point"] + SWEPT
    rs = rows(j1)
    assert len(rs) == 4 * PER_POINT
    for i, r in enumerate(rs):
        p = i // PER_POINT
        assert int(r["run"]) == i and int(r["point"]) == p
        assert r[SWEPT[0]] == SPEEDS[p // 2] and r[SWEPT[1]] == DIRS[p % 2], r


def test_per_point_summary_counts_agree_with_the_rows(j1):
    s = json.loads((j1 / "summary.json").read_text())
    sw = s["sweep"]
    assert sw["points"] == 4 and sw["runs_per_point"] == PER_POINT and sw["paths"] == SWEPT
    rs = rows(j1)
    for p, pt in enumerate(sw["by_point"]):
        mine = [r for r in rs if int(r["point"]) == p]
        assert pt["point"] == p and pt["runs_done"] == len(mine) == PER_POINT
        assert pt["values"] == {SWEPT[0]: float(SPEEDS[p // 2]), SWEPT[1]: float(DIRS[p % 2])}
        for name, o in pt["outcomes"].items():
            n = sum(1 for r in mine if r["outcome"] == name)
            assert o["n"] == n, (p, name)
            lo, hi = o["wilson95"]
            assert lo <= n / PER_POINT <= hi
        sinks = [float(r["sink_rate_fps"]) for r in mine if r["sink_rate_fps"]]
        if sinks:
            assert pt["metric_means"]["sink_rate_fps"] == pytest.approx(sum(sinks) / len(sinks), rel=1e-12)
    assert sum(sum(o["n"] for o in pt["outcomes"].values()) for pt in sw["by_point"]) == s["runs_done"]


def test_the_wind_is_swept_not_drawn(j1):
    # Points differ by the swept values: the zero-wind points and the 20 kt ones fly different winds.
    rs = rows(j1)
    assert {r[SWEPT[0]] for r in rs} == set(SPEEDS) and {r[SWEPT[1]] for r in rs} == set(DIRS)


def test_draws_are_those_of_the_run_number_without_the_sweep(j1, tmp_path):
    # A draw depends on (seed, run, path) only: removing the sweep leaves run i's draws as they were.
    text = open(SWEEP).read()
    plain = text.split("runs_per_point:")[0] + "runs: 12\n" + "dispersions:" + text.split("dispersions:")[1]
    plain = plain.replace("../../scenarios", os.path.join(HERE, "..", "..", "scenarios"))
    (tmp_path / "plain.yaml").write_text(plain)
    r = campaign([str(tmp_path / "plain.yaml"), "-o", str(tmp_path / "plain"), "-j", "2", "-q"])
    assert r.returncode == 0, r.stderr
    a, b = rows(j1), rows(tmp_path / "plain")
    for key in ["initial.trim.weight_lbf", "environment.turbulence.w20_kt", "pilot.decrab.height_ft", "turbulence_seed"]:
        assert [x[key] for x in a] == [x[key] for x in b], key


@pytest.mark.parametrize("i", [0, 5, 11])
def test_run_i_of_a_sweep_reproduces_its_row(j1, tmp_path, i):
    r = campaign([SWEEP, "--run", str(i)])
    lines = (j1 / "runs.csv").read_text().splitlines(keepends=True)
    assert r.stdout == lines[0] + lines[1 + i], r.stderr


def test_two_threads_give_the_same_bytes_kept_runs_included(j1, tmp_path):
    d = tmp_path / "j2"
    r = campaign([SWEEP, "-o", str(d), "-j", "2", "-q"])
    assert r.returncode == 0, r.stderr
    assert tree(d) == tree(j1)


@pytest.mark.skipif(os.environ.get("B720_MPI") != "1", reason="this build has no MPI (-DB720_MPI=ON)")
def test_two_mpi_ranks_give_the_same_bytes_kept_runs_included(j1, tmp_path):
    mpirun = os.environ.get("B720_MPIRUN") or shutil.which("mpirun")
    assert mpirun
    d = tmp_path / "mpi"
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    r = subprocess.run([mpirun, "--oversubscribe", "-np", "2", B720, "campaign", SWEEP, "-o", str(d), "-j", "1", "-q"],
                       capture_output=True, text=True, timeout=300, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    assert tree(d) == tree(j1)


def test_kept_runs_are_the_first_in_run_order_and_fly_as_b720_run(j1, tmp_path):
    rs = rows(j1)
    want = [int(r["run"]) for r in rs if r["outcome"] in ("landed", "landed_outside_criteria")][:3]
    assert want, "no landed run to keep: the test needs one"
    names = sorted(os.listdir(j1 / "runs"))
    assert names == sorted([f"run-{i:06d}.csv" for i in want] + [f"run-{i:06d}.summary.json" for i in want])
    i = want[-1]
    s = json.loads((j1 / "runs" / f"run-{i:06d}.summary.json").read_text())
    assert s["outcome"] == rs[i]["outcome"]
    r = campaign([SWEEP, "--run", str(i), "--scenario-out", str(tmp_path / "run.yaml")])
    assert r.returncode in (0, 5, 6), r.stderr
    again = subprocess.run([B720, "run", str(tmp_path / "run.yaml"), "-o", str(tmp_path / "again.csv"), "--summary", str(tmp_path / "again.json")],
                           capture_output=True, text=True, timeout=120)
    assert (tmp_path / "again.csv").read_bytes() == (j1 / "runs" / f"run-{i:06d}.csv").read_bytes()
    assert json.loads((tmp_path / "again.json").read_text())["outcome"] == s["outcome"]


def test_keep_on_the_command_line_replaces_the_files(j1, tmp_path):
    d = tmp_path / "k"
    r = campaign([SWEEP, "-o", str(d), "-j", "2", "-q", "--keep", "landed,landed_outside_criteria", "--keep-max", "1"])
    assert r.returncode == 0, r.stderr
    first = sorted(os.listdir(j1 / "runs"))[:2]
    assert sorted(os.listdir(d / "runs")) == first
    assert "keep: {outcomes: [landed, landed_outside_criteria], max: 1}" in (d / "campaign.yaml").read_text()
    assert "1 kept run in" in r.stdout


def test_resolved_sweep_campaign_runs_again(j1, tmp_path):
    resolved = (j1 / "campaign.yaml").read_text()
    assert "runs_per_point: 3" in resolved and "path: environment.wind_speed_kt" in resolved
    d = tmp_path / "again"
    r = campaign([str(j1 / "campaign.yaml"), "-o", str(d), "-q"])
    assert r.returncode == 0, r.stderr
    assert (d / "runs.csv").read_bytes() == (j1 / "runs.csv").read_bytes()
    assert tree(d / "runs") == tree(j1 / "runs")


def test_a_folder_with_kept_runs_is_replaced_and_a_stranger_in_runs_is_not(j1, tmp_path):
    d = tmp_path / "out"
    shutil.copytree(j1, d)
    r = campaign([SWEEP, "-o", str(d), "-q", "--keep", "crashed"])
    assert r.returncode == 0, r.stderr
    assert "left at" not in r.stderr, "the earlier folder (with its runs/) was not removed"
    crashed = [f"run-{int(x['run']):06d}.csv" for x in rows(d) if x["outcome"] == "crashed"]
    assert sorted(n for n in os.listdir(d / "runs") if n.endswith(".csv")) == crashed if crashed else not os.path.exists(d / "runs")
    assert not [n for n in os.listdir(tmp_path) if ".b720-" in n], "a partial or earlier folder was left beside out"
    shutil.rmtree(d)
    shutil.copytree(j1, d)
    (d / "runs" / "notes.txt").write_text("mine")
    before = tree(d)
    r = campaign([SWEEP, "-o", str(d), "-q"])
    assert r.returncode == 2
    assert "runs holds 'notes.txt', which no campaign writes" in r.stderr
    assert tree(d) == before


@pytest.mark.parametrize("args,message", [
    (["--keep", "crashd"], "--keep crashd: unknown outcome 'crashd'"),
    (["--keep", "crashed,"], "--keep crashed,: an empty outcome"),
    (["--keep", "crashed", "--keep-max", "0"], "--keep-max 0: give 1 to 200"),
    (["--keep", "scenario_refused"], "a scenario_refused run was never flown"),
])
def test_bad_keep_options_are_refused_before_anything_is_written(tmp_path, args, message):
    r = campaign([SWEEP, "-o", str(tmp_path / "out"), *args])
    assert r.returncode == 2
    assert message in r.stderr
    assert not os.path.exists(tmp_path / "out")


@pytest.mark.parametrize("name,run,speed,frm", [("limit_conditions", 0, "25", "270"), ("limit_conditions", 399, "25", "0"),
                                                ("limit_conditions", 250, "10", "180"), ("crosswind_sweep", 319, "35", "90"),
                                                ("crosswind_sweep", 20, "0", "90")])
def test_the_sweep_campaign_files_fly_their_points(tmp_path, name, run, speed, frm):
    # Run i is point i // runs_per_point: its scenario carries that point's wind, and no dispersion sets it.
    c = os.path.join(HERE, "..", "..", "scenarios", "campaigns", name + ".yaml")
    r = campaign([c, "--run", str(run), "--scenario-out", str(tmp_path / "run.yaml")], timeout=120)
    assert r.returncode in (0, 5, 6), r.stderr
    row = next(csv.DictReader(io.StringIO(r.stdout)))
    assert (row[SWEPT[0]], row[SWEPT[1]]) == (speed, frm)
    text = (tmp_path / "run.yaml").read_text()
    assert f"wind_speed_kt: {speed}\n" in text and f"wind_from_deg: {frm}\n" in text


def test_keep_options_belong_to_a_campaign_not_to_one_run(tmp_path):
    r = campaign([SWEEP, "--run", "0", "--keep", "crashed"])
    assert r.returncode == 2
    assert "--keep and --keep-max belong to a campaign" in r.stderr
    # --keep-max alone needs outcomes to keep, from --keep or the file's keep:.
    c = os.path.join(HERE, "..", "..", "scenarios", "campaigns", "crosswind_sweep.yaml")
    r = campaign([c, "-o", str(tmp_path / "out"), "--keep-max", "5"])
    assert r.returncode == 2
    assert "--keep-max needs the outcomes to keep" in r.stderr
    assert not os.path.exists(tmp_path / "out")


def test_sensor_noise_in_calm_air_differs_run_to_run(tmp_path):
    """Each run gets its own sensors.seed (its own Philox stream): without turbulence the
    runs' sensor noises would otherwise all be seed 1's and the runs identical."""
    out = tmp_path / "calm"
    campaign([os.path.join(HERE, "sensors_calm.yaml"), "-o", str(out), "-q", "-j", "1"])
    r = rows(out)
    assert "turbulence_seed" not in r[0]
    seeds = [row["sensors_seed"] for row in r]
    assert len(set(seeds)) == len(seeds), seeds
    touch = [(row["t_touchdown_s"], row["lateral_offset_ft"], row["distance_past_threshold_ft"]) for row in r]
    assert len(set(touch)) == len(touch), touch
    # The run's scenario carries its seed, so `b720 run` of it flies that run.
    sc = tmp_path / "run1.yaml"
    res = campaign([os.path.join(HERE, "sensors_calm.yaml"), "--run", "1", "-o", str(tmp_path / "run1.csv"), "--scenario-out", str(sc)], timeout=120)
    assert res.returncode == 0, res.stderr
    assert "seed: " + seeds[1] in sc.read_text(), sc.read_text()[-400:]


def test_an_interrupt_while_kept_runs_fly_again_keeps_the_campaign_and_no_half_run(tmp_path):
    """SIGINT during the kept runs' second flight: the campaign (every run flown and written)
    lands whole, with no runs/ (a half-written trajectory is no kept run), exit 130."""
    import glob
    import signal
    import time
    out = tmp_path / "k"
    p = subprocess.Popen([B720, "campaign", os.path.join(HERE, "keep_many.yaml"), "-o", str(out), "-q", "-j", "1"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and p.poll() is None:
        if glob.glob(str(tmp_path / ".k.b720-partial-*" / "runs" / "*.csv")):
            p.send_signal(signal.SIGINT)
            break
        time.sleep(0.005)
    so, se = p.communicate(timeout=120)
    if p.returncode == 0:
        pytest.skip("the kept runs were flown before the interrupt came")
    assert p.returncode == 130, so + se
    assert "none is kept" in se, se
    assert not (out / "runs").exists()
    r = rows(out)
    assert len(r) == 20
    assert json.loads((out / "summary.json").read_text())["interrupted"] is False
    assert not glob.glob(str(tmp_path / ".k.b720-partial-*")), "the partial folder was left"
