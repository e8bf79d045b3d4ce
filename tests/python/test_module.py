# SPDX-License-Identifier: MIT
"""The Python module b720 against the b720 command: the same numbers, value for value."""
import json
import threading

import numpy as np
import pytest

import b720
from conftest import ROOT, assert_same_columns, cli, cli_run

# The default approach and two off-nominal cases: a microburst on the approach, a go-around at 100 ft.
SCENARIOS = ["scenarios/approach.yaml", "scenarios/captures/microburst_2nmi.yaml", "scenarios/captures/go_around_100ft.yaml"]


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_run_equals_cli(b720_bin, tmp_path, scenario):
    path = ROOT / scenario
    p, header, cols, summary = cli_run(b720_bin, path, tmp_path)
    r = b720.run(str(path))
    assert list(b720.COLUMNS) == header
    assert_same_columns(r.trajectory, cols)
    assert r.summary == summary
    assert r.outcome == summary["outcome"]
    assert r.report == p.stdout
    assert r.exit_code == p.returncode


def test_run_from_dict_and_rate(b720_bin, tmp_path):
    import yaml
    path = ROOT / "tests/golden/elevator_doublet.yaml"
    d = yaml.safe_load(path.read_text())
    r = b720.run(d, output_rate_hz=5)
    d["simulation"]["output_rate_hz"] = 5
    copy = tmp_path / "doublet5.yaml"
    copy.write_text(yaml.safe_dump(d))
    _, _, cols, summary = cli_run(b720_bin, copy, tmp_path)
    assert_same_columns(r.trajectory, cols)
    assert np.allclose(np.diff(r.trajectory["t_s"]), 0.2)
    summary.pop("scenario"), r.summary.pop("scenario")
    assert r.summary == summary


def test_to_pandas():
    pandas = pytest.importorskip("pandas")
    df = b720.run(str(ROOT / "tests/golden/elevator_doublet.yaml")).to_pandas()
    assert isinstance(df, pandas.DataFrame) and list(df.columns) == list(b720.COLUMNS)


@pytest.mark.parametrize("chunks", [[1], [7, 1, 250], [100000]])
def test_simulation_steps_equal_run(chunks):
    path = str(ROOT / "scenarios/approach.yaml")
    ref = b720.run(path)
    sim = b720.Simulation(path)
    assert sim.outcome is None and sim.time_s == 0.0
    i = 0
    while not sim.ended:
        n = chunks[i % len(chunks)]
        flown = sim.step(n)
        assert flown <= n
        i += 1
    assert sim.outcome == ref.outcome
    assert sim.summary == ref.summary
    assert_same_columns(sim.trajectory, ref.trajectory)
    assert sim.step(10) == 0
    # reset flies it again, the same
    sim.reset()
    assert sim.time_s == 0.0 and sim.outcome is None
    sim.step(10**6)
    assert sim.summary == ref.summary


def test_simulation_state_is_the_row():
    path = str(ROOT / "tests/golden/elevator_doublet.yaml")
    ref = b720.run(path)
    sim = b720.Simulation(path)
    rate = ref.summary["rate_hz"]
    every = int(round((ref.trajectory["t_s"][1] - ref.trajectory["t_s"][0]) * rate))
    for row in range(1, 6):
        sim.step(every)
        s = sim.state
        for k in ("t_s", "h_ft", "alpha_deg", "q_degps", "elevator_deg", "n_z"):
            assert s[k] == ref.trajectory[k][row], k


def test_controls_change_the_flight():
    path = str(ROOT / "scenarios/approach.yaml")
    ref = b720.run(path)
    sim = b720.Simulation(path)
    sim.step(1000)
    sim.controls.disengage("pitch")
    sim.controls.column_in = -0.5  # the column aft (nose up) with the pitch channel off
    sim.step(300)
    assert sim.refusals == [""]  # the disengage was taken
    t = sim.time_s
    i = int(np.searchsorted(ref.trajectory["t_s"], t))
    assert ref.trajectory["t_s"][i] == t == 13.0
    assert sim.state["theta_deg"] > ref.trajectory["theta_deg"][i] + 2.0
    assert sim.state["column_in"] == -0.5
    with pytest.raises(KeyError):
        sim.controls.set(yoke=1)
    with pytest.raises(ValueError):
        sim.controls.select("autoland")


def test_simulations_in_threads_equal_sequential():
    path = str(ROOT / "scenarios/captures/microburst_2nmi.yaml")
    ref = b720.run(path).summary
    sims = [b720.Simulation(path) for _ in range(3)]
    threads = [threading.Thread(target=lambda s=s: s.step(10**7)) for s in sims]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in sims:
        assert s.summary == ref


TRIMS = [
    ["--altitude-ft", 20000, "--mach", 0.4],
    ["--altitude-ft", 1500, "--keas", 140, "--flaps", 50, "--gear", "down", "--gamma-deg", -3],
    ["--altitude-ft", 1500, "--keas", 140, "--flaps", 50, "--gear", "down", "--gamma-deg", -3, "--weight-lbf", 160000,
     "--cg-mac", 0.2, "--isa-deviation-degC", 15, "--failed-engine", 1],
    ["--altitude-ft", 10000, "--keas", 140],  # outside the data: exit 4
    ["--altitude-ft", 10000, "--keas", 120],  # beyond the stall: no trim, exit 1
]


def kwargs(args):
    names = {"--altitude-ft": "altitude_ft", "--mach": "mach", "--keas": "keas", "--flaps": "flaps", "--gear": "gear",
             "--gamma-deg": "gamma_deg", "--weight-lbf": "weight_lbf", "--cg-mac": "cg_mac",
             "--isa-deviation-degC": "isa_deviation_degC"}
    kw, failed = {}, []
    for k, v in zip(args[::2], args[1::2]):
        if k == "--failed-engine":
            failed.append(v)
        else:
            kw[names[k]] = v
    return dict(kw, failed_engines=failed)


@pytest.mark.parametrize("args", TRIMS)
def test_trim_equals_cli(b720_bin, args):
    p = cli(b720_bin, "trim", *args, "--json", check=False)
    assert b720.trim(**kwargs(args)) == json.loads(p.stdout)


@pytest.mark.parametrize("args", TRIMS[:3])
def test_linearize_equals_cli(b720_bin, args):
    ref = json.loads(cli(b720_bin, "linearize", *args, "--json").stdout)
    lin = b720.linearize(**kwargs(args))
    for k in ("A", "B", "C", "D"):
        assert isinstance(lin[k], np.ndarray)
        np.testing.assert_array_equal(lin[k], np.array(ref[k], dtype=float))
    for k in ("states", "inputs", "outputs", "modes", "trim", "within_data", "envelope_violations"):
        assert lin[k] == ref[k], k


def test_trim_usage_errors():
    with pytest.raises(ValueError, match="exactly one of keas or mach"):
        b720.trim(1500)
    with pytest.raises(ValueError, match="given twice"):
        b720.trim(1500, keas=140, failed_engines=[2, 2])
    with pytest.raises(RuntimeError, match="trim failed"):
        b720.linearize(10000, keas=120)


def test_scenario_error_is_located(b720_bin, tmp_path):
    bad = tmp_path / "bad.yaml"
    text = (ROOT / "tests/golden/elevator_doublet.yaml").read_text()
    bad.write_text(text + "\nbogus_key: 1\n")
    p = cli(b720_bin, "run", bad, check=False)
    assert p.returncode == 2
    with pytest.raises(b720.ScenarioError) as e:
        b720.run(str(bad))
    assert str(e.value) == p.stderr.strip()
    assert e.value.file == str(bad)
    assert (e.value.line, e.value.column) == (text.count("\n") + 2, 1)
    assert e.value.key == "bogus_key"
    with pytest.raises(b720.ScenarioError):
        b720.Simulation(str(bad))
    with pytest.raises(b720.ScenarioError) as e:
        b720.run({"name": "x", "simulation": {"rate_hz": -5}})
    assert e.value.file == "<dict>" and e.value.line > 0


def test_coeff_vectorised_equals_cli(b720_bin):
    alpha = np.array([[-2.0, 0.0, 4.0], [7.5, 9.0, 12.0]])
    v = b720.coeff("cl_basic", alpha=alpha, flap=30)
    assert v.shape == alpha.shape
    for a, got in zip(alpha.ravel(), v.ravel()):
        out = cli(b720_bin, "coeff", "cl_basic", "alpha=%r" % a, "flap=30").stdout
        assert float(out.split("=")[1].split("[")[0]) == got
    assert isinstance(b720.coeff("cl_basic", alpha=4, flap=30), float)
    with pytest.raises(TypeError, match="missing flap"):
        b720.coeff("cl_basic", alpha=4)
    with pytest.raises(KeyError):
        b720.coeff("no_such_id", x=1)
    assert any(e["id"] == "cl_basic" for e in b720.coeff_list())


def test_campaign_equals_cli(b720_bin, tmp_path):
    src = (ROOT / "scenarios/campaigns/autoland.yaml").read_text()
    camp = tmp_path / "small.yaml"
    camp.write_text(src.replace("runs: 1000", "runs: 4").replace("seed: 720", "seed: 9001")
                    .replace("scenario: final_approach.yaml", "scenario: %s" % (ROOT / "scenarios/campaigns/final_approach.yaml")))
    out = tmp_path / "out"
    cli(b720_bin, "campaign", camp, "-o", out, "-j", 2, "-q")
    seen = []
    runs, summary = b720.campaign(str(camp), jobs=2, progress=lambda d, t: seen.append((d, t)))
    from conftest import read_csv
    import csv
    with open(out / "runs.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert list(runs) == rows[0]
    for i, name in enumerate(rows[0]):
        col = [r[i] for r in rows[1:]]
        got = runs[name]
        if got.dtype == object:
            assert list(got) == col, name
        else:
            np.testing.assert_array_equal(got, [float(v) if v else np.nan for v in col], err_msg=name)
    ref = json.loads((out / "summary.json").read_text())
    assert summary == ref
    assert seen and seen[-1] == (4, 4)
