"""The two kinds that turn the report's term-by-term sums into data.

`buildup_inputs` declares what a family of build-ups reads: scalar fields (name, unit,
range) and positions on shared axes located from one of those scalars. It becomes a C++
struct the runtime fills once per evaluation (so every prelookup is done once).

`buildup` is an output and a list of terms; each term is a product of factors (ids of
tables, formulas, constants, linkages, scalar fields of its inputs, or build-ups on the
same inputs in the same file), optionally conditional (`when`: all of, `when_any`: one of)
on comparisons of scalar fields. It becomes straight-line C++: the terms are summed left
to right and the factors multiplied left to right exactly as written, so a build-up is
evaluated in the order the YAML reads; a conditional term contributes +0.0 (and its
lookups are not done) when its condition is false.
"""
import re

import yaml

from .model import Mark, arg_name, camel, cpp_name, position_type
from .units import combine, dimension

FIELD_KEYS = {"name", "unit", "range", "doc"}
POSITION_KEYS = {"name", "axis", "of", "doc"}
COND_RE = re.compile(r"\s*([a-z][a-z0-9_]*)\s*(<=|>=|<|>|==|!=)\s*(\S+)\s*")
MAX_TERMS = 64
MAX_FACTORS = 8
MAX_FIELDS = 128  # check points grow as fields squared (each point assigns every field)


# ---------------------------------------------------------------- loading (per file)

def load_inputs(ctx, raw, m, h):
    """h: the schema's helpers (scalar, seq, map, keys, bare_name, unit, num, ident)."""
    seq = h.seq(ctx, m["fields"][1], "fields")
    if seq is None:
        return False
    if not seq:
        ctx.err(m["fields"][1], "fields is empty")
        return False
    if len(seq) > MAX_FIELDS:
        ctx.err(m["fields"][1], f"a buildup_inputs has at most {MAX_FIELDS} fields, not {len(seq)}", "split the inputs")
        return False
    raw.fields = []
    names, bare = {}, {}
    for n in seq:
        fm_ = h.map(ctx, n, "a field")
        if fm_ is None:
            return False
        if "axis" in fm_:
            ok, missing = h.keys(ctx, fm_, POSITION_KEYS, ("name", "axis", "of"), "a position field")
            if missing:
                ctx.err(n, f"position field has no '{missing}'", "a position is {name, axis: <shared axis id>, of: <scalar field>}")
                return False
            name = h.bare_name(ctx, fm_["name"][1], "field name")
            axis = h.ident(ctx, fm_["axis"][1], "axis")
            of = h.bare_name(ctx, fm_["of"][1], "of")
            if None in (name, axis, of) or not ok:
                return False
            f = dict(kind="position", name=name, axis=axis, of=of, node=n, of_node=fm_["of"][1], axis_node=fm_["axis"][1])
        else:
            ok, missing = h.keys(ctx, fm_, FIELD_KEYS, ("name", "unit", "range"), "a field")
            if missing:
                ctx.err(n, f"field has no '{missing}'", "a scalar field is {name, unit, range: [lo, hi]}; a position is {name, axis, of}")
                return False
            name = h.bare_name(ctx, fm_["name"][1], "field name")
            unit = h.unit(ctx, fm_["unit"][1], "field")
            rs = h.seq(ctx, fm_["range"][1], "range")
            if rs is None or len(rs) != 2:
                if rs is not None:
                    ctx.err(fm_["range"][1], "range is [lo, hi]")
                return False
            lo, hi = h.num(ctx, rs[0], "range lo"), h.num(ctx, rs[1], "range hi")
            if None in (name, unit, lo, hi) or not ok:
                return False
            if not lo < hi:
                ctx.err(fm_["range"][1], f"range of field '{name}' must have lo < hi")
                return False
            f = dict(kind="scalar", name=name, unit=unit, lo=lo, hi=hi, node=n)
        f["cpp"] = arg_name(f["name"], f["unit"]) if f["kind"] == "scalar" else f["name"]
        if f["cpp"] in names:
            ctx.err(n, f"field '{name}' is declared twice (C++ member '{f['cpp']}')", f"first at line {names[f['cpp']]}")
            return False
        if f["name"] in bare:
            # Terms, bindings and conditions refer to a field by its name: it must be unique.
            ctx.err(n, f"field name '{name}' is used twice (in another unit or as a position)", f"first at line {bare[f['name']]}")
            return False
        names[f["cpp"]] = bare[f["name"]] = ctx.mark(n).line
        raw.fields.append(f)
    return True


def _factor(ctx, node, h):
    """'id' or {id: {param: field, ...}}."""
    if isinstance(node, yaml.ScalarNode):
        fid = h.ident(ctx, node, "factor")
        return None if fid is None else (fid, {}, node)
    m = h.map(ctx, node, "a factor")
    if m is None:
        return None
    if len(m) != 1:
        ctx.err(node, "a factor with bindings is one id mapped to its bindings: {table_id: {axis_or_input: field}}")
        return None
    (fid, (knode, vnode)), = m.items()
    if h.ident(ctx, knode, "factor") is None:
        return None
    bm = h.map(ctx, vnode, "factor bindings")
    if bm is None:
        return None
    at = {}
    for k, (kn, vn) in bm.items():
        param = h.bare_name(ctx, kn, "binding")
        field = h.bare_name(ctx, vn, "bound field")
        if None in (param, field):
            return None
        at[param] = (field, vn)
    return (fid, at, knode)


def _conditions(ctx, node, h, what):
    seq = h.seq(ctx, node, what)
    if seq is None:
        return None
    if not seq:
        ctx.err(node, f"{what} is empty")
        return None
    out = []
    for n in seq:
        text = h.scalar(ctx, n, f"a {what} condition")
        if text is None:
            return None
        mt = COND_RE.fullmatch(text)
        if mt is None:
            ctx.err(n, f"condition '{text}' is not '<field> <op> <number or constant id>'", "op is one of < <= > >= == !=")
            return None
        rhs = mt.group(3)
        if re.fullmatch(r"[a-z][a-z0-9_]*", rhs):
            value = ("id", rhs)
        else:
            try:
                v = float(rhs)
            except ValueError:
                ctx.err(n, f"condition '{text}': '{rhs}' is neither a number nor a constant id")
                return None
            if v != v or v in (float("inf"), float("-inf")):
                ctx.err(n, f"condition '{text}': '{rhs}' is not a finite number")
                return None
            if v == 0.0 and re.search(r"[1-9]", rhs.lower().split("e")[0]):
                ctx.err(n, f"condition '{text}': '{rhs}' underflows to zero", "write 0 if zero is meant")
                return None
            value = ("num", v)
        out.append((mt.group(1), mt.group(2), value, n))
    return out


def load_buildup(ctx, raw, m, h):
    ok = h.output(ctx, m["output"][1], raw)
    raw.inputs_id = h.ident(ctx, m["inputs"][1], "inputs")
    raw.inputs_node = m["inputs"][1]
    seq = h.seq(ctx, m["terms"][1], "terms")
    if seq is None or raw.inputs_id is None or not ok:
        return False
    if not seq:
        ctx.err(m["terms"][1], "terms is empty")
        return False
    if len(seq) > MAX_TERMS:
        ctx.err(m["terms"][1], f"a build-up has at most {MAX_TERMS} terms, not {len(seq)}", "group terms into a build-up of their own")
        return False
    raw.terms = []
    for tn in seq:
        when, when_any = [], []
        if isinstance(tn, yaml.MappingNode):
            tm = h.map(ctx, tn, "a term")
            okk, missing = h.keys(ctx, tm, {"factors", "when", "when_any"}, ("factors",), "a term")
            if missing:
                ctx.err(tn, "term has no 'factors'", "a term is [factor, ...] or {factors: [...], when: [...], when_any: [...]}")
                return False
            if not okk:
                return False
            fnode = tm["factors"][1]
            if "when" in tm:
                when = _conditions(ctx, tm["when"][1], h, "when")
            if "when_any" in tm:
                when_any = _conditions(ctx, tm["when_any"][1], h, "when_any")
            if when is None or when_any is None:
                return False
        else:
            fnode = tn
        fs = h.seq(ctx, fnode, "factors")
        if fs is None:
            return False
        if not 1 <= len(fs) <= MAX_FACTORS:
            ctx.err(fnode, f"a term has 1 to {MAX_FACTORS} factors, not {len(fs)}")
            return False
        factors = []
        for fn in fs:
            f = _factor(ctx, fn, h)
            if f is None:
                return False
            factors.append(f)
        raw.terms.append((tuple(factors), tuple(when), tuple(when_any), tn))
    return True


# ---------------------------------------------------------------- resolution (all files loaded)

def finish_inputs(r, by_id, common):
    ctx = r.ctx
    scalars = {f["name"]: f for f in r.fields if f["kind"] == "scalar"}
    fields = []
    for f in r.fields:
        if f["kind"] == "scalar":
            fields.append(("scalar", f["name"], f["unit"], f["lo"], f["hi"], f["cpp"]))
            continue
        s = by_id.get(f["axis"])
        if s is None or s.kind != "axis":
            ctx.err(f["axis_node"], f"axis '{f['axis']}' does not name a shared axis entry" + (f" (it is a {s.kind})" if s else ""))
            return None
        of = scalars.get(f["of"])
        if of is None:
            ctx.err(f["of_node"], f"position '{f['name']}' is located from '{f['of']}', which is not a scalar field of '{r.id}'")
            return None
        if of["unit"] != s.unit:
            ctx.err(f["of_node"], f"position '{f['name']}' on axis '{s.id}' [{s.unit}] is located from '{f['of']}' [{of['unit']}]")
            return None
        fields.append(("position", f["name"], s.id, s.area, f["of"], f["cpp"],
                       f"b720::tables::{s.area}::{position_type(s.id)}", f"b720::tables::{s.area}::Locate{camel(s.id)}",
                       f"b720/tables/{s.area}/{s.concern}.h"))
    return common(r, fields=tuple(fields))


def _field(inputs_raw, name):
    for f in inputs_raw.fields:
        if f["name"] == name:
            return f
    return None


def finish_buildup(r, by_id, common):
    ctx = r.ctx
    inp = by_id.get(r.inputs_id)
    if inp is None or inp.kind != "buildup_inputs":
        ctx.err(r.inputs_node, f"inputs '{r.inputs_id}' does not name a buildup_inputs entry" + (f" (it is a {inp.kind})" if inp else ""))
        return None
    if not hasattr(inp, "fields"):
        return None
    refs, terms = [r.inputs_id], []
    want = dimension(r.out_unit)
    for k, (factors, when, when_any, tnode) in enumerate(r.terms):
        out_f = []
        dim, units = {}, []
        for fid, at, fnode in factors:
            rf = _resolve_factor(ctx, r, inp, by_id, fid, at, fnode)
            if rf is None:
                return None
            if rf[0] != "field" and fid not in refs:
                refs.append(fid)
            out_f.append(rf)
            u = _field(inp, fid)["unit"] if rf[0] == "field" else _unit_of(by_id[fid])
            units.append(f"{fid} [{u}]")
            d = dimension(u)
            dim = None if d is None or dim is None else combine(dim, d)
        # Every term must be in the output's unit: 1/deg times deg is 1, s times 1/deg times
        # deg/s is 1, lbf/psf times psf is lbf; a missing rate or a per-rad slope is refused.
        if want is not None and dim is not None and dim != want:
            ctx.err(tnode, f"term {k + 1} of '{r.id}' is not in its output's unit [{r.out_unit}]: {' * '.join(units)}",
                    "each term's factors must multiply to the output's unit (deg, rad, in, ft, kt and fps are distinct)")
            return None
        conds = []
        for group in (when, when_any):
            g = []
            for name, op, value, cn in group:
                f = _field(inp, name)
                if f is None or f["kind"] != "scalar":
                    ctx.err(cn, f"condition on '{name}', which is not a scalar field of '{inp.id}'")
                    return None
                if value[0] == "id":
                    if _field(inp, value[1]) is not None:
                        ctx.err(cn, f"condition compares with '{value[1]}', which is both a field of '{inp.id}' and an entry id",
                                "a condition's right side is a number or a constant; rename one")
                        return None
                    s = by_id.get(value[1])
                    if s is None or s.kind not in ("constant", "linkage"):
                        ctx.err(cn, f"condition compares with '{value[1]}', which is not a constant id")
                        return None
                    if s.unit != f["unit"]:
                        ctx.err(cn, f"condition compares '{name}' [{f['unit']}] with '{s.id}' [{s.unit}]")
                        return None
                    if s.id not in refs:
                        refs.append(s.id)
                    g.append((f["cpp"], op, ("const", f"b720::tables::{s.area}::{cpp_name(s.kind, s.id, s.unit)}", s.id, s.value), name))
                else:
                    g.append((f["cpp"], op, ("num", value[1]), name))
            conds.append(tuple(g))
        terms.append((tuple(out_f), conds[0], conds[1]))
    return common(r, out_name=r.out_name, out_unit=r.out_unit, inputs_id=r.inputs_id, inputs_area=inp.area, terms=tuple(terms), const_refs=tuple(refs))


def _unit_of(s):
    """The unit a factor's entry gives: a constant's or linkage's unit, a table's, formula's or build-up's output."""
    return s.unit if s.kind in ("constant", "linkage") else s.out_unit


def _resolve_factor(ctx, r, inp, by_id, fid, at, fnode):
    """-> ("field", cpp, name) | ("value", cpp, id) | ("call", cpp, id, ((param, field_kind, field_name, field_cpp), ...))."""
    f = _field(inp, fid)
    s = by_id.get(fid)
    if f is not None and s is not None:
        ctx.err(fnode, f"factor '{fid}' is both a field of '{inp.id}' and an entry id", f"the entry is defined at {s.mark}; rename one")
        return None
    if f is not None:
        if at:
            ctx.err(fnode, f"factor '{fid}' is a field and takes no bindings")
            return None
        if f["kind"] != "scalar":
            ctx.err(fnode, f"factor '{fid}' is a position; a position is an argument of a table, not a factor")
            return None
        return ("field", "c." + f["cpp"], fid)
    if s is None:
        ctx.err(fnode, f"factor '{fid}' is neither a field of '{inp.id}' nor an entry id")
        return None
    if s.kind in ("constant", "linkage"):
        if at:
            ctx.err(fnode, f"factor '{fid}' is a {s.kind} and takes no bindings")
            return None
        return ("value", f"b720::tables::{s.area}::{cpp_name(s.kind, s.id, s.unit)}", fid)
    if s.kind == "buildup":
        if s is r:
            ctx.err(fnode, f"build-up '{r.id}' refers to itself")
            return None
        if s.inputs_id != r.inputs_id or s.file != r.file:
            ctx.err(fnode, f"build-up '{fid}' can be a factor of '{r.id}' only on the same inputs ('{r.inputs_id}') and in the same file",
                    f"'{fid}' is defined at {s.mark}")
            return None
        if at:
            ctx.err(fnode, f"factor '{fid}' is a build-up and takes no bindings (it reads the same inputs)")
            return None
        return ("buildup", f"b720::tables::{s.area}::{camel(s.id)}", fid, ())
    if s.kind not in ("table", "formula"):
        ctx.err(fnode, f"factor '{fid}' is a {s.kind}; factors are tables, formulas, constants, linkages, build-ups or fields")
        return None
    params = []  # (param name, unit, shared axis id or None)
    if s.kind == "table":
        for kind_, node, a, ex in s.axes:
            if kind_ == "ref":
                ax = by_id.get(a)
                if ax is None or ax.kind != "axis":
                    return None  # the table reports its bad ref
                params.append((ax.name, ax.unit, ax.id))
            else:
                params.append((a.name, a.unit, None))
    else:
        params = [(n, u, None) for n, u, _lo, _hi in s.inputs]
    pnames = [p[0] for p in params]
    for k, (field, vn) in at.items():
        if k not in pnames:
            ctx.err(vn, f"'{fid}' has no axis or input '{k}'", f"its {'axes' if s.kind == 'table' else 'inputs'}: {', '.join(pnames)}")
            return None
    args = []
    for pname, punit, shared in params:
        if shared:
            if pname in at:
                fname, vn = at[pname]
                f = _field(inp, fname)
                if f is None or f["kind"] != "position" or f["axis"] != shared:
                    ctx.err(vn, f"'{fname}' is not a position on axis '{shared}' in '{inp.id}'", f"table '{fid}' takes '{pname}' on the shared axis '{shared}'")
                    return None
            else:
                cands = [f for f in inp.fields if f["kind"] == "position" and f["axis"] == shared]
                if len(cands) != 1:
                    why = "none" if not cands else "several: " + ", ".join(c["name"] for c in cands)
                    ctx.err(fnode, f"table '{fid}' takes '{pname}' on the shared axis '{shared}'; '{inp.id}' has {why}",
                            f"add a position field {{name, axis: {shared}, of: <field>}}" if not cands else f"bind it: {{{fid}: {{{pname}: <position>}}}}")
                    return None
                f = cands[0]
            args.append((pname, "position", f["name"], f["cpp"]))
        else:
            fname, vn = at.get(pname, (pname, fnode))
            f = _field(inp, fname)
            if f is None or f["kind"] != "scalar":
                ctx.err(vn, f"'{fid}' takes '{pname}' [{punit}]; '{inp.id}' has no scalar field '{fname}'",
                        f"bind it to a field: {{{fid}: {{{pname}: <field>}}}}" if pname not in at else "a table's own axis or a formula input binds to a scalar field")
                return None
            if f["unit"] != punit:
                ctx.err(vn, f"'{fid}' takes '{pname}' in {punit}; field '{fname}' is in {f['unit']}")
                return None
            clamped = s.kind == "formula" and s.piecewise and s.piecewise[0] == pname and s.piecewise[2] != "linear"
            if s.kind == "formula" and not clamped:
                lo, hi = next((l, h) for n, _u, l, h in s.inputs if n == pname)
                if f["lo"] < lo or f["hi"] > hi:
                    # The formula's interval analysis covers its declared range only.
                    ctx.err(vn, f"field '{fname}' [{f['lo']:g}, {f['hi']:g}] {punit} reaches outside formula '{fid}''s input '{pname}' [{lo:g}, {hi:g}]",
                            "narrow the field's range or widen the formula's (its analysis covers its declared range only)")
                    return None
            args.append((pname, "scalar", f["name"], f["cpp"]))
    shared_any = s.kind == "table" and any(p[2] for p in params)
    fn = camel(s.id) + ("At" if shared_any else "")
    return ("call", f"b720::tables::{s.area}::{fn}", fid, tuple(args))


def check_cycles(ds, errors):
    """Build-ups refer only to build-ups in their own file; refuse a cycle among them."""
    state = {}

    def visit(e, path):
        if state.get(e.id) == 2:
            return True
        if state.get(e.id) == 1:
            errors.add(e.mark, f"build-up '{e.id}' is part of a cycle: {' -> '.join(path + [e.id])}")
            return False
        state[e.id] = 1
        for factors, _w, _a in e.terms:
            for f in factors:
                g = ds.by_id.get(f[2])  # absent: it failed, and said so
                if f[0] == "buildup" and g is not None and not visit(g, path + [e.id]):
                    return False
        state[e.id] = 2
        return True

    ok = True
    for e in ds.entries():
        if e.kind == "buildup":
            ok = visit(e, []) and ok
    return ok


def complete(e, ds):
    """Whether everything a build-up evaluates finished (else it failed with an error and the
    build-up's check points cannot be evaluated)."""
    if not all(r in ds.by_id for r in e.const_refs):
        return False
    return all(complete(ds.by_id[f[2]], ds) for t in e.terms for f in t[0] if f[0] == "buildup")


def _same_file_deps(e):
    """Ids an entry's C++ names (C++ wants them declared first)."""
    if e.kind == "table":
        return [a.shared_id for a in e.axes if a.shared_id]
    if e.kind == "buildup_inputs":
        return [f[2] for f in e.fields if f[0] == "position"]
    return list(e.const_refs)


def _includes(e):
    """(header, id) for each other entry whose header e's C++ needs (what emit.header_for includes)."""
    out = [(a.shared_header, a.shared_id) for a in e.axes if a.shared_header]
    out += [(f[8], f[2]) for f in e.fields if f[0] == "position"]
    return out


def check_include_cycles(ds, errors):
    """Generated headers include the headers of what they use; two that include each other do not
    compile (#pragma once hides the second's declarations from the first). Refuse such a cycle."""
    edges = {}  # header -> {header: (entry, ref id)}, first entry in file order
    for tf in ds.files:
        for e in tf.entries:
            refs = _includes(e) + [(ds.by_id[c].include, c) for c in e.const_refs if c in ds.by_id]
            for h, rid in refs:
                if h != tf.header:
                    edges.setdefault(tf.header, {}).setdefault(h, (e, rid))
    state = {}

    def visit(h, path):
        if state.get(h) == 2:
            return True
        if state.get(h) == 1:
            cyc = path[path.index(h):] + [h]
            e, rid = edges[cyc[0]][cyc[1]]
            errors.add(e.mark, f"'{e.id}' uses '{rid}' of tables/{ds.by_id[rid].file}, whose generated header already needs this file's: {' -> '.join(cyc)}",
                       "generated headers cannot include each other; keep the dependencies between files one way (move an entry)")
            return False
        state[h] = 1
        for n in sorted(edges.get(h, {})):
            if not visit(n, path + [h]):
                return False
        state[h] = 2
        return True

    return all(visit(h, []) for h in sorted(edges))


def ordered(entries):
    """Entries of one file in emission order: everything else first (each after what of this file
    it names, else in file order), then build-ups, each after the build-ups it uses."""
    here = {e.id: e for e in entries}
    rest, seen = [], set()

    def put_rest(e):
        if e.id in seen:
            return
        seen.add(e.id)
        for d in _same_file_deps(e):
            if d in here and here[d].kind != "buildup":
                put_rest(here[d])
        rest.append(e)

    for e in entries:
        if e.kind != "buildup":
            put_rest(e)
    bus = {e.id: e for e in entries if e.kind == "buildup"}
    out, done = [], set()

    def put(e):
        if e.id in done:
            return
        done.add(e.id)
        for factors, _w, _a in e.terms:
            for f in factors:
                if f[0] == "buildup" and f[2] in bus:
                    put(bus[f[2]])
        out.append(e)

    for e in entries:
        if e.kind == "buildup":
            put(e)
    return rest + out


# ---------------------------------------------------------------- C++ text

def term_cpp(term, fmt, area):
    """The term as C++ inside namespace b720::tables::<area> (names there are not qualified)."""
    factors, when, when_any = term
    here = f"b720::tables::{area}::"

    def local(name):
        return name[len(here):] if name.startswith(here) else name

    parts = []
    for f in factors:
        if f[0] in ("field", "value"):
            parts.append(local(f[1]))
        elif f[0] == "buildup":
            parts.append(f"{local(f[1])}(c)")
        else:
            parts.append(f"{local(f[1])}({', '.join('c.' + a[3] for a in f[3])})")
    prod = " * ".join(parts)
    if not when and not when_any:
        return prod

    def one(c):
        cpp, op, value, _n = c
        rhs = local(value[1]) if value[0] == "const" else fmt(value[1])
        return f"c.{cpp} {op} {rhs}"

    cs = [one(c) for c in when]
    if when_any:
        anyc = " || ".join(one(c) for c in when_any)
        cs.append(f"({anyc})" if len(when_any) > 1 and cs else anyc)
    cond = " && ".join(cs)
    return f"({cond} ? {prod} : 0.0)"


def term_text(term):
    """The term as the data sheet and the generated comment show it."""
    factors, when, when_any = term
    prod = " * ".join(f[2] for f in factors)
    conds = []
    if when:
        conds.append(" and ".join(f"{c[3]} {c[1]} {c[2][1] if c[2][0] == 'num' else c[2][2]}" for c in when))
    if when_any:
        conds.append("(" + " or ".join(f"{c[3]} {c[1]} {c[2][1] if c[2][0] == 'num' else c[2][2]}" for c in when_any) + ")")
    return prod + (f" [when {' and '.join(conds)}]" if conds else "")
