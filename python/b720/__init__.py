# SPDX-License-Identifier: MIT
"""b720: the Boeing 720B simulation from Python.

The functions call the runtime the ``b720`` command is made of (the same loader, run loop,
trim, linearisation, campaign executor and generated tables), so their numbers are the
command's, value for value::

    import b720
    r = b720.run("scenarios/approach.yaml")
    r.outcome, r.summary["touchdown"]["sink_rate_fps"], r.trajectory["h_ft"]

See README.md "From Python" and b720/__init__.pyi for the signatures.
"""

import json as _json
import os as _os

import numpy as _np

from . import _b720
from ._errors import ScenarioError

__all__ = ["run", "Result", "Simulation", "trim", "linearize", "campaign", "campaign_rows", "campaign_header", "campaign_info", "coeff", "coeff_list", "ScenarioError", "COLUMNS"]

#: The CSV's column names, in its order (``b720 run -o``'s header).
COLUMNS = tuple(_b720._csv_columns())


def _source(scenario, output_rate_hz=None):
    """(source, is_text, name) for the loader: a path as is, a dict (or a changed rate) as YAML text."""
    if isinstance(scenario, (str, _os.PathLike)):
        path = _os.fspath(scenario)
        if output_rate_hz is None:
            return path, False, path
        import yaml
        with open(path, encoding="utf-8") as f:
            scenario = yaml.safe_load(f)
        name = path
    elif isinstance(scenario, dict):
        name = "<dict>"
    else:
        raise TypeError("scenario: a path or a dict of the scenario YAML, not %s" % type(scenario).__name__)
    import yaml
    if output_rate_hz is not None:
        scenario = dict(scenario)
        scenario["simulation"] = dict(scenario.get("simulation") or {}, output_rate_hz=output_rate_hz)
    return yaml.safe_dump(scenario, sort_keys=False), True, name


def _columns(a):
    return {name: a[i] for i, name in enumerate(COLUMNS)}


class Result:
    """A flown scenario: what ``b720 run S.yaml -o run.csv --summary run.json`` writes.

    summary     the JSON summary as a dict
    outcome     its outcome (``summary["outcome"]``: "inside", "outside", "crashed", ...)
    trajectory  dict of 1-D float arrays keyed by the CSV's column names (``t_s``, ``h_ft``...);
                an empty CSV field ("not applicable") is NaN
    report      the end-of-run report ``b720 run`` prints
    exit_code   the status ``b720 run`` would exit with (0, 3 diverged, 4 envelope error...)
    messages    what ``b720 run`` would print on stderr
    """

    def __init__(self, summary, trajectory, report="", exit_code=0, messages=""):
        self.summary = summary
        self.trajectory = trajectory
        self.report = report
        self.exit_code = exit_code
        self.messages = messages

    @property
    def outcome(self):
        return self.summary["outcome"]

    def to_pandas(self):
        """The trajectory as a pandas DataFrame (pandas must be installed: Debian python3-pandas)."""
        import pandas
        return pandas.DataFrame(self.trajectory)

    def __repr__(self):
        n = len(self.trajectory["t_s"]) if self.trajectory else 0
        return "<b720.Result %r: %s, %d rows>" % (self.summary.get("scenario"), self.outcome, n)


def run(scenario, *, output_rate_hz=None):
    """Fly a scenario as ``b720 run`` does; returns a Result.

    scenario: a path to the scenario YAML, or a dict of the same YAML. output_rate_hz: the
    trajectory's rate instead of the scenario's ``simulation.output_rate_hz``. A scenario the
    loader refuses raises ScenarioError (file, line, column). The GIL is released while flying.
    """
    source, is_text, name = _source(scenario, output_rate_hz)
    code, report, messages, summary, data = _b720._run(source, is_text, name)
    if code == 2 and not data.shape[1]:
        raise RuntimeError(messages.strip())
    return Result(_json.loads(summary), _columns(data), report, code, messages)


class _Controls:
    """Cockpit inputs for the next step (``sim.controls.column_in = 1.5``)."""

    _names = ("column_in", "wheel_deg", "pedal_in", "throttle", "flaps_deg", "gear", "airbrake_deg", "stabilizer_deg")

    def __init__(self, sim):
        object.__setattr__(self, "_sim", sim)

    def __setattr__(self, name, value):
        if name not in self._names:
            raise AttributeError("no control %r (%s)" % (name, ", ".join(self._names)))
        self._sim._s.set_controls(**{name: value})

    def set(self, **controls):
        """Several at once: ``sim.controls.set(column_in=1, throttle=[0.8] * 4)``."""
        self._sim._s.set_controls(**controls)

    def engage(self, *channels):
        """Autopilot channels: "pitch", "roll", "yaw"."""
        self._sim._s.action("engage", list(channels))

    def disengage(self, *channels):
        self._sim._s.action("disengage", list(channels))

    def select(self, *selectors):
        """Mode selectors: "localizer", "alt_hold", "gs_auto", "gs_man", "manual"."""
        self._sim._s.action("select", list(selectors))

    def deselect(self, *selectors):
        self._sim._s.action("deselect", list(selectors))

    def go_around(self):
        self._sim._s.action("go_around", [])


class Simulation:
    """A scenario flown step by step: the run loop of ``b720 run`` (the same numbers, step for step).

    sim = b720.Simulation("scenarios/approach.yaml"); sim.step(100); sim.state["h_ft"]

    Inputs set through ``controls`` act from the next step, through the cockpit controls and
    the autopilot's interlocks (as ``b720 fly``'s pilot and panel); ``refusals`` lists the
    autopilot actions the last step refused, with why. ``step`` releases the GIL: simulations
    run in threads (one thread per Simulation).
    """

    def __init__(self, scenario):
        self._s = _b720._Simulation(*_source(scenario))
        self.controls = _Controls(self)

    def reset(self):
        """Back to t = 0 (the scenario's initial state; the inputs set are dropped)."""
        self._s.reset()

    def step(self, n=1):
        """Fly up to n steps; returns how many were flown (fewer once the run ends)."""
        return self._s.step(n)

    @property
    def time_s(self):
        return self._s.time_s

    @property
    def steps(self):
        return self._s.steps

    @property
    def ended(self):
        """True once the run has ended (touchdown, crash, its duration...)."""
        return self._s.ended

    @property
    def state(self):
        """The current sample as a dict keyed by the CSV's column names."""
        return dict(zip(COLUMNS, self._s.row()))

    @property
    def outcome(self):
        """The judged outcome once the run has ended, else None."""
        return self._s.outcome()

    @property
    def summary(self):
        """The summary dict (``b720 run --summary``) once the run has ended, else None."""
        s = self._s.summary()
        return None if s is None else _json.loads(s)

    @property
    def trajectory(self):
        """The rows so far, at the output rate, as ``Result.trajectory``."""
        return _columns(self._s.trajectory())

    @property
    def refusals(self):
        return list(self._s.refusals)

    def result(self):
        """A Result of the run so far (summary None until it ends)."""
        return Result(self.summary, self.trajectory)


def _trim_kwargs(altitude_ft, keas, mach, flaps, gear, gamma_deg, bank_deg, weight_lbf, cg_mac, isa_deviation_degC,
                 failed_engines, trim_with, stabilizer_deg):
    kw = dict(altitude_ft=altitude_ft, keas=keas, mach=mach, flaps=flaps, gear=gear, gamma_deg=gamma_deg, bank_deg=bank_deg,
              weight_lbf=weight_lbf, cg_mac=cg_mac, isa_deviation_degC=isa_deviation_degC,
              failed_engines=list(failed_engines), trim_with=trim_with, stabilizer_deg=stabilizer_deg)
    if (keas is None) == (mach is None):
        raise ValueError("give exactly one of keas or mach")
    return kw


def trim(altitude_ft, *, keas=None, mach=None, flaps=0.0, gear="up", gamma_deg=0.0, bank_deg=0.0, weight_lbf=None,
         cg_mac=None, isa_deviation_degC=0.0, failed_engines=(), trim_with="stabilizer", stabilizer_deg=None):
    """Trim as ``b720 trim ... --json``; returns its JSON object as a dict.

    A trim that does not converge returns ``converged: False`` (the command exits 3); one outside
    the model's data has ``within_data: False`` and its ``envelope_violations`` (exit 4).
    """
    return _json.loads(_b720._trim(_trim_kwargs(altitude_ft, keas, mach, flaps, gear, gamma_deg, bank_deg, weight_lbf, cg_mac,
                                                isa_deviation_degC, failed_engines, trim_with, stabilizer_deg)))


def linearize(altitude_ft, *, keas=None, mach=None, flaps=0.0, gear="up", gamma_deg=0.0, bank_deg=0.0, weight_lbf=None,
              cg_mac=None, isa_deviation_degC=0.0, failed_engines=(), trim_with="stabilizer", stabilizer_deg=None):
    """Trim and linearise as ``b720 linearize ... --json``: a dict with A, B, C, D as numpy arrays,
    ``states``, ``inputs``, ``outputs`` (their names), ``modes`` (name, wn_rad_s, zeta...),
    ``trim`` and ``within_data``. A trim that fails raises RuntimeError."""
    d = _json.loads(_b720._linearize(_trim_kwargs(altitude_ft, keas, mach, flaps, gear, gamma_deg, bank_deg, weight_lbf, cg_mac,
                                                  isa_deviation_degC, failed_engines, trim_with, stabilizer_deg)))
    for k in ("A", "B", "C", "D"):
        d[k] = _np.array(d[k], dtype=float)
    return d


def coeff(id, **inputs):
    """Evaluate a generated table (``b720 coeff ID name=value...``) over numpy arrays.

    Inputs broadcast against each other; the result has their shape (a float for scalars).
    One generated lookup per element, in C++ with the GIL released.
    """
    names = [n for n, _, _, _ in _b720._coeff_inputs(id)]
    missing = [n for n in names if n not in inputs]
    extra = [n for n in inputs if n not in names]
    if missing or extra:
        raise TypeError("%s takes %s; %s" % (id, ", ".join(names) or "no inputs",
                                            ("missing " + ", ".join(missing)) if missing else ("no input " + ", ".join(extra))))
    arrays = _np.broadcast_arrays(*[_np.asarray(inputs[n], dtype=float) for n in names]) if names else []
    shape = arrays[0].shape if arrays else ()
    flat = [_np.ascontiguousarray(a).ravel() for a in arrays]
    out = _b720._coeff_eval(id, flat, int(_np.prod(shape)) if shape else 1)
    return float(out[0]) if shape == () else out.reshape(shape)


def coeff_list():
    """Every generated entry: id, kind, unit, inputs, provenance, source (``b720 coeff --list``)."""
    return _b720._coeff_list()


def _parse_runs_csv(text):
    import csv
    import io
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    table = {}
    for i, name in enumerate(header):
        col = [r[i] for r in body]
        try:
            table[name] = _np.array([float(v) if v != "" else _np.nan for v in col])
        except ValueError:
            table[name] = _np.array(col, dtype=object)
    return table


def campaign_rows(campaign, runs, *, jobs=1):
    """Runs ``runs`` (indices) of a campaign file: their runs.csv lines as text, without the header,
    byte for byte those of ``b720 campaign`` (tools/dask_sweep.py flies a campaign in such shares)."""
    text, _ = _b720._campaign(_os.fspath(campaign), int(jobs), None, [int(i) for i in runs])
    return text.split("\n", 1)[1]


def campaign_info(campaign):
    """A campaign file as loaded: name, runs (a sweep's points x runs per point), seed, points."""
    return _b720._campaign_info(_os.fspath(campaign))


def campaign_header(campaign):
    """runs.csv's header line of a campaign file (no runs flown)."""
    text, _ = _b720._campaign(_os.fspath(campaign), 1, None, [])
    return text


def campaign(campaign, *, jobs=None, progress=None, as_pandas=False):
    """Fly a campaign file as ``b720 campaign FILE -o DIR -j jobs`` does (the same runs.csv and summary.json).

    Returns (runs, summary): runs is a dict of arrays keyed by runs.csv's columns (a DataFrame
    with as_pandas=True), summary the summary.json dict. progress(done, total) is called on the
    calling thread every quarter second. Nothing is written to disk.
    """
    jobs = jobs or (_os.cpu_count() or 1)
    text, summary = _b720._campaign(_os.fspath(campaign), int(jobs), progress)
    runs = _parse_runs_csv(text)
    if as_pandas:
        import pandas
        runs = pandas.DataFrame(runs)
    return runs, _json.loads(summary)
