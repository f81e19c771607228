"""The shift of a free course that passes the fixed parts with room for the belief's uncertainty.

A demonstrated course is placed relative to the part of the contact it goes to make; the other
parts, placed independently, and even that part, known only to the belief's uncertainty, may be
nearer the course than they were to the demonstrator, or across it (a peg lowered between two
blocks the belief puts 1.9 mm closer together than the demonstrator had them). :func:`shift`
finds the one translation of the whole course, within ``±limit_m``, that keeps every
feature pair the demonstrator did not touch at least its ``room`` apart, or where the parts leave
less than that, the translation that leaves the most to the nearest (the middle of a passage
narrower than twice the room). The translation is along the surfaces of the contacts the
course goes to make, never towards or away from them (the course must still end where they are
made): a peg lowered onto a floor is shifted sideways only, one lowered into a corner not at all.

What is measured is the signed distance of every vertex from the other part: its distance from
the part's nearest edge, negative inside the part (the depth a vertex of the course goes into a
part the belief puts across it), so a translation that takes the course out of a part and one
that takes it past a corner are scored alike. The search is a grid over the translation, refined
once around its best point: exact distances, no linearisation (a vertex passing a corner is
nearest to the corner on one side and to an edge on the other).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray

from hds.contacts import ContactPair
from hds.planar import Part
from hds.planar.contacts import vertex_edge_distances
from hds_tasks.planar.cell import Array

GRID = 8
"""The search's grid: ``2 · GRID + 1`` translations a side, over ``±limit_m`` and then over one
step around the best (``limit_m / GRID²``, 0.01 mm at the bundled tasks' 0.8 mm)."""


@dataclass(frozen=True)
class Near:
    """One sample of the course with a moving part near a fixed one, as the search scores it:
    the fixed part's vertices and edges, the moving part's, and which pairs the demonstrator
    touched there (left out: the course meant them)."""

    moving: Part
    fixed: Part
    room_m: float
    """The distance every other pair wants."""
    meant: frozenset[ContactPair]


def near_samples(
    course: Sequence[Sequence[Part]],
    fixed: Sequence[Part],
    meant: Sequence[frozenset[ContactPair]],
    room_m: Mapping[str, float],
    limit_m: float,
) -> list[tuple[int, Near]]:
    """Per sample ``k`` of ``course`` (the moving parts placed along it), the fixed parts a
    translation within ``±limit_m`` could bring within their room (``room_m`` per fixed part),
    with the pairs ``meant[k]`` the demonstrator touched there."""
    outlines = {part.name: shapely.Polygon(part.world_vertices()) for part in fixed}
    reach = float(np.sqrt(2.0)) * limit_m
    found = []
    for k, parts in enumerate(course):
        for moving in parts:
            outline = shapely.Polygon(moving.world_vertices())
            for part in fixed:
                room = room_m[part.name]
                if shapely.distance(outline, outlines[part.name]) <= reach + room:
                    found.append((k, Near(moving, part, room, meant[k])))
    return found


def _signed(points: Array, part: Part, excluded: Array) -> Array:
    """Per translation and point (``points``: T × P × 2): its distance from ``part``'s nearest
    edge not ``excluded`` (P × E, pairs the course meant), negative inside the part (from its
    nearest edge of all; NaN for a point inside that meets an edge it was meant to touch)."""
    corners = part.world_vertices()
    edges = part.polygon.edges
    count, size = points.shape[:2]
    flat = points.reshape(-1, 2)
    distances = vertex_edge_distances(flat, corners, edges).T.reshape(count, size, len(edges))
    inside: NDArray[np.bool_] = np.asarray(
        shapely.contains_xy(shapely.Polygon(corners), flat[:, 0], flat[:, 1])
    ).reshape(count, size)
    outside = np.where(excluded[None, :, :], np.inf, distances).min(axis=2)
    depth = -distances.min(axis=2)
    meant: NDArray[np.bool_] = np.asarray(excluded.any(axis=1), dtype=bool)
    pressing = meant[None, :] & inside  # a meant contact pressed in
    signed: Array = np.where(inside, depth, outside)
    signed[pressing] = np.nan
    return signed


def _meant(near: Near, vertex_part: Part, edge_part: Part) -> Array:
    """Vertices × edges: the pairs of ``vertex_part``'s vertices and ``edge_part``'s edges the
    course meant to touch."""
    return np.array(
        [
            [frozenset({vertex, edge}) in near.meant for edge in edge_part.polygon.edge_labels]
            for vertex in vertex_part.polygon.vertex_labels
        ],
        dtype=bool,
    )


def _margins(near: Near, translations: Array) -> Array:
    """Per translation (T × 2) of the moving part: the least of every pair's distance less the
    room, for one sample (the moving part's vertices from the fixed part, and the fixed part's
    from the moving part: from it unmoved, the fixed vertices translated back)."""
    moving, fixed = near.moving, near.fixed
    ahead = moving.world_vertices()[None, :, :] + translations[:, None, :]
    back = fixed.world_vertices()[None, :, :] - translations[:, None, :]
    both = np.concatenate(
        [
            _signed(ahead, fixed, _meant(near, moving, fixed)),
            _signed(back, moving, _meant(near, fixed, moving)),
        ],
        axis=1,
    )
    least: Array = np.min(np.where(np.isnan(both), np.inf, both), axis=1) - near.room_m
    return least


def _grid(centre: Array, step: float, basis: Array) -> Array:
    """Translations about ``centre``, ``GRID`` steps each way along each column of ``basis``."""
    offsets = np.arange(-GRID, GRID + 1) * step
    axes = np.meshgrid(*([offsets] * basis.shape[1]), indexing="ij")
    coordinates = np.column_stack([axis.ravel() for axis in axes])
    grid: Array = centre + coordinates @ basis.T
    return grid


def _score(nears: Sequence[Near], translations: Array) -> Array:
    """Per translation: the least margin over every sample (at most 0: every pair with its
    room)."""
    score = np.zeros(len(translations))
    for near in nears:
        score = np.minimum(score, _margins(near, translations))
    return score


def shift(nears: Sequence[Near], limit_m: float, basis: Array) -> Array:
    """The translation (m, world; along the columns of ``basis``, 2 × 0–2 orthonormal, within
    ``±limit_m`` along each) that gives every pair of ``nears`` its room, the shortest one that
    does; where none does, the one that leaves the most to the nearest pair."""
    if not nears or basis.shape[1] == 0:
        return np.zeros(2)
    best = np.zeros(2)
    step = limit_m / GRID
    for _ in range(2):
        translations = _grid(best, step, basis)
        translations = translations[np.all(np.abs(translations @ basis) <= limit_m + 1e-12, axis=1)]
        scores = _score(nears, translations)
        top = float(scores.max())
        ties = translations[scores >= top - 1e-9]
        best = ties[np.argmin(np.linalg.norm(ties, axis=1))]
        step /= GRID
    return best


def crowded(near: Near) -> bool:
    """Whether the course, untranslated, leaves some pair of this sample less than its room."""
    return bool(_margins(near, np.zeros((1, 2)))[0] < 0.0)
