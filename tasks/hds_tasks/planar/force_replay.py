"""The force DEC on a planar cell: the paper's replay, with the demonstrator's push.

In every state the stage replays the demonstrator's relative motion (:mod:`replay`) through the
:class:`~hds.control.force.ForceController`:

- **the state's contacts the next state keeps** (their normals, from the geometry at the sensed
  pose in the robot's belief of the cell; a contact the next state drops is left to the
  replay): where the demonstrator pressed on one with ``PUSH_FORCE_N`` or more at
  some moment of the segment, the robot presses along it with the demonstrated component at
  this moment (or where that was a lighter touch, at the nearest moment it was not, so the
  contact holds), wherever its entry happened
  and wherever the parts are in this cell; where the demonstrator barely touched it, the replay
  runs along it as recorded. Either way the force along it is capped at what the demonstration
  shows there (``FORCE_MARGIN`` times its peak plus ``FORCE_MARGIN_N``), not at the stage's
  limit. Along the contacts (the tangent directions) the replay keeps tracking the demonstrated
  course, so a pivot or a slide goes where the demonstrator's did. Where none of the state's
  contacts is found at the sensed pose, the demonstrated push's own direction is pressed;
- **the contacts the segment expects** (the pairs of the next state the current one lacks):
  those made already (within ``TOUCH_M`` in the robot's belief, their part's sensor loaded) are
  pressed with the
  demonstrated push along them; while the nearest of the others is more than ``NEAR_M`` away
  the replay runs at its own speed (past the end of the replayed motion, the robot moves on
  towards them at ``GUARDED_SPEED_M_S``); within ``NEAR_M`` it approaches at
  ``GUARDED_SPEED_M_S``, slowing as the load on the nearest one's part rises above what it was
  when the guarded approach began (what the contacts held there press already). The approach
  goes along the step that closes every expected gap at once while keeping the contacts made
  (least squares over their directions, refined by Gauss–Newton at the pose it leads to): into
  the seat between two flanks, not onto the nearer flank or the corner at its top. It aims
  ``SEAT_SIGMAS`` standard deviations of the robot's belief of a part inside the ends of the
  part's edges, and in free motion it is the whole translation, straight to that seat: a bar
  dropped into a slot with a millimetre to spare lands clear of the walls, not on their corners;
- **leaving**: in a state none of whose contacts the next state keeps, the whole force is
  capped at the segment's demonstrated peak (``FORCE_MARGIN`` × it + ``FORCE_MARGIN_N``), so
  the replay slides off the contact it leaves (a chamfer into a slot) instead of jamming on it
  where the cell differs;
- **patience**: a segment times out ``FORCE_HOLD_S`` after the replayed motion ends, unless the
  expected contact is still getting closer (by ``PROGRESS_M`` within ``FORCE_HOLD_S``): a long
  slide at the guarded speed is waited for, a jam is not.

This is the force control paper 1's robot lacked.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from hds.contacts import ContactFormation
from hds.context import RunContext
from hds.control.force import ForceController, ForceLimits, ForceReference
from hds.planar import Pose2
from hds.runtime import TIMEOUT
from hds_tasks.planar.calibration import CellModel
from hds_tasks.planar.cell import FORCE_THRESHOLD_N, Array, PlanarCell, PlanarSample
from hds_tasks.planar.replay import TAIL_S, ReplayController, ReplaySegment

PUSH_FORCE_N = 0.3
"""A contact is force-controlled where the demonstrator pressed on it at least this hard."""
GUARDED_SPEED_M_S = 0.01
"""Speed of the guarded approach towards the contact a segment expects."""
NEAR_M = 0.003
"""Within this gap of the expected contact the approach is guarded."""
TOUCH_M = 3e-4
"""An expected contact this close in the robot's belief, on a part whose sensor reads more than
ψ's gate (``FORCE_THRESHOLD_N``), is made: it is pressed as the state's own contacts are, and
the approach goes on to close the others."""
LINES_RCOND = 0.05
"""Directions of expected contacts closer than this (relative singular value: within about 6°)
are one constraint in the approach step (the two ends of a flush face), not a near-singular
pair."""
SEAT_SIGMAS = 2.0
"""The approach aims this many standard deviations of the belief of a part's position inside
the ends of the part's edges it expects to touch (a bar dropped into a slot with a millimetre to
spare lands clear of the slot's walls, not on their corners)."""
SEAT_ITERATIONS = 5
SEAT_TOLERANCE_M = 1e-5
"""The Gauss–Newton refinement of the approach's seat stops after this many iterations, or once a
correction is smaller than this."""
PROGRESS_M = 2e-4
"""The expected contact counts as getting closer when its gap shrinks by this much."""
FORCE_MARGIN = 1.5
FORCE_MARGIN_N = 1.0
"""The force along a contact is capped at ``FORCE_MARGIN`` × the demonstrated peak along it
+ ``FORCE_MARGIN_N``."""
FORCE_HOLD_S = 2.0
"""How long past a segment's end (or past the last approach to the expected contact) the force
DEC keeps pushing for the event (the replay: its ``HOLD_S``)."""
ACCELERATION_PER_S = 250.0
"""Acceleration limits: the velocity limits times this (1/s)."""
ADMITTANCE_M_S_N = 2.5e-4
"""The force loop's gain: k_e·dt·K_a = 0.21 at 480 Hz with the contact stiffness below."""
DEFAULT_STIFFNESS_N_M = 1e5
"""The contact stiffness assumed when the scene's contacts are rigid."""
CONTACT_POINTS = 4
"""PyBullet applies a link's contact stiffness at every contact point and a face pressed flush
has up to four: the stiffness the force loop meets is up to this many times the scene's
(measured: 10 N pressed a flush face 0.035 mm in at 1e5 N/m)."""


def planar_force_controller(
    max_velocity: Array,
    dt_s: float,
    force_limit_n: float,
    stiffness_n_m: float | None,
    solver: str = "daqp",
) -> ForceController:
    limits = ForceLimits(max_velocity, max_velocity * ACCELERATION_PER_S, force_limit_n)
    return ForceController(
        3,
        dt_s,
        limits,
        solver=solver,
        admittance_m_s_n=ADMITTANCE_M_S_N,
        stiffness_n_m=CONTACT_POINTS * (stiffness_n_m or DEFAULT_STIFFNESS_N_M),
    )


def applied_force(observation: PlanarSample) -> Array:
    """The force the stage applies to the fixed parts, in its (x, y, θ) command frame."""
    total = np.sum([force for force in observation.forces_n.values()], axis=0)
    return np.array([total[0], total[1], 0.0])


@dataclass
class _Approach:
    """The progress towards the contact the current segment expects, since entry."""

    entry_s: float
    gap_m: float = math.inf
    progress_s: float = 0.0
    baseline_n: dict[str, Array] = field(default_factory=dict)
    """Each part's load when the guarded approach towards a contact on it began: what the
    contacts the robot holds there already press (the load that counts is the rise above it)."""


@dataclass
class _Rows:
    """Force-controlled or force-capped directions in the plane, and their data."""

    rows: list[Array] = field(default_factory=list)
    targets: list[float] = field(default_factory=list)
    caps: list[float] = field(default_factory=list)
    pressed: list[bool] = field(default_factory=list)
    """Whether each row is force-controlled (else replayed with its force capped)."""

    def add(self, row: Array, target: float, cap: float, pressed: bool) -> None:
        self.rows.append(row)
        self.targets.append(target)
        self.caps.append(cap)
        self.pressed.append(pressed)


def _orthogonal(direction: Array, rows: Sequence[Array]) -> Array | None:
    """``direction`` without its components along the orthonormal ``rows``, made unit; None
    when little of it is left (it is what the rows constrain already)."""
    for row in rows:
        direction = direction - row * float(row @ direction)
    norm = float(np.linalg.norm(direction))
    return None if norm < 0.3 else direction / norm


def _pressing(series: Array, time_s: Array, elapsed_s: float) -> float:
    """The demonstrated press along a contact ``elapsed_s`` into the segment, or where it was
    weaker than ``PUSH_FORCE_N`` (a light touch while sliding), the press at the nearest moment
    it was not: the robot keeps the contact closed as the demonstrator did when pressing."""
    now = float(np.interp(elapsed_s, time_s, series))
    if now >= PUSH_FORCE_N:
        return now
    strong = np.flatnonzero(series >= PUSH_FORCE_N)
    return float(series[strong[np.argmin(np.abs(time_s[strong] - elapsed_s))]])


def seat_step(
    cell: PlanarCell,
    observation: PlanarSample,
    pairs: Sequence[frozenset[str]],
    made: Sequence[bool],
    held: Sequence[Array],
    step: Array,
    inset_m: Mapping[str, float] | None,
) -> Array:
    """The translation to the seat of the expected ``pairs`` (sorted, as :meth:`PlanarCell.gaps`
    returns them; ``made`` says which are closed already): ``step`` (the least-squares step that
    closes the open gaps and keeps the ``held`` directions, linearised at the sensed pose)
    refined by Gauss–Newton on the gaps at the pose it leads to, until a correction is smaller
    than ``SEAT_TOLERANCE_M``. Linearised where a vertex is still beyond the end of its edge,
    the step aims at the edge's end (the corner of a post, not its flank); the refined one aims
    at where the vertex will touch."""
    pose = observation.pose
    for _ in range(SEAT_ITERATIONS):
        moved = replace(
            observation,
            pose=Pose2(pose.x_m + float(step[0]), pose.y_m + float(step[1]), pose.theta_rad),
        )
        gaps = cell.gaps(moved, pairs, inset_m)
        lines = [*held, *(direction for _, direction, _ in gaps)]
        wanted = [0.0] * len(held) + [
            0.0 if done else gap for (gap, _, _), done in zip(gaps, made, strict=True)
        ]
        correction = np.linalg.lstsq(np.array(lines), np.array(wanted), rcond=LINES_RCOND)[0]
        step = step + correction
        if float(np.linalg.norm(correction)) < SEAT_TOLERANCE_M:
            break
    return step


class ForceReplayController(ReplayController):
    """φ: the replay with the state's contacts force-controlled and a guarded approach to the
    expected one (see the module docstring)."""

    def __init__(
        self,
        segments: Sequence[ReplaySegment],
        schedule: Sequence[ReplaySegment] = (),
        *,
        max_velocity: Array,
        controller: ForceController,
        cell: CellModel,
    ) -> None:
        """``cell`` is the robot's belief of the cell (its contacts' normals are read there)."""
        super().__init__(segments, schedule, max_velocity=max_velocity, hold_s=FORCE_HOLD_S)
        self.controller = controller
        self.cell = cell
        self._approach = _Approach(-1.0)

    def reference(self, context: RunContext, observation: PlanarSample) -> ForceReference:
        """The step's reference: tangential tracking of the replay, the state's contacts
        pressed (or capped) as demonstrated, the expected contact approached."""
        rate, tracking = self.feedforward_and_tracking(context, observation)
        nominal = rate + tracking
        segment = self.segment(context)
        if segment is None:
            return ForceReference(nominal)
        elapsed = context.time_s - context.state_entry_time_s
        applied = applied_force(observation)[:2]
        target = context.automaton.state(segment.target).formation.unrefined
        rows = self._held(context, observation, segment, elapsed, target)
        expected = target.pairs - context.formation.unrefined.pairs
        motion = nominal.copy()
        for row, pressed in zip(rows.rows, rows.pressed, strict=True):
            if pressed:  # the force loop moves along it, not the replay
                motion[:2] -= row * float(row @ motion[:2])
        if expected:
            motion = self._approach_step(
                context, observation, segment, elapsed, expected, rows, motion
            )
        turn = self.cell.cell.flush_turn(observation, target.pairs)
        if turn is not None:  # lay the next state's faces flush, in the robot's belief
            limit = float(self.max_velocity[2])
            motion[2] = float(np.clip(self.gain_per_s * turn, -limit, limit))
        if not rows.rows:
            cap = self._leaving_cap(context, segment, target)
            return ForceReference(motion, magnitude_limit_n=cap)
        normals = np.array(rows.rows)
        measured = normals @ applied
        return ForceReference(
            motion,
            np.hstack([normals, np.zeros((len(normals), 1))]),
            np.where(rows.pressed, rows.targets, measured),
            np.full(len(normals), float(np.linalg.norm(self.max_velocity[:2]))),
            np.maximum(rows.caps, 1.1 * measured + FORCE_MARGIN_N),  # room to back off
        )

    @staticmethod
    def _leaving_cap(
        context: RunContext, segment: ReplaySegment, target: ContactFormation
    ) -> float | None:
        """In contact with nothing the next state keeps, the whole force is capped at what the
        demonstration shows in the segment: the replay slides off the contacts it leaves (a
        chamfer into a slot) instead of jamming on them where the cell differs."""
        formation = context.formation.unrefined
        if formation.is_free or formation.pairs & target.pairs:
            return None
        return FORCE_MARGIN * segment.peak_load_n + FORCE_MARGIN_N

    def _held(
        self,
        context: RunContext,
        observation: PlanarSample,
        segment: ReplaySegment,
        elapsed: float,
        target: ContactFormation,
    ) -> _Rows:
        """The state's contacts' normals (orthonormal, pointing into the fixed parts): pressed
        as demonstrated where the demonstrator pressed on them, else replayed; capped at the
        demonstrated peak with a margin."""
        found = _Rows()
        if context.formation.is_free:
            return found
        kept = ContactFormation.of(context.formation.unrefined.pairs & target.pairs)
        if not kept.pairs:  # the next state leaves every contact: nothing to hold
            return found
        normals = self.cell.cell.push_directions(observation, kept)
        if not normals:  # none of them where the robot believes: the demonstrated push's way
            push = segment.push_at(elapsed, PUSH_FORCE_N)
            if push is not None:
                magnitude = float(np.linalg.norm(push))
                cap = FORCE_MARGIN * magnitude + FORCE_MARGIN_N
                found.add(push / magnitude, magnitude, cap, True)
            return found
        _, values, basis = np.linalg.svd(np.array(normals))
        demonstrated = segment.load_n
        for row in basis[: int(np.sum(values > 1e-6 * values[0]))]:
            if float(np.mean(np.array(normals) @ row)) < 0:
                row = -row  # into the contacts
            series = demonstrated @ row
            peak = max(float(series.max()), 0.0)
            cap = FORCE_MARGIN * peak + FORCE_MARGIN_N
            if peak >= PUSH_FORCE_N:
                found.add(row, _pressing(series, segment.time_s, elapsed), cap, True)
            else:
                found.add(row, 0.0, cap, False)
        return found

    def _approach_step(
        self,
        context: RunContext,
        observation: PlanarSample,
        segment: ReplaySegment,
        elapsed: float,
        expected: frozenset[frozenset[str]],
        rows: _Rows,
        motion: Array,
    ) -> Array:
        """The motion that closes the expected contacts not yet made, the ones made already added
        to ``rows`` to be pressed; records the approach's progress for the patience."""
        replaying = elapsed < segment.duration_s - TAIL_S
        onwards = context.formation.is_free and not replaying  # past the replay, in free motion
        inset = (  # aimed clear of the ends of the edges it expects to touch
            {part: SEAT_SIGMAS * sigma for part, sigma in self.cell.sigmas_m().items()}
            if onwards
            else None
        )
        gaps = self.cell.cell.gaps(observation, expected, inset)
        if not gaps:
            return motion
        demonstrated = segment.load_n
        loads = observation.support_forces_n
        made = [
            gap <= TOUCH_M and loads.get(part, 0.0) > FORCE_THRESHOLD_N for gap, _, part in gaps
        ]
        for (_, direction, _), done in zip(gaps, made, strict=True):
            free = _orthogonal(direction, rows.rows)
            if done and free is not None:  # made already: pressed, as the state's own contacts
                target = max(float(np.max(demonstrated @ free, initial=0.0)), PUSH_FORCE_N)
                rows.add(free, target, FORCE_MARGIN * target + FORCE_MARGIN_N, True)
                motion[:2] -= free * float(free @ motion[:2])
        opened = [found for found, done in zip(gaps, made, strict=True) if not done]
        if not opened:
            self._progress(context, 0.0)
            return motion
        # the step that closes every expected gap at once and keeps the contacts made (least
        # squares): to the seat between two flanks, not to the nearer flank first; a contact
        # the belief puts within reach but no sensor feels is closed by at least TOUCH_M more
        lines = [*rows.rows, *(direction for _, direction, _ in gaps)]
        wanted = [0.0] * len(rows.rows) + [
            0.0 if done else max(gap, TOUCH_M) for (gap, _, _), done in zip(gaps, made, strict=True)
        ]
        step = np.linalg.lstsq(np.array(lines), np.array(wanted), rcond=LINES_RCOND)[0]
        if not replaying or float(np.linalg.norm(step)) <= NEAR_M:  # the approach steers by it
            pairs = sorted(expected, key=sorted)
            step = seat_step(self.cell.cell, observation, pairs, made, rows.rows, step, inset)
        gap = float(np.linalg.norm(step))
        self._progress(context, gap)
        free = None if gap < 1e-6 else _orthogonal(step / gap, rows.rows)
        if free is None:
            return motion
        direction = free  # along the contacts made: the force loop holds them
        part = min(opened, key=lambda found: found[0])[2]
        along = float(direction @ motion[:2])
        if gap > NEAR_M and replaying:
            return motion
        peak = float(np.max(demonstrated @ direction, initial=0.0))
        target = max(peak, PUSH_FORCE_N)  # the demonstrated push into it
        if gap > NEAR_M:  # past the replayed motion: on towards it
            speed = max(along, GUARDED_SPEED_M_S)
        else:  # near: guarded, slowing as the load on the part it is on rises
            sensed = np.asarray(observation.forces_n.get(part, (0.0, 0.0)), dtype=np.float64)
            baseline = self._approach.baseline_n.setdefault(part, sensed)
            load = float((sensed - baseline) @ direction)
            speed = GUARDED_SPEED_M_S * float(np.clip(1.0 - load / target, 0.0, 1.0))
        adjusted = motion.copy()
        if onwards:  # the approach is the whole translation: straight to the seat
            adjusted[:2] = direction * speed
        else:  # along the contacts the replay goes on as demonstrated
            adjusted[:2] += direction * (speed - along)
        return adjusted

    def _progress(self, context: RunContext, gap: float) -> None:
        approach = self._approach
        if approach.entry_s != context.state_entry_time_s:
            approach = self._approach = _Approach(context.state_entry_time_s)
        if gap <= approach.gap_m - PROGRESS_M or approach.gap_m == math.inf:
            approach.gap_m, approach.progress_s = gap, context.time_s

    def failure(self, context: RunContext) -> str | None:
        """As the replay's (no segment, or out of time), with patience for an expected contact
        still getting closer."""
        reason = super().failure(context)
        approach = self._approach
        if (
            reason == TIMEOUT
            and approach.entry_s == context.state_entry_time_s
            and context.time_s - approach.progress_s <= self.hold_s
        ):
            return None
        return reason

    def command(self, context: RunContext, observation: PlanarSample) -> Array:
        reference = self.reference(context, observation)
        return self.controller(reference, applied_force(observation), context.time_s)
