"""b720 campaign through the binary.

The 40-run campaign (forty.yaml) gives the same bytes at -j 1, -j 2 and on two MPI ranks;
--run I reproduces row I, and the scenario it writes flies the same under b720 run; the
resolved campaign.yaml runs again to the same rows; an interrupt ends with complete outputs for
the runs done; progress is a redrawn bar on a terminal and a line per 10 % off one.
"""
import csv
import io
import json
import math
import os
import pty
import shutil
import signal
import subprocess
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
FORTY = os.path.join(HERE, "forty.yaml")
B720 = os.environ.get("B720_BIN", os.path.join(HERE, "..", "..", "build", "b720"))
OUTPUTS = ("runs.csv", "summary.json", "campaign.yaml", "scenario.yaml")


def campaign(args, cwd=None, timeout=300, **kw):
    return subprocess.run([B720, "campaign", *args], cwd=cwd, capture_output=True, text=True, timeout=timeout, **kw)


@pytest.fixture(scope="module")
def j1(tmp_path_factory):
    d = tmp_path_factory.mktemp("j1") / "out"
    r = campaign([FORTY, "-o", str(d), "-j", "1"])
    assert r.returncode == 0, r.stderr
    return d


def read(d, name):
    return (d / name).read_bytes()


def rows(d):
    return list(csv.DictReader(io.StringIO(read(d, "runs.csv").decode())))


def test_forty_runs_all_judged(j1):
    rs = rows(j1)
    assert [int(r["run"]) for r in rs] == list(range(40))
    summary = json.loads(read(j1, "summary.json"))
    assert summary["runs_done"] == 40 and summary["interrupted"] is False
    assert sum(summary["outcomes"].values()) == 40
    assert summary["outcomes"]["landed"] + summary["outcomes"]["landed_outside_criteria"] > 30
    # The choice was drawn with its weights (1, 2, 1): every value appears.
    assert set(summary["dispersions"]["pilot.decrab.height_ft"]) == {"15", "20", "30"}
    assert all(r["environment.ils.glideslope_angle_error_deg"] == "0.1" for r in rs)
    # The tailwind limit redrew some runs (their draws, not only their count, go through -j 2 and MPI).
    assert sum(int(r["wind_redraw"]) > 0 for r in rs) >= 2
    tail = [-float(r["environment.wind_speed_kt"]) * math.cos(math.radians(float(r["environment.wind_from_deg"]))) for r in rs]
    assert max(tail) <= 10.0  # the runway heads north: a wind from 180 is all tailwind


def test_two_threads_give_the_same_bytes(j1, tmp_path):
    d = tmp_path / "j2"
    r = campaign([FORTY, "-o", str(d), "-j", "2"])
    assert r.returncode == 0, r.stderr
    for name in OUTPUTS:
        assert read(d, name) == read(j1, name), name


@pytest.mark.skipif(os.environ.get("B720_MPI") != "1", reason="this build has no MPI (-DB720_MPI=ON)")
def test_two_mpi_ranks_give_the_same_bytes(j1, tmp_path):
    mpirun = os.environ.get("B720_MPIRUN") or shutil.which("mpirun")
    assert mpirun, "an MPI build needs mpirun (Debian openmpi-bin)"
    d = tmp_path / "mpi"
    # Open MPI refuses root without these (CI runs as root); other users are unaffected.
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    r = subprocess.run([mpirun, "--oversubscribe", "-np", "2", B720, "campaign", FORTY, "-o", str(d), "-j", "1"],
                       capture_output=True, text=True, timeout=300, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    for name in OUTPUTS:
        assert read(d, name) == read(j1, name), name


@pytest.mark.parametrize("i", [0, 17, 39])
def test_run_i_alone_reproduces_its_row(j1, tmp_path, i):
    r = campaign([FORTY, "--run", str(i), "-o", str(tmp_path / "run.csv"), "--summary", str(tmp_path / "run.json"),
                  "--scenario-out", str(tmp_path / "run.yaml")])
    lines = read(j1, "runs.csv").decode().splitlines(keepends=True)
    assert r.stdout == lines[0] + lines[1 + i]
    assert r.returncode in (0, 5, 6), r.stderr
    row = rows(j1)[i]
    s = json.loads((tmp_path / "run.json").read_text())
    assert s["outcome"] == row["outcome"]
    if s.get("touchdown"):
        assert s["touchdown"]["distance_past_threshold_ft"] == float(row["distance_past_threshold_ft"])
        assert s["touchdown"]["sink_rate_fps"] == float(row["sink_rate_fps"])
    # The run's scenario, alone, flies the same under b720 run.
    again = subprocess.run([B720, "run", str(tmp_path / "run.yaml"), "-o", str(tmp_path / "again.csv")],
                           capture_output=True, text=True, timeout=120)
    assert again.returncode == r.returncode, again.stderr
    assert (tmp_path / "again.csv").read_bytes() == (tmp_path / "run.csv").read_bytes()


def test_run_index_outside_the_campaign_is_refused(tmp_path):
    r = campaign([FORTY, "--run", "40"])
    assert r.returncode == 2
    assert "the campaign has runs 0 to 39" in r.stderr


def test_resolved_campaign_runs_again(j1, tmp_path):
    resolved = read(j1, "campaign.yaml").decode()
    assert "scenario: scenario.yaml" in resolved and "runs: 40" in resolved
    assert read(j1, "scenario.yaml") == open(os.path.join(HERE, "..", "..", "scenarios", "campaigns", "final_approach.yaml"), "rb").read()
    d = tmp_path / "again"
    r = campaign([str(j1 / "campaign.yaml"), "-o", str(d)])
    assert r.returncode == 0, r.stderr
    assert read(d, "runs.csv") == read(j1, "runs.csv")
    # The same campaign again, but for the first line, which says where it was resolved from.
    assert resolved.splitlines()[1:] == read(d, "campaign.yaml").decode().splitlines()[1:]


def test_progress_off_a_terminal_is_a_line_per_tenth(j1, tmp_path):
    r = campaign([FORTY, "-o", str(tmp_path / "p"), "-j", "2"])
    lines = [l for l in r.stderr.splitlines() if l.startswith("forty: ")]
    # One line for each tenth, reached as it is reached (a run or two later at most).
    done = [int(l.split()[1].split("/")[0]) for l in lines]
    assert len(done) == 10 and done[-1] == 40, r.stderr
    assert all(4 * (k + 1) <= d <= 4 * (k + 1) + 2 for k, d in enumerate(done)), r.stderr
    assert "runs/s" in lines[-1] and "ETA" in lines[-1] and "landed" in lines[-1]


def test_progress_on_a_terminal_is_a_redrawn_bar(tmp_path):
    main, sub = pty.openpty()
    p = subprocess.Popen([B720, "campaign", FORTY, "-o", str(tmp_path / "t"), "-j", "2"], stdout=subprocess.DEVNULL,
                         stderr=sub, stdin=subprocess.DEVNULL)
    os.close(sub)
    out = b""
    while True:
        try:
            chunk = os.read(main, 65536)
        except OSError:
            break
        if not chunk:
            break
        out += chunk
    assert p.wait(timeout=300) == 0
    os.close(main)
    text = out.decode()
    assert "\r\x1b[K" in text and "[" + "#" * 24 + "] 40/40 runs 100%" in text


def test_interrupt_writes_complete_outputs_for_the_runs_done(tmp_path):
    c = tmp_path / "long.yaml"
    c.write_text(open(FORTY).read().replace("runs: 40", "runs: 2000").replace("../../scenarios", os.path.join(HERE, "..", "..", "scenarios")))
    out = tmp_path / "out"
    p = subprocess.Popen([B720, "campaign", str(c), "-o", str(out), "-j", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    # Wait for the first progress line (10 %: 200 runs), then interrupt.
    deadline = time.time() + 240
    seen = ""
    while time.time() < deadline:
        line = p.stderr.readline()
        seen += line
        if "200/2000" in line or "/2000 runs" in line:
            break
    time.sleep(0.5)
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=60)
    assert p.returncode == 130, seen + stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["interrupted"] is True and 200 <= s["runs_done"] < 2000
    rs = list(csv.reader(open(out / "runs.csv")))
    header, body = rs[0], rs[1:]
    assert len(body) == s["runs_done"] == sum(s["outcomes"].values())
    assert all(len(r) == len(header) for r in body)
    assert s["outcomes"]["interrupted"] == 0  # runs in flight finished; none was cut short
    assert "interrupted" in stdout
    # A run done in the interrupted campaign is the run --run flies.
    last = body[-1]
    one = campaign([str(c), "--run", last[0]])
    assert one.stdout.splitlines()[1] == ",".join(last) or list(csv.reader(io.StringIO(one.stdout)))[1] == last


def test_an_output_that_cannot_be_written_is_refused_before_the_runs(tmp_path):
    # summary.json a folder: refused before flying, nothing written, and no "wrote" line.
    d = tmp_path / "out"
    (d / "summary.json").mkdir(parents=True)
    r = campaign([FORTY, "-o", str(d), "-j", "2", "-q"], timeout=30)
    assert r.returncode == 2
    assert "summary.json" in r.stderr and "it is a directory; nothing was written" in r.stderr, r.stderr
    assert "wrote" not in r.stdout and "runs" not in r.stdout
    assert sorted(p.name for p in d.iterdir()) == ["summary.json"]
