"""Corners the simulator blunts: where a part's simulated shape leaves the file's polygon.

:mod:`hds_tasks.planar.world` builds a part from convex pieces (:func:`hds.planar.decompose.
convex_pieces`, cut at the polygon's inside corners); a piece that is not a rectangle is a
convex mesh, inset by the collision margin that PyBullet dilates it by again
(:data:`~hds_tasks.planar.world.MESH_INSET_M`, 1 mm). Faces come back where the polygon has
them, but every corner of such a piece is rounded by the margin, and a corner of angle α loses
``margin × (1 / sin(α/2) − 1)`` of its tip: 0.41 mm at 90° (ψ allows for that), 1 mm at 60°,
7.2 mm at 14°. The pieces are cut along an inside corner's bisector where a cut along an edge
would leave a corner under 60° (:data:`hds.planar.decompose.SHARPEST_CUT_CORNER_RAD`: a shallow
ramp rising from a floor is simulated as drawn), so the sharp corners left are a part's own (a
wedge's tip, a knife edge) or where a cut meets the outline at a sharp angle.
:func:`blunted_corners` names every exposed piece corner that loses more than the margin
itself, so that ``hds discover`` can say so before a demonstration stalls there for no visible
reason.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import shapely

from hds.planar.decompose import EPSILON_M, as_rectangle, convex_pieces, inset_at_most
from hds.spec.scene import SceneSpec
from hds_tasks.planar.cell import Array
from hds_tasks.planar.world import MESH_INSET_M


class BluntCorner(NamedTuple):
    """An exposed corner of a mesh piece: where it is, its angle (rad), how much of its tip
    the margin cuts off (m), and how far from the corner along each face the faces begin again
    (where the rounding meets them), with those two points."""

    point: Array
    angle_rad: float
    loss_m: float
    reach_m: float
    ends: tuple[Array, Array]


def _piece_corners(polygon: Array) -> list[BluntCorner]:
    """Every exposed corner of ``polygon``'s mesh pieces: a corner with a face of the part
    beside it (a piece edge on the polygon's boundary)."""
    boundary = shapely.Polygon(polygon).exterior.buffer(EPSILON_M)
    found = []
    for piece in convex_pieces(polygon):
        if as_rectangle(piece) is not None:
            continue  # an exact box
        _, margin = inset_at_most(piece, MESH_INSET_M)
        count = len(piece)
        for i in range(count):
            before, corner, after = piece[i - 1], piece[i], piece[(i + 1) % count]
            faces = (shapely.LineString([before, corner]), shapely.LineString([corner, after]))
            if not any(boundary.contains(face) for face in faces):
                continue
            a, b = before - corner, after - corner
            a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
            angle = math.acos(max(-1.0, min(1.0, float(a @ b))))
            reach = margin / math.tan(angle / 2.0)
            loss = margin * (1.0 / math.sin(angle / 2.0) - 1.0)
            ends = (corner + reach * a, corner + reach * b)
            found.append(BluntCorner(corner, angle, loss, reach, ends))
    return found


def _buried(corner: BluntCorner, others: list[shapely.Polygon]) -> bool:
    """Whether the two points where a blunted corner's faces begin again lie inside one of
    ``others`` (fixed parts, which may overlap): the lost tip is then inside that part, where
    nothing meets it."""
    points = [shapely.Point(float(end[0]), float(end[1])) for end in corner.ends]
    return any(all(other.contains(point) for point in points) for other in others)


def blunted_corners(scene: SceneSpec) -> list[str]:
    """A warning for every exposed corner of a part's mesh pieces whose tip the simulator cuts
    back by more than its rounding radius, the margin itself (a corner under 60°; a right
    angle's 0.41 mm is within what ψ allows for), with the angle, the loss and what to change:
    the part's own corner, or one a cut at an inside corner made; a fixed part's corner sunk
    into another fixed part as far as its faces begin again is not exposed."""
    fixed = [(part.name, part.vertices, True) for part in scene.fixed]
    parts = [*fixed, (scene.moving.name, scene.moving.vertices, False)]
    if scene.moving.compliant is not None:
        parts.append((scene.moving.compliant.name, scene.moving.compliant.vertices, False))
    found = []
    for name, vertices, is_fixed in parts:
        polygon = np.asarray(vertices, dtype=np.float64)
        others = [shapely.Polygon(v) for other, v, _ in fixed if is_fixed and other != name]
        for corner in _piece_corners(polygon):
            # compared as printed: a 60° corner drawn to four digits loses the margin, no more
            lost = f"{1000 * corner.loss_m:.1f}"
            if float(lost) <= 1000 * MESH_INSET_M or _buried(corner, others):
                continue
            at = f"({corner.point[0]:.4g}, {corner.point[1]:.4g}) m"
            found.append(
                f"part {name!r}: the simulator builds it of convex pieces and rounds their "
                f"corners by its {1000 * MESH_INSET_M:.0f} mm collision margin, so the "
                f"{math.degrees(corner.angle_rad):.0f}° corner at {at} loses {lost} mm of "
                "its tip: a part moving over it meets the "
                "face that far from where the file has it, as a step. Corners under 60° lose "
                "more than 1 mm: give the faces there 60° or more between them, or make the "
                "sharp piece a fixed part of its own whose tip lies inside another for "
                f"{1000 * corner.reach_m:.1f} mm along both its faces (fixed parts may overlap: "
                "a wedge sunk into the floor)"
            )
    return found
