"""tools/plot_campaign_report.py: the breakdown, compare and funnel pictures drawn from the JSON that
b720 campaign report / compare write for the hand-made folders of tests/campaign/report_fixture/,
and from synthetic trajectories; a malformed input names its file and exits 2, writing nothing.
Skipped when matplotlib is missing (apt-get install python3-matplotlib).
"""
import os
import shutil
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib")

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "plot_campaign_report.py")
FIX = os.path.join(HERE, "..", "campaign", "report_fixture")
B720 = os.environ.get("B720_BIN", os.path.join(HERE, "..", "..", "build", "b720"))
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
TRAJ_HEAD = ["t_s", "h_gear_ft", "h_dot_fps", "theta_deg", "ve_kt", "thrust1_lbf", "thrust2_lbf", "thrust3_lbf", "thrust4_lbf"]


def plot(*args, cwd):
    return subprocess.run([sys.executable, TOOL, *args], cwd=cwd, capture_output=True, text=True, timeout=120)


@pytest.fixture
def folders(tmp_path):
    if not os.path.exists(B720):
        pytest.skip("build/b720 not built")
    for d in ("a", "b"):
        shutil.copytree(os.path.join(FIX, d), tmp_path / d)
    return tmp_path


def test_breakdown_one_and_two_way(folders):
    assert subprocess.run([B720, "campaign", "report", "a", "--by", "environment.turbulence.w20_kt", "-o", "rep"], cwd=folders).returncode == 0
    r = plot("breakdown", "rep.json", "-o", "b.png", cwd=folders)
    assert r.returncode == 0, r.stderr
    assert (folders / "b.png").read_bytes()[:8] == PNG_MAGIC
    assert subprocess.run([B720, "campaign", "report", "a", "--by", "environment.turbulence.intensity", "--by",
                           "environment.turbulence.w20_kt=15,25,30", "-o", "two"], cwd=folders).returncode == 0
    assert plot("breakdown", "two.json", "-o", "t.png", cwd=folders).returncode == 0
    r = plot("breakdown", "two.json", "--outcome", "diverged", "-o", "u.png", cwd=folders)
    assert r.returncode == 2 and "--outcome: error: outcome 'diverged' does not occur" in r.stderr
    assert not (folders / "u.png").exists()


def test_compare_picture(folders):
    assert subprocess.run([B720, "campaign", "compare", "a", "b", "-o", "cmp"], cwd=folders, capture_output=True).returncode == 0
    r = plot("compare", "cmp.json", "--metric", "sink_rate_fps", "-o", "c.png", cwd=folders)
    assert r.returncode == 0, r.stderr
    assert (folders / "c.png").read_bytes()[:8] == PNG_MAGIC
    r = plot("compare", "cmp.json", "--metric", "pitch_deg", "-o", "d.png", cwd=folders)
    assert r.returncode == 2 and "cmp.json: error: no transitions or no paired difference of 'pitch_deg'" in r.stderr


def write_trajectory(path, sink_fps):
    """A straight descent from 300 ft at sink_fps, 10 samples a second, to the contact and a rollout."""
    lines = [",".join(TRAJ_HEAD)]
    t, h = 0.0, 300.0
    while h > -1:
        lines.append(",".join(str(v) for v in (t, max(h, 0.0), -sink_fps if h > 0 else 0.0, 2.0, 135.0, 2000, 2000, 2000, 2000)))
        t += 0.1
        h -= sink_fps * 0.1
    open(path, "w").write("\n".join(lines) + "\n")


def test_funnel_from_kept_trajectories(folders):
    os.mkdir(folders / "a" / "runs")
    for run, sink in ((0, 3.0), (4, 13.0), (9, 9.0)):
        write_trajectory(folders / "a" / "runs" / f"run-{run:06d}.csv", sink)
    for extra in ([], ["--log"]):
        r = plot("funnel", "a", "-o", "f.png", *extra, cwd=folders)
        assert r.returncode == 0, r.stderr
        assert (folders / "f.png").read_bytes()[:8] == PNG_MAGIC
    write_trajectory(folders / "a" / "runs" / "run-000099.csv", 5.0)  # not a run of runs.csv
    r = plot("funnel", "a", "-o", "g.png", cwd=folders)
    assert r.returncode == 2 and "run-000099.csv: error: run 99 is not in a/runs.csv" in r.stderr and not (folders / "g.png").exists()


def test_funnel_without_trajectories_says_how_to_keep_them(folders):
    r = plot("funnel", "b", "-o", "f.png", cwd=folders)
    assert r.returncode == 2 and "b/runs: error: no kept trajectories" in r.stderr
