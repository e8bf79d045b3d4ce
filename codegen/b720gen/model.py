"""Frozen, validated data model, typed records throughout. schema.py and the kind modules
(kinds.py, formula_kind.py, buildup.py) build it; emit.py, interp.py and the templates read it.

Everything the templates need is worked out here (C++ names, strides, search
strategy), so the Jinja templates only loop and branch.
"""
from dataclasses import dataclass, field
from typing import ClassVar, Optional, Tuple, Union

from .errors import Mark
from .units import suffix_for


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
    if kind in ("constant", "linkage", "band"):
        return "k" + camel(id_) + camel(suffix_for(unit))
    if kind == "axis":
        return "Locate" + camel(id_)
    return camel(id_)


def emitted_names(kind, id_, unit, area, concern, n_axes=0, probability=False):
    """Every (namespace, name) the headers declare for an entry; two entries must not share one."""
    cpp = cpp_name(kind, id_, unit)
    detail = f"b720::tables::{area}::detail_{concern}"
    out = [(f"b720::tables::{area}", cpp)]
    if probability:
        out += [(f"b720::tables::{area}", n) for n in probability_names(id_)]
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


def probability_names(id_):
    """The C++ names of a criterion limit's probability (constants with `probability:`): whether
    it is a limit criterion (else average-risk), and the probability outside it to be shown."""
    return ("k" + camel(id_) + "IsLimitCriterion", "k" + camel(id_) + "OutsideAtMost")


def position_type(axis_id):
    """The C++ type of a position on a shared axis: one type per axis, so a position located on
    one axis cannot be handed to a table on another (a compile error, not a wrong value)."""
    return camel(axis_id) + "Index"


def arg_name(name, unit):
    s = suffix_for(unit)
    return f"{name}_{s}" if s else name


@dataclass(frozen=True)
class SourceItem:
    """One key of an entry's `source:` (document, table, figure, ...) and its text."""

    key: str
    text: str


@dataclass(frozen=True)
class Provenance:
    kind: str  # report | erratum | estimated | evidence (a band's)
    source: Tuple[SourceItem, ...]  # in SOURCE_KEYS order
    basis: Optional[str] = None
    reference: Optional[str] = None
    erratum_readings: Tuple[str, ...] = ()
    erratum_chosen: Optional[str] = None
    erratum_why: Optional[str] = None

    @property
    def source_text(self):
        parts = []
        for item in self.source:
            if item.key == "document":
                continue
            parts.append(f"{item.key.capitalize()} {item.text}")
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
    def lo(self):
        return self.breakpoints[0]

    @property
    def hi(self):
        return self.breakpoints[-1]

    @property
    def spacing(self):
        """The first segment's width: a uniform axis's spacing."""
        return self.breakpoints[1] - self.breakpoints[0]

    @property
    def uniform(self):
        bp = self.breakpoints
        if len(bp) < 3:
            return True
        d = self.spacing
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
class FormulaInput:
    """An argument with its unit and the domain it is valid on: a formula's declared input, or a
    table's axis as b720 coeff passes it (the domain is then the breakpoints' span)."""

    name: str  # bare, as in the YAML
    unit: str
    lo: float
    hi: float

    @property
    def arg(self):
        """The C++ parameter name (the unit's suffix appended)."""
        return arg_name(self.name, self.unit)


@dataclass(frozen=True)
class Branch:
    """One piece of a piecewise formula, on [lo, hi) of its `on` input."""

    lo: float
    hi: float
    cpp: str  # the expression as C++
    py: str  # the expression as written in the YAML
    note: str = ""  # how the C++ evaluates it when not as written (a fitted polynomial)
    basis: str = ""  # why that approximation (estimated): the data sheet shows it


@dataclass(frozen=True)
class Piecewise:
    on: str  # the input the branches split
    extrapolation: str  # clamp | linear | error, outside [lo, hi]
    branches: Tuple[Branch, ...]  # contiguous and increasing

    @property
    def lo(self):
        return self.branches[0].lo

    @property
    def hi(self):
        return self.branches[-1].hi


@dataclass(frozen=True)
class ScalarField:
    """A number a build-up's inputs struct holds, with the range its check points cover."""

    kind: ClassVar[str] = "scalar"
    name: str
    unit: str
    lo: float
    hi: float
    cpp: str  # the C++ member (unit suffix appended)


@dataclass(frozen=True)
class PositionField:
    """A position on a shared axis, located from one of the struct's scalar fields."""

    kind: ClassVar[str] = "position"
    name: str
    axis: str  # the shared axis entry's id
    area: str  # the shared axis's area
    of: str  # the scalar field it is located from
    of_cpp: str  # that field's C++ member
    cpp: str  # the C++ member
    type: str  # qualified C++ position type
    locate: str  # qualified C++ Locate function of the axis
    header: str  # the header declaring the axis


Field = Union[ScalarField, PositionField]


@dataclass(frozen=True)
class Binding:
    """One argument of a call factor: the callee's parameter and the inputs field that feeds it."""

    param: str  # the table's axis or formula's input
    kind: str  # "scalar" | "position": the field's kind
    field: str  # the field's YAML name
    cpp: str  # the field's C++ member


@dataclass(frozen=True)
class Factor:
    """One factor of a build-up term."""

    kind: str  # field | value (a constant or linkage) | buildup | call (a table or formula)
    cpp: str  # the qualified C++ name; a field's is its member, "c.<member>"
    name: str  # the YAML name: the field's name or the entry's id
    args: Tuple[Binding, ...] = ()  # a call's arguments, in the callee's order


@dataclass(frozen=True)
class Condition:
    """`<field> <op> <number or constant>`: part of a term's `when` or `when_any`."""

    field: str  # the scalar field's YAML name
    field_cpp: str  # its C++ member
    op: str  # < <= > >= == !=
    value: float  # the right side: the number, or the constant's value
    const_id: Optional[str] = None  # the constant the right side names, if any
    const_cpp: Optional[str] = None  # its qualified C++ name

    @property
    def rhs_text(self):
        """The right side as the YAML writes it (a constant by its id)."""
        return self.const_id if self.const_id is not None else self.value


@dataclass(frozen=True)
class Term:
    """A product of factors, counted when every `when` and (if any) one `when_any` condition holds."""

    factors: Tuple[Factor, ...]
    when: Tuple[Condition, ...] = ()
    when_any: Tuple[Condition, ...] = ()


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
    # constant with `probability:` (a landing criterion's limit): "limit" | "average", and the
    # probability outside the criterion to be shown (limit: about 1e-6; average: 0.05, 95 % inside)
    prob_kind: Optional[str] = None
    prob_outside: Optional[float] = None
    # linkage
    numerator: Tuple[Union[float, str], ...] = ()  # a number, or the id of a constant or linkage
    denominator: Tuple[Union[float, str], ...] = ()
    stated_text: Optional[str] = None
    computed: Optional[float] = None
    # axis
    axis: Optional[Axis] = None
    # table / formula
    out_name: Optional[str] = None
    out_unit: Optional[str] = None
    axes: Tuple[Axis, ...] = ()
    data: Tuple[float, ...] = ()
    inputs: Tuple[FormulaInput, ...] = ()
    expr_cpp: Optional[str] = None
    expr_py: Optional[str] = None
    piecewise: Optional[Piecewise] = None
    const_refs: Tuple[str, ...] = ()
    # buildup_inputs
    fields: Tuple[Field, ...] = ()
    # buildup: the inputs entry and the terms, resolved by buildup.py
    inputs_id: Optional[str] = None
    inputs_area: Optional[str] = None
    terms: Tuple[Term, ...] = ()
    documentation_only: Optional[str] = None  # the reason, when no code reads the entry
    # band
    quantity: Optional[str] = None
    lo: Optional[float] = None  # None: open below
    hi: Optional[float] = None  # None: open above
    condition: Tuple[Tuple[str, float], ...] = ()  # (name, value) in band_kind.CONDITION_FIELDS order
    gear_down: Optional[bool] = None
    disagreement: Optional[str] = None  # a band the model is known to miss, and why

    @property
    def prob_cpp(self):
        """(is-limit name, outside-at-most name) of a constant with `probability:`."""
        return probability_names(self.id)

    @property
    def band_cpp(self):
        """The Band's initialiser: open ends are infinite, the condition designated in member order."""
        inf = "std::numeric_limits<double>::infinity()"
        cond = [f".{n} = {cpp_float(v)}" for n, v in self.condition]
        if self.gear_down is not None:
            cond.append(f".gear_down = {'true' if self.gear_down else 'false'}")
        return (f"{{{cpp_string(self.id)}, {cpp_string(self.quantity)}, {cpp_string(self.unit)}, "
                f"{'-' + inf if self.lo is None else cpp_float(self.lo)}, {inf if self.hi is None else cpp_float(self.hi)}, "
                f"{cpp_string(self.band_source)}, {{{', '.join(cond)}}}, "
                f"{cpp_string(self.disagreement) if self.disagreement else 'nullptr'}}}")

    @property
    def band_source(self):
        """A band's source with its document first: evidence comes from many documents."""
        doc = next((i.text for i in self.prov.source if i.key == "document"), None)
        return f"{doc}: {self.prov.source_text}" if doc else self.prov.source_text

    @property
    def band_text(self):
        """The band as the data sheet shows it."""
        lo = "" if self.lo is None else repr(self.lo)
        hi = "" if self.hi is None else repr(self.hi)
        cond = [f"{n} {v!r}" for n, v in self.condition] + ([] if self.gear_down is None else [f"gear {'down' if self.gear_down else 'up'}"])
        return f"[{lo}, {hi}] [{self.unit}] at {', '.join(cond)}"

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
        """What b720 coeff passes, in argument order."""
        if self.kind == "table":
            return tuple(FormulaInput(a.name, a.unit, a.lo, a.hi) for a in self.axes)
        if self.kind == "formula":
            return self.inputs
        return ()

    @property
    def inputs_cpp(self):
        """The build-up's inputs struct, qualified."""
        return f"b720::tables::{self.inputs_area}::{camel(self.inputs_id)}"

    @property
    def scalar_fields(self):
        return tuple(f for f in self.fields if f.kind == "scalar")

    @property
    def position_fields(self):
        return tuple(f for f in self.fields if f.kind == "position")

    @property
    def on_input(self):
        """The input a piecewise formula's branches split."""
        return next(i for i in self.inputs if i.name == self.piecewise.on)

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


def cpp_string(text):
    """A C++ string literal of `text` (UTF-8 kept, quotes, backslashes and controls escaped)."""
    out = []
    for ch in text:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\x{ord(ch):02x}\"\"")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


# Entries that are one number (or one band): they live in <concern>_constants.h, apart from the tables.
SCALAR_KINDS = ("constant", "linkage", "band")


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
