"""Convex pieces of a simple polygon, and which of them are rectangles (for PyBullet).

PyBullet collides convex shapes only, so a non-convex part is built from convex pieces. The
polygon is cut at a reflex vertex along the extension of one of its two edges (the shorter cut),
and each side is cut again until every piece is convex; a rectilinear outline (a support with a
recess, a slot) falls into rectangles this way. A cut along an edge leaves a corner of the
reflex angle less 180° at the vertex, so where that would be sharper than
``SHARPEST_CUT_CORNER_RAD`` (a shallow ramp rising from a floor, a curve drawn as short edges)
the cut runs along the reflex angle's bisector instead, leaving two corners of half of it.
Rectangles become exact box primitives; other pieces become convex meshes, shrunk by the
simulator's collision margin so that their faces lie where the polygon's edges are (see
:func:`inset`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

EPSILON_M = 1e-9
RIGHT_ANGLE_TOLERANCE = 1e-7
SHARPEST_CUT_CORNER_RAD = 2 * np.arcsin(0.5)
"""The sharpest corner a cut along an edge may leave at a reflex vertex: a simulator that rounds
convex pieces by a radius r cuts a corner of angle α back by r × (1 / sin(α/2) − 1), which is r
itself at α = 2 asin(1/2) = 60° and more below (the blunted-corner warning's criterion; a ramp
rising 14° from a floor would begin 7 mm up its slope). Sharper, the cut runs along the
bisector. Not a rule for one shape: every reflex vertex of every part is tested against it."""


def _cross(a: Array, b: Array) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def signed_area(vertices: Array) -> float:
    """Twice-halved shoelace sum: positive for counter-clockwise vertices."""
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def without_collinear(vertices: Array) -> Array:
    """The polygon without repeated vertices and without vertices on a straight line."""
    points = [p for i, p in enumerate(vertices) if np.linalg.norm(p - vertices[i - 1]) > EPSILON_M]
    changed = True
    while changed and len(points) > 3:
        changed = False
        for i in range(len(points)):
            before, here, after = points[i - 1], points[i], points[(i + 1) % len(points)]
            scale = float(np.linalg.norm(here - before) * np.linalg.norm(after - here))
            if abs(_cross(here - before, after - here)) <= 1e-12 * max(scale, EPSILON_M):
                del points[i]
                changed = True
                break
    return np.array(points)


def _reflex(vertices: Array) -> int | None:
    """The first vertex whose interior angle exceeds 180° (counter-clockwise order)."""
    n = len(vertices)
    for i in range(n):
        incoming = vertices[i] - vertices[i - 1]
        outgoing = vertices[(i + 1) % n] - vertices[i]
        if _cross(incoming, outgoing) < -1e-15:
            return i
    return None


def _ray_hit(vertices: Array, start: int, direction: Array) -> tuple[float, int, Array] | None:
    """The nearest point where the ray from vertex ``start`` meets an edge not touching it:
    (distance along the ray, edge index, point)."""
    n = len(vertices)
    origin = vertices[start]
    best = None
    for edge in range(n):
        a, b = vertices[edge], vertices[(edge + 1) % n]
        if start in (edge, (edge + 1) % n):
            continue
        along = b - a
        denominator = _cross(direction, along)
        if abs(denominator) < 1e-18:
            continue
        t = _cross(a - origin, along) / denominator
        s = _cross(a - origin, direction) / denominator
        if t > EPSILON_M and -1e-12 <= s <= 1 + 1e-12 and (best is None or t < best[0]):
            best = (t, edge, a + np.clip(s, 0.0, 1.0) * along)
    return best


def _split(vertices: Array, start: int, edge: int, point: Array) -> tuple[Array, Array]:
    """The two polygons on either side of the cut from vertex ``start`` to ``point`` on ``edge``."""
    n = len(vertices)
    ring = list(vertices)
    following = (edge + 1) % n
    if np.linalg.norm(point - ring[following]) <= EPSILON_M:
        cut = following
    elif np.linalg.norm(point - ring[edge]) <= EPSILON_M:
        cut = edge
    else:
        ring.insert(edge + 1, point)
        cut = edge + 1
        if start > edge:
            start += 1
    n = len(ring)
    first = [ring[(start + k) % n] for k in range((cut - start) % n + 1)]
    second = [ring[(cut + k) % n] for k in range((start - cut) % n + 1)]
    return np.array(first), np.array(second)


def convex_pieces(vertices: Array) -> list[Array]:
    """Convex polygons (counter-clockwise) whose union is the simple polygon ``vertices``."""
    polygon = np.asarray(vertices, dtype=np.float64)
    if signed_area(polygon) < 0:
        polygon = polygon[::-1]
    polygon = without_collinear(polygon)
    reflex = _reflex(polygon)
    if reflex is None:
        return [polygon]
    n = len(polygon)
    along_in = polygon[reflex] - polygon[reflex - 1]  # the edges' extensions past the vertex
    along_out = polygon[reflex] - polygon[(reflex + 1) % n]
    along_in_unit = along_in / np.linalg.norm(along_in)
    along_out_unit = along_out / np.linalg.norm(along_out)
    # the corner an edge cut leaves is the reflex angle less 180°, π less the extensions' angle
    left_by_edge_cut = np.pi - np.arccos(np.clip(float(along_in_unit @ along_out_unit), -1, 1))
    directions = (
        [along_in, along_out]
        if left_by_edge_cut >= SHARPEST_CUT_CORNER_RAD
        else [along_in_unit + along_out_unit]  # the bisector
    )
    cuts = [
        hit
        for direction in directions
        if (hit := _ray_hit(polygon, reflex, direction / np.linalg.norm(direction))) is not None
    ]
    _, edge, point = min(cuts, key=lambda hit: hit[0])
    first, second = _split(polygon, reflex, edge, point)
    return convex_pieces(first) + convex_pieces(second)


@dataclass(frozen=True)
class Rectangle:
    """A rectangular piece: centre (m), half extents along its own axes (m), heading (rad)."""

    centre_m: tuple[float, float]
    half_extents_m: tuple[float, float]
    angle_rad: float


def as_rectangle(piece: Array) -> Rectangle | None:
    """The piece as a rectangle, or None when it is not one."""
    if len(piece) != 4:
        return None
    edges = [piece[(i + 1) % 4] - piece[i] for i in range(4)]
    for i in range(4):
        a, b = edges[i], edges[(i + 1) % 4]
        if abs(float(a @ b)) > RIGHT_ANGLE_TOLERANCE * np.linalg.norm(a) * np.linalg.norm(b):
            return None
    centre = piece.mean(axis=0)
    return Rectangle(
        (float(centre[0]), float(centre[1])),
        (float(np.linalg.norm(edges[0])) / 2, float(np.linalg.norm(edges[1])) / 2),
        float(np.arctan2(edges[0][1], edges[0][0])),
    )


def inset(piece: Array, distance_m: float) -> Array:
    """A convex counter-clockwise piece with every edge moved inwards by ``distance_m``.

    A convex mesh in PyBullet collides as its hull grown by a margin (1 mm for meshes, measured):
    insetting by the margin puts the colliding faces on the polygon's edges again (its corners
    are rounded by the margin's radius)."""
    n = len(piece)
    normals = []
    for i in range(n):
        direction = piece[(i + 1) % n] - piece[i]
        normals.append(np.array([direction[1], -direction[0]]) / np.linalg.norm(direction))
    result = []
    for i in range(n):
        previous, here = (i - 1) % n, i
        # offset lines: n · x = n · p - d, for the edges before and after vertex i
        rows = np.array([normals[previous], normals[here]])
        rhs = np.array(
            [
                normals[previous] @ piece[previous] - distance_m,
                normals[here] @ piece[here] - distance_m,
            ]
        )
        result.append(np.linalg.solve(rows, rhs))
    shrunk = np.array(result)
    if signed_area(shrunk) <= 0 or _reflex(shrunk) is not None:
        raise ValueError(f"a convex piece is too thin to inset by {distance_m * 1000:g} mm")
    return shrunk


def inset_at_most(piece: Array, distance_m: float, steps: int = 20) -> tuple[Array, float]:
    """The piece inset by ``distance_m``, or where it is too thin for that (a sliver of a
    polygon cut at a shallow angle), by the most it takes (bisected in ``steps``): the piece
    and the inset used. Such a sliver collides up to the margin less that inset fatter than
    the polygon."""
    try:
        return inset(piece, distance_m), distance_m
    except ValueError:
        pass
    low, high = 0.0, distance_m
    for _ in range(steps):
        middle = (low + high) / 2
        try:
            inset(piece, middle)
            low = middle
        except ValueError:
            high = middle
    return (inset(piece, low) if low > 0 else np.asarray(piece, dtype=np.float64)), low
