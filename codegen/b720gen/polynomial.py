"""A piecewise branch emitted as a polynomial in its `on` input (issue 27: the atmosphere's `pow`).

A branch may say `polynomial: {degree: N, max_relative_error: E, basis: ...}`: its `expr` stays
the definition (the check points and interp.py evaluate it), and the C++ evaluates instead the
degree-N polynomial that interpolates it at N + 1 Chebyshev points of the branch, in
t = (x - mid) * (1 / half) on [-1, 1], by Horner's rule. The fit is worked out here in 60-digit
decimal arithmetic from the constants' double values; the generator refuses a fit that leaves
the expression by more than E (relative) anywhere on a 2,001-point grid of the branch and at the
fit's own points' midpoints, judged twice: the double coefficients evaluated exactly (the fit), and
the emitted code's own arithmetic (t and Horner's rule in IEEE doubles, in the emitted order, as
Python's floats do it; the build has no fused multiply-add: x86-64's baseline, no -march). The fit
covers [lo, hi] only, so an end branch must clamp (or refuse) outside it (formula_kind.py).
"""
import ast
import math
from decimal import Decimal, DecimalException, localcontext

from . import formula as fm
from .model import cpp_float

PRECISION_DIGITS = 60
CHECK_POINTS = 2001
MAX_DEGREE = 24


class FitError(Exception):
    pass


def _dec(node, env):
    """The expression in decimal arithmetic (the fit's reference); env maps names to Decimal."""
    if isinstance(node, ast.Constant):
        return Decimal(float(node.value))
    if isinstance(node, ast.Name):
        return env[node.id]
    if isinstance(node, ast.UnaryOp):
        v = _dec(node.operand, env)
        return -v if isinstance(node.op, ast.USub) else v
    if isinstance(node, ast.BinOp):
        a, b = _dec(node.left, env), _dec(node.right, env)
        if isinstance(node.op, ast.Add):
            return a + b
        if isinstance(node.op, ast.Sub):
            return a - b
        if isinstance(node.op, ast.Mult):
            return a * b
        if isinstance(node.op, ast.Div):
            return a / b
        if b == b.to_integral_value():
            return a ** int(b)
        return (a.ln() * b).exp()  # a > 0: the formula check refuses a base that can be negative
    if isinstance(node, ast.Call):
        args = [_dec(a, env) for a in node.args]
        f = node.func.id
        if f == "min":
            return min(args)
        if f == "max":
            return max(args)
        if f == "abs":
            return abs(args[0])
        if f == "sqrt":
            return args[0].sqrt()
        if f == "exp":
            return args[0].exp()
        raise FitError(f"cannot evaluate {f}() in decimal arithmetic")
    raise FitError(f"cannot evaluate {type(node).__name__}")


def _frame(lo, hi):
    mid = (lo + hi) / 2.0
    return mid, 1.0 / ((hi - lo) / 2.0)


def fit(tree, on, constants, lo, hi, degree):
    """Monomial coefficients (doubles, constant term first) in t = (x - mid) * inv_half."""
    mid, inv_half = _frame(lo, hi)
    with localcontext() as c:
        c.prec = PRECISION_DIGITS
        env = {k: Decimal(float(v)) for k, v in constants.items()}
        ts = [Decimal(math.cos(math.pi * (j + 0.5) / (degree + 1))) for j in range(degree + 1)]
        xs = [Decimal(mid) + t / Decimal(inv_half) for t in ts]
        cs = [_dec(tree, dict(env, **{on: x})) for x in xs]
        # Newton's divided differences, then expanded to monomials in t.
        for k in range(1, degree + 1):
            for i in range(degree, k - 1, -1):
                cs[i] = (cs[i] - cs[i - 1]) / (ts[i] - ts[i - k])
        poly = [Decimal(0)] * (degree + 1)
        for k in range(degree, -1, -1):
            new = [Decimal(0)] * (degree + 1)
            for i in range(degree):
                new[i + 1] += poly[i]
                new[i] -= poly[i] * ts[k]
            new[0] += cs[k]
            poly = new
        return [float(p) for p in poly], mid, inv_half


def max_relative_error(tree, on, constants, lo, hi, coefs, mid, inv_half):
    """Largest |p(t) / expr(x) - 1| over the check grid, p's double coefficients evaluated exactly."""
    worst = 0.0
    with localcontext() as c:
        c.prec = PRECISION_DIGITS
        env = {k: Decimal(float(v)) for k, v in constants.items()}
        n = len(coefs) - 1
        grid = [lo + (hi - lo) * j / (CHECK_POINTS - 1) for j in range(CHECK_POINTS)]
        grid += [mid + math.cos(math.pi * (j + 1.0) / (n + 1)) / inv_half for j in range(n)]
        for x in grid:
            t = (Decimal(x) - Decimal(mid)) * Decimal(inv_half)
            p = Decimal(0)
            for a in reversed(coefs):
                p = p * t + Decimal(a)
            # The emitted code's arithmetic: t's two roundings and Horner's, in doubles.
            tf = (x - mid) * inv_half
            pf = coefs[-1]
            for a in reversed(coefs[:-1]):
                pf = pf * tf + a
            want = _dec(tree, dict(env, **{on: Decimal(x)}))
            if want == 0:
                raise FitError(f"the expression is 0 at {on} = {x!r}: a relative bound cannot hold there")
            worst = max(worst, float(abs(p / want - 1)), float(abs(Decimal(pf) / want - 1)))
    return worst


def horner_cpp(coefs, arg, mid, inv_half):
    """C++ text: Horner's rule in t, t worked out inline from the argument."""
    t = f"(({arg} - {cpp_float(mid)}) * {cpp_float(inv_half)})"
    text = cpp_float(coefs[-1])
    for a in reversed(coefs[:-1]):
        text = f"({text} * t + {cpp_float(a)})"
    return f"[&] {{ const double t = {t}; return {text}; }}()"


def branch_cpp(tree, on, arg, constants, lo, hi, degree, bound):
    """(C++ text, measured max relative error) for a polynomial branch; FitError if it misses the bound."""
    if not 1 <= degree <= MAX_DEGREE:
        raise FitError(f"polynomial degree {degree} is outside 1..{MAX_DEGREE}")
    others = [n for n in fm.names_in(tree) if n != on and n not in constants]
    if others:
        raise FitError(f"a polynomial branch must depend on '{on}' alone; it also reads {', '.join(others)}")
    try:
        coefs, mid, inv_half = fit(tree, on, constants, lo, hi, degree)
        err = max_relative_error(tree, on, constants, lo, hi, coefs, mid, inv_half)
    except (DecimalException, ArithmeticError) as e:
        raise FitError(f"the expression cannot be fitted on [{lo!r}, {hi!r}]: {type(e).__name__} in decimal arithmetic") from None
    if not err <= bound:
        raise FitError(f"the degree-{degree} polynomial leaves the expression by {err:.3g} (relative), above max_relative_error {bound:.3g}")
    return horner_cpp(coefs, arg, mid, inv_half), err
