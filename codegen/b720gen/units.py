"""Allowed units and the name suffix each one puts on generated identifiers.

The report works in feet, slugs, pounds, degrees and knots; data stays in those
units and the generated argument names say which (alpha_deg, ve_kt).
"""

# unit string as written in YAML -> suffix appended to generated names ("" = dimensionless)
UNIT_SUFFIX = {
    "1": "",
    "deg": "deg",
    "rad": "rad",
    "ft": "ft",
    "in": "in",
    "s": "s",
    "Hz": "hz",
    "slug": "slug",
    "lbf": "lbf",
    "psf": "psf",
    "fps": "fps",
    "fps2": "fps2",
    "kt": "kt",
    "degps": "degps",
    "radps": "radps",
    "degps2": "degps2",
    "ft2": "ft2",
    "in2": "in2",      # landing gear (tables/ground/gear.yaml): oleo piston areas
    "in3": "in3",      # oleo gas volumes
    "psi": "psi",      # oleo gas pressures
    "slugft2": "slugft2",
    "slugpft3": "slugpft3",
    "degR": "degR",
    "degC": "degC",    # a temperature offset (b720 trim --isa-deviation-degC, scenario isa_deviation_degC)
    "lbph": "lbph",
    "pct": "pct",
    "1/deg": "per_deg",
    "1/s": "per_s",
    "1/s2": "per_s2",
    "deg/deg": "deg_per_deg",
    "deg/in": "deg_per_in",
    "in/in": "in_per_in",
    "in/deg": "in_per_deg",
    "lbf/in": "lbf_per_in",
    "lbf/ft": "lbf_per_ft",
    "lbf*s/ft": "lbf_s_per_ft",
    "lbf*s2/ft2": "lbf_s2_per_ft2",  # oleo orifice coefficients (force over stroke rate squared)
    "lbf/deg": "lbf_per_deg",
    "lbf/psf": "lbf_per_psf",
    "lbf/(psf*deg)": "lbf_per_psf_deg",
    "lbf*s2/deg": "lbf_s2_per_deg",
    "lbf*s2/in": "lbf_s2_per_in",
    "deg/ft": "deg_per_ft",
    "deg/(deg*s)": "deg_per_deg_s",
    "deg/(ft*s)": "deg_per_ft_s",
    "degR/ft": "degR_per_ft",
    "ft2/(s2*degR)": "ft2_per_s2_degR",
    "degps/deg": "degps_per_deg",
    "deg/degps": "deg_per_degps",
    "lbf/kt2": "lbf_per_kt2",
    "psf/kt2": "psf_per_kt2",
    "1/lbf": "per_lbf",
    "deg/pct": "deg_per_pct",
    "1/kt": "per_kt",
    "1/(kt*s)": "per_kt_s",
    "s/kt": "s_per_kt",
    "1/ft": "per_ft",
    "kt/s": "kt_per_s",
    "deg/s": "degps",
    "deg/fps": "deg_per_fps",
    "deg/kt": "deg_per_kt",
    "deg/rad": "deg_per_rad",
    "deg/lbf": "deg_per_lbf",
    "s/deg": "s_per_deg",
    "byte": "bytes",   # run limits (tables/common/run_limits.yaml): output sizes
    "MB": "mb",        # 10^6 bytes, as b720 run --max-output-mb counts them
}

# Suffixes a bare name must not already end with (the generator appends them).
KNOWN_SUFFIXES = sorted({s for s in UNIT_SUFFIX.values() if s}, key=len, reverse=True)


def suffix_for(unit):
    return UNIT_SUFFIX[unit]


def carries_suffix(name):
    """Return the unit suffix a bare name already ends with, or None."""
    for s in KNOWN_SUFFIXES:
        if name.endswith("_" + s):
            return s
    return None


# Dimensions, for checking that a build-up's terms are in its output's unit. Each unit word is a
# product of primitive units with integer powers; deg, rad, in, ft, kt and fps stay distinct
# (a term mixing them needs a conversion factor of its own, which is what the check wants).
_WORDS = {
    "1": {}, "deg": {"deg": 1}, "rad": {"rad": 1}, "ft": {"ft": 1}, "in": {"in": 1}, "s": {"s": 1},
    "Hz": {"s": -1}, "slug": {"slug": 1}, "lbf": {"lbf": 1}, "psf": {"lbf": 1, "ft": -2},
    "fps": {"ft": 1, "s": -1}, "fps2": {"ft": 1, "s": -2}, "kt": {"kt": 1}, "degps": {"deg": 1, "s": -1},
    "degps2": {"deg": 1, "s": -2}, "ft2": {"ft": 2}, "in2": {"in": 2}, "in3": {"in": 3},
    "psi": {"lbf": 1, "in": -2}, "s2": {"s": 2}, "kt2": {"kt": 2},
    "slugft2": {"slug": 1, "ft": 2}, "slugpft3": {"slug": 1, "ft": -3}, "degR": {"degR": 1},
    "lbph": {"lbph": 1}, "pct": {"pct": 1}, "degC": {"degC": 1}, "byte": {"byte": 1}, "MB": {"MB": 1},
}


def dimension(unit):
    """Unit string -> {primitive: power}; None when it is not one the parser reads."""
    tokens = [t for t in __import__("re").split(r"([*/()])", unit.replace(" ", "")) if t]
    pos = 0

    def factor():
        nonlocal pos
        if pos < len(tokens) and tokens[pos] == "(":
            pos += 1
            d = product()
            if pos >= len(tokens) or tokens[pos] != ")":
                raise ValueError(unit)
            pos += 1
            return d
        if pos >= len(tokens) or tokens[pos] not in _WORDS:
            raise ValueError(unit)
        pos += 1
        return dict(_WORDS[tokens[pos - 1]])

    def product():
        nonlocal pos
        d = factor()
        while pos < len(tokens) and tokens[pos] in "*/":
            op = tokens[pos]
            pos += 1
            d = combine(d, factor(), 1 if op == "*" else -1)
        return d

    try:
        d = product()
    except ValueError:
        return None
    return d if pos == len(tokens) else None


def combine(a, b, sign=1):
    out = dict(a)
    for k, v in b.items():
        out[k] = out.get(k, 0) + sign * v
        if out[k] == 0:
            del out[k]
    return out
