"""The approach panels of tools/plot_run.py, on the distance past the threshold (the last
--last-nmi only): vertical profile against the glide slope, ground track against the localizer,
ILS deviations in dots, and the wind at the aircraft in runway axes."""
import math

from plot_common import finish
from plot_run_derived import FT_PER_NMI
from plot_run_legend import quantity_legend


def draw_approach(axes, runs, last_nmi, ils, np):
    """Draws into `axes` (profile, track, ILS, wind); `ils` is (glide-slope deg, antenna ft) or None."""
    ax_prof, ax_track, ax_ils, ax_wind = axes

    def sel(r):
        x = r.c["along_runway_ft"] / FT_PER_NMI
        m = np.isfinite(x) if last_nmi is None else (x >= -last_nmi)
        return x, m

    for r in runs:
        x, m = sel(r)
        ax_prof.plot(x[m], r.c["h_ft"][m], color=r.colour, lw=1.3 * r.widen, label=r.label)
        ax_track.plot(x[m], r.c["cross_runway_ft"][m], color=r.colour, lw=1.3 * r.widen)
        ax_ils.plot(x[m], r.c["loc_dots"][m], color=r.colour, lw=1.2 * r.widen, ls="-")
        ax_ils.plot(x[m], r.c["gs_dots"][m], color=r.colour, lw=1.2 * r.widen, ls="--")
        ax_wind.plot(x[m], r.head_kt[m], color=r.colour, lw=1.4 * r.widen, ls="-")
        ax_wind.plot(x[m], r.cross_kt[m], color=r.colour, lw=1.4 * r.widen, ls="--")
        if r.has_turbulence:
            ax_wind.plot(x[m], r.head_tot_kt[m], color=r.colour, lw=0.5 * r.widen, ls="-", alpha=0.45)
            ax_wind.plot(x[m], r.cross_tot_kt[m], color=r.colour, lw=0.5 * r.widen, ls="--", alpha=0.45)
        if np.any(np.abs(r.up_tot_kt[m]) > 1e-6):
            ax_wind.plot(x[m], r.up_tot_kt[m], color=r.colour, lw=0.8 * r.widen, ls=":")
        for ax, y in ((ax_prof, r.c["h_ft"][r.td_i]), (ax_track, r.td_y)):
            ax.plot([r.td_x / FT_PER_NMI], [y], "X" if r.touched_down else "o", color=r.colour, mec="k", ms=8)
    shown = [x[m] for x, m in map(sel, runs) if m.any()]
    xlo = min(float(np.nanmin(x)) for x in shown) if shown else -1.0
    xhi = max(float(np.nanmax(x)) for x in shown) if shown else 1.0
    if not xhi > xlo:
        xlo, xhi = xlo - 0.5, xhi + 0.5
    if ils:
        gs_deg, antenna_ft = ils
        elev = runs[0].runway["elevation_ft"]
        xs = np.linspace(xlo, xhi, 400)
        ax_prof.plot(xs, elev + np.maximum(0.0, (antenna_ft - xs * FT_PER_NMI) * math.tan(math.radians(gs_deg))),
                     "k--", lw=0.9, label=f"{gs_deg:g} deg glide slope")
    ax_prof.legend(fontsize=8 if len(runs) <= 6 else 7, ncol=1 if len(runs) <= 6 else 2 if len(runs) <= 12 else 3,
                   loc="upper right", title="runs (X: touchdown, o: end of run)", title_fontsize=8)
    finish(ax_prof, "Vertical profile against the glide slope", "distance past threshold [nmi]", "altitude of the cg [ft]")
    ax_track.axhline(0.0, color="k", lw=0.9)
    finish(ax_track, "Ground track against the localizer (black: course)", "distance past threshold [nmi]",
           "right of centreline [ft]")
    ax_ils.set_ylim(-2.3, 2.3)
    quantity_legend(ax_ils, [("localizer", "-", 1.2), ("glide slope", "--", 1.2)], loc="lower left")
    finish(ax_ils, "ILS deviations", "distance past threshold [nmi]", "dots (+ fly left / + fly down)")
    went = [("headwind", "-", 1.4), ("crosswind, + from the left", "--", 1.4)]
    if any(r.has_turbulence for r in runs):
        went.append(("thin: with turbulence and gusts", "-", 0.5))
    if any(np.any(np.abs(r.up_tot_kt) > 1e-6) for r in runs):
        went.append(("vertical, + up", ":", 0.8))
    quantity_legend(ax_wind, went)
    finish(ax_wind, "Wind at the aircraft, runway axes", "distance past threshold [nmi]", "kt")
    for ax in (ax_prof, ax_track, ax_ils, ax_wind):
        ax.set_xlim(xlo, xhi + 0.02 * (xhi - xlo))
