"""Frozen, validated data model. schema.py builds it; emit.py and interp.py read it.

Everything the templates need is worked out here (C++ names, strides, search
strategy), so the Jinja templates only loop and branch.
"""
from dataclasses import dataclass, field
from typing import Optional, Tuple

from .units import suffix_for


@dataclass(frozen=True)
class Mark:
    path: str  # repo-relative
    line: int  # 1-based
    col: int  # 1-based

    def __str__(self):
        return f"{self.path}:{self.line}:{self.col}"


def camel(snake):
    return "".join(p[:1].upper() + p[1:] for p in snake.split("_") if p)


def cpp_float(x):
    """Shortest round-trip spelling that C++ reads as a double literal."""
    r = repr(float(x))
    if r in ("inf", "-inf", "nan"):
        raise ValueError(f"non-finite value {r} reached the emitter")
    if "e" not in r and "." not in r:
        r += ".0"
    return r


def cpp_name(kind, id_, unit):
    """The C++ name of an entry in its area's namespace."""
    if kind in ("constant", "linkage"):
        return "k" + camel(id_) + camel(suffix_for(unit))
    if kind == "axis":
        return "Locate" + camel(id_)
    return camel(id_)


def emitted_names(kind, id_, unit, area, concern, n_axes=0):
    """Every (namespace, name) the headers declare for an entry; two entries must not share one."""
    cpp = cpp_name(kind, id_, unit)
    detail = f"b720::tables::{area}::detail_{concern}"
    out = [(f"b720::tables::{area}", cpp)]
    if kind == "table":
        out.append((f"b720::tables::{area}", cpp + "At"))
        out.append((detail, "k" + cpp + "Data"))
        out += [(detail, f"k{cpp}Axis{k}") for k in range(n_axes)]
    if kind == "axis":
        out.append((detail, "k" + cpp))
        out.append((f"b720::tables::{area}", position_type(id_)))
    if kind == "buildup_inputs":
        out.append((f"b720::tables::{area}", "Locate" + cpp))
    return out


def position_type(axis_id):
    """The C++ type of a position on a shared axis: one type per axis, so a position located on
    one axis cannot be handed to a table on another (a compile error, not a wrong value)."""
    return camel(axis_id) + "Index"


def arg_name(name, unit):
    s = suffix_for(unit)
    return f"{name}_{s}" if s else name


@dataclass(frozen=True)
class Provenance:
    kind: str  # report | erratum | estimated
    source: Tuple[Tuple[str, str], ...]  # ordered (key, text) pairs from the YAML
    basis: Optional[str] = None
    reference: Optional[str] = None
    erratum_readings: Tuple[str, ...] = ()
    erratum_chosen: Optional[str] = None
    erratum_why: Optional[str] = None

    @property
    def source_text(self):
        parts = []
        for k, v in self.source:
            if k == "document":
                continue
            parts.append(f"{k.capitalize()} {v}")
        return "; ".join(parts) if parts else "b720b-model-report"


@dataclass(frozen=True)
class Axis:
    name: str
    unit: str
    breakpoints: Tuple[float, ...]
    extrapolation: str  # clamp | linear | error
    shared_id: Optional[str] = None  # id of the shared axis entry, if any
    shared_cpp: Optional[str] = None  # C++ Locate function of the shared axis
    shared_header: Optional[str] = None
    shared_area: Optional[str] = None

    @property
    def position_cpp(self):
        """Fully qualified position type of a shared axis."""
        return f"b720::tables::{self.shared_area}::{position_type(self.shared_id)}"

    @property
    def arg(self):
        return arg_name(self.name, self.unit)

    @property
    def n(self):
        return len(self.breakpoints)

    @property
    def uniform(self):
        bp = self.breakpoints
        if len(bp) < 3:
            return True
        d = bp[1] - bp[0]
        return all(abs((bp[i + 1] - bp[i]) - d) <= 1e-12 * max(1.0, abs(d)) for i in range(len(bp) - 1))

    @property
    def search(self):
        """How the generated code finds the segment: the generator picks and says so."""
        if self.uniform:
            return "uniform"
        if self.n <= 8:
            # A branch-free count: n - 2 compares cost less than a binary search's
            # mispredicted branches when the input sits near a breakpoint (beta at 0).
            return "unrolled"
        return "binary"


@dataclass(frozen=True)
class Entry:
    id: str
    kind: str
    doc: str
    prov: Provenance
    file: str  # tables-relative yaml path
    area: str
    concern: str
    mark: Mark
    # constant / linkage
    value: Optional[float] = None
    unit: Optional[str] = None
    vmin: Optional[float] = None
    vmax: Optional[float] = None
    # linkage
    numerator: Tuple = ()  # items: float or entry id (str)
    denominator: Tuple = ()
    stated_text: Optional[str] = None
    computed: Optional[float] = None
    # axis
    axis: Optional[Axis] = None
    # table / formula
    out_name: Optional[str] = None
    out_unit: Optional[str] = None
    axes: Tuple[Axis, ...] = ()
    data: Tuple[float, ...] = ()
    inputs: Tuple = ()  # tuple of (name, unit, lo, hi)
    expr_cpp: Optional[str] = None
    expr_py: Optional[str] = None
    piecewise: Optional[Tuple] = None  # (on, extrapolation, ((lo, hi, cpp, py), ...))
    const_refs: Tuple[str, ...] = ()
    # buildup_inputs: ("scalar", name, unit, lo, hi, cpp) | ("position", name, axis, area, of, cpp, type, locate, header)
    fields: Tuple = ()
    # buildup: the inputs entry and the terms (factors, when, when_any), resolved by buildup.py
    inputs_id: Optional[str] = None
    inputs_area: Optional[str] = None
    terms: Tuple = ()
    documentation_only: Optional[str] = None  # the reason, when no code reads the entry

    @property
    def cpp(self):
        return cpp_name(self.kind, self.id, self.unit)

    @property
    def cpp_namespace(self):
        return f"b720::tables::{self.area}"

    @property
    def header(self):
        return f"b720/tables/{self.area}/{self.concern}.h"

    @property
    def include(self):
        """The header another file's code includes to use this entry: a constant's or linkage's is
        its file's small constants header (runtime code that needs one value does not recompile
        when the file's tables change), anything else's its file's header."""
        return constants_header(self.area, self.concern) if self.kind in SCALAR_KINDS else self.header

    @property
    def out_arg(self):
        return arg_name(self.out_name, self.out_unit)

    @property
    def eval_inputs(self):
        """(name, unit, lo, hi) of what b720 coeff passes, in argument order."""
        if self.kind == "table":
            return tuple((a.name, a.unit, a.breakpoints[0], a.breakpoints[-1]) for a in self.axes)
        if self.kind == "formula":
            return self.inputs
        return ()

    @property
    def inputs_cpp(self):
        """The build-up's inputs struct, qualified."""
        return f"b720::tables::{self.inputs_area}::{camel(self.inputs_id)}"

    @property
    def scalar_fields(self):
        return tuple(f for f in self.fields if f[0] == "scalar")

    @property
    def result_unit(self):
        if self.kind in ("table", "formula", "buildup"):
            return self.out_unit
        return self.unit

    @property
    def strides(self):
        s, out = 1, []
        for a in reversed(self.axes):
            out.append(s)
            s *= a.n
        return tuple(reversed(out))


# Entries that are one number: they live in <concern>_constants.h, apart from the tables.
SCALAR_KINDS = ("constant", "linkage")


def constants_header(area, concern):
    return f"b720/tables/{area}/{concern}_constants.h"


@dataclass(frozen=True)
class TableFile:
    path: str  # tables-relative, e.g. aero/lift.yaml
    area: str
    concern: str
    doc: str
    entries: Tuple[Entry, ...]

    @property
    def header(self):
        return f"b720/tables/{self.area}/{self.concern}.h"

    @property
    def constants_header(self):
        """Its constants and linkages, or None when it has none."""
        if any(e.kind in SCALAR_KINDS for e in self.entries):
            return constants_header(self.area, self.concern)
        return None


@dataclass(frozen=True)
class DataSet:
    files: Tuple[TableFile, ...]
    by_id: dict = field(default_factory=dict, compare=False, hash=False)

    def entries(self):
        for f in self.files:
            yield from f.entries
