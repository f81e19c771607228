"""Planar contact formations: polygons with labelled features, vertex–edge contacts, dof, ψ.

Notation: poses are ``(x_m, y_m, theta_rad)`` of a body frame in the plane; polygons list their
vertices counter-clockwise in the body frame, in metres; edge ``i`` runs from vertex ``i`` to
vertex ``i + 1``. Fixed parts' vertices are lettered and edges numbered in the paper's style
unless labels are given.
"""

from hds.planar.contacts import PlanarContact, classify, formation_of
from hds.planar.detector import PlanarContactDetector, PlanarObservation
from hds.planar.dof import formation_dof
from hds.planar.geometry import Part, Polygon, Pose2

__all__ = [
    "Part",
    "PlanarContact",
    "PlanarContactDetector",
    "PlanarObservation",
    "Polygon",
    "Pose2",
    "classify",
    "formation_dof",
    "formation_of",
]
