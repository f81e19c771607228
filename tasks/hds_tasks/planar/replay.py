"""φ as in paper 1, section 5: in each state, replay the demonstrator's motion relative to its
pose at entry into the state, from the pose the robot actually entered it at.

A :class:`ReplaySegment` is the part of a demonstration log from the moment the monitor confirmed
state i to the moment it confirmed the next state j, as pose offsets from the entry pose (world
frame: the fixed parts do not move). :class:`ReplayController` commands the stage velocity that
tracks ``entry pose + offset(t)`` with the offsets' rate as feed-forward, at every control step.
A segment runs on for ``TAIL_S`` past the event with what the demonstrator did next (an event
reached exactly at the recorded pose sits on the boundary between two formations: the motion
must carry through it, as the demonstrator's did); after that it holds the last pose for
``HOLD_S`` and then gives up (``timeout``).

Which segment of which demonstration: on a demonstrated path, the demonstration's own segment for
each step (copying the demonstrated path); on a planned path, or after replanning, the segment of
transition i → j whose entry (pose and compression) is nearest the robot's actual entry.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hds.automaton import Automaton, StateId, Transition
from hds.context import RunContext
from hds.control import DiscreteEventController
from hds.debounce import Visit
from hds.runtime import TIMEOUT
from hds.spec.models import TaskSpec
from hds_tasks.planar.cell import Array, PlanarCell, PlanarSample
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.monitor import PlanarDetector
from hds_tasks.planar.segmentation import task_refiner

TRACKING_GAIN_PER_S = 20.0
TAIL_S = 0.5
HOLD_S = 0.5
HEADING_SCALE_M = 0.1
"""Metres per radian when comparing entry poses."""


@dataclass(frozen=True)
class ReplaySegment:
    """The demonstrator's motion in state ``source`` until the event into ``target``."""

    demonstration: str
    source: StateId
    target: StateId
    time_s: Array  # from the entry, starting at 0, up to the event plus the tail
    offset: Array  # T × 3 pose minus the entry pose: x m, y m, θ rad
    entry: Array  # x m, y m, θ rad, compression m at entry
    forces_n: Array  # T × P × 2: the loads the demonstrator caused on each fixed part

    @property
    def transition(self) -> Transition:
        return (self.source, self.target)

    @functools.cached_property
    def load_n(self) -> Array:
        """T × 2: the total horizontal force the demonstrator applied to the fixed parts."""
        total: Array = self.forces_n.sum(axis=1)
        return total

    @functools.cached_property
    def peak_load_n(self) -> float:
        """The largest magnitude of :attr:`load_n` over the segment (N)."""
        return float(np.linalg.norm(self.load_n, axis=1).max(initial=0.0))

    @property
    def duration_s(self) -> float:
        """The replayed time, tail included."""
        return float(self.time_s[-1])

    def force_at(self, elapsed_s: float) -> Array:
        """The total horizontal force the demonstrator applied to the fixed parts (N)."""
        return np.array([np.interp(elapsed_s, self.time_s, column) for column in self.load_n.T])

    def push_at(self, elapsed_s: float, at_least_n: float) -> Array | None:
        """The demonstrated force ``elapsed_s`` after entry, or where it is weaker than
        ``at_least_n``, the force at the nearest moment of the segment it was not (None when
        the demonstrator never pressed that hard in this segment)."""
        force = self.force_at(elapsed_s)
        if float(np.linalg.norm(force)) >= at_least_n:
            return force
        total = self.load_n
        strong = np.flatnonzero(np.linalg.norm(total, axis=1) >= at_least_n)
        if strong.size == 0:
            return None
        nearest = strong[np.argmin(np.abs(self.time_s[strong] - elapsed_s))]
        push: Array = total[nearest]
        return push

    def target_at(self, elapsed_s: float) -> tuple[Array, Array]:
        """The offset and its rate ``elapsed_s`` after entry (held after the end)."""
        t = self.time_s
        offset = np.array([np.interp(elapsed_s, t, column) for column in self.offset.T])
        if elapsed_s >= t[-1]:
            return offset, np.zeros(3)
        k = min(int(np.searchsorted(t, elapsed_s, side="right")), len(t) - 1)
        rate = (self.offset[k] - self.offset[k - 1]) / (t[k] - t[k - 1])
        return offset, rate


def entered_observation(context: RunContext) -> PlanarSample:
    """The observation at entry into the current state (the loop records this plant's)."""
    entered = context.state_entry_observation
    if not isinstance(entered, PlanarSample):
        raise TypeError("the run context holds no planar observation at entry into the state")
    return entered


def entry_vector(sample: PlanarSample) -> Array:
    return np.array([sample.pose.x_m, sample.pose.y_m, sample.pose.theta_rad, sample.compression_m])


def log_visits(log: PlanarLog, automaton: Automaton, spec: TaskSpec) -> list[Visit]:
    """The visits of a log's states, confirmed by ψ and the debounce exactly as online (so
    entries are confirmed at the same moments), on the recording cell."""
    if spec.scene is None:
        raise ValueError(f"task {spec.name!r} declares no scene")
    detector = PlanarDetector(automaton, PlanarCell(spec.scene, log.offsets_m), task_refiner(spec))
    updates = (detector.update(sample, index) for index, sample in enumerate(log.samples()))
    return [visit for visit in updates if visit is not None]


def visited_state(automaton: Automaton, visit: Visit) -> StateId:
    """The state of a visit (its formation is one of the automaton's: ψ skips the others)."""
    state = automaton.by_formation(visit.item)
    if state is None:
        raise ValueError(f"formation {visit.item} is no state of the automaton")
    return state.id


def segments_of(
    log: PlanarLog, name: str, automaton: Automaton, spec: TaskSpec
) -> list[ReplaySegment]:
    """The replay segments of one demonstration log, one per step of its state path."""
    samples = log.samples()
    visits = log_visits(log, automaton, spec)
    found = []
    for step, (visit, following) in enumerate(itertools.pairwise(visits)):
        # online the run starts in its first state: the log's first visit starts at its start
        first = visit.entry_index if step == 0 else visit.confirmed_index
        event = following.confirmed_index
        last = int(np.searchsorted(log.time_s, log.time_s[event] + TAIL_S, side="right"))
        pose = log.pose[first:last]
        found.append(
            ReplaySegment(
                name,
                visited_state(automaton, visit),
                visited_state(automaton, following),
                log.time_s[first:last] - log.time_s[first],
                pose - pose[0],
                entry_vector(samples[first]),
                log.forces_n[first:last],
            )
        )
    return found


class ReplayController(DiscreteEventController[PlanarSample, Array]):
    """φ: the replayed relative motion of the desired transition as a stage velocity."""

    command_type = np.ndarray

    def __init__(
        self,
        segments: Sequence[ReplaySegment],
        schedule: Sequence[ReplaySegment] = (),
        *,
        max_velocity: Array,
        gain_per_s: float = TRACKING_GAIN_PER_S,
        hold_s: float = HOLD_S,
    ) -> None:
        """``segments`` are every demonstrated transition's candidates; ``schedule`` (a
        demonstrated path's own segments, in order) is followed until the first replanning;
        ``max_velocity`` is the stage's limit (m/s, m/s, rad/s)."""
        self.candidates: dict[Transition, list[ReplaySegment]] = {}
        for segment in segments:
            self.candidates.setdefault(segment.transition, []).append(segment)
        self.schedule = list(schedule)
        self.max_velocity = np.asarray(max_velocity, dtype=np.float64)
        self.gain_per_s = gain_per_s
        self.hold_s = hold_s
        self._chosen: tuple[float, Transition, ReplaySegment] | None = None

    def segment(self, context: RunContext) -> ReplaySegment | None:
        """The segment replayed for the desired event in the current state."""
        desired = context.desired_event
        if desired is None:
            return None
        key = (context.state_entry_time_s, desired)
        if self._chosen is not None and self._chosen[:2] == key:
            return self._chosen[2]
        planned = 0 if context.plan is None else len(context.plan.events)
        step = len(self.schedule) - planned
        if context.replans == 0 and 0 <= step < len(self.schedule):
            chosen: ReplaySegment | None = self.schedule[step]
        else:
            entry = entry_vector(entered_observation(context))
            chosen = min(
                self.candidates.get(desired, []),
                key=lambda s: _entry_distance(s.entry, entry),
                default=None,
            )
        if chosen is not None:
            self._chosen = (*key, chosen)
        return chosen

    def feedforward_and_tracking(
        self, context: RunContext, observation: PlanarSample
    ) -> tuple[Array, Array]:
        """The replay's velocity in two parts: the offsets' rate, and the correction that
        tracks ``entry + offset(t)``."""
        segment = self.segment(context)
        if segment is None:
            return np.zeros(3), np.zeros(3)
        pose = entry_vector(observation)[:3]
        entry = entry_vector(entered_observation(context))[:3]
        offset, rate = segment.target_at(context.time_s - context.state_entry_time_s)
        return rate, self.gain_per_s * (entry + offset - pose)

    def nominal(self, context: RunContext, observation: PlanarSample) -> Array:
        """The replay's velocity: the offsets' rate plus tracking of ``entry + offset(t)``."""
        feedforward, tracking = self.feedforward_and_tracking(context, observation)
        return feedforward + tracking

    def command(self, context: RunContext, observation: PlanarSample) -> Array:
        return np.clip(self.nominal(context, observation), -self.max_velocity, self.max_velocity)

    def failure(self, context: RunContext) -> str | None:
        segment = self.segment(context)
        if context.desired_event is not None and segment is None:
            return "no-demonstration"
        elapsed = context.time_s - context.state_entry_time_s
        if segment is not None and elapsed > segment.duration_s + self.hold_s:
            return TIMEOUT
        return None


def _entry_distance(a: Array, b: Array) -> float:
    scale = np.array([1.0, 1.0, HEADING_SCALE_M, 1.0])
    return float(np.linalg.norm((a - b) * scale))
