"""Vertex–edge contacts between a moving polygon and fixed ones, by geometry.

A vertex of one part is in contact with an edge of another when its distance to the edge segment
is at most the tolerance and the vertex is not deep inside the other part. Both directions count:
a moving vertex on a fixed edge and a fixed vertex on a moving edge.

**Near-flush faces.** When two edges lie flush, each end vertex that lies on the other edge is a
contact of its own, so a flush face-to-face contact is named by all those vertex–edge pairs
(typically two). The simulator's contact list often reports just one corner for such a face;
the geometric name is used because it does not depend on the solver.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hds.contacts import ContactFormation
from hds.planar.geometry import Part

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


def _contacts(vertex_part: Part, edge_part: Part, tolerance_m: float) -> list[PlanarContact]:
    distances = vertex_edge_distances(
        vertex_part.world_vertices(), edge_part.world_vertices(), edge_part.polygon.edges
    )
    return [
        PlanarContact(
            vertex_part.name,
            vertex_part.polygon.vertex_labels[vertex_index],
            edge_part.name,
            edge_part.polygon.edge_labels[edge_index],
            float(distances[edge_index, vertex_index]),
        )
        for edge_index, vertex_index in zip(*np.nonzero(distances <= tolerance_m), strict=True)
    ]


def classify(
    moving: Part, fixed: Sequence[Part], tolerance_m: float = DEFAULT_TOLERANCE_M
) -> list[PlanarContact]:
    """Every vertex–edge contact between ``moving`` and the ``fixed`` parts."""
    found: list[PlanarContact] = []
    for part in fixed:
        found += _contacts(moving, part, tolerance_m)
        found += _contacts(part, moving, tolerance_m)
    return found


def formation_of(contacts: Sequence[PlanarContact]) -> ContactFormation:
    """The contact formation (unordered vertex–edge pairs) of a set of contacts."""
    return ContactFormation.of(contact.pair for contact in contacts)
