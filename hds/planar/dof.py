"""Degrees of freedom of a planar contact formation, from its contact constraints.

Each vertex–edge contact keeps the vertex on the edge's line: one constraint on the moving part's
velocity ``(ẋ, ẏ, θ̇)`` along the edge normal ``n``. For a moving vertex at world point ``p`` on a
fixed edge the row is ``[n_x, n_y, n · ω×(p − o)]``; for a fixed vertex on a moving edge the normal
turns with the part, and the row is the same with the sign of the whole row irrelevant to the
rank. The formation keeps ``3 − rank`` degrees of freedom (bilateral approximation, as ``A_i`` in
paper 1: sliding along a contact keeps it, lifting off does not).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from hds.planar.contacts import PlanarContact
from hds.planar.geometry import Part

RANK_TOLERANCE = 1e-6


def _normal(part: Part, edge_label: str) -> tuple[np.ndarray, np.ndarray]:
    index = part.polygon.edge_labels.index(edge_label)
    i, j = part.polygon.edges[index]
    corners = part.world_vertices()
    direction = corners[j] - corners[i]
    normal = np.array([direction[1], -direction[0]])  # outward for counter-clockwise polygons
    return normal / np.linalg.norm(normal), corners[i]


def formation_dof(
    moving: Part | Sequence[Part], fixed: Sequence[Part], contacts: Sequence[PlanarContact]
) -> int:
    """``A_i``: 3 minus the rank of the contacts' constraint rows.

    ``moving`` may be several parts moving as one rigid body (a spindle and its plunger); the
    first one's pose is the body's reference point.
    """
    movers = [moving] if isinstance(moving, Part) else list(moving)
    parts = {part.name: part for part in [*movers, *fixed]}
    origin = np.array([movers[0].pose.x_m, movers[0].pose.y_m])
    rows = []
    for contact in contacts:
        vertex_part = parts[contact.vertex_part]
        index = vertex_part.polygon.vertex_labels.index(contact.vertex)
        point = vertex_part.world_vertices()[index]
        normal, _ = _normal(parts[contact.edge_part], contact.edge)
        lever = point - origin
        rows.append([normal[0], normal[1], lever[0] * normal[1] - lever[1] * normal[0]])
    if not rows:
        return 3
    return 3 - int(np.linalg.matrix_rank(np.array(rows), tol=RANK_TOLERANCE))
