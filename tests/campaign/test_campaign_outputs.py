"""b720 campaign's outputs survive (issue 26), through the binary.

runs.csv grows as the runs finish, in run order, in a partial folder beside -o DIR that is renamed
into place whole (an earlier campaign's folder replaced, never mixed); a SIGKILL leaves the earlier
outputs as they were; a second campaign on the same folder is refused by a lock; a full disk stops
the campaign with the rows flown kept and marked; progress into a closed pipe does not stop it;
SIGUSR1, SIGUSR2 and SIGALRM stop it as SIGINT does; a campaign whose every run the scenario
refused exits 2; under mpirun --run is flown by rank 0 alone and an interrupt of the ranks exits 130.
"""
import csv
import io
import json
import os
import re
import shutil
import signal
import subprocess
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
FORTY = os.path.join(HERE, "forty.yaml")
SCENARIOS = os.path.join(HERE, "..", "..", "scenarios")
B720 = os.environ.get("B720_BIN", os.path.join(HERE, "..", "..", "build", "b720"))
OUTPUTS = ["campaign.yaml", "runs.csv", "scenario.yaml", "summary.json"]
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def campaign_file(tmp_path, runs, name="long"):
    c = tmp_path / (name + ".yaml")
    c.write_text(open(FORTY).read().replace("runs: 40", f"runs: {runs}").replace("../../scenarios", SCENARIOS))
    return str(c)


def start(args, cwd, **kw):
    return subprocess.Popen([B720, "campaign", *args], cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def first_progress(p, runs):
    """Reads stderr to the first progress line (a tenth of the runs flown)."""
    deadline, seen = time.time() + 240, ""
    while time.time() < deadline:
        line = p.stderr.readline()
        seen += line
        if f"/{runs} runs" in line or not line:
            return seen
    return seen


def rows(path):
    return list(csv.reader(open(path, newline="")))


def snapshot(d):
    return {n: (d / n).read_bytes() for n in sorted(os.listdir(d))}


def beside(parent, name="out"):
    return sorted(n for n in os.listdir(parent) if n.startswith("." + name + ".b720-"))


def small_campaign(tmp_path, cwd, out="out", runs=2):
    r = subprocess.run([B720, "campaign", campaign_file(tmp_path, runs, "small"), "-o", out, "-j", "2", "-q"], cwd=cwd,
                       capture_output=True, text=True, timeout=120)
    return r


def test_runs_csv_grows_as_runs_finish_and_a_sigkill_leaves_the_earlier_outputs(tmp_path):
    assert small_campaign(tmp_path, tmp_path).returncode == 0
    out = tmp_path / "out"
    earlier = snapshot(out)
    p = start([campaign_file(tmp_path, 400), "-o", "out", "-j", "2"], tmp_path)
    first_progress(p, 400)
    time.sleep(0.5)
    partial = [n for n in beside(tmp_path) if ".b720-partial-" in n]
    assert len(partial) == 1, beside(tmp_path)
    grown = rows(tmp_path / partial[0] / "runs.csv")
    assert grown[0][0] == "run" and len(grown) > 30
    assert [int(r[0]) for r in grown[1:]] == list(range(len(grown) - 1)), "rows out of run order"
    assert snapshot(out) == earlier, "a campaign in flight touched the earlier outputs"
    p.kill()
    p.communicate(timeout=60)
    # The earlier campaign whole; the killed one's rows only in the folder named partial.
    assert snapshot(out) == earlier
    assert os.listdir(tmp_path / partial[0]) == ["runs.csv"]
    r = small_campaign(tmp_path, tmp_path, runs=3)
    assert r.returncode == 0, r.stderr
    assert len(rows(out / "runs.csv")) == 4
    assert ".out.b720-lock" not in os.listdir(tmp_path), "the lock outlived its campaign"


def test_a_second_campaign_on_the_same_folder_is_refused(tmp_path):
    p = start([campaign_file(tmp_path, 400), "-o", "out", "-j", "2"], tmp_path)
    first_progress(p, 400)
    r = small_campaign(tmp_path, tmp_path)
    lock = os.path.join(os.path.realpath(tmp_path), ".out.b720-lock")
    assert r.returncode == 2
    assert r.stderr.splitlines()[0] == f"b720 campaign: error: -o out: another campaign is writing it (it holds {lock}); nothing was written"
    p.send_signal(signal.SIGINT)
    _, stderr = p.communicate(timeout=120)
    assert p.returncode == 130, stderr
    assert sorted(os.listdir(tmp_path / "out")) == OUTPUTS
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["interrupted"] is True and len(rows(tmp_path / "out" / "runs.csv")) == s["runs_done"] + 1
    assert beside(tmp_path) == [], "a partial folder or lock left behind"


def test_an_earlier_campaigns_folder_is_replaced_whole(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "runs.csv").write_text("run,outcome\n0,an earlier campaign's row\n")
    (out / "summary.json").write_text("{}\n")
    os.chmod(out, 0o750)
    r = small_campaign(tmp_path, tmp_path)
    assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(out)) == OUTPUTS
    assert json.loads((out / "summary.json").read_text())["runs_done"] == 2
    assert os.stat(out).st_mode & 0o777 == 0o750, "the replaced folder's mode is kept"
    assert beside(tmp_path) == []
    assert r.stdout.splitlines()[-1] == "wrote out/runs.csv, out/summary.json, out/campaign.yaml, out/scenario.yaml"


def test_a_symlinked_folder_is_replaced_behind_its_link(tmp_path):
    (tmp_path / "real").mkdir()
    os.symlink("real", tmp_path / "out")
    assert small_campaign(tmp_path, tmp_path).returncode == 0
    assert os.path.islink(tmp_path / "out") and sorted(os.listdir(tmp_path / "real")) == OUTPUTS
    assert small_campaign(tmp_path, tmp_path, runs=3).returncode == 0
    assert os.path.islink(tmp_path / "out") and len(rows(tmp_path / "real" / "runs.csv")) == 4


def test_a_full_disk_stops_the_campaign_with_the_rows_flown_kept(tmp_path):
    if os.geteuid() != 0:
        pytest.skip("mounting a small tmpfs needs root")
    mnt = tmp_path / "small_disk"
    mnt.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=32k", "tmpfs", str(mnt)], capture_output=True).returncode != 0:
        pytest.skip("cannot mount a tmpfs here")
    try:
        out = mnt / "out"
        out.mkdir()
        (out / "runs.csv").write_text("run,outcome\n0,an earlier campaign's row\n")
        earlier = snapshot(out)
        r = subprocess.run([B720, "campaign", campaign_file(tmp_path, 200), "-o", str(out), "-j", "2", "-q"], capture_output=True,
                           text=True, timeout=300)
        assert r.returncode == 2, r.stderr
        m = re.fullmatch(r"b720 campaign: error: (\S+/\.out\.b720-partial-\w+)/runs\.csv: No space left on device; the campaign stopped; "
                         r"the (\d+) runs written are kept in \1( \(its summary.json says what is missing\))?, and the output folder is as it was",
                         r.stderr.strip())
        assert m, r.stderr
        assert snapshot(out) == earlier, "a failed campaign touched the earlier outputs"
        kept = rows(os.path.join(m.group(1), "runs.csv"))
        n = int(m.group(2))
        assert 0 < n < 200 and len(kept) == n + 1
        assert [int(x[0]) for x in kept[1:]] == list(range(n)) and all(len(x) == len(kept[0]) for x in kept)
        if m.group(3):
            s = json.loads(open(os.path.join(m.group(1), "summary.json")).read())
            assert s["output_error"] == "runs.csv: No space left on device" and s["runs_done"] == n and s["interrupted"] is True
        assert "wrote" not in r.stdout
    finally:
        subprocess.run(["umount", str(mnt)])


def test_progress_into_a_closed_pipe_does_not_stop_the_campaign(tmp_path):
    # `b720 campaign ... 2>&1 | head -1`: the progress after the first line meets a closed pipe.
    p = subprocess.Popen([B720, "campaign", FORTY, "-o", str(tmp_path / "out"), "-j", "2"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    assert b"/40 runs" in p.stdout.readline()
    p.stdout.close()
    assert p.wait(timeout=300) == 0
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["runs_done"] == 40 and s["interrupted"] is False


@pytest.mark.parametrize("sig", [signal.SIGUSR1, signal.SIGUSR2, signal.SIGALRM])
def test_the_runs_signals_stop_a_campaign_as_sigint_does(tmp_path, sig):
    p = start([campaign_file(tmp_path, 400), "-o", "out", "-j", "2"], tmp_path)
    first_progress(p, 400)
    p.send_signal(sig)
    stdout, stderr = p.communicate(timeout=120)
    assert p.returncode == 130, stderr
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["interrupted"] is True and 40 <= s["runs_done"] < 400
    assert len(rows(tmp_path / "out" / "runs.csv")) == s["runs_done"] + 1
    assert "(interrupted)" in stdout


def test_a_campaign_with_no_run_flown_exits_2(tmp_path):
    # Each dispersion alone loads; together the trim puts the gear below the runway: every run refused.
    shutil.copytree(os.path.join(HERE, "..", "bad_input", "campaign", "base"), tmp_path / "base")
    (tmp_path / "refused.yaml").write_text("scenario: base/approach.yaml\nruns: 3\nseed: 1\ndispersions:\n"
                                           "  environment.runway.elevation_ft: {fixed: 2000}\n  initial.trim.altitude_ft: {fixed: 1600}\n")
    r = subprocess.run([B720, "campaign", "refused.yaml", "-o", "out", "-q"], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert r.stderr.splitlines()[-1] == ("b720 campaign: error: no run was flown: the scenario refused every run's draws "
                                         "(outcome scenario_refused; runs.csv gives each message)")
    assert sorted(os.listdir(tmp_path / "out")) == OUTPUTS  # the refusals are the result, written
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["outcomes"]["scenario_refused"] == 3


def mpirun():
    m = os.environ.get("B720_MPIRUN") or shutil.which("mpirun")
    if not m or os.environ.get("B720_MPI") != "1":
        pytest.skip("an MPI build with mpirun (B720_MPI=1)")
    return m


def test_run_under_mpirun_is_flown_by_rank_0_alone(tmp_path):
    alone = subprocess.run([B720, "campaign", FORTY, "--run", "3"], capture_output=True, text=True, timeout=120)
    r = subprocess.run([mpirun(), "--oversubscribe", "-np", "2", B720, "campaign", FORTY, "--run", "3"], capture_output=True, text=True,
                       timeout=120, env=MPI_ENV)
    assert r.returncode == 0, r.stderr
    assert r.stdout == alone.stdout and len(r.stdout.splitlines()) == 2


def ranks_of(pid):
    out = []
    for d in filter(str.isdigit, os.listdir("/proc")):
        try:
            stat = open(f"/proc/{d}/stat").read()
        except OSError:
            continue
        if int(stat.rsplit(")", 1)[1].split()[1]) == pid and "b720" in stat.split(")", 1)[0]:
            out.append(int(d))
    return out


@pytest.mark.parametrize("whom", ["ranks", "mpirun"])
def test_an_interrupt_under_mpirun_keeps_the_runs_flown(tmp_path, whom):
    p = subprocess.Popen([mpirun(), "--oversubscribe", "-np", "2", B720, "campaign", campaign_file(tmp_path, 400), "-o", "out", "-j", "1"],
                         cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=MPI_ENV)
    first_progress(p, 200)  # rank 0's share
    ranks = ranks_of(p.pid)
    assert len(ranks) == 2, ranks
    for pid in (ranks if whom == "ranks" else [p.pid]):
        os.kill(pid, signal.SIGINT)
    _, stderr = p.communicate(timeout=120)
    # Rank 0 exits 130 and the others 0 once it has written; Open MPI's mpirun, itself
    # interrupted, ends with its own status 1 (docs/cluster.md).
    assert p.returncode == (130 if whom == "ranks" else 1), stderr[-2000:]
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["interrupted"] is True and 0 < s["runs_done"] < 400
    assert len(rows(tmp_path / "out" / "runs.csv")) == s["runs_done"] + 1
