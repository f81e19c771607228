"""Vertex–edge contacts between a moving polygon and fixed ones, by geometry.

A vertex of one part is in contact with an edge of another when its distance to the edge segment
is at most the tolerance and the vertex is not deep inside the other part. Both directions count:
a moving vertex on a fixed edge and a fixed vertex on a moving edge.

**Rounded corners.** A simulator that collides convex shapes with a margin rounds their corners
by it: a vertex of interior angle θ touches with its rounded corner while lying up to
r (1/sin(θ/2) − 1) inside the other part (the cut of the rounding along the corner's bisector,
0.41 r at a right angle), and near a rounded corner of the other part the outline runs below its
edges' lines. Given ``rounding_m`` = r, a vertex whose projection falls inside an edge and that
lies inside the edge's part by at most both together (plus the tolerance) touches it too.

**Near-flush faces.** When two edges lie flush, each end vertex that lies on the other edge is a
contact of its own, so a flush face-to-face contact is named by all those vertex–edge pairs
(typically two). The simulator's contact list often reports just one corner for such a face;
the geometric name is used because it does not depend on the solver.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hds.contacts import ContactFormation
from hds.planar.geometry import Part, interior_angles

Array = NDArray[np.float64]

DEFAULT_TOLERANCE_M = 2e-4
"""0.1–0.5 mm agreed with the simulator's contacts on 97 % of steps (DESIGN §7)."""


@dataclass(frozen=True)
class PlanarContact:
    """One vertex–edge contact: which part's vertex touches which part's edge."""

    vertex_part: str
    vertex: str
    edge_part: str
    edge: str
    distance_m: float

    @property
    def pair(self) -> tuple[str, str]:
        return (self.vertex, self.edge)


def vertex_edge_distances(points: Array, corners: Array, edges: Sequence[tuple[int, int]]) -> Array:
    """The distance of every point from every edge segment (edges × points)."""
    starts = corners[[i for i, _ in edges]]
    alongs = corners[[j for _, j in edges]] - starts
    relative = points[None, :, :] - starts[:, None, :]
    squared = np.maximum(np.einsum("ek,ek->e", alongs, alongs), 1e-18)
    t = np.clip(np.einsum("epk,ek->ep", relative, alongs) / squared[:, None], 0.0, 1.0)
    closest = starts[:, None, :] + t[:, :, None] * alongs[:, None, :]
    distances: Array = np.linalg.norm(points[None, :, :] - closest, axis=2)
    return distances


def _cross(a: Array, b: Array) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def corner_sinks(vertices: Array, rounding_m: float) -> Array:
    """How deep each vertex of a counter-clockwise polygon may lie inside another part while its
    corner, rounded by ``rounding_m``, touches it: r (1/sin(θ/2) − 1) at a convex vertex of
    interior angle θ, 0 at a reflex one (a reflex corner is not rounded away)."""
    interior, convex = interior_angles(vertices)
    sinks: Array = np.where(convex, rounding_m * (1.0 / np.sin(interior / 2) - 1.0), 0.0)
    return sinks


def corner_sink_towards(vertices: Array, index: int, direction: Array, rounding_m: float) -> float:
    """How deep vertex ``index`` of a counter-clockwise polygon lies inside a face it presses
    along unit ``direction`` (in the polygon's frame) when its corner is rounded by r:
    r (cos α / sin(θ/2) − 1), α between ``direction`` and the corner's bisector, where the
    corner is the polygon's support in that direction (0 elsewhere, and at a reflex vertex)."""
    interior, convex = interior_angles(vertices)
    if not convex[index]:
        return 0.0
    vertex = vertices[index]
    before = vertex - vertices[index - 1]
    after = vertices[(index + 1) % len(vertices)] - vertex
    normals = [np.array([v[1], -v[0]]) / float(np.linalg.norm(v)) for v in (before, after)]
    if _cross(normals[0], direction) < 0.0 or _cross(direction, normals[1]) < 0.0:
        return 0.0  # a face, not this corner, is the support that way
    bisector = normals[0] + normals[1]
    bisector /= float(np.linalg.norm(bisector))
    half = float(interior[index]) / 2
    return max(0.0, rounding_m * (float(bisector @ direction) / math.sin(half) - 1.0))


def edge_end_dips(
    vertices: Array, edges: Sequence[tuple[int, int]], along_m: Array, r: float
) -> Array:
    """How far below each edge's line the rounded outline runs where a point projects on it
    (edges × points, ``along_m`` from the edge's start): a convex corner of interior angle θ
    rounded by r leaves its edges r/tan(θ/2) from it, the arc dipping r − √(r² − u²) at u past
    that tangent point."""
    interior, convex = interior_angles(vertices)
    tangent = np.where(convex, r / np.tan(interior / 2), 0.0)
    starts = np.array([i for i, _ in edges])
    ends = np.array([j for _, j in edges])
    lengths = np.linalg.norm(vertices[ends] - vertices[starts], axis=1)

    def dip(past: Array) -> Array:
        u = np.clip(past, 0.0, r)
        result: Array = r - np.sqrt(r * r - u * u)
        return result

    from_start = dip(tangent[starts][:, None] - along_m)
    from_end = dip(tangent[ends][:, None] - (lengths[:, None] - along_m))
    dips: Array = np.maximum(from_start, from_end)
    return dips


def vertex_edge_depths(
    points: Array, corners: Array, edges: Sequence[tuple[int, int]]
) -> tuple[Array, Array]:
    """How far every point lies inside every edge of a counter-clockwise polygon, along the
    edge's inward normal, and where it projects on the edge, from its start (edges × points
    each); NaN where the point does not project inside the edge."""
    starts = corners[[i for i, _ in edges]]
    alongs = corners[[j for _, j in edges]] - starts
    lengths = np.maximum(np.linalg.norm(alongs, axis=1), 1e-18)
    relative = points[None, :, :] - starts[:, None, :]
    along: Array = np.einsum("epk,ek->ep", relative, alongs) / lengths[:, None]
    inward = np.stack([-alongs[:, 1], alongs[:, 0]], axis=1) / lengths[:, None]
    depths: Array = np.einsum("epk,ek->ep", relative, inward)
    outside = (along <= 0.0) | (along >= lengths[:, None])
    depths[outside] = np.nan
    along[outside] = np.nan
    return depths, along


def _contacts(
    vertex_part: Part, edge_part: Part, tolerance_m: float, rounding_m: float
) -> list[PlanarContact]:
    points, corners = vertex_part.world_vertices(), edge_part.world_vertices()
    edges = edge_part.polygon.edges
    distances = vertex_edge_distances(points, corners, edges)
    touching = distances <= tolerance_m
    if rounding_m > 0.0:
        depths, along = vertex_edge_depths(points, corners, edges)
        sinks = corner_sinks(vertex_part.polygon.vertices, rounding_m)
        with np.errstate(invalid="ignore"):
            dips = edge_end_dips(edge_part.polygon.vertices, edges, along, rounding_m)
            allowed = sinks[None, :] + dips + tolerance_m
            touching |= (depths > 0.0) & (depths <= allowed)
    return [
        PlanarContact(
            vertex_part.name,
            vertex_part.polygon.vertex_labels[vertex_index],
            edge_part.name,
            edge_part.polygon.edge_labels[edge_index],
            float(distances[edge_index, vertex_index]),
        )
        for edge_index, vertex_index in zip(*np.nonzero(touching), strict=True)
    ]


def classify(
    moving: Part,
    fixed: Sequence[Part],
    tolerance_m: float = DEFAULT_TOLERANCE_M,
    rounding_m: float = 0.0,
) -> list[PlanarContact]:
    """Every vertex–edge contact between ``moving`` and the ``fixed`` parts (ψ's geometry);
    ``rounding_m``: how much the parts' corners are rounded (a simulator's collision margin)."""
    found: list[PlanarContact] = []
    for part in fixed:
        found += _contacts(moving, part, tolerance_m, rounding_m)
        found += _contacts(part, moving, tolerance_m, rounding_m)
    return found


def formation_of(contacts: Sequence[PlanarContact]) -> ContactFormation:
    """The contact formation (unordered vertex–edge pairs) of a set of contacts."""
    return ContactFormation.of(contact.pair for contact in contacts)
