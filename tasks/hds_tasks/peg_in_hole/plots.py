"""The paper's Figures 5–7 as one PNG: generated trajectories and holes, success map, success
rate against distance."""

from __future__ import annotations

import io
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from hds.io import write_atomic


def plot(result: Mapping[str, Any], path: Path) -> None:
    """Draw the three panels for a ``peg-generalization`` result."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    origin = result["settings"]["original_hole_xy_m"]
    figure, (paths, holes, rate) = plt.subplots(1, 3, figsize=(15, 4.8))
    for trajectory in result["trajectories_tip_xy_m"]:
        xs = [(p[0] - origin[0]) * 1000 for p in trajectory]
        ys = [(p[1] - origin[1]) * 1000 for p in trajectory]
        paths.plot(xs, ys, "r--", lw=0.7)
    for axes in (paths, holes):
        for hole in [result["original"], *result["holes"]]:
            angle = math.radians(hole["angle_deg"])
            x, y = hole["radius_mm"] * math.cos(angle), hole["radius_mm"] * math.sin(angle)
            colour = "k" if axes is paths else ("tab:green" if hole["success"] else "tab:red")
            axes.add_patch(plt.Circle((x, y), 6.0, fill=axes is holes, color=colour, alpha=0.8))
        axes.set_aspect("equal")
        axes.set_xlim(-140, 140)
        axes.set_ylim(-140, 140)
        axes.set_xlabel("x from the original hole (mm)")
        axes.set_ylabel("y (mm)")
    paths.set_title("Generated trajectories (tip, top view) and holes")
    holes.set_title("Success (green) and failure (red)")
    radii = sorted(int(r) for r in result["success_rate"])
    rate.plot(radii, [100 * result["success_rate"][str(r)] for r in radii], "o-")
    rate.set_ylim(-5, 105)
    rate.set_xticks(radii)
    rate.set_xlabel("distance from the original hole (mm)")
    rate.set_ylabel("success rate (%)")
    rate.set_title(f"Success vs distance ({result['variant']}, noise {result['hole_noise_mm']} mm)")
    rate.grid(alpha=0.3)
    figure.suptitle(f"peg-generalization, seed {result['seed']}")
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110)
    plt.close(figure)
    write_atomic(path, buffer.getvalue())


def report(result: Mapping[str, Any]) -> str:
    """Success per radius and the failures, as text."""
    lines = [
        f"peg-generalization · variant {result['variant']} · dec {result['dec']} · "
        f"hole noise {result['hole_noise_mm']} mm · seed {result['seed']}",
        f"original hole: {'inserted' if result['original']['success'] else 'failed'}",
    ]
    for radius, rate in result["success_rate"].items():
        rows = [h for h in result["holes"] if int(h["radius_mm"]) == int(radius)]
        failures = [
            f"{int(h['angle_deg'])}°: {h['failure']} ({h['peak_force_n']:.0f} N)"
            for h in rows
            if not h["success"]
        ]
        lines.append(f"{radius:>4} mm: {100 * rate:5.1f} %  " + "; ".join(failures))
    return "\n".join(lines)
