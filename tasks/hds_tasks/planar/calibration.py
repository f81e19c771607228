"""What the robot knows of where the fixed parts are: a calibration with a declared error,
refined online from contact events.

A trial's cell places every fixed part with a random error (the scene's
``variation.placement_error_m``); the robot does not know that placement. It knows a
**calibration** of it — the true placement seen through a camera from above, as in paper 1 —
with Gaussian errors of ``variation.calibration_error_m`` per axis and
``variation.calibration_error_deg`` in orientation (:func:`calibrate`). :class:`CellModel`
holds that belief as a :class:`~hds_tasks.planar.cell.PlanarCell`, which ψ and the controllers
read; the simulator's placement is used only to draw the calibration.

With the scene's ``localise_from_contacts`` the belief improves from contact events: while a
fixed part's force sensor is loaded, the moving part touches it, and the vertex–edge pairs
nearest each other (within a gate of the belief's uncertainty) must be at zero distance. Each
such sample is a measurement of the part's position error ``(dx, dy)`` with a Kalman update
(prior: the calibration's covariance), so a part touched along two directions is known to a few
hundredths of a millimetre. The nearest pair is taken as touching, and the contacts ψ
confirmed while they carry load; another candidate only where the force is more than those can
carry within their friction cones (the fewest contacts that explain the load: the friction of a
slide is not a second contact). Pairs that
push the same way cannot be told apart, so only the nearest is taken, and a part's orientation
stays as calibrated (which corner of an almost flush face touches is exactly what a force
cannot tell).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import scipy.optimize

from hds.planar import Part
from hds.planar.contacts import corner_sink_towards
from hds.spec.scene import SceneSpec
from hds_tasks.planar.cell import Array, PlanarCell, PlanarSample, has_mesh_pieces, placement

Pair = tuple[Part, int, bool, int]
"""A moving part, its feature index, whether that feature is the vertex, and the fixed part's
feature index (the edge, or the vertex)."""
LOADED_N = 0.5
"""A fixed part's sensor reading above this means it is being touched (a firmer gate than ψ's,
so that a measurement is a contact and not a graze)."""
MEASUREMENT_SIGMA_M = 1e-4
"""How far a touching vertex may read from the edge it touches (penetration of compliant
contacts)."""
MESH_SIGMA_M = 2e-4
"""... and in addition on a part built with convex mesh pieces: their faces collide where the
polygon has them, their corners (and a box's against them) are rounded
(:data:`hds_tasks.planar.cell.COLLISION_ROUNDING_M`) and touch up to a few tenths of a
millimetre inside."""
GATE_SIGMAS = 3.0
"""Pairs farther apart than this many standard deviations of the belief, plus the contact
tolerance, are not taken as the contact."""
FLOOR_SIGMA_M = 2e-5
"""The belief never becomes more certain than this (the measurements are not independent)."""
SPLIT_RIDGE = 1e-2
"""The weight of the contact forces' squares in a split of a load over candidate contacts: forces
of the load's size cost a hundredth of its square, a squeeze of the part between two walls at ten
times the load costs as much as leaving the whole load unexplained."""
STEP_M = 1e-5
"""Finite-difference step of the measurement Jacobian."""
CARRYING_FRACTION = 0.2
"""A force this fraction of the sensed one (at least ``LOADED_N``) is what a contact must carry:
a confirmed contact is taken when its share of a split over the candidates' normals is at least
this, another candidate only when the taken ones leave at least this much unexplained and it
explains that much more."""
PARALLEL_COS = math.cos(math.radians(10.0))
"""Candidate pairs whose contact normals are within 10° of each other push the part the same
way: the sensed force cannot tell which of them touches, so only the nearest is taken (two
corners of a face that is almost flush: the nearer one touches)."""
CORNER_MARGIN_M = 0.0
"""Only a vertex whose projection lies this far inside the edge (from both its ends) measures
the edge's position: a vertex at a corner may touch the corner, whose normal is ambiguous."""


def calibrate(
    scene: SceneSpec, true_offsets_m: Mapping[str, Sequence[float]], rng: np.random.Generator
) -> dict[str, list[float]]:
    """The robot's calibration of the fixed parts: the true placement with the scene's
    calibration errors drawn from ``rng`` (``[dx, dy, dθ]`` per part)."""
    sigma_m = scene.variation.calibration_error_m
    sigma_rad = math.radians(scene.variation.calibration_error_deg)
    believed = {}
    for part in scene.fixed:
        dx, dy, *turn = [*true_offsets_m.get(part.name, (0.0, 0.0))]
        error = rng.normal(0.0, 1.0, 3) * (sigma_m, sigma_m, sigma_rad)
        believed[part.name] = [
            float(dx + error[0]),
            float(dy + error[1]),
            float((turn[0] if turn else 0.0) + error[2]),
        ]
    return believed


def _edge_frame(part: Part, edge: int) -> tuple[Array, Array, float]:
    """An edge's start corner, unit outward normal and length (world frame)."""
    corners = part.world_vertices()
    i, j = part.polygon.edges[edge]
    along = corners[j] - corners[i]
    length = float(np.linalg.norm(along))
    return corners[i], np.array([along[1], -along[0]]) / length, length


def _distances(vertex_part: Part, edge_part: Part) -> tuple[Array, Array]:
    """The signed distance of every vertex of one part from every edge's line of another
    (vertices × edges; NaN where the vertex does not project inside the edge, ``CORNER_MARGIN_M``
    from its ends), and the edges' unit outward normals."""
    points = vertex_part.world_vertices()
    corners = edge_part.world_vertices()
    starts = corners[[i for i, _ in edge_part.polygon.edges]]
    alongs = corners[[j for _, j in edge_part.polygon.edges]] - starts
    lengths = np.linalg.norm(alongs, axis=1)
    tangents = alongs / lengths[:, None]
    normals = np.column_stack([tangents[:, 1], -tangents[:, 0]])
    relative = points[:, None, :] - starts[None, :, :]
    position = np.einsum("vek,ek->ve", relative, tangents)
    distance = np.einsum("vek,ek->ve", relative, normals)
    inside = (position >= CORNER_MARGIN_M) & (position <= lengths[None, :] - CORNER_MARGIN_M)
    return np.where(inside, distance, np.nan), normals


def _signed_distance(vertex_part: Part, vertex: int, edge_part: Part, edge: int) -> float | None:
    """The signed distance of a vertex from an edge's line (positive outside the edge's part),
    or None when the vertex does not project inside the edge (``CORNER_MARGIN_M`` from its
    ends)."""
    point = vertex_part.world_vertices()[vertex]
    start, outward, length = _edge_frame(edge_part, edge)
    along = np.array([-outward[1], outward[0]])
    position = float((point - start) @ along)
    if not CORNER_MARGIN_M <= position <= length - CORNER_MARGIN_M:
        return None
    return float((point - start) @ outward)


def _rounded_sink(
    vertex_part: Part, vertex: int, edge_part: Part, edge: int, rounding_m: float
) -> float:
    """How deep a vertex whose corner the simulator rounds by ``rounding_m`` lies inside the
    edge it presses on (:func:`hds.planar.contacts.corner_sink_towards`): a contact measures
    the edge there, not on the vertex."""
    if rounding_m <= 0.0:
        return 0.0
    _, outward, _ = _edge_frame(edge_part, edge)
    turn = vertex_part.pose.theta_rad
    local = np.array(
        [
            math.cos(turn) * -outward[0] + math.sin(turn) * -outward[1],
            -math.sin(turn) * -outward[0] + math.cos(turn) * -outward[1],
        ]
    )
    return corner_sink_towards(vertex_part.polygon.vertices, vertex, local, rounding_m)


class CellModel:
    """The robot's belief of the cell: calibrated placements, refined from contacts."""

    def __init__(
        self,
        scene: SceneSpec,
        offsets_m: Mapping[str, Sequence[float]],
        *,
        localise: bool | None = None,
    ) -> None:
        """``offsets_m`` is the calibration (``[dx, dy, dθ]`` per part); ``localise`` (default:
        the scene's ``localise_from_contacts``) switches the online refinement."""
        self.scene = scene
        self.localise = scene.localise_from_contacts if localise is None else localise
        self.estimate = {
            part.name: np.array([*offsets_m.get(part.name, (0.0, 0.0)), 0.0][:3], dtype=float)
            for part in scene.fixed
        }
        self.calibration_sigma_m = max(scene.variation.calibration_error_m, FLOOR_SIGMA_M)
        """The calibration's σ of each part's position (the belief before any contact)."""
        variance = self.calibration_sigma_m**2
        self.covariance = {name: np.eye(2) * variance for name in self.estimate}
        """Of each part's position error (dx, dy); its orientation stays as calibrated."""
        self._sigmas: dict[str, tuple[Array, float]] = {}
        self.friction = max(scene.friction, *scene.variation.friction)
        """The friction coefficient contact forces are explained with (the most the scene's
        variation allows: the robot does not know a cell's friction)."""
        self.measurement_sigma_m = {
            part.name: MEASUREMENT_SIGMA_M
            + (MESH_SIGMA_M if has_mesh_pieces(part.vertices) else 0.0)
            for part in scene.fixed
        }
        """How far a touching vertex may read from each part's edges."""
        self.updates = 0
        self.cell = self._cell()

    @classmethod
    def known(cls, cell: PlanarCell) -> CellModel:
        """A cell known exactly, never refined (a demonstration log's recording cell)."""
        return cls(cell.scene, cell.offsets_m(), localise=False)

    def _cell(self) -> PlanarCell:
        return PlanarCell(self.scene, {name: list(v) for name, v in self.estimate.items()})

    def offsets_m(self) -> dict[str, list[float]]:
        """The current belief of every part's placement error ``[dx, dy, dθ]``."""
        return {name: [float(v) for v in value] for name, value in self.estimate.items()}

    def observe(self, sample: PlanarSample, held: frozenset[frozenset[str]] = frozenset()) -> None:
        """Refine the belief from one sample (a no-op without localisation). ``held`` are the
        contacts of the state ψ is in: ψ confirmed them, so while their part is loaded they stay
        candidates within the calibration's own uncertainty, not only the refined belief's (a
        belief grown too certain must not lose a contact the robot still presses on)."""
        if not self.localise:
            return
        changed = False
        for name, force in sample.support_forces_n.items():
            if force > LOADED_N:
                changed |= self._update(name, sample, held)
        if changed:
            self.cell = self._cell()

    def sigmas_m(self) -> dict[str, float]:
        """Every part's standard deviation of position in the belief (its larger axis, m)."""
        return {name: self._sigma(name) for name in self.estimate}

    def uncertainty_m(self, part: str, *, prior: bool = False) -> float:
        """How far the belief may place part ``part``'s edges from where they are:
        ``GATE_SIGMAS`` of its position's σ (with ``prior``, the calibration's, before any
        contact refined it) plus ψ's tolerance."""
        sigma = self.calibration_sigma_m if prior else self._sigma(part)
        return GATE_SIGMAS * sigma + self.cell.contact_tolerance_m(part)

    def _sigma(self, name: str) -> float:
        """The belief's standard deviation of part ``name``'s position (its larger axis); kept
        until its covariance is replaced (a control step asks for it many times)."""
        covariance = self.covariance[name]
        kept = self._sigmas.get(name)
        if kept is not None and kept[0] is covariance:
            return kept[1]
        sigma = math.sqrt(float(np.max(np.linalg.eigvalsh(covariance))))
        self._sigmas[name] = (covariance, sigma)
        return sigma

    def _part(self, name: str, offset: Array) -> Part:
        spec = next(part for part in self.scene.fixed if part.name == name)
        nominal = next(part for part in self.cell.fixed if part.name == name)
        return nominal.at(placement(spec.vertices, [float(v) for v in offset]))

    def _pairs(
        self, name: str, sample: PlanarSample, held: frozenset[frozenset[str]]
    ) -> list[Pair]:
        """The vertex–edge pairs between the moving parts and part ``name`` that carry the
        measured load, of the pairs within the gate of the belief (for the ``held`` ones, of the
        calibration): the nearest pair, the ``held`` ones a split over the normals says carry
        load, and any other only while the force is more than those carry within their friction
        cones (added one at a time, first the one whose normal carries most of the load)."""
        fixed = self._part(name, self.estimate[name])
        tolerance = self.cell.contact_tolerance_m(name)
        gate = GATE_SIGMAS * self._sigma(name) + tolerance
        calibrated = GATE_SIGMAS * self.calibration_sigma_m + tolerance
        candidates: list[tuple[float, Pair, Array]] = []
        for moving in self.cell.moving_parts(sample.pose, sample.compression_m):
            # the moving vertices push the part inwards, against its edges' normals; the moving
            # edges push the part's vertices outwards, along their own normals
            for vertex_part, edge_part, moving_vertex in (
                (moving, fixed, True),
                (fixed, moving, False),
            ):
                distances, normals = _distances(vertex_part, edge_part)
                near = np.abs(distances) <= gate
                if held:
                    vertices = vertex_part.polygon.vertex_labels
                    edges = edge_part.polygon.edge_labels
                    for v, e in zip(*np.nonzero(np.abs(distances) <= calibrated), strict=True):
                        near[v, e] |= frozenset({vertices[v], edges[e]}) in held
                for v, e in zip(*np.nonzero(near), strict=True):
                    pair = (
                        (moving, int(v), True, int(e))
                        if moving_vertex
                        else (moving, int(e), False, int(v))
                    )
                    push = -normals[e] if moving_vertex else normals[e]
                    candidates.append((abs(float(distances[v, e])), pair, push))
        if not candidates:
            return []
        candidates.sort(key=lambda c: c[0])
        distinct: list[tuple[float, Pair, Array]] = []
        for candidate in candidates:  # a force cannot tell apart pairs pushing the same way
            if all(float(candidate[2] @ kept[2]) < PARALLEL_COS for kept in distinct):
                distinct.append(candidate)
        candidates = distinct
        force = np.asarray(sample.forces_n[name], dtype=float)
        carrying = max(LOADED_N, CARRYING_FRACTION * float(np.linalg.norm(force)))
        # the contacts ψ confirmed: carrying by the split over their normals alone (the
        # friction cones, at the most friction the scene allows, would let the nearest pair
        # explain a wedge's load by itself)
        frictionless, _ = _split(force, np.array([push for _, _, push in candidates]).T)
        taken = [
            index
            for index, (_, pair, _) in enumerate(candidates)
            if index == 0 or (_labels(pair, fixed) in held and frictionless[index] >= carrying)
        ]
        # any other pair only where those cannot carry the force within their friction cones
        # (at the most friction the scene allows): of several ways to explain a load, the one
        # with the fewest contacts (a slide's friction is not a second contact), each added the
        # one whose normal carries most of what is left (a load straight down is a face's under
        # it, not two walls' friction)
        pushes = [push for _, _, push in candidates]
        while True:
            residual = _unexplained(force, [pushes[k] for k in taken], self.friction)
            rest = [k for k in range(len(candidates)) if k not in taken]
            if residual < carrying or not rest:
                break
            best = min(
                rest, key=lambda k: _unexplained(force, [pushes[j] for j in [*taken, k]], 0.0)
            )
            if _unexplained(force, [pushes[j] for j in [*taken, best]], self.friction) > (
                residual - carrying
            ):
                break
            taken.append(best)
        return [candidates[k][1] for k in sorted(taken)]

    def _residuals(self, name: str, offset: Array, pairs: list[Pair]) -> Array:
        fixed = self._part(name, offset)
        values = []
        for moving, moving_index, moving_vertex, fixed_index in pairs:
            rounding = self.cell.corner_rounding_m(name, moving.name)
            if moving_vertex:
                distance = _signed_distance(moving, moving_index, fixed, fixed_index)
                sink = _rounded_sink(moving, moving_index, fixed, fixed_index, rounding)
            else:
                distance = _signed_distance(fixed, fixed_index, moving, moving_index)
                sink = _rounded_sink(fixed, fixed_index, moving, moving_index, rounding)
            values.append(0.0 if distance is None else distance + sink)
        return np.array(values)

    def _update(
        self, name: str, sample: PlanarSample, held: frozenset[frozenset[str]] = frozenset()
    ) -> bool:
        pairs = self._pairs(name, sample, held)
        if not pairs:
            return False
        estimate, covariance = self.estimate[name], self.covariance[name]
        predicted = self._residuals(name, estimate, pairs)
        jacobian = np.zeros((len(pairs), 2))
        for k in range(2):
            shifted = estimate.copy()
            shifted[k] += STEP_M
            jacobian[:, k] = (self._residuals(name, shifted, pairs) - predicted) / STEP_M
        noise = np.eye(len(pairs)) * self.measurement_sigma_m[name] ** 2
        gain = covariance @ jacobian.T @ np.linalg.inv(jacobian @ covariance @ jacobian.T + noise)
        self.estimate[name] = estimate - np.append(gain @ predicted, 0.0)
        updated = (np.eye(2) - gain @ jacobian) @ covariance
        self.covariance[name] = _floored(updated)
        self.updates += 1
        return True


def _split(force: Array, generators: Array) -> tuple[Array, float]:
    """A non-negative combination of the columns of ``generators`` (2 × G) that makes
    ``force``, and what of the force it leaves (N). Ridge-regularised (``SPLIT_RIDGE``): two
    almost opposite contacts could make any force by squeezing the part with forces far beyond
    it, which explains nothing."""
    count = generators.shape[1]
    stacked = np.vstack([generators, math.sqrt(SPLIT_RIDGE) * np.eye(count)])
    weights, _ = scipy.optimize.nnls(stacked, np.concatenate([force, np.zeros(count)]))
    return weights, float(np.linalg.norm(generators @ weights - force))


def _unexplained(force: Array, pushes: Sequence[Array], friction: float) -> float:
    """How much of ``force`` no non-negative combination of contacts pushing along ``pushes``
    within their friction cones (coefficient ``friction``) carries (N)."""
    generators = [
        push + side * friction * np.array([-push[1], push[0]])
        for push in pushes
        for side in (-1.0, 1.0)
    ]
    return _split(force, np.array(generators).T)[1]


def _labels(pair: Pair, fixed: Part) -> frozenset[str]:
    """A pair's feature labels (its vertex and its edge) with fixed part ``fixed``."""
    moving, moving_index, moving_vertex, fixed_index = pair
    if moving_vertex:
        return frozenset(
            {moving.polygon.vertex_labels[moving_index], fixed.polygon.edge_labels[fixed_index]}
        )
    return frozenset(
        {fixed.polygon.vertex_labels[fixed_index], moving.polygon.edge_labels[moving_index]}
    )


def _floored(covariance: Array) -> Array:
    """A covariance whose variances are at least the floor's (correlations kept)."""
    variances = np.diag(covariance)
    scale = np.sqrt(np.maximum(FLOOR_SIGMA_M**2, variances) / np.maximum(variances, 1e-30))
    floored: Array = covariance * np.outer(scale, scale)
    return floored
