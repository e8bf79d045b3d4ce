"""The figure of tools/plot_run.py: each run's colour and line width, the layout of the panels,
the title (scenario, outcome and conditions of each run), and the panels drawn in their slots."""
from plot_run_approach import draw_approach
from plot_run_read import read_ils_geometry
from plot_run_touchdown import draw_runway, draw_table, runway_scale_title
from plot_run_whole import draw_whole_run
from plot_run_zoom import draw_zoom


def draw(runs, a, np, plt):
    """The whole figure for `runs` (each with its label) and the options `a` (last_nmi, last_s)."""
    cmap = plt.get_cmap("tab10" if len(runs) <= 10 else "tab20")
    for k, r in enumerate(runs):
        r.colour = cmap(k % cmap.N)
        # Earlier runs drawn wider, so that identical stretches of two runs both show.
        r.widen = 1.0 + 0.8 * (len(runs) - 1 - k) / (len(runs) - 1) if 1 < len(runs) <= 4 else 1.0
    ils = read_ils_geometry()

    fig = plt.figure(figsize=(16, 22), layout="constrained")
    # Nested grids, one per block: constrained layout cannot place spans that do not line up.
    blocks = fig.add_gridspec(4, 1, height_ratios=[1.95, 1.1, 1.8, 1.7])
    g_app, g_rwy = blocks[0].subgridspec(2, 2), blocks[1].subgridspec(1, 2, width_ratios=[2, 1])
    g_zoom, g_full = blocks[2].subgridspec(2, 4), blocks[3].subgridspec(2, 3)
    ax_prof, ax_track, ax_ils, ax_wind = (fig.add_subplot(g_app[i, j]) for i in range(2) for j in range(2))
    ax_rwy, ax_tab = fig.add_subplot(g_rwy[0, 0]), fig.add_subplot(g_rwy[0, 1])
    zoom = [fig.add_subplot(g_zoom[i, j]) for i in range(2) for j in range(4)]
    full = [fig.add_subplot(g_full[i, j]) for i in range(2) for j in range(3)]

    # Title: scenario, outcome and conditions of each run.
    lines = []
    for r in runs[:4]:
        head = r.label + (f" ({r.scenario()})" if r.scenario() and r.scenario() != r.label else "")
        lines.append(" — ".join(x for x in (head, r.outcome(), r.conditions()) if x))
    if len(runs) > 4:
        lines.append(f"... and {len(runs) - 4} more runs (see the touchdown table)")
    fig.suptitle("b720 run" + ("s" if len(runs) > 1 else "") + ":  " + "\n".join(lines), fontsize=12,
                 fontweight="bold" if len(runs) == 1 else "normal")

    draw_approach((ax_prof, ax_track, ax_ils, ax_wind), runs, a.last_nmi, ils, np)
    extent = draw_runway(ax_rwy, runs, ils, np)
    draw_table(ax_tab, runs)
    draw_zoom(zoom, runs, a.last_s, np)
    draw_whole_run(full, runs, np)

    # The lateral exaggeration, now that the layout fixes the panel's size.
    fig.canvas.draw()
    runway_scale_title(ax_rwy, extent)
    return fig
