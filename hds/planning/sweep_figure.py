"""Paper 1's Figure 6 for any task file: per swept weight, one bar of the weight axis coloured
by the path ξ chooses there (:mod:`hds.planning.sweep`), each path lettered and listed."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

from hds.figures import DPI, column_width_in, write_figure
from hds.planning.sweep import Path as StatePath
from hds.planning.sweep import WeightSweep

ROW_IN = 0.42
"""Height of one swept weight's bar."""
LEGEND_LINE_IN = 0.17
"""Height of one line of the list of paths."""


def path_text(path: StatePath) -> str:
    """A path as a line of state ids (``no path`` for an empty one)."""
    return " → ".join(map(str, path)) if path else "no path"


def draw_sweeps(
    sweeps: Sequence[WeightSweep], letters: dict[StatePath, str], out: Path, title: str
) -> Path:
    """Write the bands of ``sweeps`` to ``out`` (PNG, SVG or PDF), atomically; ``letters``
    names each path (:func:`~hds.planning.sweep.path_letters`). A black mark on each bar is
    the weight the term has when it is not swept."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter

    colours = plt.get_cmap("tab10")
    legend_in = LEGEND_LINE_IN * (len(letters) + 1)
    height = 0.9 + ROW_IN * len(sweeps) + legend_in
    figure = plt.figure(figsize=(column_width_in(DPI), height))
    axes = figure.add_axes((0.16, (legend_in + 0.45) / height, 0.8, ROW_IN * len(sweeps) / height))
    logarithmic = all(sweep.bands[0].low > 0 for sweep in sweeps)
    for row, sweep in enumerate(sweeps):
        for band in sweep.bands:
            index = list(letters).index(band.path)
            axes.barh(
                row,
                band.high - band.low,
                left=band.low,
                height=0.7,
                color=colours(index % 10),
                edgecolor="white",
            )
            centre = math.sqrt(band.low * band.high) if logarithmic else (band.low + band.high) / 2
            axes.text(centre, row, letters[band.path], ha="center", va="center", fontsize=8)
        given = sweep.weights[sweep.term]
        axes.plot([given, given], [row - 0.4, row + 0.4], color="black", linewidth=1.2)
    if logarithmic:
        axes.set_xscale("log")
        axes.xaxis.set_major_formatter(FuncFormatter(lambda value, _: f"{value:g}"))
    low = min(sweep.bands[0].low for sweep in sweeps)
    high = max(sweep.bands[-1].high for sweep in sweeps)
    axes.set_xlim(low, high)
    axes.set_yticks(range(len(sweeps)), [sweep.term for sweep in sweeps], fontsize=8)
    axes.invert_yaxis()
    axes.tick_params(axis="x", labelsize=7)
    axes.set_xlabel(
        "weight of the swept term (the others as given; black: the term's own weight)",
        fontsize=8,
    )
    axes.set_title(title, fontsize=9)
    for k, (path, letter) in enumerate(letters.items()):
        y = (legend_in - LEGEND_LINE_IN * (k + 1)) / height
        figure.text(0.02, y, f"{letter}: {path_text(path)}", fontsize=7, color=colours(k % 10))
    return write_figure(figure, out, DPI)
