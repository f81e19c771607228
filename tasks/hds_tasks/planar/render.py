"""Pictures of a declared planar cell seen from above, drawn with matplotlib from the scene's
geometry (the same polygons PyBullet collides): the scene with every feature labelled (fixed
parts grey with their vertices and edges named, the moving part and its compliant part at the
start pose, the start region and the goal pose dashed), a feature-frame segment placed in
several cells, where an approach in a cell aims the moving part, and how close trials came to
the parts on their way to the first contact."""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from hds.figures import DPI, column_width_in, write_png
from hds.planar import Part, Pose2
from hds.spec.scene import SceneSpec
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.feature_frame import FeatureSegment
from hds_tasks.planar.world import start_poses

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

FIXED_COLOUR = "#b8bcc4"
MOVING_COLOUR = "#4a7fc1"
COMPLIANT_COLOUR = "#e8913a"
GOAL_COLOUR = "#2ca02c"


def _draw_part(axes: Axes, part: Part, colour: str, text_colour: str, size_m: float) -> None:
    from matplotlib.patches import Polygon as Patch

    corners = part.world_vertices()
    axes.add_patch(Patch(corners, closed=True, facecolor=colour, edgecolor="black", lw=0.8))
    offset = 0.025 * size_m

    def label(
        at: np.ndarray, away: np.ndarray, text: str, size: float, style: str, weight: str
    ) -> None:
        x, y = at + away / max(float(np.linalg.norm(away)), 1e-12) * offset
        axes.text(
            x,
            y,
            text,
            ha="center",
            va="center",
            color=text_colour,
            fontsize=size,
            style=style,
            weight=weight,
        )

    centre = corners.mean(axis=0)
    for text, corner in zip(part.polygon.vertex_labels, corners, strict=True):
        label(corner, corner - centre, text, 8, "normal", "bold")
    for text, (i, j) in zip(part.polygon.edge_labels, part.polygon.edges, strict=True):
        along = corners[j] - corners[i]
        label(
            (corners[i] + corners[j]) / 2,
            np.array([along[1], -along[0]]),
            text,
            7,
            "italic",
            "normal",
        )


def _save_png(figure: Figure, path: str | os.PathLike[str], dpi: int) -> Path:
    """Write ``figure`` as a PNG atomically and close it."""
    return write_png(figure, path, dpi, tight=True)


def _label_plane(axes: Axes, title: str) -> None:
    """Equal scales, the axes named in metres, the title."""
    axes.set_aspect("equal")
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    axes.set_title(title)


def render_scene(scene: SceneSpec, path: str | os.PathLike[str], title: str = "") -> Path:
    """Write the picture (PNG) atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon as Patch
    from matplotlib.patches import Rectangle

    cell = PlanarCell(scene)
    start = start_poses(scene, np.random.default_rng(0), 1)[0]
    if scene.start.region is not None:
        region = scene.start.region
        start = Pose2(
            sum(region.x_m) / 2, sum(region.y_m) / 2, math.radians(sum(region.theta_deg) / 2)
        )
    points = np.vstack([p.world_vertices() for p in [*cell.fixed, *cell.moving_parts(start)]])
    size = float(np.ptp(points, axis=0).max())
    figure, axes = plt.subplots(figsize=(8, 6))
    for part in cell.fixed:
        _draw_part(axes, part, FIXED_COLOUR, "#333333", size)
    colours = [MOVING_COLOUR, COMPLIANT_COLOUR]
    for part, colour in zip(cell.moving_parts(start), colours, strict=False):
        _draw_part(axes, part, colour, "#0b2f66", size)
    if scene.start.region is not None:
        region = scene.start.region
        axes.add_patch(
            Rectangle(
                (region.x_m[0], region.y_m[0]),
                np.ptp(region.x_m),
                np.ptp(region.y_m),
                fill=False,
                ls=":",
                ec=MOVING_COLOUR,
                label="start region",
            )
        )
    if scene.goal.pose is not None:
        goal = Pose2(*scene.goal.pose.as_tuple())
        for part in cell.moving_parts(goal):
            axes.add_patch(
                Patch(
                    part.world_vertices(), closed=True, fill=False, ls="--", ec=GOAL_COLOUR, lw=1.5
                )
            )
        axes.plot([], [], ls="--", color=GOAL_COLOUR, label="goal pose")
    else:
        pairs = ", ".join("–".join(pair) for pair in scene.goal.pairs())
        axes.plot([], [], ls="", label=f"goal formation: {pairs}")
    axes.plot([], [], ls="", marker="s", color=MOVING_COLOUR, label="moving part at the start")
    _label_plane(axes, title or "scene")
    axes.autoscale_view()
    axes.margins(0.08)
    axes.legend(loc="best", fontsize=8)
    return _save_png(figure, path, 120)


def render_segment(
    scene: SceneSpec,
    segment: FeatureSegment,
    cells: dict[str, PlanarCell],
    path: str | os.PathLike[str],
    samples: int = 6,
) -> Path:
    """A feature-frame segment placed in several cells (one panel each, ``cells`` by title):
    the fixed parts where each cell has them, and the moving part at ``samples`` moments of
    the segment placed with its frame there (light to dark; the event's pose outlined). The
    motion moves with the part it is stored relative to."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon as Patch

    figure, panels = plt.subplots(
        1, len(cells), figsize=(6 * len(cells), 5), sharex=True, sharey=True, squeeze=False
    )
    moments = np.linspace(0, len(segment.time_s) - 1, samples).round().astype(int)
    for axes, (title, cell) in zip(panels[0], cells.items(), strict=True):
        frame = segment.frame.pose(cell)
        for part in cell.fixed:
            highlight = part.name == segment.frame.position
            axes.add_patch(
                Patch(
                    part.world_vertices(),
                    closed=True,
                    facecolor="#8c96a8" if highlight else FIXED_COLOUR,
                    edgecolor="black",
                    lw=0.8,
                )
            )
        for shade, index in enumerate(moments):
            pose = frame.compose(Pose2(*segment.pose[index]))
            compression = float(segment.channels[index][0])
            alpha = 0.2 + 0.7 * shade / max(len(moments) - 1, 1)
            for part, colour in zip(
                cell.moving_parts(pose, compression),
                [MOVING_COLOUR, COMPLIANT_COLOUR],
                strict=False,
            ):
                axes.add_patch(
                    Patch(part.world_vertices(), closed=True, facecolor=colour, alpha=alpha, lw=0)
                )
        event = frame.compose(Pose2(*segment.pose[segment.event_index]))
        for part in cell.moving_parts(event, float(segment.channels[segment.event_index][0])):
            axes.add_patch(
                Patch(part.world_vertices(), closed=True, fill=False, ec=GOAL_COLOUR, lw=1.5)
            )
        offsets = ", ".join(
            f"{name} ({1e3 * dx:+.1f}, {1e3 * dy:+.1f}) mm"
            for name, (dx, dy, *_) in cell.offsets_m().items()
        )
        axes.set_title(f"{title}\n{offsets}", fontsize=9)
        axes.set_aspect("equal")
        axes.autoscale_view()
        axes.set_xlabel("x (m)")
    panels[0][0].set_ylabel("y (m)")
    figure.suptitle(
        f"{segment.demonstration}: {segment.source} → {segment.target} in the frame of "
        f"'{segment.frame.position}' (event pose outlined)"
    )
    figure.tight_layout()
    return _save_png(figure, path, DPI)


APPROACH_STYLES = (("#d62728", "--"), (GOAL_COLOUR, "-"), ("#9467bd", ":"))


def render_approach(
    cell: PlanarCell,
    pose: Pose2,
    aims: dict[str, Pose2],
    path: str | os.PathLike[str],
    title: str = "",
) -> Path:
    """The cell's fixed parts, the moving part at ``pose`` (filled) and, outlined, where each of
    ``aims`` (by label) would put it: the seat an approach steers to, and what it would be
    without a refinement of it. Written atomically as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon as Patch

    moving = cell.moving_parts(pose)
    points = np.vstack([part.world_vertices() for part in moving])
    size = float(np.ptp(points, axis=0).max())
    figure, axes = plt.subplots(figsize=(7, 5))
    for part in cell.fixed:
        _draw_part(axes, part, FIXED_COLOUR, "#333333", size)
    for part in moving:
        _draw_part(axes, part, MOVING_COLOUR, "#0b2f66", size)
    for (label, aim), (colour, style) in zip(aims.items(), APPROACH_STYLES, strict=False):
        for part in cell.moving_parts(aim):
            axes.add_patch(
                Patch(part.world_vertices(), closed=True, fill=False, ec=colour, ls=style, lw=1.5)
            )
        axes.plot([], [], color=colour, ls=style, label=label)
    low, high = points.min(axis=0) - 0.3 * size, points.max(axis=0) + 0.3 * size
    for aim in aims.values():
        for part in cell.moving_parts(aim):
            low = np.minimum(low, part.world_vertices().min(axis=0) - 0.1 * size)
            high = np.maximum(high, part.world_vertices().max(axis=0) + 0.1 * size)
    axes.set_xlim(low[0], high[0])
    axes.set_ylim(low[1], high[1])
    for text in axes.texts:  # the labels of features outside the view
        text.set_clip_on(True)
    _label_plane(axes, title or "approach")
    axes.legend(loc="upper right", fontsize=8)
    return _save_png(figure, path, DPI)


def render_clearance(
    cell: PlanarCell,
    runs: Mapping[str, Sequence[PlanarSample]],
    clearance_m: float,
    path: str | os.PathLike[str],
    title: str = "",
) -> Path:
    """How far the moving part was from the nearest fixed part of ``cell`` over time, for each
    of ``runs`` (by label: the observations of a trial, until its first contact), against the
    ``clearance_m`` within which the feature DEC keeps the demonstrated pace. Written
    atomically as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(7, 3.6))
    for label, samples in runs.items():
        poses = np.array([sample.pose_vector() for sample in samples])
        compressions = np.array([sample.compression_m for sample in samples])
        distances = cell.clearances_m(poses, compressions)
        touched = np.flatnonzero(distances <= 0.0)
        end = int(touched[0]) + 1 if len(touched) else len(samples)
        times = [sample.time_s for sample in samples[:end]]
        reached = f"{label}: first contact at {times[-1]:.2f} s"
        axes.plot(times, 1e3 * distances[:end], label=reached)
    axes.axhline(1e3 * clearance_m, color="#888888", ls="--", lw=1, label="free_clearance_m")
    axes.set_yscale("symlog", linthresh=1.0)
    axes.set_ylim(bottom=0.0)
    axes.set_xlabel("time (s)")
    axes.set_ylabel("clearance to the parts (mm)")
    axes.set_title(title or "free motion to the first contact")
    axes.legend(loc="upper right", fontsize=8)
    return _save_png(figure, path, DPI)


SPLIT_COLOURS = {"kept": "#2ca02c", "made": "#e8913a", "broken": "#d62728"}
SPLIT_TEXT = {
    "kept": "kept: force-held along its normal",
    "made": "made: approached, guarded, pressed",
    "broken": "broken: left along its normal",
}


def render_split(
    cell: PlanarCell,
    sample: PlanarSample,
    split: Mapping[str, Sequence[frozenset[str]]],
    tangent: np.ndarray,
    path: str | os.PathLike[str],
    title: str = "",
) -> Path:
    """What the contact-driven DEC controls at ``sample`` for an event whose contacts split as
    ``split`` (``kept``, ``made``, ``broken``: lists of pairs): each contact drawn at its
    point with an arrow — kept ones along the normal the force is held on, made ones along the
    way the part closes them, broken ones along the way it leaves them — and ``tangent`` (the
    direction in the plane the course is tracked along, position-controlled) at the part's
    centre. Written atomically as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    moving = cell.moving_parts(sample.pose, sample.compression_m)
    points = np.vstack([part.world_vertices() for part in moving])
    size = float(np.ptp(points, axis=0).max())
    figure, axes = plt.subplots(figsize=(column_width_in(DPI), 3.4))
    for part in cell.fixed:
        _draw_part(axes, part, FIXED_COLOUR, "#333333", size)
    for part in moving:
        _draw_part(axes, part, "#c9d9ef", "#0b2f66", size)
    arrow = 0.15 * size
    tips = [points]
    for kind, pairs in split.items():
        ordered = sorted(pairs, key=sorted)
        if not ordered:
            continue
        where = cell.pair_points(sample, ordered)
        directions = (
            [d for _, d, _ in cell.gaps(sample, ordered)]
            if kind == "made"
            else cell.press_directions(sample, ordered)
        )
        for pair, point, direction in zip(ordered, where, directions, strict=True):
            heading = -direction if kind == "broken" else direction
            colour = SPLIT_COLOURS[kind]
            tip = point + heading * arrow
            label = point + heading * arrow * 1.15
            axes.annotate(
                "",
                xy=(float(tip[0]), float(tip[1])),
                xytext=(float(point[0]), float(point[1])),
                arrowprops={"arrowstyle": "-|>", "color": colour, "lw": 2},
            )
            tips.append(np.array([point + heading * arrow * 1.3]))
            axes.plot(*point, "o", color=colour, ms=7)
            axes.text(
                float(label[0]),
                float(label[1]),
                "-".join(sorted(pair)),
                color=colour,
                fontsize=10,
                weight="bold",
                ha="center",
                va="center",
            )
        axes.plot([], [], color=SPLIT_COLOURS[kind], lw=2, label=SPLIT_TEXT[kind])
    centre = points.mean(axis=0)
    unit = tangent / max(float(np.linalg.norm(tangent)), 1e-12)
    axes.annotate(
        "",
        xy=centre + unit * arrow,
        xytext=centre,
        arrowprops={"arrowstyle": "-|>", "color": MOVING_COLOUR, "lw": 2, "ls": "--"},
    )
    axes.plot([], [], color=MOVING_COLOUR, lw=2, ls="--", label="tangent: the course, tracked")
    shown = np.vstack(tips)
    low, high = shown.min(axis=0) - 0.05 * size, shown.max(axis=0) + 0.05 * size
    axes.set_xlim(low[0], high[0])
    axes.set_ylim(low[1], high[1])
    for text in axes.texts:
        text.set_clip_on(True)
    _label_plane(axes, title or "kept, made and broken contacts")
    axes.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncols=2, fontsize=8)
    return _save_png(figure, path, DPI)
