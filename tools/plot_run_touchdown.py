"""The touchdown panels of tools/plot_run.py: the runway plan view, to scale along the runway and
exaggerated across it, with the touchdown box and each touchdown; and the touchdown figures of
each run against its criteria (green: pass, red: fail)."""
from plot_common import finish, finite

# Touchdown figures shown for every run, in this order: (criterion / summary key, heading, decimals).
# The speed is KEAS when the criteria judge it (tables/ground/landing.yaml does), else airspeed.
TOUCHDOWN_COLUMNS = [("distance_past_threshold_ft", "past\nthr. [ft]", 0), ("lateral_offset_ft", "right\n[ft]", 1),
                     ("sink_rate_fps", "sink\n[ft/s]", 2), ("pitch_deg", "pitch\n[deg]", 1),
                     ("bank_deg", "bank\n[deg]", 1), ("crab_deg", "crab\n[deg]", 1)]
SPEED_COLUMNS = {"ve_kt": ("ve_kt", "KEAS\n[kt]", 1), "airspeed_kt": ("airspeed_kt", "airspeed\n[kt]", 1)}
PASS_COLOUR, FAIL_COLOUR = "#cdeccd", "#f5c2c2"


def draw_runway(ax_rwy, runs, ils, np):
    """The plan view of runs[0]'s runway (and any other size among the runs); returns its extent
    (x0, x1, half: along from, to, and half the lateral span, ft) for runway_scale_title."""
    from matplotlib.patches import Rectangle
    from matplotlib.lines import Line2D

    rw = runs[0].runway
    length, width = rw["length_ft"], rw["width_ft"]
    # The runway, the box and what comes near them, within bounds: half a runway length beyond
    # either end and a runway width either side, so the 27 ft of the box stay visible. A touchdown
    # further off is drawn at the edge, pointing outwards, its figures in the legend.
    boxes = []
    for r in runs:
        if r.box() not in boxes:
            boxes.append(r.box())
    x_cap, half_cap = (-0.5 * length, 1.5 * length), 2.0 * width
    x0 = max(x_cap[0], min([-1500.0] + [r.td_x - 500.0 for r in runs]))
    x1 = min(x_cap[1], max([length + 500.0] + [r.td_x + 500.0 for r in runs]))
    half = max([0.75 * width] + [1.4 * max(abs(b[2]), abs(b[3])) for b in boxes] +
               [min(1.15 * abs(r.td_y), half_cap) for r in runs])
    for r in runs:
        x, y = r.c["along_runway_ft"], r.c["cross_runway_ft"]
        m = (x >= x0) & (x <= x1) & np.isfinite(y)
        if m.any():
            half = max(half, min(1.1 * float(np.max(np.abs(y[m]))), half_cap))
    seen = set()
    for r in runs:
        key = (r.runway["length_ft"], r.runway["width_ft"])
        if key in seen:
            continue
        seen.add(key)
        L, W = key
        ax_rwy.add_patch(Rectangle((0.0, -W / 2), L, W, fc="0.85", ec="k", lw=1.0, zorder=0))
        ax_rwy.plot([0.0, L], [0.0, 0.0], color="w", lw=1.2, ls=(0, (8, 6)), zorder=1)
        ax_rwy.plot([0.0, 0.0], [-W / 2, W / 2], color="k", lw=2.5, zorder=1)
    for k, (a0, a1, l0, l1) in enumerate(boxes):
        ax_rwy.add_patch(Rectangle((a0, l0), a1 - a0, l1 - l0, fc="#4caf50", alpha=0.30, ec="#1b5e20", lw=1.2,
                                   zorder=2, label=f"touchdown box {a0:.0f}-{a1:.0f} ft, {l0:+.0f}..{l1:+.0f} ft"
                                   if k < 3 else None))
    if ils:
        ax_rwy.axvline(ils[1], color="0.4", lw=0.8, ls=":", zorder=1)
        ax_rwy.annotate("glide-slope antenna", (ils[1], half), fontsize=7, color="0.3", ha="left",
                        xytext=(3, -3), textcoords="offset points", va="top")
    for k, r in enumerate(runs):
        x, y = r.c["along_runway_ft"], r.c["cross_runway_ft"]
        before = r.t <= r.td_t
        ax_rwy.plot(np.where(before, x, np.nan), np.where(before, y, np.nan), color=r.colour, lw=1.4 * r.widen, zorder=3)
        ax_rwy.plot(np.where(~before, x, np.nan), np.where(~before, y, np.nan), color=r.colour, lw=1.0 * r.widen, ls=":",
                    zorder=3)
        what = "touchdown" if r.touched_down else "end of run, no touchdown"
        px, py = min(max(r.td_x, x0 + 0.01 * (x1 - x0)), x1 - 0.01 * (x1 - x0)), min(max(r.td_y, -0.96 * half), 0.96 * half)
        off = "" if (px, py) == (r.td_x, r.td_y) else " (off the plot)"
        mk = ("X" if r.touched_down else "o") if not off else \
            (">" if r.td_x > px else "<" if r.td_x < px else "^" if r.td_y > py else "v")
        ax_rwy.plot([px], [py], mk, color=r.colour, mec="k", ms=11, zorder=4, clip_on=False,
                    label=f"{r.label}: {what} {number(r.td_x, 0)} ft past, {signed(r.td_y, 1)} ft{off}" if len(runs) <= 6 else None)
    ax_rwy.set_xlim(x0, x1)
    ax_rwy.set_ylim(-half, half)
    handles, _ = ax_rwy.get_legend_handles_labels()
    if len(runs) > 6:
        handles.append(Line2D([], [], marker="X", ls="", color="0.5", mec="k", ms=9, label="touchdown"))
    handles.append(Line2D([], [], color="0.5", ls=":", label="after touchdown"))
    ax_rwy.legend(handles=handles, fontsize=8, loc="lower right", framealpha=0.9)
    finish(ax_rwy, "Runway plan view", "distance past threshold [ft]", "right of centreline [ft]")
    return x0, x1, half


def runway_scale_title(ax_rwy, extent):
    """The lateral exaggeration in the plan view's title, once the layout fixes the panel's size."""
    x0, x1, half = extent
    bb = ax_rwy.get_window_extent()
    if bb.width > 0 and bb.height > 0:
        exaggeration = ((x1 - x0) / bb.width) / ((2 * half) / bb.height)   # ft per pixel, along over across
        ax_rwy.set_title(f"Runway plan view (lateral scale x{exaggeration:.0f}; X: touchdown)", fontsize=10, loc="left")


def number(v, decimals):
    text = f"{v:.{decimals}f}"
    return text[1:] if text.startswith("-") and float(text) == 0.0 else text   # no "-0.00"


def signed(v, decimals):
    text = number(v, decimals)
    return text if text.startswith("-") else "+" + text


def limits_text(c):
    lo, hi = c.get("min"), c.get("max")
    if finite(lo) and finite(hi):
        return f"±{hi:g}" if lo == -hi else f"{lo:g}–{hi:g}"
    if finite(hi):
        return f"≤ {hi:g}"
    if finite(lo):
        return f"≥ {lo:g}"
    return ""


def wrap_words(text, width):
    out, line = [], ""
    for w in text.split():
        if line and len(line) + 1 + len(w) > width:
            out.append(line)
            line = w
        else:
            line = f"{line} {w}" if line else w
    return "\n".join(out + [line])


def draw_table(ax, runs):
    """The touchdown figures of each run, coloured by its criteria; a first row gives the limits."""
    ax.axis("off")
    speed = SPEED_COLUMNS["ve_kt" if any("ve_kt" in r.criteria for r in runs) else "airspeed_kt"]
    shown = list(TOUCHDOWN_COLUMNS) + [speed]
    extra = sorted({k for r in runs for k in r.criteria} - {k for k, _, _ in shown})
    cols = shown + [(k, wrap_words(k.replace("_", " "), 9), 2) for k in extra]
    header = [h for _, h, _ in cols] + ["outcome"]
    judged = [r for r in runs if r.criteria]
    cells, colours, labels = [], [], []
    if judged:
        crit = judged[0].criteria
        cells.append([limits_text(crit.get(k, {})) for k, _, _ in cols] + [""])
        colours.append(["0.95"] * len(header))
        differ = any({k: limits_text(v) for k, v in r.criteria.items()} != {k: limits_text(v) for k, v in crit.items()}
                     for r in judged)
        labels.append("limits" + (f" ({judged[0].label})" if differ else ""))
    for r in runs:
        row, rc = [], []
        for key, _, dec in cols:
            v = r.touchdown_value(key)
            row.append("—" if v is None else number(v, dec))
            ok = r.criteria.get(key, {}).get("pass")
            rc.append(PASS_COLOUR if ok is True else FAIL_COLOUR if ok is False else "white")
        o = r.s.get("outcome")
        if isinstance(o, str) and o:
            row.append(wrap_words(o.replace("_", " "), 15))
            rc.append(PASS_COLOUR if o == "landed" else FAIL_COLOUR)
        else:   # no judged outcome: the status, uncoloured
            st = r.s.get("status")
            row.append(f"({st})" if isinstance(st, str) and st else "—")
            rc.append("white")
        cells.append(row)
        colours.append(rc)
        labels.append(r.label)
    # Inside the axes (bbox), so that the layout keeps it in its slot; the run labels and the
    # outcome wider than the figures.
    height = min(1.0, 0.13 * (len(cells) + 1))
    t = ax.table(cellText=cells, cellColours=colours, colLabels=header, rowLabels=labels,
                 cellLoc="center", bbox=[0.0, 1.0 - height, 1.0, height])
    t.auto_set_font_size(False)
    t.set_fontsize(8 if len(cells) <= 9 else 6)
    widths = {-1: 2.4, 0: 1.3, len(header) - 1: 1.9}
    first_run_row = 2 if judged else 1
    for (i, j), cell in t.get_celld().items():
        cell.set_width(widths.get(j, 1.0))
        if i == 0:
            cell.get_text().set_fontweight("bold")
        elif i < first_run_row:
            cell.get_text().set_fontstyle("italic")
        elif j == -1:
            cell.get_text().set_color(runs[i - first_run_row].colour)
            cell.get_text().set_fontweight("bold")
    ax.set_title("Touchdown" + (" against the criteria (green pass, red fail)" if judged
                                else " (the summary has no criteria)"), fontsize=10, loc="left")

