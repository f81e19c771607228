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


def _point_segment_distance(points: Array, a: Array, b: Array) -> Array:
    ab = b - a
    t = np.clip(((points - a) @ ab) / max(float(ab @ ab), 1e-18), 0.0, 1.0)
    closest = a + t[:, None] * ab
    return np.linalg.norm(points - closest, axis=1)


def _contacts(vertex_part: Part, edge_part: Part, tolerance_m: float) -> list[PlanarContact]:
    vertices = vertex_part.world_vertices()
    corners = edge_part.world_vertices()
    found = []
    for edge_index, (i, j) in enumerate(edge_part.polygon.edges):
        distances = _point_segment_distance(vertices, corners[i], corners[j])
        for vertex_index in np.flatnonzero(distances <= tolerance_m):
            found.append(
                PlanarContact(
                    vertex_part.name,
                    vertex_part.polygon.vertex_labels[vertex_index],
                    edge_part.name,
                    edge_part.polygon.edge_labels[edge_index],
                    float(distances[vertex_index]),
                )
            )
    return found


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
