"""What the plotters share (tools/plot_run.py and its plot_run_*.py parts, tools/plot_campaign.py,
tools/plot_weather.py): the defaults read from tables/, every input error collected and printed
together before exiting, a JSON summary read with located errors, the axes' finish, and the PNG
written beside its target and renamed (a failed plot leaves an earlier one whole)."""
import json
import math
import os
import sys
import tempfile
from pathlib import Path

TABLES = Path(__file__).resolve().parent.parent / "tables"


def table_constants(relpath):
    """{id: value} of the constants of tables/<relpath>: the plots draw the model's data from the one
    source (tests/tables/test_one_source.py), not from numbers typed again here."""
    import yaml  # Debian python3-yaml; only the tools that draw table data need it
    entries = yaml.safe_load((TABLES / relpath).read_text(encoding="utf-8"))["entries"]
    return {e["id"]: float(e["value"]) for e in entries if e.get("kind") == "constant"}


def default_runway_ft():
    """(length, width) of a scenario's runway when it does not say (tables/common/scenario_limits.yaml)."""
    sc = table_constants("common/scenario_limits.yaml")
    return sc["scenario_runway_length_default"], sc["scenario_runway_width_default"]


def default_touchdown_box_ft():
    """(along min, max, lateral min, max) of the touchdown box (tables/ground/landing.yaml, issue 11)."""
    td = table_constants("ground/landing.yaml")
    return (td["touchdown_distance_min"], td["touchdown_distance_max"], -td["touchdown_lateral_max"], td["touchdown_lateral_max"])


class Errors:
    """Every error across all inputs, printed together before exiting `exit_code` (house style, section 4)."""

    def __init__(self, exit_code):
        self.lines = []
        self.exit_code = exit_code

    def add(self, where, message):
        self.lines.append(f"{where}: error: {message}")

    def note(self, where, message):
        self.lines.append(f"{where}: note: {message}")

    def exit_if_any(self):
        if self.lines:
            print("\n".join(self.lines), file=sys.stderr)
            sys.exit(self.exit_code)


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def read_json_object(path, errors, what, hint):
    """The JSON object in `path`, or None with a located error (`what`: "the summary", ...; `hint`:
    what the file should be, said when it is JSON but not an object)."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as e:
        errors.add(path, f"cannot read {what}: {e.strerror}")
        return None
    except UnicodeDecodeError as e:
        errors.add(path, f"summary is not UTF-8: {e}")
        return None
    try:
        s = json.loads(text)
    except json.JSONDecodeError as e:
        errors.add(f"{path}:{e.lineno}:{e.colno}", f"summary is not valid JSON: {e.msg}")
        return None
    if not isinstance(s, dict):
        errors.add(path, f"summary is not a JSON object (is this {hint}?)")
        return None
    return s


def finish(ax, title, xlabel=None, ylabel=None):
    ax.set_title(title, fontsize=10, loc="left")
    if xlabel:
        ax.set_xlabel(xlabel, fontsize=9)
    if ylabel:
        ax.set_ylabel(ylabel, fontsize=9)
    ax.tick_params(labelsize=8)
    ax.grid(True, alpha=0.35)


def pyplot(tool, exit_code):
    """numpy and matplotlib's pyplot on the Agg backend, or a clear error naming the package."""
    try:
        import numpy as np
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"{tool}: error: needs matplotlib: apt-get install python3-matplotlib", file=sys.stderr)
        sys.exit(exit_code)
    return np, plt


def save(fig, output, dpi, exit_code, fmt=None):
    """Write beside the target and rename, so that a failed plot leaves any earlier one whole."""
    target = Path(os.path.realpath(output))

    def fail(e):
        print(f"{output}: error: cannot write the plot: {getattr(e, 'strerror', None) or e}", file=sys.stderr)
        sys.exit(exit_code)

    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
    except OSError as e:
        fail(e)
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, dpi=dpi, format=fmt or target.suffix[1:].lower() or "png")
        if target.exists():
            mode = target.stat().st_mode & 0o7777
        else:
            umask = os.umask(0)
            os.umask(umask)
            mode = 0o666 & ~umask
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException as e:
        os.unlink(tmp)
        if isinstance(e, (OSError, ValueError)):
            fail(e)
        raise
