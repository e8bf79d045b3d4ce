"""b720 campaign report and compare (issue 23 items 2 and 5) on hand-made campaign folders.

report_fixture/a and b are twelve runs each, the same draws, written by hand with RFC 4180
quoting in the messages (a quoted comma, doubled quotes, a line break). The expected counts are
counted by hand from those files; the Wilson bounds are computed here from the formula (an
independent implementation of statistics.cc's).
"""
import csv
import json
import math
import os
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
FIX = os.path.join(HERE, "report_fixture")
B720 = os.environ.get("B720_BIN", os.path.join(HERE, "..", "..", "build", "b720"))
W20 = "environment.turbulence.w20_kt"


def wilson(k, n, z=1.959963984540054):
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (0.0 if k == 0 else c - h, 1.0 if k == n else c + h)


def b720(*args, cwd):
    return subprocess.run([B720, "campaign", *args], cwd=cwd, capture_output=True, text=True, timeout=60)


@pytest.fixture
def folders(tmp_path):
    for d in ("a", "b"):
        shutil.copytree(os.path.join(FIX, d), tmp_path / d)
    return tmp_path


def test_report_by_given_edges_counts_fractions_wilson_and_means(folders):
    r = b720("report", "a", "--by", W20 + "=15,20,25,30", "-o", "rep", cwd=folders)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[-1] == "wrote rep.csv, rep.json"
    rows = list(csv.DictReader(open(folders / "rep.csv")))
    assert [x[W20] for x in rows] == ["[15, 20)", "[20, 25)", "[25, 30]"]
    # By hand: runs 0-3 | 4-6 | 7-11 (30 is in the last, closed bin).
    expect = {"[15, 20)": {"n": 4, "landed": 3, "landed_outside_criteria": 1},
              "[20, 25)": {"n": 3, "landed": 1, "landed_outside_criteria": 1, "crashed": 1},
              "[25, 30]": {"n": 5, "landed": 2, "landed_outside_criteria": 1, "crashed": 1, "no_touchdown": 1}}
    sink = {"[15, 20)": (4, 19 / 4), "[20, 25)": (3, 26 / 3), "[25, 30]": (4, 35 / 4)}
    for x in rows:
        e = expect[x[W20]]
        n = e["n"]
        assert int(x["n"]) == n
        for o in ("landed", "landed_outside_criteria", "crashed", "no_touchdown"):
            k = e.get(o, 0)
            assert int(x[o + ":count"]) == k
            assert float(x[o + ":fraction"]) == pytest.approx(k / n, abs=1e-15)
            lo, hi = wilson(k, n)
            assert float(x[o + ":wilson95_lo"]) == pytest.approx(lo, abs=1e-12)
            assert float(x[o + ":wilson95_hi"]) == pytest.approx(hi, abs=1e-12)
        assert int(x["sink_rate_fps:n"]) == sink[x[W20]][0]
        assert float(x["sink_rate_fps:mean"]) == pytest.approx(sink[x[W20]][1], abs=1e-12)
    j = json.load(open(folders / "rep.json"))
    assert j["outcomes"] == ["landed", "landed_outside_criteria", "no_touchdown", "crashed"]  # the campaign's order
    assert j["rows"][1]["outcomes"]["crashed"]["wilson95"] == pytest.approx(list(wilson(1, 3)), abs=1e-12)
    assert "0.750 [0.301, 0.954]" in r.stdout  # landed in [15, 20): 3 of 4


def test_report_default_bins_words_and_two_way(folders):
    r = b720("report", "a", "--by", W20, cwd=folders)
    assert r.returncode == 0, r.stderr
    # Beside the folder, never in it.
    assert os.path.exists(folders / ("a.by-" + W20 + ".csv")) and sorted(os.listdir(folders / "a")) == ["runs.csv", "summary.json"]
    j = json.load(open(folders / ("a.by-" + W20 + ".json")))
    assert j["by"][0]["edges"] == [15, 17.5, 20, 22.5, 25, 27.5, 30]  # range 15: a fifth is 3, the round width 2.5
    assert [x["n"] for x in j["rows"]] == [2, 2, 2, 1, 2, 3]
    r = b720("report", "a", "--by", "environment.turbulence.intensity", "--metric", "distance_past_threshold_ft", "-o", "w", cwd=folders)
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(folders / "w.csv")))
    assert [(x["environment.turbulence.intensity"], x["n"], x["landed:count"]) for x in rows] == [("light", "6", "3"), ("moderate", "6", "3")]
    assert float(rows[0]["distance_past_threshold_ft:mean"]) == pytest.approx((1500 + 1600 + 2600 + 2900 + 3000 + 2000) / 6)
    r = b720("report", "a", "--by", "environment.turbulence.intensity", "--by", W20 + "=15,25,30", "-o", "two", cwd=folders)
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(folders / "two.csv")))
    # light: runs 0,1,2,6 below 25 and 9,11 above; moderate: 3,4,5 and 7,8,10.
    assert [(x["environment.turbulence.intensity"], x[W20], x["n"]) for x in rows] == [
        ("light", "[15, 25)", "4"), ("light", "[25, 30]", "2"), ("moderate", "[15, 25)", "3"), ("moderate", "[25, 30]", "3")]


def test_report_of_a_metric_column_gives_the_runs_without_a_value_a_bin(folders):
    r = b720("report", "a", "--by", "sink_rate_fps=0,10,20", "-o", "s", cwd=folders)
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(folders / "s.csv")))
    assert [(x["sink_rate_fps"], x["n"]) for x in rows] == [("[0, 10)", "9"), ("[10, 20]", "2"), ("(no value)", "1")]


def test_report_is_byte_identical_when_run_again(folders):
    for k in (1, 2):
        assert b720("report", "a", "--by", W20, "-o", f"r{k}", cwd=folders).returncode == 0
    for ext in (".csv", ".json"):
        assert open(folders / ("r1" + ext), "rb").read() == open(folders / ("r2" + ext), "rb").read()


def test_compare_transitions_and_paired_differences(folders):
    r = b720("compare", "a", "b", "--metric", "sink_rate_fps", "--top", "3", "-o", "cmp", cwd=folders)
    assert r.returncode == 0, r.stderr
    j = json.load(open(folders / "cmp.json"))
    assert j["outcomes"] == ["landed", "landed_outside_criteria", "no_touchdown", "crashed"]
    # By hand, rows A, columns B: landed stays landed (0,1,3,5,7,11); loc -> landed (2,9), loc stays (6);
    # no_touchdown -> landed (10); crashed -> loc (4), crashed stays (8).
    assert j["transitions"] == [[6, 0, 0, 0], [2, 1, 0, 0], [1, 0, 0, 0], [0, 1, 0, 1]]
    d = [2.5 - 3, 3.5 - 4, 5 - 7, 4 - 5, 9 - 13, 4.5 - 5, 7 - 8, 5 - 6, 13 - 14, 6 - 9, 5 - 6]  # run 10 has no A value
    mean = sum(d) / len(d)
    sd = math.sqrt(sum((x - mean) ** 2 for x in d) / (len(d) - 1))
    half = 2.2281388519649385 * sd / math.sqrt(len(d))  # Student t 0.975 at 10 degrees of freedom
    s = j["differences"]["sink_rate_fps"]
    assert s["n"] == 11 and s["b_only"] == 1 and s["a_only"] == 0
    assert s["mean"] == pytest.approx(mean, abs=1e-12) and s["sd"] == pytest.approx(sd, abs=1e-12)
    assert s["t95"] == pytest.approx([mean - half, mean + half], abs=1e-4)
    # Changed outcomes first (2, 4, 9, 10), by |difference| largest first: 4 (4), 9 (3), 2 (2).
    assert [x["run"] for x in j["changed_most"]] == [4, 9, 2]
    rows = list(csv.DictReader(open(folders / "cmp.csv")))
    assert len(rows) == 12 and rows[10]["sink_rate_fps:a"] == "" and rows[10]["sink_rate_fps:b"] == "5"
    assert j["warnings"] == []


def test_compare_leaves_out_runs_flown_in_one_only_with_a_warning(folders):
    lines = open(folders / "b" / "runs.csv").read().splitlines(keepends=True)
    open(folders / "b" / "runs.csv", "w").write("".join(lines[:-2]))  # an interrupted B: runs 0-9
    r = b720("compare", "a", "b", "-o", "cmp", cwd=folders)
    assert r.returncode == 0, r.stderr
    assert "warning: 10 runs in both are compared; 2 flown in a only and 0 in b only are left out" in r.stderr
    assert sum(map(sum, json.load(open(folders / "cmp.json"))["transitions"])) == 10


def test_compare_warns_when_a_dispersed_column_differs(folders):
    text = open(folders / "b" / "runs.csv").read().replace("\n3,19,moderate", "\n3,19.5,moderate")
    open(folders / "b" / "runs.csv", "w").write(text)
    r = b720("compare", "a", "b", "-o", "cmp", cwd=folders)
    assert r.returncode == 0 and "warning: environment.turbulence.w20_kt differs in 1 of the paired runs" in r.stderr
