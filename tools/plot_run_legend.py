"""What the panels of tools/plot_run.py share: the legend that tells the quantities apart."""


def quantity_legend(ax, entries, **kw):
    """A legend of line styles in black: which quantity is which, whatever the run's colour."""
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color="k", ls=e[1], lw=e[2], marker=e[3] if len(e) > 3 else None,
                      mfc="w" if len(e) > 3 else None, label=e[0]) for e in entries]
    kw.setdefault("fontsize", 8)
    kw.setdefault("loc", "best")
    ax.legend(handles=handles, **kw)
