"""Restricted arithmetic expressions: parsed with ast, checked, turned into C++ and Python.

Allowed: numbers, names (declared inputs or scalar constants by id), + - * / **,
unary +/-, and calls to min, max, abs, sqrt, exp. Anything else is an error.
"""
import ast
import math

ALLOWED_CALLS = {"min": 2, "max": 2, "abs": 1, "sqrt": 1, "exp": 1}
CPP_CALL = {"min": "std::fmin", "max": "std::fmax", "abs": "std::fabs", "sqrt": "std::sqrt", "exp": "std::exp"}

_BINOPS = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/"}


class FormulaError(Exception):
    def __init__(self, msg, col_offset=0):
        super().__init__(msg)
        self.col_offset = col_offset


def parse(text):
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as e:
        raise FormulaError(f"formula does not parse: {e.msg}", max(0, (e.offset or 1) - 1))
    except (RecursionError, MemoryError, ValueError):
        raise FormulaError(f"formula is too large or nested too deeply to parse")
    return tree.body


def names_in(node):
    calls = {id(n.func) for n in ast.walk(node) if isinstance(n, ast.Call)}
    out = []
    for n in ast.walk(node):
        if isinstance(n, ast.Name) and id(n) not in calls and n.id not in out:
            out.append(n.id)
    return out


def check(node):
    """Reject every construct outside the restricted grammar."""
    for n in ast.walk(node):
        if isinstance(n, (ast.Expression, ast.Load, ast.operator, ast.unaryop)):
            continue
        if isinstance(n, ast.BinOp):
            if type(n.op) not in _BINOPS and not isinstance(n.op, ast.Pow):
                raise FormulaError(f"operator '{type(n.op).__name__}' is not allowed", n.col_offset)
        elif isinstance(n, ast.UnaryOp):
            if not isinstance(n.op, (ast.USub, ast.UAdd)):
                raise FormulaError(f"unary operator '{type(n.op).__name__}' is not allowed", n.col_offset)
        elif isinstance(n, ast.Constant):
            if isinstance(n.value, bool) or not isinstance(n.value, (int, float)):
                raise FormulaError(f"constant {n.value!r} is not a number", n.col_offset)
            try:
                v = float(n.value)
            except OverflowError:
                raise FormulaError(f"the number {str(n.value)[:12]}... is beyond the double range", n.col_offset)
            if not math.isfinite(v):
                raise FormulaError("non-finite number in formula", n.col_offset)
        elif isinstance(n, ast.Name):
            if n.id in ALLOWED_CALLS and not any(isinstance(c, ast.Call) and c.func is n for c in ast.walk(node)):
                raise FormulaError(f"'{n.id}' is a function, not a value", n.col_offset)
        elif isinstance(n, ast.Call):
            if not isinstance(n.func, ast.Name) or n.func.id not in ALLOWED_CALLS:
                raise FormulaError("only min, max, abs, sqrt and exp may be called", n.col_offset)
            if n.keywords or len(n.args) != ALLOWED_CALLS[n.func.id]:
                raise FormulaError(f"{n.func.id}() takes {ALLOWED_CALLS[n.func.id]} argument(s)", n.col_offset)
        else:
            raise FormulaError(f"'{type(n).__name__}' is not allowed in a formula", getattr(n, "col_offset", 0))


def _is_small_int(node):
    return isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and float(node.value).is_integer() and 1 <= node.value <= 4


def to_cpp(node, rename, fmt_float):
    """C++ expression text. rename maps YAML names to C++ identifiers."""
    if isinstance(node, ast.Constant):
        return fmt_float(node.value)
    if isinstance(node, ast.Name):
        return rename[node.id]
    if isinstance(node, ast.UnaryOp):
        op = "-" if isinstance(node.op, ast.USub) else "+"
        return f"({op}{to_cpp(node.operand, rename, fmt_float)})"
    if isinstance(node, ast.BinOp):
        a = to_cpp(node.left, rename, fmt_float)
        if isinstance(node.op, ast.Pow):
            # Small integer powers become products: no std::pow in the hot path.
            if _is_small_int(node.right):
                return "(" + " * ".join([a] * int(node.right.value)) + ")"
            return f"std::pow({a}, {to_cpp(node.right, rename, fmt_float)})"
        b = to_cpp(node.right, rename, fmt_float)
        return f"({a} {_BINOPS[type(node.op)]} {b})"
    if isinstance(node, ast.Call):
        args = ", ".join(to_cpp(a, rename, fmt_float) for a in node.args)
        return f"{CPP_CALL[node.func.id]}({args})"
    raise FormulaError(f"cannot translate {type(node).__name__}")


def evaluate(node, env):
    """Independent Python evaluation (reference for the check-point tests)."""
    if isinstance(node, ast.Constant):
        return float(node.value)
    if isinstance(node, ast.Name):
        return float(env[node.id])
    if isinstance(node, ast.UnaryOp):
        v = evaluate(node.operand, env)
        return -v if isinstance(node.op, ast.USub) else v
    if isinstance(node, ast.BinOp):
        a, b = evaluate(node.left, env), evaluate(node.right, env)
        if isinstance(node.op, ast.Add):
            return a + b
        if isinstance(node.op, ast.Sub):
            return a - b
        if isinstance(node.op, ast.Mult):
            return a * b
        if isinstance(node.op, ast.Div):
            return a / b
        return a ** b
    if isinstance(node, ast.Call):
        args = [evaluate(a, env) for a in node.args]
        return {"min": min, "max": max, "abs": abs, "sqrt": math.sqrt, "exp": math.exp}[node.func.id](*args)
    raise FormulaError(f"cannot evaluate {type(node).__name__}")


MAX_DEPTH = 64  # nesting of the parsed expression; the interval analysis recurses this deep


class DomainError(Exception):
    """A formula that can leave the reals or the double range for inputs inside their ranges."""

    def __init__(self, msg, node, division=False):
        super().__init__(msg)
        self.node = node
        self.division = division


def depth(node):
    """Nesting depth of an expression tree, measured without recursion."""
    best, stack = 0, [(node, 1)]
    while stack:
        n, d = stack.pop()
        best = max(best, d)
        stack.extend((c, d + 1) for c in ast.iter_child_nodes(n))
    return best


def _finite(node, lo, hi):
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise DomainError(f"'{ast.unparse(node)}' overflows the double range for inputs inside their declared ranges", node)
    return (lo, hi)


def _corners(node, f, xs, ys):
    try:
        p = [f(x, y) for x in xs for y in ys]
    except OverflowError:
        raise DomainError(f"'{ast.unparse(node)}' overflows the double range for inputs inside their declared ranges", node)
    return _finite(node, min(p), max(p))


def _ipow(node, a, k):
    """[a] ** k for an integer k."""
    if k < 0 and a[0] <= 0.0 <= a[1]:
        raise DomainError(f"'{ast.unparse(node.left)}' is raised to the negative power {k} and can be zero for inputs inside their declared ranges", node)
    try:
        c = [math.pow(a[0], k), math.pow(a[1], k)]
    except (OverflowError, ValueError):
        raise DomainError(f"'{ast.unparse(node)}' overflows the double range for inputs inside their declared ranges", node)
    lo, hi = min(c), max(c)
    if k > 0 and k % 2 == 0 and a[0] <= 0.0 <= a[1]:
        lo = 0.0
    return _finite(node, lo, hi)


def interval(node, ranges):
    """Sound interval bounds of an expression over the declared input ranges.

    Raises DomainError where the expression can divide by zero, raise zero to a negative
    power, take a non-integer power or the square root of a negative number, or overflow
    the double range for some inputs inside the ranges. Constants have point ranges.
    """
    if isinstance(node, ast.Constant):
        v = float(node.value)
        return (v, v)
    if isinstance(node, ast.Name):
        return ranges[node.id]
    if isinstance(node, ast.UnaryOp):
        r = interval(node.operand, ranges)
        return (-r[1], -r[0]) if isinstance(node.op, ast.USub) else r
    if isinstance(node, ast.BinOp):
        a, b = interval(node.left, ranges), interval(node.right, ranges)
        if isinstance(node.op, ast.Add):
            return _finite(node, a[0] + b[0], a[1] + b[1])
        if isinstance(node.op, ast.Sub):
            return _finite(node, a[0] - b[1], a[1] - b[0])
        if isinstance(node.op, ast.Mult):
            return _corners(node, lambda x, y: x * y, a, b)
        if isinstance(node.op, ast.Div):
            if b[0] <= 0.0 <= b[1]:
                raise DomainError(ast.unparse(node.right), node.right, division=True)
            return _corners(node, lambda x, y: x / y, a, b)
        # Pow
        if b[0] == b[1] and b[0].is_integer():
            return _ipow(node, a, int(b[0]))
        if a[0] < 0.0:
            raise DomainError(f"'{ast.unparse(node.left)}' is raised to a non-integer power and can be negative for inputs inside their declared ranges", node)
        if a[0] == 0.0 and b[0] <= 0.0:
            raise DomainError(f"'{ast.unparse(node.left)}' is raised to a power that can be negative or zero and can itself be zero for inputs inside their declared ranges", node)
        # A positive base: x ** y is monotonic in each argument, so the corners bound it.
        return _corners(node, math.pow, a, b)
    if isinstance(node, ast.Call):
        rs = [interval(a, ranges) for a in node.args]
        f = node.func.id
        if f == "min":
            return (min(rs[0][0], rs[1][0]), min(rs[0][1], rs[1][1]))
        if f == "max":
            return (max(rs[0][0], rs[1][0]), max(rs[0][1], rs[1][1]))
        if f == "abs":
            lo, hi = rs[0]
            return (0.0 if lo <= 0 <= hi else min(abs(lo), abs(hi)), max(abs(lo), abs(hi)))
        if f == "exp":
            try:
                return _finite(node, math.exp(rs[0][0]), math.exp(rs[0][1]))
            except OverflowError:
                raise DomainError(f"'{ast.unparse(node)}' overflows the double range for inputs inside their declared ranges", node)
        if f == "sqrt":
            lo, hi = rs[0]
            if lo < 0.0:
                raise DomainError(f"sqrt of '{ast.unparse(node.args[0])}', which can be negative for inputs inside their declared ranges", node)
            return (math.sqrt(lo), math.sqrt(hi))
    raise DomainError(f"cannot bound '{ast.unparse(node)}'", node)
