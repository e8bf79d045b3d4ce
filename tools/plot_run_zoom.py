"""The zoom panels of tools/plot_run.py: the last --last-s seconds before touchdown (x: time from
touchdown; a run without one is aligned on its last row): main-gear height, sink rate, pitch and
bank, lateral offset, heading and track, crab and sideslip, wind components, airspeed and ground
speed."""
import math

from plot_common import finish, finite
from plot_run_legend import quantity_legend


def draw_zoom(zoom, runs, last_s, np):
    """Draws into the eight axes `zoom`; the touchdown box and runway width are runs[0]'s."""
    after_s = max(2.0, min(10.0, max(float(r.t[-1]) - r.td_t for r in runs)))
    zoom_specs = [
        ("Main-gear height", "ft", [("h_gear_ft", "-")]),
        ("Sink rate", "ft/s", [("sink", "-")]),
        ("Pitch and bank", "deg", [("theta_deg", "-"), ("phi_deg", "--")]),
        ("Lateral offset", "right of centreline [ft]", [("cross_runway_ft", "-")]),
        ("Heading and track, from runway heading", "deg", [("psi_rel", "-"), ("track_rel", "--")]),
        ("Crab and sideslip", "deg", [("crab", "-"), ("beta_deg", "--")]),
        ("Wind at the aircraft, runway axes", "kt", [("head", "-"), ("cross", "--")]),
        ("Speeds", "kt", [("ve_kt", "-"), ("gs", "--")]),
    ]
    series = {"sink": lambda r: r.sink_fps, "psi_rel": lambda r: r.psi_rel_deg, "track_rel": lambda r: r.track_rel_deg,
              "crab": lambda r: r.crab_deg, "head": lambda r: r.head_kt, "cross": lambda r: r.cross_kt,
              "gs": lambda r: r.gs_kt}
    for ax, (title, unit, keys) in zip(zoom, zoom_specs):
        lo, hi = math.inf, -math.inf
        for r in runs:
            tt = r.t - r.td_t
            m = (tt >= -last_s - 1.0) & (tt <= after_s + 1.0)
            for key, ls in keys:
                y = series[key](r) if key in series else r.c[key]
                ax.plot(tt[m], y[m], color=r.colour, ls=ls, lw=1.3 * r.widen)
                if key in ("head", "cross") and r.has_turbulence:
                    yt = r.head_tot_kt if key == "head" else r.cross_tot_kt
                    ax.plot(tt[m], yt[m], color=r.colour, ls=ls, lw=0.5 * r.widen, alpha=0.45)
                w = y[m & (tt >= -last_s) & (tt <= after_s)]
                w = w[np.isfinite(w)]
                if len(w):
                    lo, hi = min(lo, float(w.min())), max(hi, float(w.max()))
        ax.axvline(0.0, color="k", lw=0.8, alpha=0.6)
        ax.set_xlim(-last_s, after_s)
        if math.isfinite(lo):
            pad = max(0.08 * (hi - lo), 0.5)
            ax.set_ylim(lo - pad, hi + pad)
        finish(ax, title, "t from touchdown [s]", unit)
    z_gear, z_sink, z_att, z_lat, z_hdg, z_crab, z_wind, z_spd = zoom
    # Flare and go-around engagement on the gear height.
    for r in runs:
        for mode, mk in ((3, "v"), (4, "^")):
            t_on = r.first_time(r.c["ap_pitch_mode"] == mode, np)
            if t_on is not None:
                z_gear.plot([t_on - r.td_t], [np.interp(t_on, r.t, r.c["h_gear_ft"])], mk, color=r.colour, mec="k", ms=8)
    quantity_legend(z_gear, [("flare engaged", "", 1.0, "v"), ("go-around engaged", "", 1.0, "^")], loc="upper right")
    sink_max = [r.criteria.get("sink_rate_fps", {}).get("max") for r in runs]
    sink_max = sorted({float(v) for v in sink_max if finite(v)})
    for v in sink_max:
        z_sink.axhline(v, color="#c62828", lw=1.0, ls="-.")
        z_sink.annotate(f"touchdown limit {v:g} ft/s", (-last_s, v), xytext=(4, 3), textcoords="offset points",
                        fontsize=7, color="#c62828")
    quantity_legend(z_att, [("pitch", "-", 1.3), ("bank", "--", 1.3)])
    a0, a1, l0, l1 = runs[0].box()
    width = runs[0].runway["width_ft"]
    lo, hi = z_lat.get_ylim()
    z_lat.set_ylim(min(lo, 1.25 * l0), max(hi, 1.25 * l1))   # the box's sides always in view
    for v in (l0, l1):
        z_lat.axhline(v, color="#1b5e20", lw=1.0, ls="-.")
    for v in (-width / 2, width / 2):
        z_lat.axhline(v, color="k", lw=0.9, ls=":")
    quantity_legend(z_lat, [("touchdown box", "-.", 1.0), ("runway edge", ":", 0.9)])
    z_lat.get_legend().get_lines()[0].set_color("#1b5e20")
    if max(abs(v) for v in z_lat.get_ylim()) > 2.0 * width:
        # A run far off would flatten the others: linear across the runway, logarithmic beyond.
        from matplotlib.ticker import FuncFormatter
        z_lat.set_yscale("symlog", linthresh=width / 2, linscale=1.5)
        top = max(abs(v) for v in z_lat.get_ylim())
        ticks = sorted({0.0, l0, l1, -width / 2, width / 2} |
                       {sg * 10.0 ** k for k in range(2, 7) for sg in (-1, 1) if width < 10.0 ** k <= top})
        z_lat.set_yticks(ticks)
        z_lat.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        z_lat.set_title(f"Lateral offset (logarithmic beyond ±{width / 2:g} ft)", fontsize=10, loc="left")
    quantity_legend(z_hdg, [("heading", "-", 1.3), ("ground track", "--", 1.3)])
    quantity_legend(z_crab, [("crab (heading - track, + nose right)", "-", 1.3), ("sideslip beta", "--", 1.3)])
    went = [("headwind", "-", 1.3), ("crosswind, + from the left", "--", 1.3)]
    if any(r.has_turbulence for r in runs):
        went.append(("thin: with turbulence", "-", 0.5))
    quantity_legend(z_wind, went)
    quantity_legend(z_spd, [("equivalent airspeed", "-", 1.3), ("ground speed", "--", 1.3)])
