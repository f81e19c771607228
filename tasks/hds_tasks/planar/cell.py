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
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from hds.contacts import ContactFormation
from hds.planar import Part, PlanarContact, Polygon, Pose2, classify, formation_dof, formation_of
from hds.refinement import Refiner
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


def centroid(vertices: Sequence[Sequence[float]]) -> Array:
    """The area centroid of a polygon."""
    v = np.asarray(vertices, dtype=np.float64)
    x, y = v[:, 0], v[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    centre: Array = np.array([((x + xn) * cross).sum(), ((y + yn) * cross).sum()]) / (
        3 * cross.sum()
    )
    return centre


def placement(vertices: Sequence[Sequence[float]], offset: Sequence[float]) -> Pose2:
    """The placement of a fixed part declared at ``vertices`` (world frame) displaced by
    ``offset`` = ``(dx, dy)`` or ``(dx, dy, dθ)`` (turned about its centroid)."""
    dx, dy, *turn = offset
    if not turn or turn[0] == 0.0:
        return Pose2(float(dx), float(dy))
    return Pose2.about(centroid(vertices), float(dx), float(dy), float(turn[0]))


class PlanarCell:
    """The parts of a scene, placed: fixed ones at their (calibrated) positions, the moving part
    and its compliant part at a pose and compression."""

    def __init__(
        self, scene: SceneSpec, offsets_m: Mapping[str, Sequence[float] | Array] | None = None
    ) -> None:
        """``offsets_m[name] = (dx, dy)`` or ``(dx, dy, dθ)`` is a fixed part's placement error
        in this cell: shifted by (dx, dy) m after turning by dθ rad about its centroid."""
        self.scene = scene
        labels = scene.part_labels()
        self._offsets = {
            part.name: [float(v) for v in (offsets_m or {}).get(part.name, (0.0, 0.0))]
            for part in scene.fixed
        }
        self.fixed = [
            Part(
                part.name,
                _polygon(part.vertices, labels[part.name]),
                placement(part.vertices, self._offsets[part.name]),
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
        self.compliant_name = "" if moving.compliant is None else moving.compliant.name
        self.axis = np.zeros(2) if moving.compliant is None else np.asarray(moving.compliant.axis)
        self.fixed_names = [part.name for part in self.fixed]
        self._frames: dict[tuple[str, str], Pose2] = {}

    def offsets_m(self) -> dict[str, list[float]]:
        """Each fixed part's placement error as given: ``[dx, dy]`` or ``[dx, dy, dθ]``."""
        return {name: list(offset) for name, offset in self._offsets.items()}

    def placement(self, name: str) -> Pose2:
        """Where fixed part ``name`` is: the motion from its declared (nominal) place."""
        return next(part.pose for part in self.fixed if part.name == name)

    def frame_pose(self, position: str, heading: str) -> Pose2:
        """A frame that moves with fixed part ``position`` but turns with part ``heading``: the
        motion that displaces ``position``'s centroid as ``position`` is displaced, turning by
        ``heading``'s orientation error."""
        key = (position, heading)
        if key not in self._frames:
            dx, dy, *_ = self._offsets[position]
            turn = [*self._offsets[heading][2:], 0.0][0]
            vertices = next(part.vertices for part in self.scene.fixed if part.name == position)
            self._frames[key] = Pose2.about(centroid(vertices), dx, dy, turn)
        return self._frames[key]

    def moving_parts(self, pose: Pose2, compression_m: float = 0.0) -> list[Part]:
        """The moving part (and its compliant part, ``compression_m`` along the axis)."""
        parts = [Part(self.scene.moving.name, self.body, pose)]
        if self.compliant is not None:
            shift = pose.rotation() @ (self.axis * compression_m)
            placed = Pose2(pose.x_m + shift[0], pose.y_m + shift[1], pose.theta_rad)
            parts.append(Part(self.compliant_name, self.compliant, placed))
        return parts

    def contacts(self, sample: PlanarSample, *, gated: bool = True) -> list[PlanarContact]:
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

    def push_directions(
        self, sample: PlanarSample, formation: ContactFormation, part: str | None = None
    ) -> list[Array]:
        """For each contact of ``formation`` (with fixed part ``part``, or any) present at the
        sensed pose (geometry, ungated): the unit direction in the plane in which the moving
        part presses into the fixed part (against the outward normal of the edge touched)."""
        moving = set(self.scene.moving_names())
        present = [
            frozenset(contact.pair)
            for contact in self.contacts(sample, gated=False)
            if frozenset(contact.pair) in formation.pairs
            and part
            in (None, contact.vertex_part if contact.edge_part in moving else contact.edge_part)
        ]
        return self.press_directions(sample, present)

    def press_directions(
        self, sample: PlanarSample, pairs: Iterable[frozenset[str]]
    ) -> list[Array]:
        """For each vertex–edge pair (in contact or not), the unit direction in the plane in
        which the moving part at the sensed pose must move to close it: into a fixed edge
        (against its outward normal), or with a moving edge towards a fixed vertex (along the
        edge's outward normal)."""
        parts = [*self.fixed, *self.moving_parts(sample.pose, sample.compression_m)]
        moving = set(self.scene.moving_names())
        edges = {
            label: (part, index)
            for part in parts
            for index, label in enumerate(part.polygon.edge_labels)
        }
        found = []
        for pair in sorted(pairs, key=sorted):  # an order that does not depend on str hashes
            edge = next((label for label in pair if label in edges), None)
            if edge is None:
                continue
            part, index = edges[edge]
            i, j = part.polygon.edges[index]
            corners = part.world_vertices()
            along = corners[j] - corners[i]
            outward = np.array([along[1], -along[0]]) / np.linalg.norm(along)
            found.append(outward if part.name in moving else -outward)
        return found

    @staticmethod
    def channels(sample: PlanarSample) -> dict[str, float | tuple[float, float]]:
        """The continuous channels a ``refine:`` section can band (:mod:`hds.refinement`)."""
        pose = sample.pose
        return {
            "compression": sample.compression_m,
            "theta": math.remainder(pose.theta_rad, math.tau),
            "position": (pose.x_m, pose.y_m),
        }

    def formation(
        self, sample: PlanarSample, refiner: Refiner | None = None, *, gated: bool = True
    ) -> ContactFormation:
        """ψ: the formation the recorded channels show, in its bands when a ``refiner`` of the
        task's refined channels is given (it keeps the bands' hysteresis: one per sequence)."""
        formation = formation_of(self.contacts(sample, gated=gated))
        return formation if refiner is None else refiner.refine(formation, self.channels(sample))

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
        if goal.pose is None:
            raise ValueError("a goal is contacts or a pose (validated on load)")
        pose = Pose2(*goal.pose.as_tuple())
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
