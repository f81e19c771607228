"""φ in the frame of the parts a transition touches: the feature-frame DEC.

A :class:`FeatureSegment` is the demonstrator's motion in state i until the event into j (and
``TAIL_S`` past it), stored relative to its :class:`Frame`: it moves with the fixed part the
event touches (for an event that makes no contact, the part the demonstrator touched next:
the one the motion was heading for) and turns with the part the state's contacts hold the
moving part against; the world for free-to-free transitions. At execution the segment is placed
with those parts **as the robot knows them** (:mod:`hds_tasks.planar.calibration`: a
calibration with a declared error, refined online from contact events), never the simulator's
truth, so a demonstration recorded on one cell reproduces its contacts on another.

:class:`FeatureFrameController` enters each segment at its sample nearest the robot's state
(the pose in the segment's frame and the compliant joint's compression), not at its start (of
segments entered alike, the one that reaches its event soonest), and tracks the demonstrated
poses from there with their rate as feed-forward (in free motion, where the course keeps the
scene's ``free_clearance_m`` from the parts, at up to the stage's speed rather than the
demonstrator's pace), except along the normal of a contact the demonstrator slid along while
pressing on it: there the force/impedance controller
(:mod:`hds.control.force`) holds the demonstrated push. Once the demonstrated event time has
passed without the event, the **closing press** takes over: along the normals of the contacts
the target formation adds (from the robot's model of the cell) it holds the push the
demonstrator applied there, the other directions holding the event pose, until ψ confirms the
event or ``PRESS_S`` has passed — unless the robot has lost every contact the target keeps
from the state, which no press on the added contacts brings back: then it follows the
demonstrated motion on past the event (the segment's tail), as the demonstrator went on from
a formation it held only for a moment. It reports how far the robot is from the demonstrated course
(``RunContext.course_error_m``, for ψ's graze rule) and admits a skip-ahead into a state only
inside the spread of the demonstrated entries into it (:meth:`FeatureFrameController.admits`).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hds.automaton import Automaton, StateId, Transition
from hds.contacts import ContactFormation, ContactPair
from hds.context import RunContext
from hds.control import DiscreteEventController
from hds.control.force import ForceController, ForceReference
from hds.planar import Pose2
from hds.runtime import TIMEOUT
from hds.spec.models import TaskSpec
from hds.spec.scene import SceneSpec
from hds_tasks.planar.calibration import CellModel
from hds_tasks.planar.cell import Array, PlanarCell, PlanarSample
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.replay import (
    HEADING_SCALE_M,
    HOLD_S,
    TAIL_S,
    TRACKING_GAIN_PER_S,
    log_visits,
    visited_state,
)

PRESS_S = 3.0
"""How long the closing press holds the demonstrated push before the DEC gives up."""
PRESS_MIN_N = 1.0
"""The closing press pushes with at least this much along each contact normal it closes."""
ENTRY_SLACK_M = 0.001
"""Segments whose nearest sample is within this of the nearest one's (and within the graze
tube) are entered alike; of them the one that reaches its event soonest is replayed."""
HOLD_MIN_N = 0.1
"""A contact the state keeps is force-held where the demonstrator pressed on it with at least
this much along its normal."""
HOLD_SPEED_M_S = 0.002
"""... and where the demonstrated motion along that normal was slower than this: a contact the
demonstrator slid along, not one it drove into (compressing a compliant joint)."""
MONITOR_PERIOD_S = 1 / 48
"""How often the held contacts' normals are read from the geometry (the monitor's rate)."""
PRESS_SPEED_M_S = 0.01
"""Speed cap along the press normals: the approach to a contact not yet made is guarded."""
PACE_MAX = 20.0
"""In free motion, where the course keeps the scene's ``free_clearance_m`` from every fixed
part, the DEC follows it at most this many times the demonstrator's pace (a wait passes at this
rate) ..."""
PACE_SPEED_FRACTION = 0.9
"""... and with the course's speed at most this fraction of the stage's top speed on each axis
(the tracking's correction keeps the rest)."""
WORLD = ""
"""The frame name of a free-to-free transition's segment: the world."""


@dataclass(frozen=True)
class FeatureSegment:
    """The demonstrator's motion in state ``source`` until the event into ``target``, in its
    ``frame`` (the parts' placement in the demonstrator's cell removed)."""

    demonstration: str
    source: StateId
    target: StateId
    frame: Frame
    """The fixed parts whose placement carries the segment."""
    time_s: Array  # T, from the segment's first sample (0)
    pose: Array  # T × 3: x m, y m, θ rad of the moving part in the frame
    channels: Array  # T × C: the compliant channels (compression m)
    push_n: Array  # T × 2: the demonstrator's load on the frame part, in the frame
    event_index: int
    """The sample at which the monitor confirmed the event into ``target``."""
    loads_n: Array  # T × P × 2: the demonstrator's load on every fixed part (world, N)
    part_names: tuple[str, ...]
    """The fixed parts of :attr:`loads_n`, in its order."""
    held: tuple[frozenset[ContactPair], ...] = ()
    """Per sample: the contacts the demonstrator held (ψ's contact formation on the recording
    cell, as it is: a state's formation may name fewer, a goal its declared contacts only)."""
    log_start_s: float = 0.0
    """The log time of the segment's first sample."""

    @property
    def transition(self) -> Transition:
        return (self.source, self.target)

    @property
    def event_s(self) -> float:
        return float(self.time_s[self.event_index])

    @property
    def duration_s(self) -> float:
        """The demonstrated time, tail included."""
        return float(self.time_s[-1])

    def index_at(self, time_s: float) -> int:
        """The last sample at or before ``time_s`` into the segment (the first before it)."""
        return max(int(np.searchsorted(self.time_s, time_s, side="right")) - 1, 0)

    def pose_at(self, time_s: float) -> tuple[Array, Array]:
        """The pose in the frame ``time_s`` into the segment, and its rate (held after the end)."""
        t = self.time_s
        pose = np.array([np.interp(time_s, t, column) for column in self.pose.T])
        if time_s >= t[-1] or len(t) < 2:
            return pose, np.zeros(3)
        k = min(max(int(np.searchsorted(t, time_s, side="right")), 1), len(t) - 1)
        return pose, (self.pose[k] - self.pose[k - 1]) / (t[k] - t[k - 1])

    def push_at(self, time_s: float) -> Array:
        """The demonstrator's load on the frame part ``time_s`` into the segment (frame, N)."""
        return np.array([np.interp(time_s, self.time_s, column) for column in self.push_n.T])

    def push_at_event(self) -> Array:
        """The demonstrator's load on the frame part from the event to the end of the tail:
        the strongest sample (frame coordinates, N)."""
        tail = self.push_n[self.event_index :]
        strongest: Array = tail[int(np.argmax(np.linalg.norm(tail, axis=1)))]
        return strongest

    def distance_from(self, state: Array) -> float:
        """How far a pose in the frame is from the demonstrated course (m; headings weigh
        ``HEADING_SCALE_M`` per radian): the nearest sample's pose."""
        return float(np.min(_distances(self.pose, state[:3])))

    def nearest_sample(self, state: Array) -> tuple[int, float]:
        """The sample up to the event nearest ``state`` (pose in the frame, then the channels)
        and its distance (m; headings weigh ``HEADING_SCALE_M`` per radian)."""
        rows = np.hstack([self.pose, self.channels])[: self.event_index + 1]
        distances = _distances(rows, state)
        index = int(np.argmin(distances))
        return index, float(distances[index])


def _distances(rows: Array, state: Array) -> Array:
    """The distance of ``state`` from each row (pose, then channels): headings wrapped and
    weighed ``HEADING_SCALE_M`` per radian."""
    difference = rows - state
    difference[:, 2] = np.remainder(difference[:, 2] + math.pi, math.tau) - math.pi
    difference[:, 2] *= HEADING_SCALE_M
    distances: Array = np.sqrt(np.einsum("ij,ij->i", difference, difference))
    return distances


def _touched(pairs: frozenset[frozenset[str]], part_of: Mapping[str, str]) -> str | None:
    """The fixed part most of ``pairs`` touch (ties: the first by name), or None."""
    parts = [part_of[f] for pair in pairs for f in pair if f in part_of]
    return max(sorted(set(parts)), key=parts.count) if parts else None


def _span(normals: Array, towards: Array) -> list[Array]:
    """An orthonormal basis of the directions spanned by contact ``normals`` (rows), each turned
    to point along ``towards`` (the push, or the normals' mean)."""
    _, values, basis = np.linalg.svd(normals)
    span = basis[: int(np.sum(values > 1e-6 * values[0]))]
    return [row if row @ towards >= 0 else -row for row in span]


def feature_part(path: Sequence[ContactFormation], step: int, part_of: Mapping[str, str]) -> str:
    """The fixed part a segment moves with, for step ``step`` (``path[step] → path[step + 1]``)
    of a demonstrated path of formations: the one the contacts the event makes touch (the most
    of them); for an event that makes no contact (a contact lost, a band changed), the one the
    demonstrator touched next (the part the motion was heading for); else the one the source's
    contacts touch; ``WORLD`` when no contact is involved."""
    for later in range(step, len(path) - 1):
        made = _touched(path[later + 1].pairs - path[later].pairs, part_of)
        if made is not None:
            return made
    return _touched(path[step].pairs, part_of) or _touched(path[step + 1].pairs, part_of) or WORLD


def fixed_part_of_features(scene: SceneSpec) -> dict[str, str]:
    """Every fixed part's feature labels, mapped to the part's name."""
    moving = set(scene.moving_names())
    return {
        label: name
        for name, (vertices, edges) in scene.part_labels().items()
        if name not in moving
        for label in (*vertices, *edges)
    }


def in_frame(pose: Pose2, frame: Pose2) -> Pose2:
    """A world pose seen from ``frame``."""
    return frame.inverse().compose(pose)


@dataclass(frozen=True)
class Frame:
    """Where a segment is anchored: it moves with fixed part ``position`` (the part the motion
    heads for) and turns with fixed part ``heading`` (the part the source state's contacts hold
    the moving part against, whose orientation the motion must keep); ``WORLD`` for none."""

    position: str
    heading: str

    def pose(self, cell: PlanarCell) -> Pose2:
        """The frame in ``cell`` (identity for the world)."""
        if self.position == WORLD:
            return Pose2()
        return cell.frame_pose(self.position, self.heading)


def channel_vector(sample: PlanarSample) -> Array:
    """The compliant channels of a sample (the compression, m)."""
    return np.array([sample.compression_m])


def feature_segments_of(
    log: PlanarLog, name: str, automaton: Automaton, spec: TaskSpec
) -> list[FeatureSegment]:
    """The feature-frame segments of one demonstration log, one per step of its state path
    (ψ and the debounce exactly as online), each in the frame of its transition's part with the
    recording cell's placement removed."""
    scene = spec.scene
    if scene is None:
        raise ValueError(f"task {spec.name!r} declares no scene")
    samples = log.samples()
    cell = PlanarCell(scene, log.offsets_m)
    visits = log_visits(log, automaton, spec)
    part_of = fixed_part_of_features(scene)
    parts = log.part_names
    found = []
    formations = [visit.item for visit in visits]
    for step, (visit, following) in enumerate(itertools.pairwise(visits)):
        first = visit.entry_index if step == 0 else visit.confirmed_index
        event = following.confirmed_index
        last = int(np.searchsorted(log.time_s, log.time_s[event] + TAIL_S, side="right"))
        source = visit.item
        position = feature_part(formations, step, part_of)
        frame = Frame(position, _touched(source.pairs, part_of) or position)
        placed = frame.pose(cell)
        poses = [in_frame(s.pose, placed) for s in samples[first:last]]
        turn = placed.rotation().T
        push = (
            np.zeros((last - first, 2))
            if position == WORLD
            else log.forces_n[first:last, parts.index(position)] @ turn.T
        )
        found.append(
            FeatureSegment(
                name,
                visited_state(automaton, visit),
                visited_state(automaton, following),
                frame,
                log.time_s[first:last] - log.time_s[first],
                _unwrapped(np.array([[p.x_m, p.y_m, p.theta_rad] for p in poses])),
                np.array([channel_vector(s) for s in samples[first:last]]),
                push,
                event - first,
                log.forces_n[first:last],
                tuple(parts),
                tuple(cell.contact_formation(s).pairs for s in samples[first:last]),
                float(log.time_s[first]),
            )
        )
    return found


EntryRegion = tuple[Frame, Array, Array]
"""A frame and the low and high corners of a box of state vectors (pose in the frame,
channels)."""


def entry_regions(
    segments: Sequence[FeatureSegment], margin_m: float
) -> dict[StateId, list[EntryRegion]]:
    """Per state, per frame: the box spanned by the first samples of the segments that leave
    it, widened by ``margin_m`` (headings by ``margin_m / HEADING_SCALE_M`` rad)."""
    entries: dict[tuple[StateId, Frame], list[Array]] = {}
    for segment in segments:
        first = np.hstack([segment.pose[0], segment.channels[0]])
        entries.setdefault((segment.source, segment.frame), []).append(first)
    regions: dict[StateId, list[EntryRegion]] = {}
    for (state, frame), vectors in entries.items():
        stacked = np.array(vectors)
        margin = np.full(stacked.shape[1], margin_m)
        margin[2] = margin_m / HEADING_SCALE_M
        low, high = stacked.min(axis=0) - margin, stacked.max(axis=0) + margin
        regions.setdefault(state, []).append((frame, low, high))
    return regions


def _unwrapped(poses: Array) -> Array:
    """Poses with a continuous heading (no jumps of 2π), for interpolation."""
    poses[:, 2] = np.unwrap(poses[:, 2])
    return poses


@dataclass(frozen=True)
class _Entry:
    """The segment chosen on entering a state, and where in it the robot entered."""

    key: tuple[float, Transition | None]
    segment: FeatureSegment
    start_s: float
    """The segment time the robot entered at (its nearest sample)."""
    clear_until_s: Array | None = None
    """In a free state (with the scene's ``free_clearance_m``), per sample up to the event: the
    time of the last sample before the course first comes closer than the clearance to a fixed
    part (at most the sample's own time where it is that close); None elsewhere."""


def clear_until(time_s: Array, clear: NDArray[np.bool_]) -> Array:
    """Per sample: the time of the last sample of the run of ``clear`` samples it starts (the
    sample's own time, or its predecessor's, where it is not clear)."""
    count = len(time_s)
    blocked = np.append(np.flatnonzero(~clear), count)  # the end as the last block
    end = blocked[np.searchsorted(blocked, np.arange(count))]  # the first block from each
    until: Array = time_s[np.clip(end - 1, 0, count - 1)]
    return until


class FeatureFrameController(DiscreteEventController[PlanarSample, Array]):
    """φ: the desired transition's demonstrated motion in its feature frame, placed with the
    robot's model of the cell, entered at the nearest sample, closed by a force-held press."""

    command_type = np.ndarray

    def __init__(
        self,
        segments: Sequence[FeatureSegment],
        schedule: Sequence[FeatureSegment] = (),
        *,
        model: CellModel,
        controller: ForceController,
        max_velocity: Array,
        gain_per_s: float = TRACKING_GAIN_PER_S,
    ) -> None:
        """``segments`` are every demonstrated transition's candidates; ``schedule`` (a
        demonstrated path's own segments) is followed until the first replanning; ``model``
        is the robot's belief of the cell (calibrated placements, refined from contacts; the
        one ψ reads); ``controller`` is the force/impedance QP of the closing press."""
        self.candidates: dict[Transition, list[FeatureSegment]] = {}
        for segment in segments:
            self.candidates.setdefault(segment.transition, []).append(segment)
        self.schedule = list(schedule)
        self.model = model
        self.controller = controller
        self.max_velocity = np.asarray(max_velocity, dtype=np.float64)
        self.gain_per_s = gain_per_s
        self._entry: _Entry | None = None
        self._clock = (0.0, 0.0)
        """The control time of the last step and the segment time reached then."""
        self._held: tuple[float, Array] | None = None
        self._kept: tuple[float, bool] | None = None
        self.pressing = False
        self.entry_regions = entry_regions(segments, model.scene.graze_tube_m)

    def state_vector(self, observation: PlanarSample, frame: Frame) -> Array:
        """The robot's pose in ``frame`` (as it knows the frame) and its channels."""
        pose = in_frame(observation.pose, frame.pose(self.model.cell))
        return np.array([pose.x_m, pose.y_m, pose.theta_rad, *channel_vector(observation)])

    def options(self, context: RunContext) -> list[FeatureSegment]:
        """The segments that may drive the desired event: a demonstrated path's own (until the
        first replanning), else every demonstration's."""
        desired = context.desired_event
        if desired is None:
            return []
        if context.plan is None:
            return []
        step = len(self.schedule) - len(context.plan.events)
        if context.replans == 0 and 0 <= step < len(self.schedule):
            return [self.schedule[step]]
        return self.candidates.get(desired, [])

    def entry(self, context: RunContext, observation: PlanarSample) -> _Entry | None:
        """The segment (and its entry time) for the desired event in the current state: of
        the options, the one with the sample nearest the robot's state at entry."""
        key = (context.state_entry_time_s, context.desired_event)
        if self._entry is not None and self._entry.key == key:
            return self._entry
        options = self.options(context)
        if not options:
            return None
        entered = context.state_entry_observation
        reference = entered if isinstance(entered, PlanarSample) else observation
        scored = []
        for segment in options:
            state = self.state_vector(reference, segment.frame)
            index, distance = segment.nearest_sample(state)
            remaining = segment.event_s - float(segment.time_s[index])
            scored.append((distance, remaining, segment, index))
        nearest = min(item[0] for item in scored)
        reach = min(nearest + ENTRY_SLACK_M, self.model.scene.graze_tube_m)
        within = [item for item in scored if item[0] <= reach]
        _, _, segment, index = (
            min(within, key=lambda item: item[1])  # entered alike by several: the quickest
            if within
            else min(scored, key=lambda item: item[0])
        )
        start_s = float(segment.time_s[index])
        self._entry = _Entry(key, segment, start_s, self.free_course(context, segment))
        self._clock = (context.state_entry_time_s, start_s)
        self._kept = None  # the kept contacts are the new desired event's
        self.pressing = False
        return self._entry

    def free_course(self, context: RunContext, segment: FeatureSegment) -> Array | None:
        """In a free state, for the scene's ``free_clearance_m``: where the segment's course up
        to its event stays that far from the fixed parts as the robot knows them
        (:attr:`_Entry.clear_until_s`); None in contact or without a clearance."""
        clearance = self.model.scene.free_clearance_m
        if clearance is None or not context.formation.is_free:
            return None
        placed = segment.frame.pose(self.model.cell)
        course = segment.pose[: segment.event_index + 1]
        world = [placed.compose(Pose2(*pose)) for pose in course]
        poses = np.array([[pose.x_m, pose.y_m, pose.theta_rad] for pose in world])
        compressions = segment.channels[: segment.event_index + 1, 0]
        clear = self.model.cell.clearances_m(poses, compressions) >= clearance
        return clear_until(segment.time_s[: segment.event_index + 1], clear)

    def pace(self, entry: _Entry, segment_s: float, state: Array) -> tuple[float, float]:
        """How many times the demonstrator's pace the segment is followed at ``segment_s``, and
        the segment time that pace may reach (the end of the clear course). Above 1 only in
        free motion before the event where the course ahead is clear (:meth:`free_course`) and
        the robot (``state``: its pose in the segment's frame, its channels) is on it, within
        the clearance: there at most ``PACE_MAX`` times, the course's speed at most
        ``PACE_SPEED_FRACTION`` of the stage's top speed on each axis."""
        until = entry.clear_until_s
        segment = entry.segment
        clearance = self.model.scene.free_clearance_m
        if until is None or clearance is None or segment_s >= segment.event_s:
            return 1.0, math.inf
        index = segment.index_at(segment_s)
        end = float(until[index])
        if end <= segment_s:
            return 1.0, math.inf
        pose, rate = segment.pose_at(segment_s)
        on_course = np.hstack([pose, segment.channels[index]])
        if _distances(on_course[None, :], state)[0] > clearance:
            return 1.0, math.inf
        turn = segment.frame.pose(self.model.cell).rotation()
        world_rate = np.array([*(turn @ rate[:2]), rate[2]])
        fraction = float(np.max(np.abs(world_rate) / self.max_velocity))
        return min(PACE_MAX, max(1.0, PACE_SPEED_FRACTION / max(fraction, 1e-12))), end

    def advance(self, context: RunContext, entry: _Entry, state: Array) -> tuple[float, float]:
        """The segment time now and the pace it was reached at (:meth:`pace`; at a pace above
        1 never past the clear course's end)."""
        last_s, segment_s = self._clock
        step = max(context.time_s - last_s, 0.0)
        pace, end = self.pace(entry, segment_s, state)
        ahead = min(segment_s + step * pace, max(segment_s + step, end))
        self._clock = (context.time_s, ahead)
        return ahead, pace

    def elapsed(self, context: RunContext) -> float:
        """The segment time now (at the demonstrator's pace since the last step)."""
        last_s, segment_s = self._clock
        return segment_s + max(context.time_s - last_s, 0.0)

    def _tracking_parts(
        self, entry: _Entry, sampled: tuple[Array, Array], observation: PlanarSample
    ) -> tuple[Array, Array]:
        """The tracking velocity's feed-forward (the segment's rate) and its correction
        (``gain × (target − pose)``), both in the world frame, for the segment's pose and rate
        ``sampled`` at the current segment time (:meth:`FeatureSegment.pose_at`)."""
        placed = entry.segment.frame.pose(self.model.cell)
        pose, rate = sampled
        target = placed.compose(Pose2(*pose))
        turn = placed.rotation()
        feedforward = np.array([*(turn @ rate[:2]), rate[2]])
        error = np.array(
            [
                target.x_m - observation.pose.x_m,
                target.y_m - observation.pose.y_m,
                math.remainder(target.theta_rad - observation.pose.theta_rad, math.tau),
            ]
        )
        return feedforward, self.gain_per_s * error

    def held_contacts(
        self, context: RunContext, observation: PlanarSample, segment: FeatureSegment
    ) -> Array:
        """The directions (world, in the plane) the current formation's contacts with the
        frame part constrain, at the sensed pose (from the robot's model of the cell; read at
        the monitor's rate, ``MONITOR_PERIOD_S``)."""
        cached = self._held
        if cached is not None and context.time_s - cached[0] < MONITOR_PERIOD_S:
            return cached[1]
        if context.formation.is_free or segment.frame.position == WORLD:
            normals = np.zeros((0, 2))
        else:
            found = self.model.cell.push_directions(
                observation, context.formation, segment.frame.position
            )
            normals = np.array(found) if found else np.zeros((0, 2))
        self._held = (context.time_s, normals)
        return normals

    def hold(
        self,
        context: RunContext,
        observation: PlanarSample,
        entry: _Entry,
        time_s: float,
        sampled: tuple[Array, Array],
    ) -> Array | None:
        """Where the demonstrator pressed on a contact the state keeps while sliding along it,
        the force/impedance controller holds that push along the contact's normal (at least
        ``PRESS_MIN_N``) and the segment is tracked in the other directions; None elsewhere (the
        segment is tracked as it is)."""
        normals = self.held_contacts(context, observation, entry.segment)
        if len(normals) == 0:
            return None
        segment = entry.segment
        turn = segment.frame.pose(self.model.cell).rotation()
        push = turn @ segment.push_at(time_s)  # world frame, on the frame part
        rate = turn @ sampled[1][:2]  # the demonstrated motion (world)
        pushed = [  # pressed on, but not driven along (a compliant joint being compressed)
            row
            for row in _span(normals, push)
            if row @ push >= HOLD_MIN_N and abs(row @ rate) <= HOLD_SPEED_M_S
        ]
        if not pushed:
            return None
        constrained = np.array(pushed)
        targets = np.maximum(constrained @ push, PRESS_MIN_N)
        return self._force_controlled(
            context, observation, entry, time_s, sampled, constrained, targets
        )

    @staticmethod
    def desired_pairs(context: RunContext) -> tuple[frozenset[ContactPair], frozenset[ContactPair]]:
        """The contacts of the desired event's source and target formations (none without a
        desired event)."""
        desired = context.desired_event
        if desired is None:
            return frozenset(), frozenset()
        state = context.automaton.state
        return state(desired[0]).formation.pairs, state(desired[1]).formation.pairs

    def closing_normals(self, context: RunContext, observation: PlanarSample) -> Array:
        """The unit directions (world, in the plane) the moving part presses along to close
        the contacts the desired event adds (from the robot's model of the cell)."""
        source, target = self.desired_pairs(context)
        closing = target - source
        if not closing:
            return np.zeros((0, 2))
        return np.array(self.model.cell.press_directions(observation, closing))

    def press_can_close(self, context: RunContext, observation: PlanarSample) -> bool:
        """Whether the closing press can make the desired event: not when the target formation
        keeps contacts of the state and the robot's model of the cell sees none of them at the
        sensed pose any more (read at the monitor's rate, ``MONITOR_PERIOD_S``)."""
        cached = self._kept
        if cached is not None and context.time_s - cached[0] < MONITOR_PERIOD_S:
            return cached[1]
        source, target = self.desired_pairs(context)
        kept = source & target
        holds = not kept or bool(kept & self.model.cell.contact_formation(observation).pairs)
        self._kept = (context.time_s, holds)
        return holds

    def press(self, context: RunContext, observation: PlanarSample, entry: _Entry) -> Array | None:
        """The closing press's command, or None when the event adds no contact: along the
        normals of the contacts to close, the demonstrated push (at least ``PRESS_MIN_N``);
        in the other directions the event's pose held."""
        normals = self.closing_normals(context, observation)
        if len(normals) == 0:
            return None
        rows = np.array(_span(normals, normals.mean(axis=0)))
        segment = entry.segment
        push = segment.frame.pose(self.model.cell).rotation() @ segment.push_at_event()
        targets = np.maximum(rows @ push, PRESS_MIN_N)
        at_event = segment.pose_at(segment.event_s)
        return self._force_controlled(
            context, observation, entry, segment.event_s, at_event, rows, targets
        )

    def _force_controlled(
        self,
        context: RunContext,
        observation: PlanarSample,
        entry: _Entry,
        time_s: float,
        sampled: tuple[Array, Array],
        rows: Array,
        targets: Array,
    ) -> Array:
        """Hybrid force/position control: the force/impedance QP holds ``targets`` along the
        orthonormal ``rows`` (world, in the plane) and tracks the segment (``sampled`` at
        ``time_s``) in the other directions (past the event: its pose, held still)."""
        feedforward, correction = self._tracking_parts(entry, sampled, observation)
        if time_s >= entry.segment.event_s:
            feedforward = np.zeros(3)  # past the event: its pose, held still
        along = rows @ correction[:2]  # position tracking may press, never pull off a contact
        planar = correction[:2] - rows.T @ (along - np.maximum(along, 0.0))
        nominal = feedforward + np.array([*planar, correction[2]])
        reference = ForceReference(
            nominal,
            np.hstack([rows, np.zeros((len(rows), 1))]),
            targets,
            np.full(len(rows), PRESS_SPEED_M_S),
            np.maximum(2.0 * targets + 5.0, 1.0),
        )
        applied = self._applied(observation, entry.segment.frame)
        return self.controller(reference, applied, context.time_s)

    @staticmethod
    def _applied(observation: PlanarSample, frame: Frame) -> Array:
        """The force the stage applies through the moving part on the frame part (world)."""
        if frame.position == WORLD:
            total = np.sum([force for force in observation.forces_n.values()], axis=0)
        else:
            total = np.asarray(observation.forces_n[frame.position])
        return np.array([total[0], total[1], 0.0])

    def admits(self, state: StateId, observation: PlanarSample, context: RunContext) -> bool:
        """Skip-ahead into ``state`` only inside its demonstrated entries: the robot's pose and
        channels within the spread of the entries of the segments that leave it (in each
        segment's frame), widened by the scene's ``graze_tube_m``."""
        for frame, low, high in self.entry_regions.get(state, ()):
            vector = self.state_vector(observation, frame)
            if np.all((vector >= low) & (vector <= high)):
                return True
        return False

    def command(self, context: RunContext, observation: PlanarSample) -> Array:
        entry = self.entry(context, observation)
        if entry is None:
            context.course_error_m = None
            return np.zeros(3)
        state = self.state_vector(observation, entry.segment.frame)
        context.course_error_m = entry.segment.distance_from(state)
        time_s, pace = self.advance(context, entry, state)
        if time_s >= entry.segment.event_s and self.press_can_close(context, observation):
            pressed = self.press(context, observation, entry)
            if pressed is not None:
                self.pressing = True
                return pressed
        pose, rate = entry.segment.pose_at(time_s)  # once per step: hold and tracking share it
        sampled = (pose, rate * pace)
        held = self.hold(context, observation, entry, time_s, sampled)
        if held is not None:
            return held
        feedforward, correction = self._tracking_parts(entry, sampled, observation)
        velocity = np.clip(feedforward + correction, -self.max_velocity, self.max_velocity)
        self.controller.previous = velocity  # the force loop takes over from this motion
        return velocity

    def failure(self, context: RunContext) -> str | None:
        if context.desired_event is None:
            return None
        if not self.options(context):
            return "no-demonstration"
        entry = self._entry
        if entry is None or entry.key != (context.state_entry_time_s, context.desired_event):
            return None  # entered now: the next command chooses the segment
        segment = entry.segment
        limit = segment.event_s + PRESS_S if self.pressing else segment.duration_s + HOLD_S
        return TIMEOUT if self.elapsed(context) > limit else None
