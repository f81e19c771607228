"""The geometric model of a declared planar cell: its parts as labelled polygons, ψ from the
recorded channels, the dof ``A_i`` of a formation and the goal.

Channels (what a real cell records, and all ψ uses): the moving part's pose ``(x_m, y_m,
theta_rad)``, the compliant joint's compression (m, 0 without one) and the horizontal force
``(fx, fy)`` (N, world frame) on every fixed part's force sensor. A contact with a fixed part
counts while its sensor reads more than ``FORCE_THRESHOLD_N``; see :mod:`hds.planar.contacts`
for the vertex–edge rule and how near-flush faces are named.
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import shapely
from numpy.typing import NDArray

from hds.contacts import ContactFormation
from hds.planar import Part, PlanarContact, Polygon, Pose2, classify, formation_dof, formation_of
from hds.planar.decompose import as_rectangle, convex_pieces
from hds.refinement import Refiner
from hds.spec.scene import SceneSpec
from hds_tasks.planar.principal_contacts import Features, features_of, principal_contacts

Array = NDArray[np.float64]

FORCE_THRESHOLD_N = 0.05
BOX_TOLERANCE_M = 3e-4
"""ψ's default contact tolerance: boxes, and inset convex meshes, collide within 0.1 mm of their
polygons' faces (:data:`hds_tasks.planar.world.MESH_INSET_M`)."""
COLLISION_ROUNDING_M = 1e-3
"""How much the simulator rounds the corners of two parts in contact when either has a convex
mesh piece: PyBullet collides a convex mesh, and a box against one, through their 1 mm
collision margin (measured with 3.2.7: a mesh link rests 0.99 mm above a box at any angle; a
box's right-angled corner pressed on a chamfer at 45° lies 0.44 mm inside it, the 0.41 mm its
rounding cuts off). Meshes are inset by it, so faces are where the polygon has them; ψ lets a
corner lie inside a part by its rounding (:func:`hds.planar.contacts.corner_sinks`). Two boxes
collide exactly (a box–box detector without the margin)."""


def has_mesh_pieces(vertices: Sequence[Sequence[float]]) -> bool:
    """Whether a part's convex decomposition has a piece that is no rectangle: the simulator
    builds it as a convex mesh, not a box."""
    return _has_mesh_pieces(tuple(tuple(float(c) for c in vertex) for vertex in vertices))


@functools.cache
def _has_mesh_pieces(vertices: tuple[tuple[float, ...], ...]) -> bool:
    """:func:`has_mesh_pieces` once per outline: a belief's cell is rebuilt at every refined
    observation, and decomposing its parts again was a sixth of a trial's time."""
    pieces = convex_pieces(np.asarray(vertices, dtype=np.float64))
    return any(as_rectangle(piece) is None for piece in pieces)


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
        self._goal: ContactFormation | None = None
        self._goal_pose: Pose2 | None = None
        self._fixed_shape: shapely.Geometry | None = None
        self._features: Features | None = None
        self._convex: dict[str, bool] | None = None
        self._moving: tuple[tuple[float, float, float, float], list[Part]] | None = None
        self._labels: (
            tuple[
                tuple[float, float, float, float],
                tuple[dict[str, Array], dict[str, tuple[Part, int]]],
            ]
            | None
        ) = None
        moving_meshes = {moving.name: has_mesh_pieces(moving.vertices)}
        if moving.compliant is not None:
            moving_meshes[moving.compliant.name] = has_mesh_pieces(moving.compliant.vertices)
        tolerance = scene.contact_tolerance_m
        self._tolerance = {
            (name, part.name): BOX_TOLERANCE_M if tolerance is None else tolerance
            for name in moving_meshes
            for part in scene.fixed
        }
        self._rounding = {
            (name, part.name): COLLISION_ROUNDING_M
            if mesh or has_mesh_pieces(part.vertices)
            else 0.0
            for name, mesh in moving_meshes.items()
            for part in scene.fixed
        }

    @property
    def moving_radius_m(self) -> float:
        """The moving part's reach: the farthest of its vertices (and its compliant part's, at
        rest) from its origin, the point the stage's pose and turn are about."""
        shapes = [self.body] if self.compliant is None else [self.body, self.compliant]
        points = np.vstack([shape.vertices for shape in shapes])
        return float(np.max(np.linalg.norm(points, axis=1)))

    def vertex_contacts(self, pairs: Iterable[frozenset[str]]) -> set[tuple[str, str]]:
        """The vertex–vertex contacts ``pairs`` name, as ``(vertex, corner)``: a vertex on two
        adjacent edges of another part, at the corner they share."""
        ends = self._feature_map().ends
        touched: dict[str, set[str]] = {}
        for pair in pairs:
            edge = next((label for label in pair if label in ends), None)
            if edge is not None and len(pair) == 2:
                (vertex,) = pair - {edge}
                touched.setdefault(vertex, set()).add(edge)
        return {
            (vertex, shared)
            for vertex, edges in touched.items()
            for first, second in itertools.combinations(sorted(edges), 2)
            for shared in set(ends[first]) & set(ends[second])
        }

    def corner_pairs(self, pairs: Iterable[frozenset[str]]) -> frozenset[frozenset[str]]:
        """The pairs of ``pairs`` that name a vertex–vertex contact
        (:meth:`vertex_contacts`): the vertex on the corner's two edges, and the corner on the
        vertex's two edges. Such a contact is one point whose normal is no edge's: any
        direction between the two parts' faces there (a bar pivoting about its corner on a
        slot's edge)."""
        ends = self._feature_map().ends
        by_edge = {
            frozenset(pair): (edge, *(pair - {edge}))
            for pair in pairs
            if len(pair) == 2 and (edge := next((x for x in pair if x in ends), None))
        }
        meeting = self.vertex_contacts(by_edge)
        return frozenset(
            pair
            for pair, (edge, point) in by_edge.items()
            for vertex, corner in meeting
            if (point, corner) in ((vertex, ends[edge][0]), (vertex, ends[edge][1]))
            or (point, vertex) in ((corner, ends[edge][0]), (corner, ends[edge][1]))
        )

    def passing(self, formation: ContactFormation) -> bool:
        """Whether ``formation`` is one the moving part only passes through: free motion, or a
        corner of one part on a corner of another with both corners sticking out (two convex
        corners meet at one point, where neither part's face can hold the other: a corner
        slid off a block's edge over its corner). A visit of one counts after
        ``PASSING_DWELL_S`` (:mod:`hds_tasks.planar.segmentation`)."""
        if formation.is_free:
            return True
        convex = self._convex_corners()
        return any(
            convex.get(vertex, False) and convex.get(corner, False)
            for vertex, corner in self.vertex_contacts(formation.pairs)
        )

    def _convex_corners(self) -> dict[str, bool]:
        """Every vertex label of the scene with whether its corner sticks out."""
        if self._convex is None:
            polygons = [part.polygon for part in self.fixed] + [self.body]
            polygons += [] if self.compliant is None else [self.compliant]
            self._convex = {
                label: convex
                for polygon in polygons
                for label, convex in zip(
                    polygon.vertex_labels, polygon.convex_vertices, strict=True
                )
            }
        return self._convex

    def named_alike(
        self, seen: ContactFormation, names: Iterable[ContactFormation]
    ) -> ContactFormation:
        """``seen`` (a formation ψ reads), or the first formation of ``names`` that holds the
        same contacts named by other pairs (a face slid along a face, a corner on a corner:
        :func:`~hds_tasks.planar.principal_contacts.principal_contacts`); ``names``
        unrefined."""
        names = tuple(names)
        if seen.is_free or seen in names:
            return seen
        features = self._feature_map()
        together = self._together(seen)
        held = principal_contacts(seen.pairs, features, together)
        if held == seen.pairs:  # every pair a contact of its own: no other names
            return seen
        return next(
            (name for name in names if principal_contacts(name.pairs, features, together) == held),
            seen,
        )

    def _together(self, seen: ContactFormation) -> Callable[[str, str], bool]:
        """Whether two vertices are at one place as ψ reads ``seen``: one of them on both
        edges of the other's corner (:meth:`vertex_contacts`)."""
        corners = self.vertex_contacts(seen.pairs)
        return lambda a, b: (a, b) in corners or (b, a) in corners

    def _feature_map(self) -> Features:
        """Every edge label of the scene with its two end vertices' labels, and every vertex
        label with its edges' (once per cell)."""
        if self._features is None:
            polygons = [part.polygon for part in self.fixed] + [self.body]
            polygons += [] if self.compliant is None else [self.compliant]
            self._features = features_of(
                {
                    polygon.edge_labels[k]: (
                        polygon.vertex_labels[i],
                        polygon.vertex_labels[j],
                    )
                    for polygon in polygons
                    for k, (i, j) in enumerate(polygon.edges)
                }
            )
        return self._features

    def contact_tolerance_m(self, fixed: str, moving: str | None = None) -> float:
        """ψ's tolerance between fixed part ``fixed`` and moving part ``moving`` (the largest
        over the moving parts when None): the scene's, or derived from how both are built."""
        if moving is not None:
            return self._tolerance[(moving, fixed)]
        return max(value for (_, name), value in self._tolerance.items() if name == fixed)

    def corner_rounding_m(self, fixed: str, moving: str) -> float:
        """How much the simulator rounds the corners of fixed part ``fixed`` and moving part
        ``moving`` where they touch (:data:`COLLISION_ROUNDING_M`, or 0 for two boxes)."""
        return self._rounding[(moving, fixed)]

    def tolerance_of(self, contact: PlanarContact) -> float:
        """ψ's tolerance for the two parts of ``contact``."""
        if contact.edge_part in self.fixed_names:
            return self.contact_tolerance_m(contact.edge_part, contact.vertex_part)
        return self.contact_tolerance_m(contact.vertex_part, contact.edge_part)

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
        """The moving part (and its compliant part, ``compression_m`` along the axis); the
        last pose's, kept (one control step asks for them many times)."""
        key = (pose.x_m, pose.y_m, pose.theta_rad, compression_m)
        if self._moving is not None and self._moving[0] == key:
            return list(self._moving[1])
        parts = self._place_moving(pose, compression_m)
        self._moving = (key, parts)
        return list(parts)

    def _place_moving(self, pose: Pose2, compression_m: float) -> list[Part]:
        parts = [Part(self.scene.moving.name, self.body, pose)]
        if self.compliant is not None:
            shift = pose.rotation() @ (self.axis * compression_m)
            placed = Pose2(pose.x_m + shift[0], pose.y_m + shift[1], pose.theta_rad)
            parts.append(Part(self.compliant_name, self.compliant, placed))
        return parts

    def clearances_m(self, poses: Array, compressions_m: Array) -> Array:
        """For each pose (rows ``x, y, θ``, world) and compression of the moving part: how far
        the moving parts are from the nearest fixed part (m; 0 where they touch or overlap)."""
        if self._fixed_shape is None:
            self._fixed_shape = shapely.union_all(
                [shapely.Polygon(part.world_vertices()) for part in self.fixed]
            )
        nearest = np.full(len(poses), np.inf)
        for k, (x, y, theta) in enumerate(poses):
            for part in self.moving_parts(Pose2(x, y, theta), float(compressions_m[k])):
                outline = shapely.Polygon(part.world_vertices())
                nearest[k] = min(nearest[k], shapely.distance(outline, self._fixed_shape))
        return nearest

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
            for fixed in loaded:
                tolerance = self.contact_tolerance_m(fixed.name, part.name)
                rounding = self.corner_rounding_m(fixed.name, part.name)
                found += classify(part, [fixed], tolerance, rounding)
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

    def _edges(self, sample: PlanarSample) -> dict[str, tuple[Part, int]]:
        """Every edge label of the placed parts (the moving ones at the sensed pose): its part
        and index (read-only)."""
        return self._labelled(sample)[1]

    def _vertices(self, sample: PlanarSample) -> dict[str, Array]:
        """Every vertex label of the placed parts (the moving ones at the sensed pose): where
        it is (world; read-only)."""
        return self._labelled(sample)[0]

    def _labelled(
        self, sample: PlanarSample
    ) -> tuple[dict[str, Array], dict[str, tuple[Part, int]]]:
        """The vertex and edge maps of :meth:`_vertices` and :meth:`_edges`, the last pose's
        kept (a control step asks for them many times)."""
        key = (sample.pose.x_m, sample.pose.y_m, sample.pose.theta_rad, sample.compression_m)
        if self._labels is not None and self._labels[0] == key:
            return self._labels[1]
        parts = [*self.fixed, *self.moving_parts(sample.pose, sample.compression_m)]
        vertices = {
            label: point
            for part in parts
            for label, point in zip(part.polygon.vertex_labels, part.world_vertices(), strict=True)
        }
        edges = {
            label: (part, index)
            for part in parts
            for index, label in enumerate(part.polygon.edge_labels)
        }
        self._labels = (key, (vertices, edges))
        return vertices, edges

    def _press(self, part: Part, index: int) -> Array:
        """The unit direction in which the moving part closes a pair on edge ``index`` of
        ``part``: into a fixed edge, or along a moving edge's outward normal."""
        i, j = part.polygon.edges[index]
        corners = part.world_vertices()
        along = corners[j] - corners[i]
        outward: Array = np.array([along[1], -along[0]]) / np.linalg.norm(along)
        return outward if part.name in self.scene.moving_names() else -outward

    def press_directions(
        self, sample: PlanarSample, pairs: Iterable[frozenset[str]]
    ) -> list[Array]:
        """For each vertex–edge pair (in contact or not), the unit direction in the plane in
        which the moving part at the sensed pose must move to close it: into a fixed edge
        (against its outward normal), or with a moving edge towards a fixed vertex (along the
        edge's outward normal)."""
        edges = self._edges(sample)
        found = []
        for pair in sorted(pairs, key=sorted):  # an order that does not depend on str hashes
            edge = next((label for label in pair if label in edges), None)
            if edge is not None:
                found.append(self._press(*edges[edge]))
        return found

    def facing(self, sample: PlanarSample, pairs: Iterable[frozenset[str]]) -> list[bool]:
        """For each vertex–edge pair (sorted as :meth:`press_directions` returns them): whether
        the vertex faces the edge, its projection inside the edge by more than ψ's tolerance
        from either end (at the sensed pose). A vertex at an end is at the corner there (a
        vertex–vertex contact, whose normal is no edge's), one past it has slid off the edge."""
        edges = self._edges(sample)
        vertices = self._vertices(sample)
        found = []
        for pair in sorted(pairs, key=sorted):
            edge = next((label for label in pair if label in edges), None)
            if edge is None:
                continue
            (vertex,) = pair - {edge}
            part, index = edges[edge]
            i, j = part.polygon.edges[index]
            corners = part.world_vertices()
            along = corners[j] - corners[i]
            length = float(np.linalg.norm(along))
            position = float((vertices[vertex] - corners[i]) @ along) / length
            fixed = next(
                p.name
                for p in self.fixed
                if p.polygon is part.polygon or vertex in p.polygon.vertex_labels
            )
            margin = self.contact_tolerance_m(fixed)
            found.append(margin < position < length - margin)
        return found

    def pair_points(self, sample: PlanarSample, pairs: Iterable[frozenset[str]]) -> list[Array]:
        """For each vertex–edge pair (sorted as :meth:`press_directions` returns them): where
        the contact is, the vertex's position (world, the moving parts at the sensed pose)."""
        vertices = self._vertices(sample)
        edges = self._edges(sample)
        found = []
        for pair in sorted(pairs, key=sorted):
            edge = next((label for label in pair if label in edges), None)
            if edge is not None:
                (vertex,) = pair - {edge}
                found.append(np.asarray(vertices[vertex], dtype=np.float64))
        return found

    def gaps(
        self,
        sample: PlanarSample,
        pairs: Iterable[frozenset[str]],
        inset_m: Mapping[str, float] | None = None,
    ) -> list[tuple[float, Array, str]]:
        """For each vertex–edge pair (pairs naming no edge are left out): how far the vertex is
        from the edge segment at the sensed pose (m), and the unit direction in the plane in
        which the moving part must move to close that gap (towards the segment's nearest point;
        for a pair in contact or past the edge, 0 and the press direction of
        :meth:`press_directions`), and the fixed part the pair is on.

        ``inset_m`` (per fixed part): for a pair not in contact, the point aimed at on the edge
        is kept this far inside the edge's ends (at most a quarter of its length), so that an
        approach does not aim at a corner it cannot locate better than that."""
        edges = self._edges(sample)
        moving = set(self.scene.moving_names())
        found = []
        for pair in sorted(pairs, key=sorted):
            edge = next((label for label in pair if label in edges), None)
            if edge is None:
                continue
            (vertex,) = pair - {edge}
            part, index = edges[edge]
            vertex_part = next(p for p, _ in edges.values() if vertex in p.polygon.vertex_labels)
            point = vertex_part.world_vertices()[vertex_part.polygon.vertex_labels.index(vertex)]
            i, j = part.polygon.edges[index]
            corners = part.world_vertices()
            along = corners[j] - corners[i]
            length = float(np.linalg.norm(along))
            projected = float((point - corners[i]) @ along) / length**2
            t = float(np.clip(projected, 0.0, 1.0))
            towards = corners[i] + t * along - point
            if vertex_part.name not in moving:
                towards = -towards  # the moving edge goes to the fixed vertex
            gap = float(np.linalg.norm(towards))
            press = self._press(part, index)
            fixed = part.name if part.name not in moving else vertex_part.name
            inside = 0.0 < t < 1.0  # the vertex faces the edge, not one of its ends
            if gap < 1e-6 or (inside and float(towards @ press) < 0):  # touching, or past it
                found.append((0.0, press, fixed))
                continue
            margin = min((inset_m or {}).get(fixed, 0.0) / length, 0.25)
            if margin > 0.0 and not margin <= projected <= 1.0 - margin:
                aimed = corners[i] + float(np.clip(projected, margin, 1.0 - margin)) * along
                towards = aimed - point if vertex_part.name in moving else point - aimed
                gap = float(np.linalg.norm(towards))
            found.append((gap, towards / gap, fixed))
        return found

    def flush_turn(self, sample: PlanarSample, pairs: Iterable[frozenset[str]]) -> float | None:
        """The turn of the moving part (rad, within ±90°) that lays flush the faces ``pairs``
        name: two vertices of one part on one edge of the other are a face on that edge, and
        the part must turn until the face is parallel to the edge. None when no two pairs name
        a face; the mean turn when several do."""
        turns = [turn for _, _, turn in self.face_turns(sample, pairs)]
        return None if not turns else float(np.mean(turns))

    def face_turns(
        self, sample: PlanarSample, pairs: Iterable[frozenset[str]]
    ) -> list[tuple[str, tuple[str, ...], float]]:
        """Per face ``pairs`` name (vertices of one part on one edge of the other, at least
        two): the edge, the vertices, and the turn of the moving part that lays the face flush
        (as :meth:`flush_turn`)."""
        parts = [*self.fixed, *self.moving_parts(sample.pose, sample.compression_m)]
        moving = set(self.scene.moving_names())
        owner = {
            label: part
            for part in parts
            for label in (*part.polygon.vertex_labels, *part.polygon.edge_labels)
        }
        by_edge: dict[str, set[str]] = {}
        for pair in pairs:
            edge = next((label for label in pair if _is_edge(owner, label)), None)
            if edge is not None:
                by_edge.setdefault(edge, set()).update(pair - {edge})
        faces = []
        for edge, vertices in sorted(by_edge.items()):
            if len(vertices) < 2:
                continue
            edge_part = owner[edge]
            face = _face(owner, sorted(vertices))
            if face is None:
                continue
            edge_angle = _edge_angle(edge_part, edge)
            turn = math.remainder(edge_angle - face, math.pi)
            faces.append(
                (edge, tuple(sorted(vertices)), turn if edge_part.name not in moving else -turn)
            )
        return faces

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
        """ψ: the state's formation the recorded channels show — the goal formation wherever
        :meth:`reaches_goal` says the goal holds, in its bands when a ``refiner`` of the task's
        refined channels is given (it keeps the bands' hysteresis: one per sequence)."""
        return self.as_state(self.contact_formation(sample, gated=gated), sample, refiner)

    def contact_formation(self, sample: PlanarSample, *, gated: bool = True) -> ContactFormation:
        """Every vertex–edge pair in contact in ``sample``, as it is (no goal, no bands)."""
        return formation_of(self.contacts(sample, gated=gated))

    def as_state(
        self, formation: ContactFormation, sample: PlanarSample, refiner: Refiner | None = None
    ) -> ContactFormation:
        """The formation of the state ``formation`` seen in ``sample`` belongs to: the goal
        formation where the goal holds, else ``formation`` in its bands."""
        if self.reaches_goal(formation, sample.pose):
            formation = self.goal_formation()
        return formation if refiner is None else refiner.refine(formation, self.channels(sample))

    def reaches_goal(self, formation: ContactFormation, pose: Pose2) -> bool:
        """Whether ``formation`` at ``pose`` is the goal: for a goal given as contacts, when it
        holds every declared contact (incidental ones besides do not matter); for a pose goal,
        when it is in contact with the pose within the goal's tolerance."""
        goal = self.goal_formation()
        if self.scene.goal.contacts is not None:
            return goal.pairs <= formation.pairs
        return not formation.is_free and self.at_goal_pose(pose)

    def dof(self, sample: PlanarSample, *, gated: bool = True) -> int:
        """``A_i`` of the formation in ``sample``, from its contact constraints."""
        moving = self.moving_parts(sample.pose, sample.compression_m)
        return formation_dof(moving, self.fixed, self.contacts(sample, gated=gated))

    def goal_formation(self) -> ContactFormation:
        """The goal state's formation: the declared contacts, or for a pose goal the nearest
        contacts at the goal pose in the nominal cell (geometry, the compliant part extended:
        those within the scene's contact tolerance of the closest one, which validation puts
        within the goal's tolerance), the same whatever this cell's placements."""
        if self._goal is None:
            self._goal = self._goal_formation()
        return self._goal

    def _goal_formation(self) -> ContactFormation:
        goal = self.scene.goal
        if goal.contacts is not None:
            return ContactFormation.of(goal.pairs())
        return formation_of(self._pose_goal_contacts()[1])

    def _pose_goal_contacts(self) -> tuple[PlanarCell, list[PlanarContact]]:
        """The nominal cell and a pose goal's contacts in it (:meth:`goal_formation`)."""
        goal = self.scene.goal
        if goal.pose is None:
            raise ValueError("a goal is contacts or a pose (validated on load)")
        pose = Pose2(*goal.pose.as_tuple())
        nominal = self if not any(map(any, self._offsets.values())) else PlanarCell(self.scene)
        near = [
            contact
            for part in nominal.moving_parts(pose)
            for contact in classify(part, nominal.fixed, goal.tolerance_m)
        ]
        if not near:
            return nominal, []
        closest = min(contact.distance_m for contact in near)
        return nominal, [c for c in near if c.distance_m <= closest + nominal.tolerance_of(c)]

    def goal_pose(self) -> Pose2 | None:
        """A pose goal where this cell's parts are (None for a contacts goal): the declared
        pose, which rests against fixed parts of the nominal cell, moved as those parts are
        displaced here. Each goal contact keeps its depth (the moving part moves along the
        contact's normal as the fixed part does at the contact); along what no contact fixes
        it moves with the mean motion of the parts it touches, so a goal against one part
        moves rigidly with that part, and one in a corner of two independently placed parts
        follows each part across its own face (to first order in the parts' turns)."""
        goal = self.scene.goal.pose
        if goal is None:
            return None
        declared = Pose2(*goal.as_tuple())
        if self._goal_pose is None:
            self._goal_pose = self._displaced(declared)
        return self._goal_pose

    def _displaced(self, declared: Pose2) -> Pose2:
        nominal, contacts = self._pose_goal_contacts()
        moving = set(self.scene.moving_names())
        touched = sorted(
            {c.edge_part if c.vertex_part in moving else c.vertex_part for c in contacts}
        )
        if not touched:
            return declared
        centre = np.array([declared.x_m, declared.y_m])
        motions = [self.placement(name) for name in touched]
        prior = np.array(
            [
                *np.mean([motion.apply(centre[None, :])[0] - centre for motion in motions], 0),
                np.mean([motion.theta_rad for motion in motions]) * self.moving_radius_m,
            ]
        )
        vertices, edges = nominal._labelled(PlanarSample(0.0, declared, 0.0))
        rows, depths = [], []
        for contact in contacts:
            part, index = edges[contact.edge]
            i, j = part.polygon.edges[index]
            along = part.world_vertices()[j] - part.world_vertices()[i]
            normal = np.array([-along[1], along[0]]) / np.linalg.norm(along)
            point = vertices[contact.vertex]
            fixed = contact.edge_part if contact.vertex_part in moving else contact.vertex_part
            shift = self.placement(fixed).apply(point[None, :])[0] - point
            arm = point - centre
            turn = float(normal @ np.array([-arm[1], arm[0]])) / self.moving_radius_m
            rows.append([normal[0], normal[1], turn])
            depths.append(float(normal @ shift))
        matrix = np.array(rows)
        correction = np.linalg.lstsq(matrix, np.array(depths) - matrix @ prior, rcond=None)[0]
        dx, dy, turn = prior + correction
        return Pose2(
            declared.x_m + float(dx),
            declared.y_m + float(dy),
            declared.theta_rad + float(turn) / self.moving_radius_m,
        )

    def at_goal_pose(self, pose: Pose2) -> bool:
        """Whether ``pose`` is within a pose goal's tolerance of :meth:`goal_pose` (always
        true for a formation)."""
        goal = self.goal_pose()
        if goal is None:
            return True
        tolerance = self.scene.goal
        heading = math.remainder(pose.theta_rad - goal.theta_rad, math.tau)
        return (
            math.hypot(pose.x_m - goal.x_m, pose.y_m - goal.y_m) <= tolerance.tolerance_m
            and abs(math.degrees(heading)) <= tolerance.tolerance_deg
        )


def _is_edge(owner: Mapping[str, Part], label: str) -> bool:
    return label in owner and label in owner[label].polygon.edge_labels


def _edge_angle(part: Part, label: str) -> float:
    """The direction of edge ``label`` of a placed part (rad)."""
    i, j = part.polygon.edges[part.polygon.edge_labels.index(label)]
    corners = part.world_vertices()
    along = corners[j] - corners[i]
    return math.atan2(float(along[1]), float(along[0]))


def _face(owner: Mapping[str, Part], vertices: Sequence[str]) -> float | None:
    """The direction (rad) of the line through the two farthest apart of ``vertices``, when
    they are vertices of one part; None otherwise."""
    parts = {owner[label].name for label in vertices}
    if len(parts) != 1:
        return None
    part = owner[vertices[0]]
    corners = part.world_vertices()
    points = [corners[part.polygon.vertex_labels.index(label)] for label in vertices]
    a, b = max(
        ((p, q) for k, p in enumerate(points) for q in points[k + 1 :]),
        key=lambda pq: float(np.linalg.norm(pq[1] - pq[0])),
    )
    return math.atan2(float(b[1] - a[1]), float(b[0] - a[0]))
