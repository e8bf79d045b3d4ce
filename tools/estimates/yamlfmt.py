"""Small YAML writer for the table files: keeps key order, numbers in flow lists, one data row per line."""


def _q(s):
    s = str(s)
    if s == "1" or any(c in s for c in ':#{}[],&*!|>%@`"\'') or s.strip() != s or s == "":
        return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return s


def num(x):
    r = repr(float(x)) if not isinstance(x, str) else x
    return r


def flow(d):
    if isinstance(d, dict):
        return "{" + ", ".join(f"{k}: {flow(v)}" for k, v in d.items()) + "}"
    if isinstance(d, (list, tuple)):
        return "[" + ", ".join(flow(v) for v in d) + "]"
    if isinstance(d, float):
        return num(d)
    if isinstance(d, int):
        return num(float(d))
    return _q(d)


def block_text(s, indent):
    pad = " " * indent
    words, lines, cur = s.split(), [], ""
    for w in words:
        if len(cur) + len(w) + 1 > 96 and cur:
            lines.append(cur)
            cur = w
        else:
            cur = (cur + " " + w).strip()
    lines.append(cur)
    return ">-\n" + "\n".join(pad + l for l in lines)


def data_rows(data, indent):
    pad = " " * indent
    if not isinstance(data[0], (list, tuple)):
        return flow([round(v, 6) if isinstance(v, float) else v for v in data])
    out = []
    for row in data:
        if isinstance(row[0], (list, tuple)):
            sub = data_rows(row, indent + 2)
            out.append(pad + "-\n" + sub if sub.startswith(" ") else pad + "- " + sub)
        else:
            out.append(pad + "- " + flow([round(v, 6) if isinstance(v, float) else v for v in row]))
    return "\n" + "\n".join(out)


LONG = ("doc", "basis", "reference", "why")


def entry(**kw):
    lines = []
    first = True
    for k, v in kw.items():
        pre = "  - " if first else "    "
        first = False
        if k == "data":
            lines.append(f"{pre}data:{data_rows(v, 6)}" if isinstance(v[0], (list, tuple)) else f"{pre}data: {data_rows(v, 6)}")
        elif k == "axes":
            lines.append(f"{pre}axes:")
            for a in v:
                lines.append(f"      - {flow(a)}")
        elif k == "inputs":
            lines.append(f"{pre}inputs:")
            for a in v:
                lines.append(f"      - {flow(a)}")
        elif k == "erratum":
            lines.append(f"{pre}erratum:")
            lines.append(f"      readings: {flow(v['readings'])}")
            lines.append(f"      chosen: {_q(v['chosen'])}")
            lines.append(f"      why: {block_text(v['why'], 8)}")
        elif k == "piecewise":
            lines.append(f"{pre}piecewise:")
            lines.append(f"      on: {v['on']}")
            lines.append(f"      extrapolation: {v['extrapolation']}")
            lines.append("      branches:")
            for b in v["branches"]:
                lines.append(f"        - {{from: {num(b[0])}, to: {num(b[1])}, expr: \"{b[2]}\"}}")
        elif k in ("expr",):
            lines.append(f"{pre}expr: \"{v}\"")
        elif k == "stated":
            lines.append(f"{pre}stated: {v}")
        elif k in ("numerator", "denominator"):
            lines.append(f"{pre}{k}: [{', '.join(str(x) for x in v)}]")
        elif isinstance(v, str) and k in LONG and len(v) > 70:
            lines.append(f"{pre}{k}: {block_text(v, 6)}")
        elif isinstance(v, (dict, list, tuple)):
            lines.append(f"{pre}{k}: {flow(v)}")
        elif isinstance(v, float) or isinstance(v, int) and k not in ("id",):
            lines.append(f"{pre}{k}: {num(v)}")
        else:
            lines.append(f"{pre}{k}: {_q(v)}")
    return "\n".join(lines)


def write_file(path, concern, doc, entries):
    with open(path, "w") as f:
        f.write(f"concern: {concern}\ndoc: {block_text(doc, 2)}\nentries:\n")
        f.write("\n\n".join(entries) + "\n")
