"""The formula kind: declared inputs and an expression, or a piecewise expression in one input.

formula.py is the restricted expression language (parse, check, C++, evaluation, interval
bounds); this module reads a formula entry, resolves the names its expressions use (its
inputs, or constants and linkages by id) and refuses a formula that can leave the reals or
the double range for inputs inside their declared ranges.
"""
import ast
import re
from dataclasses import dataclass
from typing import Optional, Tuple

import yaml

from . import formula as fm
from . import nodes as yn
from . import polynomial as poly
from .kinds import EXTRAPOLATIONS, read_output
from .model import Branch, FormulaInput, Piecewise, arg_name, camel, cpp_float
from .units import UNIT_SUFFIX

MAX_EXPR_CHARS = 2000


@dataclass(frozen=True)
class ParsedExpr:
    text: str  # as written in the YAML
    tree: ast.AST  # checked against the restricted grammar
    node: yaml.Node  # the scalar it was read from


@dataclass(frozen=True)
class RawBranch:
    lo: float
    hi: float
    expr: ParsedExpr
    poly_degree: Optional[int] = None  # emitted as a polynomial of this degree (polynomial.py)
    poly_max_error: Optional[float] = None
    poly_node: Optional[yaml.Node] = None
    poly_basis: Optional[str] = None  # why the approximation (reaches the header and the data sheet)


@dataclass(frozen=True)
class RawPiecewise:
    on: str
    on_node: yaml.Node
    extrapolation: str
    branches: Tuple[RawBranch, ...]


# ---------------------------------------------------------------- loading (per entry)

def _load_inputs(ctx, raw, node):
    seq = yn.seq(ctx, node, "inputs")
    if seq is None:
        return None
    out = []
    for n in seq:
        im = yn.mapping(ctx, n, "an input")
        if im is None:
            return None
        okk, missing = yn.keys(ctx, im, {"name", "unit", "range"}, ("name", "unit", "range"), "an input")
        if missing:
            ctx.err(n, f"input has no '{missing}'", "inputs need name, unit and range: [lo, hi] (the domain the formula is valid on)")
            return None
        read = yn.name_unit_range(ctx, im, "input", okk)
        if read is None:
            return None
        name, unit, lo, hi = read
        if any(o.name == name for o in out):
            ctx.err(n, f"input '{name}' is declared twice")
            return None
        out.append(FormulaInput(name, unit, lo, hi))
    return tuple(out)


def _parse_expr(ctx, node, what) -> Optional[ParsedExpr]:
    text = yn.scalar(ctx, node, what)
    if text is None:
        return None
    if len(text) > MAX_EXPR_CHARS:
        ctx.err(node, f"{what} is {len(text)} characters; formulas are limited to {MAX_EXPR_CHARS}", "split it into named formulas or a table")
        return None
    try:
        tree = fm.parse(text)
        if fm.depth(tree) > fm.MAX_DEPTH:
            raise fm.FormulaError(f"formula nests deeper than {fm.MAX_DEPTH} levels")
        fm.check(tree)
        for n in ast.walk(tree):
            if isinstance(n, ast.Constant) and n.value == 0 and re.search(r"[1-9]", (ast.get_source_segment(text, n) or "").lower().split("e")[0]):
                raise fm.FormulaError(f"the number {ast.get_source_segment(text, n)} underflows to zero", n.col_offset)
    except fm.FormulaError as e:
        ctx.err_at(ctx.scalar_mark(node, e.col_offset), f"{what}: {e}")
        return None
    return ParsedExpr(text, tree, node)


def _load_polynomial(ctx, node):
    """A branch's `polynomial: {degree, max_relative_error, basis}`: (degree, bound, basis text) or None."""
    pm = yn.mapping(ctx, node, "polynomial")
    if pm is None:
        return None
    okk, missing = yn.keys(ctx, pm, {"degree", "max_relative_error", "basis"}, ("degree", "max_relative_error", "basis"), "polynomial")
    if missing:
        ctx.err(node, f"polynomial has no '{missing}'", "polynomial: {degree: N, max_relative_error: E, basis: why the approximation}")
        return None
    deg, bound = yn.num(ctx, pm["degree"].value, "degree"), yn.num(ctx, pm["max_relative_error"].value, "max_relative_error")
    if not okk or deg is None or bound is None or yn.scalar(ctx, pm["basis"].value, "basis") is None:
        return None
    if not float(deg).is_integer() or not 1 <= deg <= poly.MAX_DEGREE:
        ctx.err(pm["degree"].value, f"polynomial degree must be an integer in 1..{poly.MAX_DEGREE}")
        return None
    if not 0.0 < bound < 1e-3:
        ctx.err(pm["max_relative_error"].value, "max_relative_error must be in (0, 1e-3)")
        return None
    return int(deg), float(bound), " ".join(str(pm["basis"].value.value).split())


def load_formula(ctx, raw, m):
    ok = read_output(ctx, m["output"].value, raw)
    raw.inputs = _load_inputs(ctx, raw, m["inputs"].value)
    if ("expr" in m) == ("piecewise" in m):
        ctx.err(raw.node, f"formula '{raw.id}' needs exactly one of 'expr' or 'piecewise'")
        return False
    raw.expr = raw.piecewise = None
    if "expr" in m:
        raw.expr = _parse_expr(ctx, m["expr"].value, "expr")
        return ok and raw.inputs is not None and raw.expr is not None
    pm = yn.mapping(ctx, m["piecewise"].value, "piecewise")
    if pm is None:
        return False
    okk, missing = yn.keys(ctx, pm, {"on", "extrapolation", "branches"}, ("on", "extrapolation", "branches"), "piecewise")
    if missing:
        ctx.err(m["piecewise"].value, f"piecewise has no '{missing}'")
        return False
    on = yn.scalar(ctx, pm["on"].value, "piecewise.on")
    ex = yn.scalar(ctx, pm["extrapolation"].value, "piecewise.extrapolation")
    if ex not in EXTRAPOLATIONS:
        ctx.err(pm["extrapolation"].value, f"extrapolation '{ex}' is not one of clamp, linear, error")
        return False
    bs = yn.seq(ctx, pm["branches"].value, "branches")
    if bs is None or not bs:
        if bs is not None:
            ctx.err(pm["branches"].value, "branches is empty")
        return False
    branches = []
    for bn in bs:
        bm = yn.mapping(ctx, bn, "a branch")
        if bm is None:
            return False
        okb, missing = yn.keys(ctx, bm, {"from", "to", "expr", "polynomial"}, ("from", "to", "expr"), "a branch")
        if missing:
            ctx.err(bn, f"branch has no '{missing}'", "each branch is {from: lo, to: hi, expr: ...}")
            return False
        lo, hi = yn.num(ctx, bm["from"].value, "from"), yn.num(ctx, bm["to"].value, "to")
        ex_ = _parse_expr(ctx, bm["expr"].value, "expr")
        if None in (lo, hi, ex_) or not okb:
            return False
        if not lo < hi:
            ctx.err(bn, "branch needs from < to")
            return False
        if branches and lo != branches[-1].hi:
            ctx.err(bm["from"].value, f"branch starts at {cpp_float(lo)} but the previous one ends at {cpp_float(branches[-1].hi)}", "branches must be contiguous and increasing")
            return False
        pd = pe = pn = pb = None
        if "polynomial" in bm:
            pn = bm["polynomial"].value
            read = _load_polynomial(ctx, pn)
            if read is None:
                return False
            pd, pe, pb = read
        branches.append(RawBranch(lo, hi, ex_, pd, pe, pn, pb))
    raw.piecewise = RawPiecewise(on, pm["on"].value, ex, tuple(branches))
    return ok and okk and raw.inputs is not None


# ---------------------------------------------------------------- finishing (all files loaded)

def finish_formula(r, by_id):
    ctx = r.ctx
    inputs = {i.name: i for i in r.inputs}
    rename, ranges, consts = {}, {}, []
    for i in r.inputs:
        rename[i.name] = arg_name(i.name, i.unit)
        ranges[i.name] = (i.lo, i.hi)

    def resolve(expr):
        for n in fm.names_in(expr.tree):
            if n in inputs:
                continue
            s = by_id.get(n)
            if s is not None and s.kind in ("constant", "linkage"):
                ns = "b720::tables::" + s.area + "::"
                rename[n] = ns + ("k" + camel(s.id) + camel(UNIT_SUFFIX[s.unit]))
                ranges[n] = (s.value, s.value)
                if s.id not in consts:
                    consts.append(s.id)
                continue
            ctx.err(expr.node, f"formula '{r.id}' uses '{n}', which is neither a declared input nor a constant id", f"declared inputs: {', '.join(inputs) or '(none)'}")
            return False
        return True

    exprs = [r.expr] if r.expr else [b.expr for b in r.piecewise.branches]
    if not all([resolve(x) for x in exprs]):
        return None
    used = set()
    for x in exprs:
        used.update(fm.names_in(x.tree))
    for name in inputs:
        if name not in used and not (r.piecewise and r.piecewise.on == name):
            ctx.err(r.m["inputs"].value, f"input '{name}' of formula '{r.id}' is never used")
            return None
    # Each branch of a piecewise formula is analysed over the part of its 'on' input it serves.
    spans = [dict(ranges)]
    if r.piecewise:
        on, bs = r.piecewise.on, r.piecewise.branches
        spans = []
        for k, b in enumerate(bs):
            lo, hi = b.lo, b.hi
            if r.piecewise.extrapolation == "linear" and on in ranges:
                lo = min(lo, ranges[on][0]) if k == 0 else lo
                hi = max(hi, ranges[on][1]) if k == len(bs) - 1 else hi
            spans.append(dict(ranges, **{on: (lo, hi)}))
    for x, rg in zip(exprs, spans):
        try:
            fm.interval(x.tree, rg)
        except fm.DomainError as e:
            if e.division:
                ctx.err(x.node, f"formula '{r.id}' divides by '{e}', which can be zero for inputs inside their declared ranges", "narrow the input range or rewrite the formula")
            else:
                ctx.err_at(ctx.scalar_mark(x.node, e.node.col_offset), f"formula '{r.id}': {e}", "narrow the input range or rewrite the formula")
            return None
    if r.piecewise:
        pw = r.piecewise
        if pw.on not in inputs:
            ctx.err(pw.on_node, f"piecewise.on '{pw.on}' is not a declared input")
            return None
        values = {n: by_id[n].value for n in consts}
        on_arg = rename[pw.on]
        branches = []
        for k, b in enumerate(pw.branches):
            cpp = fm.to_cpp(b.expr.tree, rename, cpp_float)
            end = k == 0 or k == len(pw.branches) - 1
            if b.poly_degree is not None and end and pw.extrapolation == "linear":
                ctx.err(b.poly_node, f"formula '{r.id}': a polynomial end branch is fitted on [{b.lo!r}, {b.hi!r}] only, and extrapolation 'linear' would evaluate it beyond",
                        "use extrapolation clamp or error, or no polynomial on this branch")
                return None
            if b.poly_degree is not None:
                try:
                    cpp, err = poly.branch_cpp(b.expr.tree, pw.on, on_arg, values, b.lo, b.hi, b.poly_degree, b.poly_max_error)
                except poly.FitError as e:
                    ctx.err(b.poly_node, f"formula '{r.id}': {e}", "raise the degree or the bound")
                    return None
                note = (f"evaluated as a degree-{b.poly_degree} polynomial in {pw.on}, within {b.poly_max_error:.3g} of it"
                        f" (relative; {err:.2g} on the generator's grid); estimated, basis in the YAML and the data sheet")
                branches.append(Branch(b.lo, b.hi, cpp, b.expr.text, note, b.poly_basis))
                continue
            branches.append(Branch(b.lo, b.hi, cpp, b.expr.text))
        branches = tuple(branches)
        return r.entry(out_name=r.out_name, out_unit=r.out_unit, inputs=r.inputs, piecewise=Piecewise(pw.on, pw.extrapolation, branches),
                       const_refs=tuple(consts))
    return r.entry(out_name=r.out_name, out_unit=r.out_unit, inputs=r.inputs, expr_cpp=fm.to_cpp(r.expr.tree, rename, cpp_float),
                   expr_py=r.expr.text, const_refs=tuple(consts))
