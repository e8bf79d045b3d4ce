"""The kinds that are numbers and grids: constant, axis, table, linkage.

Each kind has a loader, which checks one entry on its own and fills its RawEntry
(schema.py), and a finisher, which runs once every file is loaded (it can see the other
entries: a table's shared axes, a linkage's factors) and returns the model.Entry. Both
report located errors through the entry's Ctx; a loader returns False and a finisher
None when the entry is refused.
"""
import math
import re
from dataclasses import dataclass
from typing import Union

import yaml

from . import interp
from . import nodes as yn
from .model import Axis, camel, cpp_float

EXTRAPOLATIONS = ("clamp", "linear", "error")


@dataclass(frozen=True)
class AxisRef:
    """A table's axis given as `ref: <shared axis id>`, resolved when every file is loaded."""

    ref: str
    extrapolation: str
    node: yaml.Node


@dataclass(frozen=True)
class LinkFactor:
    """A linkage's numerator or denominator factor: a number, or the id of a constant or linkage."""

    value: Union[float, str]
    node: yaml.Node


# ---------------------------------------------------------------- loading (per entry)

def load_constant(ctx, raw, m):
    raw.unit = yn.unit(ctx, m["unit"].value, f"constant '{raw.id}'")
    raw.value = yn.num(ctx, m["value"].value, "value")
    raw.vmin = yn.num(ctx, m["min"].value, "min") if "min" in m else None
    raw.vmax = yn.num(ctx, m["max"].value, "max") if "max" in m else None
    if None in (raw.unit, raw.value):
        return False
    if "probability" in m and not load_probability(ctx, raw, m["probability"].value):
        return False
    if raw.vmin is not None and raw.value < raw.vmin or raw.vmax is not None and raw.value > raw.vmax:
        ctx.err(m["value"].value, f"value {cpp_float(raw.value)} of '{raw.id}' is outside its declared domain [{raw.vmin}, {raw.vmax}]")
        return False
    return True


PROBABILITY_KINDS = ("limit", "average")


def load_probability(ctx, raw, node):
    """`probability: {kind: limit | average, outside_at_most: p}` on a landing criterion's limit:
    a limit criterion is to be shown improbable (about 1e-6), an average-risk one met at 95 %."""
    pm = yn.mapping(ctx, node, "probability")
    if pm is None:
        return False
    ok, missing = yn.keys(ctx, pm, {"kind", "outside_at_most"}, ("kind", "outside_at_most"), "probability")
    if missing:
        ctx.err(node, f"probability of '{raw.id}' has no '{missing}'", "write probability: {kind: limit, outside_at_most: 1.0e-6}")
        return False
    kind = yn.text(ctx, pm["kind"].value, "probability kind")
    if kind is not None and kind not in PROBABILITY_KINDS:
        ctx.err(pm["kind"].value, f"probability kind '{kind}' of '{raw.id}' is not one of {', '.join(PROBABILITY_KINDS)}",
                "limit: an event to be shown improbable (1e-6); average: a criterion met at 95 % (outside_at_most 0.05)")
        return False
    p = yn.num(ctx, pm["outside_at_most"].value, "outside_at_most")
    if p is not None and not 0.0 < p < 1.0:
        ctx.err(pm["outside_at_most"].value, f"outside_at_most {cpp_float(p)} of '{raw.id}' must lie strictly between 0 and 1")
        return False
    if not ok or kind is None or p is None:
        return False
    raw.prob_kind, raw.prob_outside = kind, p
    return True


def load_axis(ctx, raw, m):
    raw.name = yn.bare_name(ctx, m["name"].value, "axis name")
    raw.unit = yn.unit(ctx, m["unit"].value, f"axis '{raw.id}'")
    raw.bp = yn.breakpoints(ctx, m["breakpoints"].value, f"axis '{raw.id}'")
    return None not in (raw.name, raw.unit, raw.bp)


def read_output(ctx, node, raw):
    """`output: {name, unit}` of a table, formula or build-up."""
    om = yn.mapping(ctx, node, "output")
    if om is None:
        return False
    ok, missing = yn.keys(ctx, om, {"name", "unit"}, ("name", "unit"), "output")
    if missing:
        ctx.err(node, f"output has no '{missing}'")
        return False
    raw.out_name = yn.bare_name(ctx, om["name"].value, "output name")
    raw.out_unit = yn.unit(ctx, om["unit"].value, "output")
    return ok and raw.out_name is not None and raw.out_unit is not None


def load_table(ctx, raw, m):
    ok = read_output(ctx, m["output"].value, raw)
    seq = yn.seq(ctx, m["axes"].value, "axes")
    if seq is None or not ok:
        return False
    if not 1 <= len(seq) <= 4:
        ctx.err(m["axes"].value, f"a table has 1 to 4 axes, not {len(seq)}")
        return False
    raw.axes = []  # Axis (its own) | AxisRef (resolved in finish_table)
    for an in seq:
        am = yn.mapping(ctx, an, "an axis")
        if am is None:
            return False
        if "ref" in am:
            okk, _ = yn.keys(ctx, am, {"ref", "extrapolation"}, (), "a shared-axis reference")
        else:
            okk, missing = yn.keys(ctx, am, {"name", "unit", "breakpoints", "extrapolation"}, ("name", "unit", "breakpoints"), "an axis")
            if missing:
                ctx.err(an, f"axis has no '{missing}'", "give name, unit, breakpoints and extrapolation, or ref: <shared axis id>")
                return False
        if not okk:
            return False
        if "extrapolation" not in am:
            ctx.err(an, "axis has no 'extrapolation'", "one of: clamp, linear, error (there is no default)")
            return False
        ex = yn.scalar(ctx, am["extrapolation"].value, "extrapolation")
        if ex not in EXTRAPOLATIONS:
            ctx.err(am["extrapolation"].value, f"extrapolation '{ex}' is not one of clamp, linear, error")
            return False
        if not okk:
            return False
        if "ref" in am:
            ref = yn.ident(ctx, am["ref"].value, "ref")
            if ref is None:
                return False
            raw.axes.append(AxisRef(ref, ex, an))
        else:
            name = yn.bare_name(ctx, am["name"].value, "axis name")
            unit = yn.unit(ctx, am["unit"].value, "axis")
            bp = yn.breakpoints(ctx, am["breakpoints"].value, f"axis '{name}'")
            if None in (name, unit, bp):
                return False
            raw.axes.append(Axis(name=name, unit=unit, breakpoints=bp, extrapolation=ex))
    raw.data_node = m["data"].value
    return True


def load_linkage(ctx, raw, m):
    raw.unit = yn.unit(ctx, m["unit"].value, f"linkage '{raw.id}'")
    sn = m["stated"].value
    raw.stated_text = yn.scalar(ctx, sn, "stated")
    raw.value = yn.num(ctx, sn, "stated")
    raw.num = _factors(ctx, m["numerator"].value, "numerator")
    raw.den = _factors(ctx, m["denominator"].value, "denominator") if "denominator" in m else ()
    return None not in (raw.unit, raw.value, raw.num, raw.den)


def _factors(ctx, node, what):
    seq = yn.seq(ctx, node, what)
    if seq is None:
        return None
    out = []
    for n in seq:
        if isinstance(n, yaml.ScalarNode) and n.style is None and re.match(r"^[a-z]", n.value):
            out.append(LinkFactor(n.value, n))
        else:
            v = yn.num(ctx, n, f"a {what} factor")
            if v is None:
                return None
            if v == 0.0:
                ctx.err(n, f"a {what} factor is zero")
                return None
            out.append(LinkFactor(v, n))
    return tuple(out)


# ---------------------------------------------------------------- finishing (all files loaded)

def finish_constant(r, by_id):
    return r.entry(value=r.value, unit=r.unit, vmin=r.vmin, vmax=r.vmax, prob_kind=r.prob_kind, prob_outside=r.prob_outside)


def finish_axis(r, by_id):
    # Its own Axis: a Locate function of the same namespace, linear (the tables on it choose their own policy).
    return r.entry(axis=Axis(name=r.name, unit=r.unit, breakpoints=r.bp, extrapolation="linear", shared_id=r.id,
                             shared_cpp="Locate" + camel(r.id), shared_header=f"b720/tables/{r.area}/{r.concern}.h", shared_area=r.area),
                   unit=r.unit)


def finish_table(r, by_id):
    ctx = r.ctx
    axes = []
    for a in r.axes:
        if isinstance(a, AxisRef):
            s = by_id.get(a.ref)
            if s is None or s.kind != "axis":
                ctx.err(a.node, f"ref '{a.ref}' does not name a shared axis entry" + (f" (it is a {s.kind})" if s else ""))
                return None
            axes.append(Axis(name=s.name, unit=s.unit, breakpoints=s.bp, extrapolation=a.extrapolation, shared_id=s.id,
                             shared_cpp="b720::tables::" + s.area + "::Locate" + camel(s.id),
                             shared_header=f"b720/tables/{s.area}/{s.concern}.h", shared_area=s.area))
        else:
            axes.append(a)
    names = [a.name for a in axes]
    if len(set(names)) != len(names):
        ctx.err(r.m["axes"].value, f"table '{r.id}' has two axes with the same name")
        return None
    data = yn.flatten(ctx, r.data_node, [a.n for a in axes], f"data of '{r.id}'")
    if data is None:
        return None
    # Interpolation forms differences and extrapolates a quarter span out: keep every
    # difference of two data values a finite double, so no lookup can overflow.
    if not math.isfinite(max(data) - min(data)) or not math.isfinite(2.5 * (max(data) - min(data)) + max(abs(max(data)), abs(min(data)))):
        ctx.err(r.data_node, f"data of '{r.id}' spans {cpp_float(min(data))} to {cpp_float(max(data))}, beyond what a double interpolates",
                "differences of data values and their extrapolation must be finite doubles")
        return None
    e = r.entry(out_name=r.out_name, out_unit=r.out_unit, axes=tuple(axes), data=data)
    return e if check_points_finite(ctx, r.data_node, e) else None


def finish_linkage(r, by_id):
    ctx = r.ctx
    comp = 1.0
    items_n, items_d = [], []
    for lst, dst, sign in ((r.num, items_n, 1), (r.den, items_d, -1)):
        for f in lst:
            if isinstance(f.value, str):
                s = by_id.get(f.value)
                if s is None or s.kind not in ("linkage", "constant"):
                    ctx.err(f.node, f"factor '{f.value}' does not name a linkage or constant entry")
                    return None
                if s is r:
                    ctx.err(f.node, f"linkage '{r.id}' refers to itself")
                    return None
                fv = s.value
            else:
                fv = f.value
            comp = comp * fv if sign > 0 else comp / fv
            dst.append(f.value)
    tol = _printed_tolerance(r.stated_text)
    if abs(comp - r.value) > tol * (1 + 1e-9) and r.prov.kind != "erratum":
        ctx.err(r.m["stated"].value, f"linkage '{r.id}': the factors multiply to {comp:.6g} but the stated value is {r.stated_text} (printed precision ±{tol:g})",
                "check the transcription; if the report itself is inconsistent, set provenance: erratum with an erratum note")
        return None
    return r.entry(value=r.value, unit=r.unit, numerator=tuple(items_n), denominator=tuple(items_d), stated_text=r.stated_text, computed=comp)


def _printed_tolerance(text):
    """Half a unit in the last printed digit: '.202' -> 0.0005, '12.91' -> 0.005."""
    t = text.strip().lstrip("+-")
    if "e" in t.lower():
        mant, exp = t.lower().split("e")
        return _printed_tolerance(mant) * 10 ** int(exp)
    if "." in t:
        return 0.5 * 10 ** (-len(t.split(".")[1]))
    return 0.5


def check_points_finite(ctx, node, e, ds=None):
    """Evaluate the check points the emitter will write; refuse any that is not a finite double (NaN is a policy)."""
    for xs in interp.check_points(e, ds):
        try:
            v = interp.evaluate(e, ds, xs)
            bad = not all(math.isfinite(x) for x in xs) or math.isinf(v) or isinstance(v, complex)
        except (ArithmeticError, ValueError):
            bad = True
        if bad:
            ctx.err(node, f"'{e.id}' is not a finite double at the check point ({', '.join(repr(x) for x in xs)})",
                    "every value the generated code can return must be a finite double")
            return False
    return True
