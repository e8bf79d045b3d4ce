"""What depends on what: build-ups on build-ups, generated headers on headers, and the order
a file's entries are emitted in (C++ wants a name declared before it is used).

Run on the finished data set (model.DataSet); a cycle is a located error (errors.py) at one of
its entries.
"""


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
        for t in e.terms:
            for f in t.factors:
                g = ds.by_id.get(f.name)  # absent: it failed, and said so
                if f.kind == "buildup" and g is not None and not visit(g, path + [e.id]):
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
    return all(complete(ds.by_id[f.name], ds) for t in e.terms for f in t.factors if f.kind == "buildup")


def _same_file_deps(e):
    """Ids an entry's C++ names (C++ wants them declared first)."""
    if e.kind == "table":
        return [a.shared_id for a in e.axes if a.shared_id]
    if e.kind == "buildup_inputs":
        return [f.axis for f in e.position_fields]
    return list(e.const_refs)


def _includes(e):
    """(header, id) for each other entry whose header e's C++ needs (what emit.header_for includes)."""
    out = [(a.shared_header, a.shared_id) for a in e.axes if a.shared_header]
    out += [(f.header, f.axis) for f in e.position_fields]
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
        for t in e.terms:
            for f in t.factors:
                if f.kind == "buildup" and f.name in bus:
                    put(bus[f.name])
        out.append(e)

    for e in entries:
        if e.kind == "buildup":
            put(e)
    return rest + out
