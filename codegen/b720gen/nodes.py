"""Reading YAML with its marks: one table file composed into nodes, and the located readers.

A file is composed with yaml.compose, so every node keeps its start mark, by a loader that refuses
aliases and deep nesting. The readers take a Ctx (errors.py) and a node, check one thing (a
scalar, a finite number, a mapping without duplicate keys, a known unit, a safe identifier, ...),
report a located error when it is wrong, and return the value or None.
"""
import keyword
import math
import os
import re
import stat
from dataclasses import dataclass

import yaml

from . import formula as fm
from .errors import Mark, did_you_mean
from .model import cpp_float
from .units import UNIT_SUFFIX, carries_suffix

MAX_FILE_BYTES = 2 * 1024 * 1024
MAX_DEPTH = 12

CPP_KEYWORDS = set(
    """alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t char16_t
    char32_t class compl concept const consteval constexpr constinit const_cast continue co_await
    co_return co_yield decltype default delete do double dynamic_cast else enum explicit export extern
    false float for friend goto if inline int long mutable namespace new noexcept not not_eq nullptr
    operator or or_eq private protected public register reinterpret_cast requires return short signed
    sizeof static static_assert static_cast struct switch template this thread_local throw true try
    typedef typeid typename union unsigned using virtual void volatile wchar_t while xor xor_eq
    final override import module std NULL assert errno""".split()
) | set(
    # Object-like lowercase macros of the C library headers the generated code and its tests
    # include (<cmath>, <limits>, gtest's): a member or parameter of that name does not compile.
    """math_errhandling sa_handler sa_sigaction sched_priority si_addr si_addr_lsb si_arch si_band
    si_call_addr si_fd si_int si_lower si_overrun si_pid si_pkey si_ptr si_status si_stime si_syscall
    si_timerid si_uid si_upper si_utime si_value sigev_notify_attributes sigev_notify_function
    st_atime st_ctime st_mtime stderr stdin stdout unix linux""".split()
)
IDENT_RE = re.compile(r"[a-z][a-z0-9]*(_[a-z0-9]+)*")  # used with fullmatch: '$' also matches before a final newline
FORMULA_RESERVED = set(fm.ALLOWED_CALLS)


@dataclass(frozen=True)
class Pair:
    """One key of a YAML mapping: the key's node (where an error about the key points) and its value's."""

    key: yaml.Node
    value: yaml.Node


class _NoAliasLoader(yaml.SafeLoader):
    """Refuses aliases: they are never needed in tables and enable expansion bombs."""

    depth = 0

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            ev = self.peek_event()
            raise yaml.MarkedYAMLError(None, None, "YAML aliases (*name) are not allowed in tables/", ev.start_mark)
        # The composer recurses once per level: refuse deep nesting before Python's stack runs out.
        if self.depth > MAX_DEPTH:
            raise _TooDeep(self.peek_event().start_mark)
        self.depth += 1
        try:
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1

    def compose_scalar_node(self, anchor):
        ev = self.peek_event()
        node = super().compose_scalar_node(anchor)
        if ev.tag not in (None, "!"):
            node.explicit_tag = ev.tag
        return node


class _TooDeep(Exception):
    def __init__(self, mark):
        super().__init__("too deep")
        self.mark = mark


def scalar(ctx, node, what):
    if not isinstance(node, yaml.ScalarNode):
        ctx.err(node, f"{what} must be a scalar, not a {nodekind(node)}")
        return None
    return node.value


def nodekind(node):
    return {yaml.ScalarNode: "scalar", yaml.SequenceNode: "list", yaml.MappingNode: "mapping"}[type(node)]


def text(ctx, node, what):
    v = scalar(ctx, node, what)
    if v is None:
        return None
    if node.tag not in ("tag:yaml.org,2002:str", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float") and node.style is None:
        if node.tag == "tag:yaml.org,2002:null" or v == "":
            ctx.err(node, f"{what} is empty")
            return None
    return v


def num(ctx, node, what):
    """A finite number. Parsed from the scalar's own text, so 1e-3 and .12 both work."""
    v = scalar(ctx, node, what)
    if v is None:
        return None
    if node.style is not None:
        ctx.err(node, f"{what} must be a number, not a quoted string ({v!r})")
        return None
    tag = getattr(node, "explicit_tag", None)
    if tag is not None:
        ctx.err(node, f"{what} must be a plain number, not a tagged scalar ({tag.replace('tag:yaml.org,2002:', '!!')} {v})")
        return None
    if v.strip().lower() in (".inf", "+.inf", "-.inf", ".nan"):
        ctx.err(node, f"{what} must be finite, not {v!r}", "NaN, inf and values beyond the double range are refused")
        return None
    try:
        x = float(v.replace("_", ""))
    except ValueError:
        ctx.err(node, f"{what} must be a number, not {v!r}")
        return None
    if not math.isfinite(x):
        ctx.err(node, f"{what} must be finite, not {v!r}", "NaN, inf and values beyond the double range are refused")
        return None
    if x == 0.0 and re.search(r"[1-9]", v.lower().split("e")[0]):
        ctx.err(node, f"{what} must not underflow to zero ({v!r})", "values this small are beyond the double range; write 0 if zero is meant")
        return None
    return x


def mapping(ctx, node, what):
    """{key text: Pair} of a mapping node whose keys are plain and unique."""
    if not isinstance(node, yaml.MappingNode):
        ctx.err(node, f"{what} must be a mapping, not a {nodekind(node)}")
        return None
    out = {}
    for k, v in node.value:
        if not isinstance(k, yaml.ScalarNode):
            ctx.err(k, f"keys of {what} must be plain names")
            continue
        if k.value in out:
            ctx.err(k, f"key '{k.value}' appears twice in {what}")
            continue
        out[k.value] = Pair(k, v)
    return out


def seq(ctx, node, what):
    if not isinstance(node, yaml.SequenceNode):
        ctx.err(node, f"{what} must be a list, not a {nodekind(node)}")
        return None
    return node.value


def keys(ctx, m, allowed, required, what):
    """Report every unknown key of mapping `m`; return (all keys known, the first missing required key or None)."""
    ok = True
    for k, p in m.items():
        if k not in allowed:
            ctx.err(p.key, f"unknown key '{k}' in {what}", *did_you_mean(k, allowed), f"allowed keys: {', '.join(sorted(allowed))}")
            ok = False
    for r in required:
        if r not in m:
            return ok and False, r
    return ok, None


def ident(ctx, node, what, kind="id"):
    v = scalar(ctx, node, what)
    if v is None:
        return None
    if not IDENT_RE.fullmatch(v) or len(v) > 64:
        shown = v if v.isprintable() else repr(v)[1:-1]
        ctx.err(node, f"{what} '{shown}' is not a safe identifier", "use lower_snake_case: [a-z][a-z0-9_]*, at most 64 characters, no double or trailing underscores")
        return None
    if v in CPP_KEYWORDS or keyword.iskeyword(v) or v in FORMULA_RESERVED:
        ctx.err(node, f"{what} '{v}' is a reserved word in C++ or in formulas", "choose another name")
        return None
    return v


def unit(ctx, node, what):
    v = scalar(ctx, node, what)
    if v is None:
        return None
    if v not in UNIT_SUFFIX:
        ctx.err(node, f"unknown unit '{v}' for {what}", f"allowed units: {', '.join(UNIT_SUFFIX)}", 'dimensionless quantities use unit: "1"')
        return None
    return v


def bare_name(ctx, node, what):
    name = ident(ctx, node, what, "name")
    if name is None:
        return None
    s = carries_suffix(name)
    if s:
        ctx.err(node, f"{what} '{name}' already ends in the unit suffix '_{s}'", f"write the bare name ('{name[: -len(s) - 1]}') and give the unit in 'unit:'; the generator appends the suffix")
        return None
    return name


def breakpoints(ctx, node, what):
    items = seq(ctx, node, what)
    if items is None:
        return None
    if len(items) < 2:
        ctx.err(node, f"{what} needs at least two breakpoints")
        return None
    vals = []
    for i, n in enumerate(items):
        v = num(ctx, n, f"breakpoint {i} of {what}")
        if v is None:
            return None
        if vals and not v > vals[-1]:
            ctx.err(n, f"breakpoints of {what} must be strictly increasing ({cpp_float(v)} after {cpp_float(vals[-1])})")
            return None
        vals.append(v)
    # The emitted code and its check points use the spacing, its reciprocal and points a
    # quarter of the span outside: all must be finite doubles.
    span = vals[-1] - vals[0]
    for i in range(len(vals) - 1):
        d = vals[i + 1] - vals[i]
        if not (math.isfinite(d) and math.isfinite(1.0 / d) and math.isfinite(0.5 * (vals[i] + vals[i + 1]))):
            ctx.err(items[i + 1], f"breakpoints of {what}: the spacing from {cpp_float(vals[i])} to {cpp_float(vals[i + 1])} is beyond what a double interpolates",
                    "spacing and its reciprocal must be finite doubles")
            return None
    if not (math.isfinite(span) and math.isfinite(vals[0] - 0.25 * span) and math.isfinite(vals[-1] + 0.25 * span)):
        ctx.err(node, f"breakpoints of {what} span {cpp_float(vals[0])} to {cpp_float(vals[-1])}, beyond what a double interpolates")
        return None
    return tuple(vals)


def flatten(ctx, node, shape, what):
    """Flatten nested lists (first axis outermost), checking the shape at every level."""
    out = []

    def rec(n, level):
        if level == len(shape):
            v = num(ctx, n, what)
            out.append(v)
            return v is not None
        items = seq(ctx, n, what if level == 0 else f"{what} (level {level + 1})")
        if items is None:
            return False
        if len(items) != shape[level]:
            hint = ()
            if len(shape) >= 2 and level == 0 and len(items) == shape[1]:
                hint = ("did you transpose rows/columns? the first axis is outermost",)
            ctx.err(n, f"{what}: level {level + 1} has {len(items)} values but axis {level + 1} has {shape[level]} breakpoints", *hint)
            return False
        return all([rec(c, level + 1) for c in items])

    ok = rec(node, 0)
    return tuple(out) if ok else None


def file_kind(mode):
    for test, name in ((stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket"), (stat.S_ISDIR, "a directory")):
        if test(mode):
            return name
    return "not a regular file"


def read(tables_dir, relpath, ctx):
    """The root node of tables/<relpath>, or None (with an error at the file) when it cannot be
    read: not a regular file, too large, not UTF-8, not YAML, empty."""
    full = os.path.join(tables_dir, relpath)
    # Non-blocking open so a FIFO cannot hang us; fstat the descriptor we read so the check
    # and the read see the same file; read at most the limit plus one byte, whatever it is.
    try:
        fd = os.open(full, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as e:
        ctx.err_file(f"cannot open: {e.strerror}")
        return None
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(f.fileno())
        if not stat.S_ISREG(st.st_mode):
            ctx.err_file(f"not a regular file ({file_kind(st.st_mode)}); only regular files are read from tables/")
            return None
        raw = f.read(MAX_FILE_BYTES + 1)
    if len(raw) > MAX_FILE_BYTES:
        size = max(st.st_size, len(raw))
        ctx.err_file(f"file is {size} bytes; table files are limited to {MAX_FILE_BYTES} bytes")
        return None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        line = raw[: e.start].count(b"\n") + 1
        ctx.err_file(f"file is not valid UTF-8 (byte 0x{raw[e.start]:02x} at offset {e.start})", line)
        return None
    try:
        root_node = yaml.compose(text, Loader=_NoAliasLoader)
    except _TooDeep as e:
        ctx.err_at(Mark.of_yaml(ctx.path, e.mark), f"nesting deeper than {MAX_DEPTH} levels")
        return None
    except yaml.MarkedYAMLError as e:
        mk = e.problem_mark or e.context_mark
        ctx.err_at(Mark.of_yaml(ctx.path, mk) if mk else Mark(ctx.path, 1, 1), f"YAML syntax: {e.problem or e.context}")
        return None
    except yaml.YAMLError as e:
        ctx.err_file(f"YAML: {e}")
        return None
    if root_node is None:
        ctx.err_file("file is empty")
        return None
    return root_node


def name_unit_range(ctx, m, noun, ok=True):
    """(name, unit, lo, hi) of a {name, unit, range: [lo, hi]} mapping (a formula's input, a
    build-up's scalar field), or None after the located error; `ok`: the keys' check passed."""
    name = bare_name(ctx, m["name"].value, f"{noun} name")
    u = unit(ctx, m["unit"].value, noun)
    rs = seq(ctx, m["range"].value, "range")
    if rs is None or len(rs) != 2:
        if rs is not None:
            ctx.err(m["range"].value, "range is [lo, hi]")
        return None
    lo, hi = num(ctx, rs[0], "range lo"), num(ctx, rs[1], "range hi")
    if None in (name, u, lo, hi) or not ok:
        return None
    if not lo < hi:
        ctx.err(m["range"].value, f"range of {noun} '{name}' must have lo < hi")
        return None
    return name, u, lo, hi
