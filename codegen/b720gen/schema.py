"""Load tables/**/*.yaml through yaml.compose (every node keeps its mark) and validate.

Every error across all files is collected and reported gcc-style
(file:line:col: error: ...); nothing is emitted unless the whole data set is clean.

The work is split by concern: nodes.py reads a file into YAML nodes and has the located readers,
errors.py collects the errors; this module checks a file's structure and what every entry has
(id, kind, doc, source, provenance), then the checks across entries (unique ids and C++ names);
each kind is loaded and finished by its own module (kinds.py: constant, axis, table, linkage;
formula_kind.py; buildup.py), and deps.py checks the cycles of the finished data set.
"""
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple

import yaml

from . import band_kind
from . import buildup as bu
from . import deps
from . import formula_kind
from . import kinds
from . import nodes as yn
from .errors import Ctx, ErrorList, Mark
from .model import DataSet, Entry, FormulaInput, Provenance, SourceItem, TableFile, emitted_names

AREAS = ("aero", "aircraft", "atmosphere", "autopilot", "common", "controls", "engine", "environment", "ground", "validation")
KINDS = ("constant", "axis", "table", "formula", "linkage", "buildup_inputs", "buildup", "band")
# evidence: published data a band (band_kind.py) holds for `b720 validate`, never flown on.
PROVENANCES = ("report", "erratum", "estimated", "evidence")
SOURCE_KEYS = ("document", "table", "figure", "section", "page", "text", "equation")

COMMON_KEYS = {"id", "kind", "doc", "source", "provenance", "basis", "reference", "erratum", "documentation_only", "documentation_only_reason"}
KIND_KEYS = {
    "constant": {"value", "unit", "min", "max", "probability"},
    "axis": {"name", "unit", "breakpoints"},
    "table": {"output", "axes", "data"},
    "formula": {"output", "inputs", "expr", "piecewise"},
    "linkage": {"unit", "numerator", "denominator", "stated"},
    "buildup_inputs": {"fields"},
    "buildup": {"output", "inputs", "terms"},
    "band": {"quantity", "unit", "lo", "hi", "condition", "disagreement"},
}
REQUIRED = {
    "constant": ("value", "unit"),
    "axis": ("name", "unit", "breakpoints"),
    "table": ("output", "axes", "data"),
    "formula": ("output", "inputs"),
    "linkage": ("unit", "numerator", "stated"),
    "buildup_inputs": ("fields",),
    "buildup": ("output", "inputs", "terms"),
    "band": ("quantity", "unit", "condition"),
}
# What support.h declares in b720::tables: an entry of that C++ name in an area's namespace would
# hide it from every later generated function there.
SUPPORT_NAMES = {"Band", "BandCondition", "kNotGiven", "Index", "Lerp", "ClampFrac", "LinearFrac", "ClampTo", "ErrorFrac", "MakeIndex", "LocateUniform", "LocateUnrolled", "LocateBinary"}

# Each kind's loader (checks the entry on its own, fills its RawEntry; False when refused) and
# finisher (runs once every file is loaded; the model.Entry, or None when refused).
LOADERS = {"constant": kinds.load_constant, "axis": kinds.load_axis, "table": kinds.load_table, "formula": formula_kind.load_formula,
           "linkage": kinds.load_linkage, "buildup_inputs": bu.load_inputs, "buildup": bu.load_buildup,
           "band": band_kind.load_band}
FINISHERS = {"constant": kinds.finish_constant, "axis": kinds.finish_axis, "table": kinds.finish_table, "formula": formula_kind.finish_formula,
             "linkage": kinds.finish_linkage, "buildup_inputs": bu.finish_inputs, "buildup": bu.finish_buildup,
             "band": band_kind.finish_band}


@dataclass
class RawEntry:
    """An entry that passed its own checks: what its kind's loader read. The checks across entries
    (finish) turn it into a model.Entry."""

    id: str
    kind: str
    doc: str
    prov: Provenance
    area: str
    concern: str
    file: str  # tables-relative yaml path
    mark: Mark
    node: yaml.Node
    m: Dict[str, yn.Pair]  # the entry's keys
    ctx: Ctx
    documentation_only: Optional[str]
    # constant, linkage, axis
    unit: Optional[str] = None
    value: Optional[float] = None
    vmin: Optional[float] = None
    vmax: Optional[float] = None
    # constant: a landing criterion's limit and the probability it is to be shown at (kinds.py)
    prob_kind: Optional[str] = None
    prob_outside: Optional[float] = None
    # axis
    name: Optional[str] = None
    bp: Tuple[float, ...] = ()
    # table, formula, buildup
    out_name: Optional[str] = None
    out_unit: Optional[str] = None
    # table
    axes: List[Any] = field(default_factory=list)  # model.Axis (its own) | kinds.AxisRef
    data_node: Optional[yaml.Node] = None
    # formula
    inputs: Optional[Tuple[FormulaInput, ...]] = None
    expr: Optional[formula_kind.ParsedExpr] = None
    piecewise: Optional[formula_kind.RawPiecewise] = None
    # linkage
    stated_text: Optional[str] = None
    num: Tuple[kinds.LinkFactor, ...] = ()
    den: Tuple[kinds.LinkFactor, ...] = ()
    # buildup_inputs
    fields: List[bu.FieldDecl] = field(default_factory=list)
    # band
    quantity: Optional[str] = None
    lo: Optional[float] = None
    hi: Optional[float] = None
    condition: Tuple[Tuple[str, float], ...] = ()
    gear_down: Optional[bool] = None
    disagreement: Optional[str] = None
    # buildup
    inputs_id: Optional[str] = None
    inputs_node: Optional[yaml.Node] = None
    terms: List[bu.RawTerm] = field(default_factory=list)

    def entry(self, **kw):
        """The finished model.Entry: what every entry has, and what its kind's finisher gives."""
        return Entry(id=self.id, kind=self.kind, doc=self.doc, prov=self.prov, file=self.file, area=self.area, concern=self.concern,
                     mark=self.mark, documentation_only=self.documentation_only, **kw)


@dataclass(frozen=True)
class RawFile:
    path: str  # tables-relative
    doc: Optional[str]
    entries: Tuple[RawEntry, ...]


def load(tables_dir):
    """Load and validate every tables/<area>/<concern>.yaml. Returns (DataSet|None, ErrorList)."""
    errors = ErrorList()
    paths = []
    for dirpath, dirnames, filenames in os.walk(tables_dir):
        dirnames.sort()
        for fn in sorted(filenames):
            if fn.endswith((".yaml", ".yml")):
                paths.append(os.path.relpath(os.path.join(dirpath, fn), tables_dir).replace(os.sep, "/"))
            elif not fn.startswith("."):
                errors.add(Mark(os.path.join("tables", os.path.relpath(os.path.join(dirpath, fn), tables_dir)), 1, 1), "only .yaml files belong in tables/")
    paths.sort()
    if not paths:
        errors.add(Mark("tables", 1, 1), "no table files found")
    files_raw = []
    for p in paths:
        rf = load_file(tables_dir, p, errors)
        if rf is not None:
            files_raw.append(rf)
    ds = finish(files_raw, errors)
    return (None if errors else ds), errors


def load_file(root, relpath, errors):
    """Parse and check one YAML file; return its RawFile, or None."""
    ctx = Ctx(os.path.join("tables", relpath), errors)
    root_node = yn.read(root, relpath, ctx)
    if root_node is None:
        return None
    top = yn.mapping(ctx, root_node, "the file")
    if top is None:
        return None
    ok, missing = yn.keys(ctx, top, {"concern", "doc", "entries"}, ("concern", "doc", "entries"), "the file")
    if missing:
        ctx.err(root_node, f"file has no '{missing}'", "a table file holds concern:, doc: and entries:")
        return None
    area = relpath.split("/")[0] if "/" in relpath else None
    stem = os.path.splitext(os.path.basename(relpath))[0]
    if area not in AREAS or relpath.count("/") != 1:
        ctx.err(root_node, f"table files live in tables/<area>/<concern>.yaml with area one of {', '.join(AREAS)}")
    concern = yn.ident(ctx, top["concern"].value, "concern")
    if concern is not None and concern != stem:
        ctx.err(top["concern"].value, f"concern '{concern}' must equal the file stem '{stem}'")
    doc = yn.text(ctx, top["doc"].value, "doc")
    seq = yn.seq(ctx, top["entries"].value, "entries")
    if seq is None:
        return None
    if not seq:
        ctx.err(top["entries"].value, "entries is empty")
    raws = []
    for en in seq:
        r = _load_entry(ctx, en, area, stem, relpath)
        if r is not None:
            raws.append(r)
    return RawFile(relpath, doc, tuple(raws))


def _load_entry(ctx, en, area, concern, relpath):
    m = yn.mapping(ctx, en, "an entry")
    if m is None:
        return None
    if "id" not in m:
        ctx.err(en, "entry has no 'id'")
        return None
    eid = yn.ident(ctx, m["id"].value, "id")
    if "kind" not in m:
        ctx.err(en, "entry has no 'kind'", f"one of: {', '.join(KINDS)}")
        return None
    kind = yn.scalar(ctx, m["kind"].value, "kind")
    if kind not in KINDS:
        ctx.err(m["kind"].value, f"kind '{kind}' is not one of {', '.join(KINDS)}")
        return None
    ok, missing = yn.keys(ctx, m, COMMON_KEYS | KIND_KEYS[kind], (), f"a {kind} entry")
    for r in ("doc",) + REQUIRED[kind]:
        if r not in m:
            ctx.err(en, f"{kind} entry '{eid}' has no '{r}'")
            ok = False
    prov = _provenance(ctx, m, en)
    doc = yn.text(ctx, m["doc"].value, "doc") if "doc" in m else None
    doc_only = _documentation_only(ctx, m, en, eid)
    if not ok or eid is None or prov is None or doc is None or doc_only is False:
        return None
    raw = RawEntry(id=eid, kind=kind, doc=doc, prov=prov, area=area, concern=concern, file=relpath, mark=ctx.mark(en), node=en, m=m, ctx=ctx,
                   documentation_only=doc_only)
    return raw if LOADERS[kind](ctx, raw, m) else None


def _documentation_only(ctx, m, en, eid):
    """documentation_only: true + documentation_only_reason: an entry no generated or runtime code
    reads (tests/tables/test_one_source.py). Returns the reason, None, or False on an error."""
    if "documentation_only" not in m:
        if "documentation_only_reason" in m:
            ctx.err(m["documentation_only_reason"].key, f"'{eid}' has documentation_only_reason but no documentation_only: true")
            return False
        return None
    n = m["documentation_only"].value
    if not (isinstance(n, yaml.ScalarNode) and n.tag == "tag:yaml.org,2002:bool" and n.value == "true"):
        ctx.err(n, "documentation_only must be true (leave it out for an entry the code reads)")
        return False
    if "documentation_only_reason" not in m:
        ctx.err(en, f"documentation_only entry '{eid}' has no 'documentation_only_reason'", "say why nothing reads it and what it documents")
        return False
    return yn.text(ctx, m["documentation_only_reason"].value, "documentation_only_reason") or False


def _provenance(ctx, m, enode):
    src = None
    if "source" not in m:
        ctx.err(enode, "entry has no 'source'", "say where the datum comes from, e.g. source: {table: 10} or {figure: 6}")
    else:
        sn = m["source"].value
        sm = yn.mapping(ctx, sn, "source")
        if sm is not None:
            yn.keys(ctx, sm, set(SOURCE_KEYS), (), "source")
            items = []
            for k in SOURCE_KEYS:
                if k in sm:
                    v = yn.scalar(ctx, sm[k].value, f"source.{k}")
                    if v is not None:
                        items.append(SourceItem(k, str(v)))
            if not any(k in sm for k in ("table", "figure", "section", "text", "equation")):
                ctx.err(sn, "source must name a table, figure, section, equation or text of the report")
            src = tuple(items)
    prov = None
    if "provenance" not in m:
        ctx.err(enode, "entry has no 'provenance'", "one of: report, erratum, estimated (evidence for a band)")
    else:
        pn = m["provenance"].value
        prov = yn.scalar(ctx, pn, "provenance")
        if prov is not None and prov not in PROVENANCES:
            ctx.err(pn, f"provenance '{prov}' is not one of report, erratum, estimated (evidence for a band)")
            prov = None
        elif prov == "evidence" and m.get("kind") is not None and m["kind"].value.value != "band":
            ctx.err(pn, "provenance 'evidence' belongs to a band", "model data is report, erratum or estimated")
            prov = None
    basis = reference = None
    readings, chosen, why = (), None, None
    if prov == "estimated":
        for k in ("basis", "reference"):
            if k not in m:
                ctx.err(enode, f"an estimated entry needs '{k}'", "basis: how the number was made; reference: what it rests on")
        basis = yn.text(ctx, m["basis"].value, "basis") if "basis" in m else None
        reference = yn.text(ctx, m["reference"].value, "reference") if "reference" in m else None
    else:
        if "basis" in m:
            basis = yn.text(ctx, m["basis"].value, "basis")
        if "reference" in m:
            reference = yn.text(ctx, m["reference"].value, "reference")
    if "erratum" in m:
        em = yn.mapping(ctx, m["erratum"].value, "erratum")
        if em is not None:
            okk, missing = yn.keys(ctx, em, {"readings", "chosen", "why"}, ("readings", "chosen", "why"), "erratum")
            if missing:
                ctx.err(m["erratum"].value, f"erratum needs '{missing}'", "give readings (the report's contradicting values), chosen, why")
            else:
                rs = yn.seq(ctx, em["readings"].value, "erratum.readings")
                if rs is not None:
                    readings = tuple(str(yn.scalar(ctx, r, "a reading")) for r in rs)
                    if len(readings) < 2:
                        ctx.err(em["readings"].value, "an erratum records at least two readings")
                chosen = yn.text(ctx, em["chosen"].value, "erratum.chosen")
                why = yn.text(ctx, em["why"].value, "erratum.why")
    elif prov == "erratum":
        ctx.err(enode, "provenance 'erratum' needs an 'erratum' note", "erratum: {readings: [...], chosen: ..., why: ...}")
    if src is None or prov is None:
        return None
    return Provenance(kind=prov, source=src, basis=basis, reference=reference, erratum_readings=readings, erratum_chosen=chosen, erratum_why=why)


def finish(files_raw, errors):
    """Cross-entry checks: unique ids, shared axes, shapes, formula names, linkage products."""
    by_id = {}
    for rf in files_raw:
        for r in rf.entries:
            if r.id in by_id:
                o = by_id[r.id]
                r.ctx.err(r.m["id"].value, f"id '{r.id}' is already used", f"first defined at {o.mark}; ids are unique across all tables")
            else:
                by_id[r.id] = r
    # C++ symbol clash (e.g. a_b vs ab both camel to Ab) within a namespace
    seen = {}
    for r in by_id.values():
        names = emitted_names(r.kind, r.id, r.unit, r.area, r.concern, len(r.axes), r.prob_kind is not None)
        for scope, name in names:
            if name in SUPPORT_NAMES:
                r.ctx.err(r.m["id"].value, f"id '{r.id}' maps to the C++ name '{name}', which the generated support.h declares", "choose another id")
                break
            o = seen.get((scope, name))
            if o is not None and o is not r:
                r.ctx.err(r.m["id"].value, f"id '{r.id}' and '{o.id}' map to the same C++ name '{name}'", f"'{o.id}' is defined at {o.mark}")
                break
        else:
            for scope, name in names:
                seen[(scope, name)] = r

    out_files = []
    for rf in files_raw:
        entries = []
        for r in rf.entries:
            if by_id.get(r.id) is not r:
                continue
            e = FINISHERS[r.kind](r, by_id)
            if e is not None:
                entries.append(e)
        area, concern = rf.path.split("/")[0], os.path.splitext(os.path.basename(rf.path))[0]
        out_files.append(TableFile(rf.path, area, concern, rf.doc, tuple(entries)))
    ds = DataSet(tuple(out_files))
    for e in ds.entries():
        ds.by_id[e.id] = e
    if deps.check_cycles(ds, errors):
        for e in ds.entries():
            if e.kind == "buildup" and deps.complete(e, ds):
                kinds.check_points_finite(by_id[e.id].ctx, by_id[e.id].node, e, ds)
    deps.check_include_cycles(ds, errors)
    return ds
