"""One source of truth (issue 14): the YAML under tables/ is the only place a datum is written.

1. Every generated name is read by something: runtime/ or other generated code (not its own
   declaration, not the id registry, not the check-point tests), unless its entry says
   `documentation_only: true` with a `documentation_only_reason`. An unread constant is a datum
   whose edit silently changes nothing.
2. No number in runtime/ (code, not comments or strings) equals a YAML constant or linkage
   value, except the trivial ones (TRIVIAL) and the listed coincidences (ALLOWED, each with its
   reason). A limit re-typed in C++ instead of read from its generated constant fails here.

Run: /usr/bin/python3 -B -m pytest -q tests/tables/test_one_source.py (ctest: one_source).
"""
import os
import re
import sys

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "codegen"))
from b720gen import schema  # noqa: E402

# C++ tokens the scan cares about; comments and string/char literals are matched so that they can
# be skipped. A number is a floating literal (a '.', or an exponent): in runtime/ physical values
# are written as doubles (25000.0), while integer literals are counts, indices, sizes, shifts and
# bit masks, which are not data.
_TOKEN = re.compile(
    r"""//[^\n]*|/\*.*?\*/|R"(?P<delim>[^(\s]*)\(.*?\)(?P=delim)"|"(?:\\.|[^"\\\n])*"|'(?:\\.|[^'\\\n])*'"""
    r"""|(?P<num>(?<![\w.'])(?:\d[\d']*\.[\d']*|\.\d[\d']*|\d[\d']*(?=[eE][+-]?\d))(?:[eE][+-]?\d+)?[fFlL]?(?![\w.]))"""
    r"""|(?P<ident>[A-Za-z_]\w*)""",
    re.S,
)

# Values too common to mean a datum wherever they appear: identities, halves and doubles, and the
# quarter, half and whole turn in degrees (latitude, angle wrapping, phase).
TRIVIAL = {0.0, 1.0, 2.0, 0.5, 90.0, 180.0, 360.0}

# (file under runtime/, literal as written, sign included) -> why it is not a re-typed datum.
ALLOWED = {
    ("src/sim/trim.cc", "4.0"): "Newton's starting guess for alpha and the pitch attitude (deg), not a datum",
    ("src/sim/trim.cc", "0.1"): "Newton's scale of the throttle unknown",
    ("src/sim/trim.cc", "0.01"): "Newton's scale of the turn-rate unknown",
    ("src/sim/runner.cc", "10.0"): "rounds a printed speed or size to one decimal",
    ("src/sim/runner.cc", "100.0"): "rounds a printed time to two decimals",
    ("src/sim/runner.cc", "1000.0"): "rounds a printed time or length to three decimals",
    ("src/sim/runner.cc", "1e6"): "bytes per MB (10^6), the unit --max-output-mb counts",
    ("src/sim/csv_row.cc", "1e4"): "the formatter's range for writing a whole number without an exponent",
    ("src/sim/csv_row.cc", "-1e4"): "the formatter's range for writing a whole number without an exponent",
    ("src/sim/scenario.cc", "100.0"): "rounds a printed height to two decimals",
    ("src/realtime/pacer.cc", "1e5"): "histogram bins per second (0.01 ms each)",
    ("src/cli/flight_commands.cc", "1e9"): "the --max-output-mb option's sanity bound",
    ("src/sim/linearize.cc", "1e-3"): "finite-difference step of the speed and position states",
    ("src/sim/linearize.cc", "1e-4"): "finite-difference step of the controls",
    ("src/sim/margins.cc", "3000.0"): "number of frequency points of the Bode sweep",
    ("src/sim/margins.cc", "-3.0"): "the sweep starts at 10^-3 rad/s",
    ("src/sim/margins.cc", "5.0"): "the sweep spans five decades",
    ("src/sim/margins.cc", "10.0"): "decades: the sweep's base",
    ("src/sim/margins.cc", "20.0"): "decibels: 20 log10 of a gain",
    ("src/campaign/campaign.cc", "100.0"): "fraction to percent",
    ("src/campaign/campaign.cc", "1e-4"): "the smallest magnitude a number is printed without an exponent",
    ("src/campaign/statistics.cc", "100.0"): "percentile to fraction",
    ("src/campaign/statistics.cc", "4.0"): "the Wilson score interval's z^2 / 4n^2 term",
    ("include/b720/campaign/statistics.h", "5.0"): "the 5th percentile reported",
    ("include/b720/campaign/statistics.h", "50.0"): "the median (50th percentile) reported",
    ("include/b720/campaign/executor.h", "0.25"): "seconds between progress lines on a terminal",
    ("include/b720/sim/integrator.h", "6.0"): "RK4's weights (1 2 2 1) / 6",
    ("src/environment/turbulence.cc", "25.0"): "series coefficient 2/25 of the Dryden filter's expansion",
    ("src/environment/wind_field.cc", "1e-4"): "below it the series replaces the closed form (cancellation)",
    ("src/environment/wind_field.cc", "3.0"): "Taylor series coefficients 1/3",
    ("src/environment/wind_field.cc", "6.0"): "Taylor series coefficients 1/6",
    ("src/environment/wind_field.cc", "8.0"): "Taylor series coefficients 1/8",
    ("src/environment/wind_field.cc", "30.0"): "Taylor series coefficients 1/30",
    ("src/realtime/pacer.cc", "10000.0"): "the pacer histogram's last bin (100 ms at 0.01 ms per bin)",
    ("src/realtime/pacer.cc", "0.01"): "ms per histogram bin",
    ("src/realtime/pacer.cc", "100.0"): "the histogram's upper end, ms",
    ("src/realtime/pacer.cc", "1e3"): "ms per s",
    ("src/realtime/pacer.cc", "0.99"): "the 99th percentile",
    ("src/realtime/session.cc", "60.0"): "s per min (vertical speed in ft/min)",
    ("src/realtime/fdm_packet.cc", "10.0"): "FlightGear's FDM packet field scaling",
    ("src/cli/fly_command.cc", "-1500.0"): "--site elevation's lower bound, written with its message (-1,500 ft)",
}


def _scan(text):
    """[(line, literal with its sign, value)] for the floating literals of C++ text."""
    out = []
    for m in _TOKEN.finditer(text):
        lit = m.group("num")
        if lit is None:
            continue
        clean = lit.replace("'", "").rstrip("fFlL")
        # A unary minus: '-' right before the number, after an operator, a bracket, a comma or return.
        if text[m.start() - 1 : m.start()] == "-" and re.search(r"(?:[=(,?:{<>+\-*/!&|\[]|\breturn)\s*$", text[max(0, m.start() - 40) : m.start() - 1]):
            clean = "-" + clean
        out.append((text.count("\n", 0, m.start()) + 1, clean, float(clean)))
    return out


def _strip(text):
    """C++ text with comments and string literals blanked (identifiers kept)."""
    return _TOKEN.sub(lambda m: m.group(0) if m.group("num") or m.group("ident") else " ", text)


@pytest.fixture(scope="module")
def dataset():
    ds, errors = schema.load(os.path.join(REPO, "tables"))
    assert not errors.items, errors.render()
    return ds


def _datum_values(ds):
    vals = {}
    for e in ds.entries():
        if e.kind in ("constant", "linkage") and e.value is not None:
            vals.setdefault(abs(e.value), []).append(e.id)
    return vals


def _cpp_files(base):
    for dp, _dn, fns in os.walk(base):
        for fn in sorted(fns):
            if fn.endswith((".cc", ".h")):
                yield os.path.join(dp, fn)


def _retyped(ds, files):
    """'path:line: literal equals id, ...' for every non-trivial, non-allowed match."""
    vals = _datum_values(ds)
    found, used_allowances = [], set()
    for path, text in files:
        for line, lit, v in _scan(text):
            if abs(v) in TRIVIAL or abs(v) not in vals:
                continue
            if (path, lit) in ALLOWED:
                used_allowances.add((path, lit))
                continue
            found.append(f"runtime/{path}:{line}: {lit} equals tables/ {', '.join(vals[abs(v)][:4])}")
    return found, used_allowances


def _runtime_files():
    base = os.path.join(REPO, "runtime")
    return [(os.path.relpath(p, base), open(p, encoding="utf-8").read()) for p in _cpp_files(base)]


def test_no_number_in_runtime_is_a_yaml_datum(dataset):
    found, _ = _retyped(dataset, _runtime_files())
    assert not found, ("numbers in runtime/ that tables/ already holds; read the generated constant instead "
                       "(or add the coincidence to ALLOWED with its reason):\n  " + "\n  ".join(found))


def test_every_allowance_is_still_needed(dataset):
    _, used = _retyped(dataset, _runtime_files())
    stale = sorted(set(ALLOWED) - used)
    assert not stale, f"ALLOWED entries that match nothing any more (remove them): {stale}"


def test_a_retyped_limit_is_caught(dataset):
    # The aileron's stops typed into a loader range instead of read from controls/aileron.yaml.
    text = 'u.aileron_deg = Num(n, "aileron_deg", -17.0, 17.0, 0.0);  // 20.0 in a comment is fine\n'
    found, _ = _retyped(dataset, [("src/sim/scenario.cc", text)])
    assert [f.split(" equals ")[0] for f in found] == ["runtime/src/sim/scenario.cc:1: -17.0", "runtime/src/sim/scenario.cc:1: 17.0"]
    assert all("aileron_inboard_stop" in f for f in found)
    assert _retyped(dataset, [("src/x.cc", 'const char* s = "17.0"; int n = 17;\n')])[0] == []


def _users(ds):
    """{entry id: number of uses} outside its declaration, the registry and the check points."""
    texts = []
    for base in ("runtime", os.path.join("generated", "include"), os.path.join("generated", "src")):
        for p in _cpp_files(os.path.join(REPO, base)):
            rel = os.path.relpath(p, REPO)
            if rel.endswith("registry.cc"):
                continue
            texts.append((rel, _strip(open(p, encoding="utf-8").read())))
    uses = {}
    for e in ds.entries():
        # A table is read as Name(...) or, on located shared axes, NameAt(...); Name calls NameAt once.
        names = [(e.cpp, 1)] + ([(e.cpp + "At", 2)] if e.kind == "table" else [])
        own = os.path.join("generated", "include", e.include)  # where it is declared (a constant: its constants header)
        n = 0
        for name, own_refs in names:
            pat = re.compile(r"\b" + re.escape(name) + r"\b")
            for rel, t in texts:
                k = len(pat.findall(t))
                n += max(0, k - own_refs) if rel == own else k
        uses[e.id] = n
    return uses


def test_every_generated_name_is_used_or_documentation_only(dataset):
    uses = _users(dataset)
    unused = [f"{e.mark}: {e.kind} '{e.id}' ({e.cpp})" for e in dataset.entries() if uses[e.id] == 0 and not e.documentation_only]
    assert not unused, ("generated names nothing in runtime/ or generated/ reads: use them, or mark the entry "
                        "documentation_only: true with a documentation_only_reason:\n  " + "\n  ".join(unused))


def test_documentation_only_entries_are_really_unused(dataset):
    uses = _users(dataset)
    wrong = [f"{e.mark}: '{e.id}' ({e.cpp}) is read {uses[e.id]} times" for e in dataset.entries() if e.documentation_only and uses[e.id]]
    assert not wrong, "documentation_only entries that code reads (drop the mark):\n  " + "\n  ".join(wrong)
