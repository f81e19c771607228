"""Polygons with named vertices and edges, and their poses in the plane."""

from __future__ import annotations

import math
import string
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from hds.planar.decompose import signed_area

Array = NDArray[np.float64]


def interior_angles(vertices: Array) -> tuple[Array, Array]:
    """Each vertex's interior angle in a counter-clockwise polygon, and whether it is convex."""
    before = vertices - np.roll(vertices, 1, axis=0)
    after = np.roll(vertices, -1, axis=0) - vertices
    turn = np.arctan2(
        before[:, 0] * after[:, 1] - before[:, 1] * after[:, 0],
        np.einsum("vk,vk->v", before, after),
    )
    return np.pi - turn, turn > 0.0


@dataclass(frozen=True)
class Pose2:
    """A planar pose: position (m) and heading (rad) of a body frame in the world."""

    x_m: float = 0.0
    y_m: float = 0.0
    theta_rad: float = 0.0

    def rotation(self) -> Array:
        c, s = math.cos(self.theta_rad), math.sin(self.theta_rad)
        return np.array([[c, -s], [s, c]])

    def apply(self, points: Array) -> Array:
        """Body-frame points (N × 2) in the world frame."""
        placed: Array = np.asarray(points) @ self.rotation().T + np.array([self.x_m, self.y_m])
        return placed

    def compose(self, other: Pose2) -> Pose2:
        """``self ∘ other``: ``other`` (a pose in this pose's frame) in the world frame."""
        x, y = self.apply(np.array([[other.x_m, other.y_m]]))[0]
        return Pose2(float(x), float(y), self.theta_rad + other.theta_rad)

    def inverse(self) -> Pose2:
        """The world frame seen from this pose's frame (``p.inverse().compose(p)`` is 0)."""
        x, y = -self.rotation().T @ np.array([self.x_m, self.y_m])
        return Pose2(float(x), float(y), -self.theta_rad)

    @classmethod
    def about(cls, centre_m: Array, dx_m: float, dy_m: float, dtheta_rad: float) -> Pose2:
        """The rigid motion that turns by ``dtheta_rad`` about ``centre_m`` and then shifts by
        ``(dx_m, dy_m)`` (a part's placement error about its own centroid)."""
        c, s = math.cos(dtheta_rad), math.sin(dtheta_rad)
        cx, cy = float(centre_m[0]), float(centre_m[1])
        return cls(cx - (c * cx - s * cy) + dx_m, cy - (s * cx + c * cy) + dy_m, dtheta_rad)


def letters(count: int) -> list[str]:
    """``a, b, …, z, aa, ab, …``: the paper's vertex labels."""
    labels = []
    for index in range(count):
        label, value = "", index
        while True:
            label = string.ascii_lowercase[value % 26] + label
            value = value // 26 - 1
            if value < 0:
                break
        labels.append(label)
    return labels


def _segments_cross(p1: Array, p2: Array, q1: Array, q2: Array) -> bool:
    def orient(a: Array, b: Array, c: Array) -> float:
        return float((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))

    d1, d2 = orient(q1, q2, p1), orient(q1, q2, p2)
    d3, d4 = orient(p1, p2, q1), orient(p1, p2, q2)
    return d1 * d2 < 0 and d3 * d4 < 0


@dataclass(frozen=True)
class Polygon:
    """A simple polygon (body frame, metres) with a label per vertex and per edge."""

    vertices: Array
    vertex_labels: tuple[str, ...] = ()
    edge_labels: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        vertices = np.asarray(self.vertices, dtype=np.float64)
        if vertices.ndim != 2 or vertices.shape[1] != 2 or len(vertices) < 3:
            raise ValueError("a polygon needs at least 3 vertices given as [x, y] pairs")
        n = len(vertices)
        vertex_labels, edge_labels = tuple(self.vertex_labels), tuple(self.edge_labels)
        if self.signed_area(vertices) < 0:  # keep counter-clockwise order, given labels with it
            vertices = vertices[::-1].copy()
            vertex_labels = vertex_labels[::-1]
            # reversed, edge k runs between old vertices n-1-k and n-2-k: old edge n-2-k
            edge_labels = tuple(edge_labels[(n - 2 - k) % n] for k in range(len(edge_labels)))
        vertex_labels = vertex_labels or tuple(letters(n))
        edge_labels = edge_labels or tuple(str(i + 1) for i in range(n))
        object.__setattr__(self, "vertices", vertices)
        if len(vertex_labels) != n or len(edge_labels) != n:
            raise ValueError(f"a polygon with {n} vertices needs {n} vertex and {n} edge labels")
        if len(set(vertex_labels) | set(edge_labels)) != 2 * n:
            raise ValueError("vertex and edge labels must all differ")
        object.__setattr__(self, "vertex_labels", vertex_labels)
        object.__setattr__(self, "edge_labels", edge_labels)
        if self.self_intersecting():
            raise ValueError("the polygon's edges cross each other (self-intersecting)")

    signed_area = staticmethod(signed_area)

    @property
    def edges(self) -> list[tuple[int, int]]:
        n = len(self.vertices)
        return [(i, (i + 1) % n) for i in range(n)]

    @property
    def convex_vertices(self) -> tuple[bool, ...]:
        """Per vertex, whether the polygon's interior angle there is under 180° (a corner that
        sticks out; a reflex one is an inside corner, a seat)."""
        return tuple(bool(convex) for convex in interior_angles(self.vertices)[1])

    def self_intersecting(self) -> bool:
        """Whether two non-adjacent edges cross."""
        v = self.vertices
        edges = self.edges
        for a, (i1, i2) in enumerate(edges):
            for b, (j1, j2) in enumerate(edges):
                if b <= a + 1 or (a == 0 and b == len(edges) - 1):
                    continue
                if _segments_cross(v[i1], v[i2], v[j1], v[j2]):
                    return True
        return False

    def contains(self, point: Array) -> bool:
        """Whether a body-frame point is strictly inside (ray casting)."""
        x, y = float(point[0]), float(point[1])
        inside = False
        v = self.vertices
        for i, j in self.edges:
            (x1, y1), (x2, y2) = v[i], v[j]
            if (y1 > y) != (y2 > y) and x < (x2 - x1) * (y - y1) / (y2 - y1) + x1:
                inside = not inside
        return inside

    @classmethod
    def box(
        cls,
        width_m: float,
        height_m: float,
        *,
        vertex_labels: Sequence[str] = (),
        edge_labels: Sequence[str] = (),
    ) -> Polygon:
        """An axis-aligned rectangle centred on the body origin."""
        w, h = width_m / 2, height_m / 2
        return cls(
            np.array([[-w, -h], [w, -h], [w, h], [-w, h]]), tuple(vertex_labels), tuple(edge_labels)
        )


@dataclass(frozen=True)
class Part:
    """A named polygon at a pose: a fixed support or the moving part."""

    name: str
    polygon: Polygon
    pose: Pose2 = field(default_factory=Pose2)

    def at(self, pose: Pose2) -> Part:
        return Part(self.name, self.polygon, pose)

    def world_vertices(self) -> Array:
        """The vertices at the part's pose (world frame; computed once, read-only)."""
        placed: Array | None = self.__dict__.get("_world_vertices")
        if placed is None:
            placed = self.pose.apply(self.polygon.vertices)
            placed.setflags(write=False)
            object.__setattr__(self, "_world_vertices", placed)  # a cache of a frozen part
        return placed
