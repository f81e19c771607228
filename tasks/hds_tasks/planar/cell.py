"""The geometric model of a declared planar cell: its parts as labelled polygons, ψ from the
recorded channels, the dof ``A_i`` of a formation and the goal.

Channels (what a real cell records, and all ψ uses): the moving part's pose ``(x_m, y_m,
theta_rad)``, the compliant joint's compression (m, 0 without one) and the horizontal force
``(fx, fy)`` (N, world frame) on every fixed part's force sensor. A contact with a fixed part
counts while its sensor reads more than ``FORCE_THRESHOLD_N``; see :mod:`hds.planar.contacts`
for the vertex–edge rule and how near-flush faces are named.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from hds.contacts import ContactFormation
from hds.planar import Part, Polygon, Pose2, classify, formation_dof, formation_of
from hds.spec.scene import SceneSpec

Array = NDArray[np.float64]

FORCE_THRESHOLD_N = 0.05


@dataclass(frozen=True)
class PlanarSample:
    """What the cell's sensors report at one instant."""

    time_s: float
    pose: Pose2
    compression_m: float
    forces_n: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    """Horizontal force on each fixed part's sensor (world frame, N)."""

    @property
    def support_forces_n(self) -> dict[str, float]:
        """The magnitude of each fixed part's horizontal load."""
        return {name: math.hypot(*force) for name, force in self.forces_n.items()}

    def pose_vector(self) -> Array:
        return np.array([self.pose.x_m, self.pose.y_m, self.pose.theta_rad])


def _polygon(vertices: Sequence[Sequence[float]], labels: tuple[list[str], list[str]]) -> Polygon:
    return Polygon(np.asarray(vertices, dtype=np.float64), tuple(labels[0]), tuple(labels[1]))


class PlanarCell:
    """The parts of a scene, placed: fixed ones at their (calibrated) positions, the moving part
    and its compliant part at a pose and compression."""

    def __init__(
        self, scene: SceneSpec, offsets_m: Mapping[str, Sequence[float]] | None = None
    ) -> None:
        """``offsets_m[name] = (dx, dy)`` is a fixed part's placement error in this cell."""
        self.scene = scene
        labels = scene.part_labels()
        offsets_m = offsets_m or {}
        self.fixed = [
            Part(
                part.name,
                _polygon(part.vertices, labels[part.name]),
                Pose2(*offsets_m.get(part.name, (0.0, 0.0))),
            )
            for part in scene.fixed
        ]
        moving = scene.moving
        self.body = _polygon(moving.vertices, labels[moving.name])
        self.compliant = (
            None
            if moving.compliant is None
            else _polygon(moving.compliant.vertices, labels[moving.compliant.name])
        )
        self.axis = np.zeros(2) if moving.compliant is None else np.asarray(moving.compliant.axis)
        self.fixed_names = [part.name for part in self.fixed]

    def offsets_m(self) -> dict[str, list[float]]:
        return {part.name: [part.pose.x_m, part.pose.y_m] for part in self.fixed}

    def moving_parts(self, pose: Pose2, compression_m: float = 0.0) -> list[Part]:
        """The moving part (and its compliant part, ``compression_m`` along the axis)."""
        parts = [Part(self.scene.moving.name, self.body, pose)]
        if self.compliant is not None:
            shift = pose.rotation() @ (self.axis * compression_m)
            placed = Pose2(pose.x_m + shift[0], pose.y_m + shift[1], pose.theta_rad)
            parts.append(Part(self.scene.moving.compliant.name, self.compliant, placed))  # type: ignore[union-attr]
        return parts

    def contacts(self, sample: PlanarSample, *, gated: bool = True):  # type: ignore[no-untyped-def]
        """Every vertex–edge contact of the moving parts with the loaded fixed parts."""
        forces = sample.support_forces_n
        loaded = [
            part
            for part in self.fixed
            if not gated or forces.get(part.name, 0.0) > FORCE_THRESHOLD_N
        ]
        found = []
        for part in self.moving_parts(sample.pose, sample.compression_m):
            found += classify(part, loaded, self.scene.contact_tolerance_m)
        return found

    def push_directions(self, sample: PlanarSample, formation: ContactFormation) -> list[Array]:
        """For each contact of ``formation`` present at the sensed pose (geometry, ungated):
        the unit direction in the plane in which the moving part presses into the fixed part
        (against the outward normal of the edge touched)."""
        parts = {
            p.name: p for p in [*self.fixed, *self.moving_parts(sample.pose, sample.compression_m)]
        }
        moving = set(self.scene.moving_names())
        found = []
        for contact in self.contacts(sample, gated=False):
            if frozenset(contact.pair) not in formation.pairs:
                continue
            edge_part = parts[contact.edge_part]
            index = edge_part.polygon.edge_labels.index(contact.edge)
            i, j = edge_part.polygon.edges[index]
            corners = edge_part.world_vertices()
            along = corners[j] - corners[i]
            outward = np.array([along[1], -along[0]]) / np.linalg.norm(along)
            # a moving vertex on a fixed edge presses against the edge's outward normal; a
            # fixed vertex on a moving edge: the moving part presses along its edge's normal
            found.append(outward if contact.edge_part in moving else -outward)
        return found

    def formation(self, sample: PlanarSample) -> ContactFormation:
        """ψ: the formation the recorded channels show."""
        return formation_of(self.contacts(sample))

    def dof(self, sample: PlanarSample, *, gated: bool = True) -> int:
        """``A_i`` of the formation in ``sample``, from its contact constraints."""
        moving = self.moving_parts(sample.pose, sample.compression_m)
        return formation_dof(moving, self.fixed, self.contacts(sample, gated=gated))

    def goal_formation(self) -> ContactFormation:
        """The goal as a formation: the declared one, or the one at the goal pose (geometry,
        with the compliant part extended)."""
        goal = self.scene.goal
        if goal.contacts is not None:
            return ContactFormation.of(goal.pairs())
        pose = Pose2(*goal.pose.as_tuple())  # type: ignore[union-attr]
        return formation_of(self.contacts(PlanarSample(0.0, pose, 0.0), gated=False))

    def at_goal_pose(self, pose: Pose2) -> bool:
        """Whether ``pose`` is within a pose goal's tolerance (always true for a formation)."""
        goal = self.scene.goal
        if goal.pose is None:
            return True
        x, y, theta = goal.pose.as_tuple()
        heading = math.remainder(pose.theta_rad - theta, math.tau)
        return (
            math.hypot(pose.x_m - x, pose.y_m - y) <= goal.tolerance_m
            and abs(math.degrees(heading)) <= goal.tolerance_deg
        )
