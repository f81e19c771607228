"""Redraw the docs' figures that are drawn from a committed result file.

    python docs/figures.py

Every ``.json`` result under ``docs/pages/images/`` whose experiment draws a picture is drawn
again next to it (the same name, ``.png``), with the plotting code of today: the spindle's
``spindle-table`` results, the peg's ``peg-generalization`` and refinement results, and the
rounds of ``hds refine``. No trial is run. The pictures drawn from a command instead (automata,
cells, trial animations) come from ``docs/gallery.py`` and the commands the pages show.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

IMAGES = Path(__file__).resolve().parent / "pages" / "images"

Plot = Callable[[Mapping[str, Any], Path], object]


def plotter(result: Mapping[str, Any]) -> Plot | None:
    """The function that draws ``result``, by the experiment it records; None for a result
    that is drawn as part of another (the peg's per-seed fits)."""
    from hds_tasks.peg_in_hole.plots import plot, plot_refinement
    from hds_tasks.spindle.plots import plot as plot_table

    from hds.refine_rounds import plot_rounds

    if "rows" in result and "settings" in result and "cells" in result["settings"]:
        return plot_table
    if "trajectories_tip_xy_m" in result:
        return plot
    if "evaluate_seed" in result:
        return plot_refinement
    if "rounds" in result and "disposition" in result:
        return plot_rounds
    return None


def main() -> None:
    drawn = 0
    for path in sorted(IMAGES.rglob("*.json")):
        result = json.loads(path.read_text())
        draw = plotter(result)
        if draw is None or not path.with_suffix(".png").exists():
            continue
        draw(result, path.with_suffix(".png"))
        drawn += 1
        print(f"drew {path.with_suffix('.png').relative_to(IMAGES.parent)}")
    print(f"{drawn} figures redrawn")


if __name__ == "__main__":
    main()
