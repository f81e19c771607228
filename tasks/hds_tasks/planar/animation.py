"""A recorded planar trial drawn as an animated GIF (``hds render FILE --trace NPZ -o
trial.gif``): the fixed parts where that trial's cell had them, the moving parts at the
recorded pose and compression, the load on each fixed part as an arrow at its contact, and a
caption with the time, the discrete state γ and the desired event τ_d."""

from __future__ import annotations

import io
import os
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from shapely.geometry import Polygon as Shape
from shapely.ops import nearest_points

from hds.sim.render import write_gif
from hds.spec.scene import SceneSpec
from hds_tasks.planar.cell import PlanarCell
from hds_tasks.planar.render import COMPLIANT_COLOUR, FIXED_COLOUR, GOAL_COLOUR, MOVING_COLOUR
from hds_tasks.planar.trial_record import PlanarTrace

ARROW_MIN_N = 0.5
"""Loads below this are not drawn."""


def animate_trial(
    scene: SceneSpec,
    trace: PlanarTrace,
    path: str | os.PathLike[str],
    fps: float = 10.0,
    width_px: int = 640,
) -> Path:
    """Write the GIF atomically: one frame per ``1/fps`` s of simulated time (real time)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon as Patch

    placement = trace.metadata.get("placement_m") or {}
    cell = PlanarCell(scene, placement)
    samples = trace.samples
    times = np.array([s.time_s for s in samples])
    frames_at = np.searchsorted(times, np.arange(times[0], times[-1], 1 / fps))
    frames_at = np.unique(np.append(frames_at, len(samples) - 1))
    outline = np.vstack(
        [p.world_vertices() for p in cell.fixed]
        + [
            p.world_vertices()
            for i in frames_at
            for p in cell.moving_parts(samples[i].pose, samples[i].compression_m)
        ]
    )
    low, high = outline.min(axis=0), outline.max(axis=0)
    size = float(np.max(high - low))
    peak = max((max(s.support_forces_n.values(), default=0.0) for s in samples), default=0.0) or 1.0
    outcome = trace.metadata.get("outcome") or {}
    result = "success" if outcome.get("success") else f"failed: {outcome.get('reason', '?')}"
    frames: list[NDArray[np.uint8]] = []
    figure, axes = plt.subplots(figsize=(width_px / 100, width_px * 0.75 / 100), dpi=100)
    figure.subplots_adjust(left=0.16, right=0.97, bottom=0.14, top=0.86)
    for index in frames_at:
        sample = samples[index]
        axes.clear()
        for part in cell.fixed:
            axes.add_patch(Patch(part.world_vertices(), closed=True, fc=FIXED_COLOUR, ec="black"))
        moving = cell.moving_parts(sample.pose, sample.compression_m)
        for part, colour in zip(moving, [MOVING_COLOUR, COMPLIANT_COLOUR], strict=False):
            axes.add_patch(Patch(part.world_vertices(), closed=True, fc=colour, ec="#0b2f66"))
        body = Shape(np.vstack([p.world_vertices() for p in moving])).convex_hull
        for part in cell.fixed:
            fx, fy = sample.forces_n.get(part.name, (0.0, 0.0))
            load = float(np.hypot(fx, fy))
            if load < ARROW_MIN_N:
                continue
            at, _ = nearest_points(Shape(part.world_vertices()), body)
            scale = 0.25 * size / peak
            axes.annotate(
                "",
                xy=(at.x + fx * scale, at.y + fy * scale),
                xytext=(at.x, at.y),
                arrowprops={"arrowstyle": "->", "color": "#c0392b", "lw": 2},
            )
            axes.text(at.x, at.y, f"{load:.0f} N", color="#c0392b", fontsize=7)
        desired = trace.desired[index].replace("->", " → ") or "none"
        axes.set_title(
            f"t = {sample.time_s:5.2f} s   state {trace.states[index]}   next event {desired}\n"
            f"formation {trace.formations[index] or 'as at the start'}",
            fontsize=9,
        )
        axes.text(
            0.01,
            0.01,
            result,
            transform=axes.transAxes,
            fontsize=8,
            color=GOAL_COLOUR if outcome.get("success") else "#c0392b",
        )
        axes.set_xlim(low[0] - 0.1 * size, high[0] + 0.1 * size)
        axes.set_ylim(low[1] - 0.1 * size, high[1] + 0.1 * size)
        axes.set_aspect("equal")
        axes.set_xlabel("x (m)")
        axes.set_ylabel("y (m)")
        buffer = io.BytesIO()
        figure.savefig(buffer, format="rgba", dpi=100)
        width, height = figure.canvas.get_width_height()
        rgba = np.frombuffer(buffer.getvalue(), dtype=np.uint8).reshape(height, width, 4)
        frames.append(rgba[..., :3].copy())
    plt.close(figure)
    return write_gif(frames, path, fps=fps)
