"""Independent Python reference evaluator.

It shares no code with the C++ emitter: tables are interpolated recursively with
bisect, formulas are walked with formula.evaluate. The generated check-point test
compares the C++ against these values.
"""
import bisect
import math

from . import formula as fm

NAN = float("nan")


def _segment(bp, x):
    if math.isnan(x):
        return 0, NAN
    i = bisect.bisect_right(bp, x) - 1
    i = min(max(i, 0), len(bp) - 2)
    return i, (x - bp[i]) / (bp[i + 1] - bp[i])


def _policy(f, ex):
    if ex == "clamp":
        return min(max(f, 0.0), 1.0) if not math.isnan(f) else f
    if ex == "error":
        return NAN if (f < 0.0 or f > 1.0) else f
    return f


def table(entry, xs):
    axes = entry.axes
    segs = []
    for a, x in zip(axes, xs):
        i, f = _segment(a.breakpoints, x)
        segs.append((i, _policy(f, a.extrapolation)))
    strides = entry.strides

    def rec(k, off):
        if k == len(axes):
            return entry.data[off]
        i, f = segs[k]
        lo = rec(k + 1, off + i * strides[k])
        hi = rec(k + 1, off + (i + 1) * strides[k])
        return lo * (1.0 - f) + hi * f

    return rec(0, 0)


def formula(entry, ds, xs):
    env = {}
    for i, x in zip(entry.inputs, xs):
        env[i.name] = x
    for cid in entry.const_refs:
        env[cid] = ds.by_id[cid].value
    if entry.expr_py is not None:
        return fm.evaluate(fm.parse(entry.expr_py), env)
    pw = entry.piecewise
    x = env[pw.on]
    lo, hi = pw.lo, pw.hi
    if pw.extrapolation == "error" and not (lo <= x <= hi):
        return NAN
    if pw.extrapolation == "clamp":
        x = min(max(x, lo), hi)
        env[pw.on] = x
    for b in pw.branches[:-1]:
        if x < b.hi:
            return fm.evaluate(fm.parse(b.py), env)
    return fm.evaluate(fm.parse(pw.branches[-1].py), env)


def buildup(entry, ds, env):
    """env: scalar field name -> value. Positions are their 'of' field's value; terms summed in order."""
    inp = ds.by_id[entry.inputs_id]
    of = {f.name: f.of for f in inp.position_fields}

    def value(f):
        if f.kind == "field":
            return env[f.name]
        if f.kind == "value":
            return ds.by_id[f.name].value
        if f.kind == "buildup":
            return buildup(ds.by_id[f.name], ds, env)
        callee = ds.by_id[f.name]
        xs = [env[of[a.field]] if a.kind == "position" else env[a.field] for a in f.args]
        return evaluate(callee, ds, xs)

    def holds(c):
        a, b = env[c.field], c.value
        return {"<": a < b, "<=": a <= b, ">": a > b, ">=": a >= b, "==": a == b, "!=": a != b}[c.op]

    total = None
    for term in entry.terms:
        if all(holds(c) for c in term.when) and (not term.when_any or any(holds(c) for c in term.when_any)):
            t = None
            for f in term.factors:
                v = value(f)
                t = v if t is None else t * v
        else:
            t = 0.0
        total = t if total is None else total + t
    return total


def evaluate(entry, ds, xs):
    if entry.kind == "buildup":
        return buildup(entry, ds, {f.name: x for f, x in zip(ds.by_id[entry.inputs_id].scalar_fields, xs)})
    if entry.kind == "table":
        return table(entry, xs)
    if entry.kind == "formula":
        return formula(entry, ds, xs)
    return entry.value


def check_points(entry, ds=None):
    """Input vectors to test: breakpoint corners, cell midpoints, points outside the range."""
    pts = []
    if entry.kind == "buildup":
        # Every scalar field of the inputs at its low end, high end, middle and 0.3 of its range
        # (conditions on fields go both ways across these), and each field alone at each end.
        fs = ds.by_id[entry.inputs_id].scalar_fields
        lows, highs = [f.lo for f in fs], [f.hi for f in fs]
        mids = [(l + h) / 2 for l, h in zip(lows, highs)]
        pts += [lows, highs, mids, [l + 0.3 * (h - l) for l, h in zip(lows, highs)]]
        for k in range(len(fs)):
            for end in (lows[k], highs[k]):
                p = list(mids)
                p[k] = end
                pts.append(p)
        return pts
    if entry.kind == "table":
        axes = entry.axes
        grids = [list(a.breakpoints) for a in axes]
        mids = [[(a.breakpoints[i] + a.breakpoints[i + 1]) / 2 for i in range(a.n - 1)] for a in axes]

        def product(lists):
            out = [[]]
            for l in lists:
                out = [o + [v] for o in out for v in l]
            return out

        pts += product(grids)
        pts += product(mids)
        center = [m[len(m) // 2] for m in mids]
        for k, a in enumerate(axes):
            span = a.hi - a.lo
            for x in (a.lo - 0.25 * span, a.hi + 0.25 * span):
                p = list(center)
                p[k] = x
                pts.append(p)
        return pts[:400]
    if entry.kind == "formula":
        ins = entry.inputs
        lows = [i.lo for i in ins]
        highs = [i.hi for i in ins]
        pts.append(lows)
        pts.append(highs)
        pts.append([(l + h) / 2 for l, h in zip(lows, highs)])
        pts.append([l + 0.3 * (h - l) for l, h in zip(lows, highs)])
        if entry.piecewise:
            k = [i.name for i in ins].index(entry.piecewise.on)
            base = [(l + h) / 2 for l, h in zip(lows, highs)]
            for b in entry.piecewise.branches:
                for x in (b.lo, (b.lo + b.hi) / 2, b.hi):
                    p = list(base)
                    p[k] = x
                    pts.append(p)
        return pts
    return [[]]
