"""φ from the contact formations themselves: the contact-driven DEC, the default for planar tasks.

For the desired event i → j the contacts split three ways (:class:`ContactSplit`): **kept**
(in both formations), **made** (added by j) and **broken** (dropped by j). What each kind says
is what the controller does, whatever the shape:

- **kept** contacts are held by force along their normals (the span of the normals, read from
  the part each contact touches as the robot believes it, whatever the event touches): the
  demonstration's force on the parts they touch at this moment of the segment, at least
  ``HOLD_FLOOR_N``, capped at its peak with a margin (``FORCE_MARGIN``, ``FORCE_MARGIN_N``).
  Along those normals the motion is the demonstrated rate alone (feed-forward: a compliant
  joint is compressed as demonstrated), its position never tracked; a kept contact whose
  parts' sensors no longer feel it is approached again at the guarded speed;
- the motion in the kept contacts' **tangent space** tracks the demonstrated course
  (:class:`~hds_tasks.planar.feature_frame.FeatureSegment`: in the frame of the part of the
  contact being made, placed where the robot believes that part is), at the demonstrated pace,
  or in free motion where the course keeps the scene's ``free_clearance_m`` from the parts at up
  to ``PACE_SPEED_FRACTION`` of the stage's speed (its waits skipped);
- a **made** contact is approached along the course until it is within the belief's uncertainty
  of its part (``GATE_SIGMAS`` σ plus ψ's tolerance); from there it is approached along its own
  direction at the *guarded* speed, a force row whose cap bounds how fast the QP lets the part
  move into it (the force predicted one step ahead at the contact's stiffness stays under the
  cap, :mod:`hds.control.force`, so the guarded speed is ``cap / (stiffness · dt)``), aimed the
  belief's uncertainty inside the ends of the edge it closes on; once the robot's belief puts it
  in touch, it is pressed with the push the demonstrator applied from the event on (at least
  ``HOLD_FLOOR_N``). Past the demonstrated event time every made contact is approached so;
- a **broken** contact is held as a kept one for as long as the demonstrator held it (one
  slid off its edge's end is pressed on until it drops off, as demonstrated), then left along
  its normal: the motion never presses into it while ψ still reads it.

A made contact no press can close — its direction among those the kept contacts hold (a key
slid under a lip while it is held on the floor) and no new face to lay flush — is left to the
course, which goes on past the demonstrated event (:meth:`ContactDrivenController.pressable`).
A load on a fixed part that no contact of the step is on is a contact the belief does not
explain: along the load the part is held at ``HOLD_FLOOR_N``, the course going on in the other
directions (:meth:`ContactDrivenController.felt_rows`). In free motion the course is shifted to
pass the parts with room for the belief's uncertainty (:mod:`hds_tasks.planar.passage`), and a
course that begins far from the robot is reached round the parts where the straight way runs
through one (:mod:`hds_tasks.planar.free_route`).

Rows and commands are in the DEC's units (:meth:`ContactDrivenController.units`): the velocity
of the kept contacts' centre and the turn as the speed of a point the moving part's reach from
it, so that a turn and a slide that move the part's points as fast weigh the same. A fixed
part's sensor reads one resultant, so a part's contacts are read, and their rows turn, about
their centre (:meth:`ContactDrivenController.centres`): a turn between two contacts on one part
is the course's, one between contacts on two parts is force-controlled.

The pairs that name a vertex–vertex contact (:meth:`~hds_tasks.planar.cell.PlanarCell.
corner_pairs`) have no normal to hold or press along: the course carries them. The heading
follows the course. Along a direction through a contact on the compliant part, the stiffness met
is the joint's spring in series with the contact's.

A state is followed with the segment of the desired transition whose sample is nearest the
robot's pose and channels (of segments entered within the belief's uncertainty of the nearest,
the one that reaches its event soonest). An event that comes before the demonstrated moment is
carried through: the robot goes on along the course it was following up to where the
demonstrator met the event, then takes the next segment where it then is. An event into a
state that lies :func:`between` the desired event's source and target is a part of it that came
first (:meth:`ContactDrivenController.on_the_way`): the event's course goes on from there, the
contacts already made now kept. The DEC gives up
(``timeout``) once the course has run out and for ``PATIENCE_S`` no made contact has come closer
by ψ's tolerance.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.linalg

from hds.automaton import StateId, Transition
from hds.contacts import ContactFormation, ContactPair
from hds.context import RunContext
from hds.control import DiscreteEventController
from hds.control.force import ForceController, ForceReference
from hds.planar import Pose2
from hds.refinement import bands_by_channel
from hds.runtime import TIMEOUT
from hds.spec.refinement import RefinementSpec
from hds_tasks.planar.calibration import LOADED_N, CellModel
from hds_tasks.planar.cell import Array, PlanarCell, PlanarSample
from hds_tasks.planar.feature_frame import (
    FeatureSegment,
    Frame,
    _distances,
    _span,
    channel_vector,
    clear_until,
    entry_regions,
    fixed_part_of_features,
    in_frame,
)
from hds_tasks.planar.free_route import free_route
from hds_tasks.planar.logs import LOG_RATE_HZ
from hds_tasks.planar.passage import crowded, near_samples, shift
from hds_tasks.planar.replay import TRACKING_GAIN_PER_S

HOLD_FLOOR_N = 1.0
"""A contact held or pressed is pushed with at least this much along its normal: ψ counts a
contact only while its part's sensor reads over ``FORCE_THRESHOLD_N`` (0.05 N), and a contact
the demonstrator barely touched must still be kept under 2 % actuation noise and the friction
of a slide."""
FORCE_MARGIN = 1.5
FORCE_MARGIN_N = 1.0
"""The force along a contact is capped at ``FORCE_MARGIN`` × the demonstrated peak along it
(or the force held, the larger) + ``FORCE_MARGIN_N``."""
PATIENCE_S = 2.0
"""Past the end of the course, the DEC waits this long for a made contact to come closer (by
ψ's tolerance) before it gives up: a press against friction or a spring settling takes up to
about a second on the bundled tasks."""
BILATERAL_COS = 0.1
"""A direction of the kept contacts' span with normals on both of its sides (components beyond
±this) is held by both: the part is squeezed between them and only the net force along it, the
demonstrated one, is controlled (no floor)."""
ALIGNED = 0.3
"""A direction at least this aligned with a contact's normal (within about 73°) is one the
contact constrains; directions closer than that to what other rows hold (within about 17°) add
no row of their own."""
SAME = math.sqrt(1.0 - ALIGNED**2)
"""... so a contact normal this aligned with a row (within about 17°) is one of the row's own."""
PACE_SPEED_FRACTION = 0.9
"""In free motion on a clear course, the course is followed at this fraction of the stage's
speed (the tracking's correction keeps the rest)."""


@dataclass(frozen=True)
class ContactSplit:
    """The contacts of a desired event i → j: kept in both, made by j, broken by j."""

    kept: frozenset[ContactPair]
    made: frozenset[ContactPair]
    broken: frozenset[ContactPair]

    @classmethod
    def of(
        cls,
        context: RunContext,
        cell: PlanarCell,
        segment: FeatureSegment | None = None,
        time_s: float = 0.0,
    ) -> ContactSplit:
        """The split of the desired event: of the state's formation i (unrefined; on the way
        of the event, the formation reached so far), against j's.
        A contact of i that the demonstrator of the event's ``segment`` still held at the event
        is kept (a state names fewer contacts than there were: a goal named by its declared
        contacts keeps the wall slid down to reach it), and so is one j drops for as long as the
        demonstrator held it, ``time_s`` into the segment: a contact broken by sliding off
        its edge's end is pressed on until then, as the demonstrator pressed (a tee slid along
        one block's top until its stem drops into the gap beside it), one lifted off is left
        where the demonstrator left it; made ones are j's alone (ψ's tolerance
        names pairs near the event that no force closed). Pairs of
        vertex–vertex contacts (:meth:`PlanarCell.corner_pairs`) are left out: no normal to
        hold or press along, the course carries them — but a pair i names at a corner that the
        demonstrator held as a plain contact ``time_s`` into the segment is plain (a vertex
        sliding down a wall from its top corner to its bottom one)."""
        desired = context.desired_event
        if desired is None:
            return cls(frozenset(), frozenset(), frozenset())
        source = context.formation.unrefined.pairs
        target = context.automaton.state(desired[1]).formation.unrefined.pairs
        now: frozenset[ContactPair] = frozenset()
        held = target
        if segment is not None and segment.held:
            now = segment.held[min(segment.index_at(time_s), segment.event_index)]
            held = target | segment.held[segment.event_index]
        plain_now = now - cell.corner_pairs(now)
        plain_source = source - (cell.corner_pairs(source) - plain_now)
        plain_target = target - cell.corner_pairs(target)
        held = held | plain_now
        return cls(plain_source & held, plain_target - source, plain_source - held)


@dataclass
class _Rows:
    """The force-controlled directions of one step and their data: orthonormal rows in the
    DEC's command units (:meth:`ContactDrivenController.units`: the velocity of the turn's
    centre, and the turn as the speed of a point the moving part's reach L from it), each a
    contact's generalised direction (its normal, and the rate at which a turn moves the
    contact point along it)."""

    rows: list[Array] = field(default_factory=list)
    targets: list[float] = field(default_factory=list)
    nominal: list[float] = field(default_factory=list)
    """The velocity along each row besides the force loop's correction."""
    caps: list[float] = field(default_factory=list)
    stiffness: list[float] = field(default_factory=list)
    measured: list[float] = field(default_factory=list)
    """The force read along each row, on the parts of its contacts."""
    pairs: list[tuple[ContactPair, ...]] = field(default_factory=list)
    """The contacts each row holds or makes."""
    kinds: list[str] = field(default_factory=list)
    """``kept``, ``made`` or ``felt`` (a load no contact of the belief explains), per row."""
    centres: dict[str, Array] = field(default_factory=dict)
    """Per fixed part with kept contacts, the point its load is read at (world): the centre of
    those contacts (:meth:`ContactDrivenController.centres`)."""

    def add(
        self,
        row: Array,
        target: float,
        nominal: float,
        cap: float,
        stiffness: float,
        measured: float,
        pairs: tuple[ContactPair, ...] = (),
        kind: str = "kept",
    ) -> None:
        self.rows.append(row)
        self.targets.append(target)
        self.nominal.append(nominal)
        self.caps.append(max(cap, measured))  # never a cap the force is already over
        self.stiffness.append(stiffness)
        self.measured.append(measured)
        self.pairs.append(pairs)
        self.kinds.append(kind)

    def free(self, direction: Array) -> Array | None:
        """``direction`` without its components along the rows, made unit; None when little
        of it is left (within about 17° of what the rows constrain)."""
        for row in self.rows:
            direction = direction - row * float(row @ direction)
        norm = float(np.linalg.norm(direction))
        return None if norm < ALIGNED else direction / norm

    def tangent(self, velocity: Array) -> Array:
        """``velocity`` (the DEC's units) without its components along the rows."""
        for row in self.rows:
            velocity = velocity - row * float(row @ velocity)
        return velocity

    def sensed(self, total: Array) -> Array:
        """The force to hand the QP: along each row the force read on its contacts' parts,
        elsewhere the total (the rows are orthonormal, so ``C f`` is what each row read)."""
        force = total.copy()
        for row, measured in zip(self.rows, self.measured, strict=True):
            force = force + row * (measured - float(row @ total))
        return force

    def reference(self, nominal: Array) -> ForceReference:
        """The QP's reference: ``nominal`` (x, y, θ), the rows force-controlled."""
        if not self.rows:
            return ForceReference(nominal)
        count = len(self.rows)
        return ForceReference(
            nominal,
            np.array(self.rows),
            np.array(self.targets),
            np.full(count, np.inf),
            np.array(self.caps),
            stiffness_n_m=np.array(self.stiffness),
        )


@dataclass(frozen=True)
class StepNote:
    """What the DEC did at its last control step (for an explanation of a failure)."""

    time_s: float
    desired: Transition | None
    demonstration: str
    """The demonstration whose course it followed ..."""
    log_time_s: float
    """... and the moment of that demonstration's log it was at."""
    split: ContactSplit
    pressing: bool
    """Whether it was pressing the made contacts (the course held at its event)."""


@dataclass(frozen=True)
class ContactNote:
    """What the DEC last did with one contact it held (``kept``) or made (``made``)."""

    kind: str
    time_s: float
    seen: bool
    """Whether ψ read the contact then."""
    demonstrated_n: float
    """The force the DEC pressed for along the contact's normal (the demonstration's, at least
    the floor) ..."""
    robot_n: float
    """... and the force the sensors read along it."""
    speed_m_s: float
    """The stage's commanded speed in the plane then ..."""
    demonstrated_speed_m_s: float
    """... and the demonstrated course's."""
    demonstration: str
    log_time_s: float
    """The moment of the demonstration's log the course was at."""


@dataclass
class _Course:
    """The segment followed in the current state and its clock."""

    segment: FeatureSegment
    time_s: float
    """The segment time reached at the last control step."""
    at_s: float
    """The control time of that step."""
    entered_s: float = 0.0
    """The segment time the robot entered the course at."""
    clear_until_s: Array | None = None
    """In free motion: per sample up to the event, where the clear run it starts ends
    (:func:`~hds_tasks.planar.feature_frame.clear_until`); None elsewhere."""
    carried: bool = False
    """The previous transition's course, carried on to where the demonstrator met the event."""
    pressing_from_s: float | None = None
    """The control time the press of the made contacts began (the course held at its event)."""
    shift_m: Array = field(default_factory=lambda: np.zeros(2))
    """In free motion: how the course is shifted to pass the parts with room for the belief's
    uncertainty (:meth:`ContactDrivenController._passage`)."""
    shifted_by_s: float = 0.0
    """The course time by which the shift is in place (it grows in from the entry)."""
    waiting: bool = False
    """In free motion: the course waits for the robot to come onto it
    (:meth:`ContactDrivenController.advance`)."""
    route: list[Array] | None = None
    """While it waits: the points (world x, y) the robot passes on its way round the parts to
    the course (:func:`~hds_tasks.planar.free_route.free_route`), those reached dropped."""


@dataclass
class _Progress:
    """How the made contacts' gap has gone since the state was entered."""

    entry_s: float
    gap_m: float = math.inf
    at_s: float = 0.0


def between(
    left: ContactFormation,
    passed: ContactFormation,
    reached: ContactFormation,
    refinements: Sequence[RefinementSpec] = (),
) -> bool:
    """Whether ``passed`` lies between ``left`` and ``reached``: it holds every contact both
    hold and none that neither holds, so going from ``left`` to ``reached`` past it makes and
    breaks the same contacts as the two steps through it, only at once (a corner that meets two
    faces in the same monitor sample, say). Of the ``refinements`` (the task's ``refine:``),
    a channel that splits all three formations puts ``passed`` in the band of one of the
    others; one that does not split them all says nothing of the way between (a free state's
    region between two contacts made and broken)."""
    first, middle, last = (formation.pairs for formation in (left, passed, reached))
    if not first & last <= middle <= first | last:
        return False
    bands = [bands_by_channel(refinements, f) for f in (left, passed, reached)]
    return all(
        bands[1][channel] in (bands[0][channel], bands[2][channel])
        for channel in bands[0].keys() & bands[1].keys() & bands[2].keys()
    )


class ContactDrivenController(DiscreteEventController[PlanarSample, Array]):
    """φ: kept contacts force-held, made ones approached, guarded and pressed, broken ones left,
    the tangent motion the demonstrated course (see the module docstring)."""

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
        refinements: Sequence[RefinementSpec] = (),
    ) -> None:
        """``segments`` are every demonstrated transition's candidates; ``schedule`` (a
        demonstrated path's own segments) is followed until the first replanning; ``model`` is
        the robot's belief of the cell (the one ψ reads); ``controller`` is the force/impedance
        QP every command goes through; ``max_velocity`` the stage's limits; ``refinements``
        the task's ``refine:`` entries."""
        self.candidates: dict[Transition, list[FeatureSegment]] = {}
        for segment in segments:
            self.candidates.setdefault(segment.transition, []).append(segment)
        self.schedule = list(schedule)
        self.model = model
        self.length_m = model.cell.moving_radius_m
        """The moving part's reach: a turn is stated as the speed ``ω · length_m`` of a point
        that far out (the metric of :class:`_Rows`)."""
        self.controller = controller.in_units(np.array([1.0, 1.0, self.length_m]))
        """The QP, in the DEC's units (:meth:`units`)."""
        self.about: Array | None = None
        """The point the step's turn is about (world; :meth:`turn_centre`), None: the origin."""
        self._previous = np.zeros(3)
        """The last command, in the stage's units."""
        self.max_velocity = np.asarray(max_velocity, dtype=np.float64)
        self.gain_per_s = gain_per_s
        self.refinements = tuple(refinements)
        """The task's ``refine:`` entries (what :func:`between` compares bands by)."""
        self.entry_regions = entry_regions(segments, model.scene.graze_tube_m)
        self.part_of = fixed_part_of_features(model.scene)
        spring = model.scene.moving.compliant
        self._spring_features = (
            frozenset()
            if spring is None
            else frozenset(itertools.chain(*model.scene.part_labels()[spring.name]))
        )
        """The compliant part's vertex and edge names (contacts that meet its spring)."""
        self._key: tuple[float, Transition | None] | None = None
        self._course: _Course | None = None
        self._progress = _Progress(-1.0)
        self._effort: dict[int, Array] = {}
        self._seen_at: tuple[float, frozenset[ContactPair]] | None = None
        self.last: StepNote | None = None
        """The last control step (what an explanation of a failure reads)."""
        self.notes: dict[ContactPair, ContactNote] = {}
        """Per contact the DEC held or made: the last step it did so."""

    # the course ------------------------------------------------------------------------------

    def options(self, context: RunContext) -> list[FeatureSegment]:
        """The segments that may drive the desired event: a demonstrated path's own (until the
        first replanning), else every demonstration's."""
        desired = context.desired_event
        if desired is None or context.plan is None:
            return []
        step = len(self.schedule) - len(context.plan.events)
        if context.replans == 0 and 0 <= step < len(self.schedule):
            return [self.schedule[step]]
        return self.candidates.get(desired, [])

    def state_vector(self, observation: PlanarSample, frame: Frame) -> Array:
        """The robot's pose in ``frame`` (as it knows the frame) and its channels."""
        pose = in_frame(observation.pose, frame.pose(self.model.cell))
        return np.array([pose.x_m, pose.y_m, pose.theta_rad, *channel_vector(observation)])

    def course(self, context: RunContext, observation: PlanarSample) -> _Course | None:
        """The course of the current state: on a new state or desired event, the previous
        course carried on to its event when the event came early, else the nearest segment."""
        key = (context.state_entry_time_s, context.desired_event)
        if key != self._key:
            previous = self._course
            self._key = key
            self._course = None
            if (
                previous is not None
                and not previous.carried
                and previous.segment.target == context.state
                and previous.time_s < previous.segment.event_s
            ):
                self._course = replace(previous, clear_until_s=None, carried=True)
        current = self._course
        if current is not None and current.carried and current.time_s >= current.segment.event_s:
            self._course = current = None  # where the demonstrator met the event: on from here
        if current is None:
            current = self._course = self._enter(context, observation)
        return current

    def _enter(self, context: RunContext, observation: PlanarSample) -> _Course | None:
        """The segment whose sample up to the event is nearest the robot's state now; of those
        within the belief's uncertainty of the nearest, the one that reaches its event soonest."""
        options = self.options(context)
        if not options:
            return None
        scored = []
        for segment in options:
            index, distance = segment.nearest_sample(self.state_vector(observation, segment.frame))
            scored.append(
                (distance, segment.event_s - float(segment.time_s[index]), segment, index)
            )
        slack = self._room()
        nearest = min(item[0] for item in scored)
        alike = [item for item in scored if item[0] <= nearest + slack]
        _, _, segment, index = min(alike, key=lambda item: item[1])
        clear = self._clear_run(context, segment)
        start_s = float(segment.time_s[index])
        course = _Course(segment, start_s, context.time_s, start_s, clear)
        if context.formation.is_free:
            course.shift_m, course.shifted_by_s = self._passage(context, segment, index)
        return course

    def _passage(
        self, context: RunContext, segment: FeatureSegment, start: int
    ) -> tuple[Array, float]:
        """In free motion: the shift of the course (world, m) that keeps it the belief's
        uncertainty of a part away from every feature the demonstrator did not touch there (the
        contacts the event makes aside), as far as the passage leaves room on its other side
        (:func:`~hds_tasks.planar.passage.shift`: a peg lowered between two blocks the belief
        puts closer together than the demonstrator had them goes down the middle), along the
        surfaces of those contacts (the null space of their normals at the event); and the
        course time by which the shift is in place (the first sample nearer a part than that).
        In contact the kept contacts guide the part, and a shift would take it off the course
        they hold it to (measured on a bar pivoted down into a slot: 5 of 6 trials without, 1
        of 6 with)."""
        cell = self.model.cell
        placed = segment.frame.pose(cell)
        made = context.automaton.state(segment.target).formation.unrefined.pairs
        room = {name: self.model.uncertainty_m(name) for name in cell.fixed_names}
        # as far as the belief puts any part from where the demonstrator had it, relative to the
        # frame's part, and the uncertainty beyond that
        offsets = {name: np.array(value[:2]) for name, value in self.model.offsets_m().items()}
        anchor = offsets.get(segment.frame.position, np.zeros(2))
        moved = max(float(np.linalg.norm(value - anchor)) for value in offsets.values())
        limit = moved + max(room.values())
        samples = range(start, segment.event_index + 1)
        course = [
            cell.moving_parts(
                placed.compose(Pose2(*segment.pose[k])), float(segment.channels[k, 0])
            )
            for k in samples
        ]
        meant = [made | (segment.held[k] if segment.held else frozenset()) for k in samples]
        nears = near_samples(course, cell.fixed, meant, room, limit)
        first = min((k for k, near in nears if crowded(near)), default=None)
        if first is None:
            return np.zeros(2), 0.0
        at_event = PlanarSample(0.0, course[-1][0].pose, float(segment.channels[samples[-1], 0]))
        normals = cell.press_directions(at_event, made)
        # normals within ALIGNED of each other are one direction (two block tops a few mrad apart)
        along = scipy.linalg.null_space(np.array(normals), rcond=ALIGNED) if normals else np.eye(2)
        nearby = [near for _, near in nears]
        return shift(nearby, limit, along), float(segment.time_s[start + first])

    def _clear_run(self, context: RunContext, segment: FeatureSegment) -> Array | None:
        """In a free state, for the scene's ``free_clearance_m``: where the course up to its
        event keeps that far from the fixed parts as the robot knows them."""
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

    def _efforts(self, segment: FeatureSegment) -> Array:
        """Per sample: the stage time the course takes to there at the stage's top speed on
        its busiest axis (translation and turn; frame coordinates)."""
        key = id(segment)
        if key not in self._effort:
            steps = np.abs(np.diff(segment.pose, axis=0))
            linear = np.linalg.norm(steps[:, :2], axis=1) / self.max_velocity[0]
            turning = steps[:, 2] / self.max_velocity[2]
            self._effort[key] = np.concatenate([[0.0], np.cumsum(np.maximum(linear, turning))])
        return self._effort[key]

    def advance(self, context: RunContext, course: _Course, state: Array) -> tuple[float, float]:
        """The segment time now and the pace it was reached at: the demonstrated pace, or in
        free motion on a clear course with the robot on it (within the clearance), as fast as
        ``PACE_SPEED_FRACTION`` of the stage's speed allows, never past the clear run's end. In
        free motion the course waits while the robot is off it by more than the clearance (the
        belief's uncertainty where the scene sets none): a segment entered far from its samples
        (a free → seat step the demonstrator began low in a passage, the robot high above it) is
        reached first and followed from there, not run out while the robot is still on its way
        (measured on a peg lowered between two blocks: 0 of 6 trials without, 5 of 6 with)."""
        step = max(context.time_s - course.at_s, 0.0)
        segment = course.segment
        now = course.time_s
        ahead = now + step
        clearance = self.model.scene.free_clearance_m
        off_course = self._off_course(course, now, state)
        if course.clear_until_s is not None and clearance is not None and now < segment.event_s:
            end = float(course.clear_until_s[segment.index_at(now)])
            if end > now and off_course <= clearance:
                effort = self._efforts(segment)
                reached = np.interp(now, segment.time_s, effort) + PACE_SPEED_FRACTION * step
                fast = float(np.interp(reached, effort, segment.time_s))
                ahead = max(ahead, min(fast, end))
        course.waiting = False
        if context.formation.is_free and now < segment.event_s:
            reach = clearance if clearance is not None else self._room()
            if off_course > reach:
                ahead = now  # the course waits for the robot to come onto it
                course.waiting = True
        course.time_s, course.at_s = ahead, context.time_s
        return ahead, (ahead - now) / step if step > 0 else 1.0

    def _off_course(self, course: _Course, time_s: float, state: Array) -> float:
        """How far ``state`` (frame coordinates) is from the course at ``time_s`` as the robot
        follows it: shifted to pass the parts (a course that waited for the robot measured
        from the unshifted one would wait for ever once the shift grew past its reach)."""
        segment = course.segment
        pose, _ = segment.pose_at(time_s)
        shift = segment.frame.pose(self.model.cell).rotation().T @ self._shift(course, time_s)
        on_course = np.hstack(
            [pose[:2] + shift, pose[2], segment.channels[segment.index_at(time_s)]]
        )
        return float(_distances(on_course[None, :], state)[0])

    @staticmethod
    def _shift(course: _Course, time_s: float) -> Array:
        """The course's shift (world, m) at segment time ``time_s``: grown in from the entry to
        :attr:`_Course.shifted_by_s`."""
        span = course.shifted_by_s - course.entered_s
        grown = 1.0 if span <= 0.0 else float(np.clip((time_s - course.entered_s) / span, 0, 1))
        shift: Array = course.shift_m * grown
        return shift

    def _room(self) -> float:
        """The belief's largest uncertainty of a fixed part's placement (m)."""
        return max(self.model.uncertainty_m(name) for name in self.model.cell.fixed_names)

    def elapsed(self, context: RunContext, course: _Course) -> float:
        """The segment time now (at the demonstrated pace since the last step)."""
        return course.time_s + max(context.time_s - course.at_s, 0.0)

    # the contacts ----------------------------------------------------------------------------

    def _seen(self, observation: PlanarSample) -> frozenset[ContactPair]:
        """The contacts as ψ reads them, read as often as ψ does (``LOG_RATE_HZ``)."""
        cached = self._seen_at
        if cached is None or observation.time_s - cached[0] >= 1.0 / LOG_RATE_HZ - 1e-9:
            self._seen_at = cached = (
                observation.time_s,
                self.model.cell.contact_formation(observation).pairs,
            )
        return cached[1]

    @staticmethod
    def _target_pairs(context: RunContext) -> frozenset[ContactPair]:
        desired = context.desired_event
        if desired is None:
            return frozenset()
        return context.automaton.state(desired[1]).formation.unrefined.pairs

    def split(self, context: RunContext, segment: FeatureSegment, time_s: float) -> ContactSplit:
        """The desired event's split, with the demonstrator's contacts ``time_s`` into
        ``segment`` when it is that event's (not a course carried on from the last one)."""
        own = segment if segment.transition == context.desired_event else None
        return ContactSplit.of(context, self.model.cell, own, time_s)

    def pair_stiffness(self, pair: ContactPair, normal: Array, observation: PlanarSample) -> float:
        """The stiffness met pressing along contact ``pair``'s ``normal``: the contact's, in
        series with the compliant joint's spring where the pair is on the compliant part (the
        part slides along its axis, so a normal along the axis meets the spring)."""
        contact = self.controller.stiffness_n_m
        scene = self.model.scene
        spring = scene.moving.compliant
        if spring is None:
            return contact
        if not pair & self._spring_features:
            return contact
        axis = observation.pose.rotation() @ np.asarray(spring.axis, dtype=np.float64)
        along = float(normal @ axis)
        return 1.0 / (1.0 / contact + along**2 / spring.stiffness_n_m)

    def guard_speed(self, cap_n: float, stiffness_n_m: float) -> float:
        """The speed into a contact at which one control step raises its force by at most
        ``cap_n`` (what the QP's force row allows from rest), at most the stage's speed."""
        return min(cap_n / (stiffness_n_m * self.controller.dt_s), float(self.max_velocity[0]))

    def _touched(self, pairs: Sequence[ContactPair]) -> set[str]:
        part_of = self.part_of
        return {part_of[label] for pair in pairs for label in pair if label in part_of}

    def _load_on(self, observation: PlanarSample, parts: set[str]) -> Array:
        """The load the sensors read on fixed parts ``parts`` (world, N)."""
        forces = [observation.forces_n[name] for name in sorted(parts)]
        return np.asarray(np.sum(forces, axis=0) if forces else np.zeros(2), dtype=np.float64)

    def _part(self, pair: ContactPair) -> str | None:
        """The fixed part contact ``pair`` touches."""
        return next((self.part_of[label] for label in sorted(pair) if label in self.part_of), None)

    def centres(self, observation: PlanarSample, pairs: Sequence[ContactPair]) -> dict[str, Array]:
        """Per fixed part, the centre of the believed points of its contacts among ``pairs``
        (world): a part's sensor reads one resultant, so a turn between two contacts on one
        part is no direction its force tells apart (it is left to the course), while one
        between contacts on two parts is (each part's load is read)."""
        grouped: dict[str, list[Array]] = {}
        for pair, point in zip(pairs, self.model.cell.pair_points(observation, pairs), strict=True):
            part = self._part(pair)
            if part is not None:
                grouped.setdefault(part, []).append(point)
        return {part: np.mean(points, axis=0) for part, points in grouped.items()}

    def turn_centre(
        self, observation: PlanarSample, kept: Sequence[ContactPair], made: Sequence[ContactPair]
    ) -> Array:
        """The point a step's turn is about (world): the centre of the ``kept`` contacts'
        points, else of the ``made`` ones', else the moving part's origin. About it a part's
        own rows are translations and the turn is left to the course, and a contact another
        part closes by a turn is closed by turning about what holds the part."""
        for pairs in (kept, made):
            if pairs:
                centre: Array = np.mean(self.model.cell.pair_points(observation, pairs), axis=0)
                return centre
        return np.array([observation.pose.x_m, observation.pose.y_m])

    def units(self, observation: PlanarSample) -> Array:
        """The DEC's command units over the stage's (3 × 3): ``(v_c, ω·L)``, the velocity of
        the turn's centre :attr:`about` and the turn as the speed of a point ``L`` (the part's
        reach) from it, of the stage's ``(v, ω)`` at the part's origin; so that a turn and a
        slide that move the part's points as fast weigh the same."""
        arm = self._about(observation) - np.array([observation.pose.x_m, observation.pose.y_m])
        return np.array([[1.0, 0.0, -arm[1]], [0.0, 1.0, arm[0]], [0.0, 0.0, self.length_m]])

    def _about(self, observation: PlanarSample) -> Array:
        if self.about is None:
            return np.array([observation.pose.x_m, observation.pose.y_m])
        return self.about

    def wrench(self, loads: Array, points: dict[str, Array], observation: PlanarSample) -> Array:
        """``(Fx, Fy, τ/L)`` of part loads ``loads`` (… × parts × 2, in the order of
        ``points``' keys), each applied at its part's point, the moment about the turn's centre:
        the load in the DEC's units, whose product with a row is the force along it."""
        arms = np.array(list(points.values())).reshape(-1, 2) - self._about(observation)
        moments = arms[:, 0] * loads[..., 1] - arms[:, 1] * loads[..., 0]
        total: Array = np.concatenate(
            [loads.sum(axis=-2), moments.sum(axis=-1, keepdims=True) / self.length_m], axis=-1
        )
        return total

    def load_at(self, observation: PlanarSample, points: dict[str, Array]) -> Array:
        """The load the sensors read on the parts of ``points``, as :meth:`wrench`."""
        loads = np.array([observation.forces_n[name] for name in points]).reshape(-1, 2)
        return self.wrench(loads, points, observation)

    def demonstrated_at(
        self, segment: FeatureSegment, points: dict[str, Array], observation: PlanarSample
    ) -> Array:
        """T × 3: the demonstrator's load over the segment on the parts of ``points``, as
        :meth:`wrench` (read at the points the robot's contacts are at now)."""
        names = list(segment.part_names)
        present = {name: point for name, point in points.items() if name in names}
        loads = segment.loads_n[:, [names.index(name) for name in present]]
        return self.wrench(loads, present, observation)

    def generalised(
        self,
        observation: PlanarSample,
        pairs: Sequence[ContactPair],
        directions: Array,
        centres: dict[str, Array] | None = None,
    ) -> Array:
        """Per pair, its direction in the plane ``d`` as a unit row of the DEC's command
        (:meth:`units`): ``(d, (r × d)_z / L)`` normalised, with ``r`` from the turn's centre
        to the contact point (to its part's entry of ``centres`` where it has one, the point
        that part's load is read at), so that the row times the command is how fast the
        moving part's point there moves along ``d`` (a turn sweeps a contact too). With ``L``
        the part's reach the turn's share is the lever's share of the part: a contact on
        another part that only a turn about a kept one closes (a stepped part set down on two
        pins of different height, the tall one met first) is a direction of its own, not one
        the kept contact holds, as it was with the turn in rad/s (a share of the lever in
        metres, 0.05)."""
        origin = self._about(observation)
        centres = centres or {}
        points = [
            centres.get(self._part(pair) or "", point)
            for pair, point in zip(
                pairs, self.model.cell.pair_points(observation, pairs), strict=True
            )
        ]
        arms = np.array(points).reshape(-1, 2) - origin
        moment = (arms[:, 0] * directions[:, 1] - arms[:, 1] * directions[:, 0]) / self.length_m
        rows = np.column_stack([directions, moment])
        unit: Array = rows / np.linalg.norm(rows, axis=1)[:, None]
        return unit

    def kept_rows(
        self,
        rows: _Rows,
        kept: frozenset[ContactPair],
        observation: PlanarSample,
        segment: FeatureSegment,
        time_s: float,
        feedforward: Array,
        seen: frozenset[ContactPair],
    ) -> None:
        """Hold the kept contacts: the directions their normals span (the stiffest contacts'
        first), each force-controlled, moving along it as the demonstration's contact point did
        (``feedforward``: the course's rate) — but a direction as soft as the compliant joint,
        where the belief's uncertainty changes the force by less than ``HOLD_FLOOR_N``, which
        the course tracks (a plunger compressed as demonstrated). A direction none of whose
        contacts ψ reads (``seen``) and whose parts' load along it is under ``HOLD_FLOOR_N`` is
        approached again at the guarded speed (a contact ψ reads on and off while it carries the
        load, the spindle's plunger on the left part's chamfer, is held, not re-approached)."""
        cell = self.model.cell
        facing = cell.facing(observation, sorted(kept, key=sorted))
        pairs = [pair for pair, on in zip(sorted(kept, key=sorted), facing, strict=True) if on]
        normals = cell.press_directions(observation, pairs)  # slid off its edge: the course's
        if not normals:
            return
        planar = np.array(normals)
        rows.centres = centres = self.centres(observation, pairs)
        stacked = self.generalised(observation, pairs, planar, centres)
        parts = self._touched(pairs)
        demonstrated = self.demonstrated_at(segment, centres, observation)
        now = np.array([np.interp(time_s, segment.time_s, column) for column in demonstrated.T])
        load = self.load_at(observation, centres)
        stiffness = np.array(
            [
                self.pair_stiffness(pair, normal, observation)
                for pair, normal in zip(pairs, planar, strict=True)
            ]
        )
        uncertainty = max(self.model.uncertainty_m(part) for part in parts)
        inwards = stacked.mean(axis=0)
        basis: list[Array] = []
        for index in np.argsort(-stiffness, kind="stable"):
            row = _Rows(basis).free(stacked[index])
            if row is not None:
                basis.append(row if row @ inwards >= 0 else -row)
        for row in basis:
            sides = stacked @ row
            k_row = float(np.max(stiffness * sides**2))
            if k_row * uncertainty < HOLD_FLOOR_N:
                continue  # as soft as the compliant joint: the course tracks it
            bilateral = bool(np.any(sides > BILATERAL_COS) and np.any(sides < -BILATERAL_COS))
            series = demonstrated @ row
            held = float(now @ row) if bilateral else max(float(now @ row), HOLD_FLOOR_N)
            peak = float(np.max(np.abs(series))) if bilateral else float(series.max())
            cap = FORCE_MARGIN * max(peak, held) + FORCE_MARGIN_N
            along = float(row @ feedforward)
            on_row = np.abs(sides) >= SAME  # the contacts this direction is theirs
            touching = any(pair in seen for pair, on in zip(pairs, on_row, strict=True) if on)
            pushed = float(row @ load) >= HOLD_FLOOR_N  # loaded along it: not lost, held
            guarded = not (bilateral or touching or pushed)
            nominal = along + self.guard_speed(cap, k_row) if guarded else along
            theirs = tuple(pair for pair, on in zip(pairs, on_row, strict=True) if on)
            rows.add(row, held, nominal, cap, k_row, float(row @ load), theirs, "kept")

    def made_rows(
        self,
        rows: _Rows,
        made: frozenset[ContactPair],
        observation: PlanarSample,
        segment: FeatureSegment,
        pressing: bool,
        context: RunContext,
        seen: frozenset[ContactPair],
        tracking: Array,
    ) -> None:
        """Guard the made contacts within the belief's uncertainty of their parts: along each,
        the course's motion (``tracking``), its speed bounded by the force row's cap. Once
        ``pressing``, close every one: along its own direction at the guarded speed until ψ
        reads it (``seen``), then by the push alone. What a part's sensor reads along a made
        contact's direction may be the friction of the kept contacts on that part (the made
        direction lies in their tangent space): a made contact is pressed with the demonstrated
        push on top of what that friction can take (the belief's friction coefficient times the
        kept contacts' normal load on the part)."""
        cell = self.model.cell
        uncertainty = {name: self.model.uncertainty_m(name) for name in cell.fixed_names}
        pairs = sorted(made, key=sorted)
        gaps = cell.gaps(observation, pairs, uncertainty)
        # each part's load read at the centre of its kept contacts, else of its made ones
        points = {**self.centres(observation, pairs), **rows.centres}
        normals = self.generalised(
            observation, pairs, np.array(cell.press_directions(observation, pairs)), points
        )
        approach = self.generalised(observation, pairs, np.array([d for _, d, _ in gaps]), points)
        kept = np.array(rows.rows) if rows.rows else np.zeros((0, 3))
        push = self.demonstrated_at(segment, points, observation)[segment.event_index]
        candidates = []
        for (gap, _, part), direction, normal, pair in zip(
            gaps, approach, normals, pairs, strict=True
        ):
            if not pressing and gap > uncertainty[part]:
                continue  # far: the course brings it closer
            load = self.load_at(observation, {part: points[part]})
            friction = self.model.friction * float(np.linalg.norm(kept @ load))
            felt = pair in seen
            # approached towards the point aimed at, pressed along the normal once felt
            aim = normal if felt else direction
            candidates.append((not felt, gap, aim, normal, pair, load, friction))
        opened = [gap for approaching, gap, *_ in candidates if approaching]
        self._note_progress(context, min(opened, default=0.0))
        for approaching, _, direction, normal, pair, load, friction in sorted(
            candidates, key=lambda c: c[:2]
        ):
            row = rows.free(direction)
            if row is None:
                continue  # what the kept contacts (or one felt) hold already
            pressed = max(float(push @ row), HOLD_FLOOR_N) + friction
            cap = FORCE_MARGIN * pressed + FORCE_MARGIN_N
            met = direction if approaching else normal  # how it will meet, or meets, the part
            k_row = self.pair_stiffness(pair, met[:2], observation) * float(met @ row) ** 2
            if k_row * uncertainty[part] < HOLD_FLOOR_N:
                continue  # as soft as the compliant joint: the course brings it
            if not approaching:
                nominal = 0.0  # ψ reads it: held by the push alone
            elif pressing:
                nominal = self.guard_speed(cap, k_row)
            else:
                nominal = float(row @ tracking)  # the course, guarded by the force row's cap
            rows.add(row, pressed, nominal, cap, k_row, float(row @ load), (pair,), "made")

    def pressable(
        self,
        split: ContactSplit,
        observation: PlanarSample,
        free: bool,
        source: frozenset[ContactPair] = frozenset(),
        target: frozenset[ContactPair] = frozenset(),
    ) -> bool:
        """Whether a press can close the made contacts: one of them along a direction the kept
        contacts do not hold (within ``ALIGNED``, as :meth:`made_rows` adds them), or a face
        the target formation has flush and the ``source`` formation has not, which a turn lays
        flush (:meth:`turns_flush`). A contact made opposite the kept ones (a key slid under a
        lip while held on the floor) cannot be pressed closed without leaving them: the course
        makes it, and goes on past the demonstrated event to where the demonstrator went."""
        cell = self.model.cell
        new_face = cell.flush_turn(observation, source) is None
        if new_face and self.turns_flush(observation, target):
            return True
        kept = [] if free else sorted(split.kept, key=sorted)
        kept = [pair for pair, on in zip(kept, cell.facing(observation, kept), strict=True) if on]
        held = _Rows(centres=self.centres(observation, kept))
        if kept:
            normals = np.array(cell.press_directions(observation, kept))
            for row in self.generalised(observation, kept, normals, held.centres):
                free_row = held.free(row)
                if free_row is not None:
                    held.rows.append(free_row)
        made = sorted(split.made, key=sorted)
        directions = cell.press_directions(observation, made)
        if not directions:
            return False
        points = {**self.centres(observation, made), **held.centres}
        return any(
            held.free(row) is not None
            for row in self.generalised(observation, made, np.array(directions), points)
        )

    def turns_flush(self, observation: PlanarSample, target: frozenset[ContactPair]) -> bool:
        """Whether a turn lays a face of ``target`` flush (:meth:`PlanarCell.face_turns`): one
        of its vertices on its edge (within the belief's uncertainty of the part), the others
        no farther from it than the turn that lays the face flush brings them (a bar pivoted
        about its corner on a slot's floor). A face all of whose vertices are farther off is
        reached along the course, not by turning (a stepped pin's head still 2 mm above the
        step it seats on, the course's event at the edge of the goal pose's tolerance)."""
        cell = self.model.cell
        for edge, vertices, turn in cell.face_turns(observation, target):
            pairs = [frozenset({vertex, edge}) for vertex in vertices]
            gaps = cell.gaps(observation, pairs)
            points = cell.pair_points(observation, pairs)
            order = np.argsort([gap for gap, _, _ in gaps], kind="stable")
            nearest, part = gaps[order[0]][0], gaps[order[0]][2]
            room = self.model.uncertainty_m(part)
            if nearest > room:
                continue
            pivot = points[order[0]]
            if all(
                gaps[k][0] <= abs(turn) * float(np.linalg.norm(points[k] - pivot)) + room
                for k in order[1:]
            ):
                return True
        return False

    def felt_rows(
        self, rows: _Rows, observation: PlanarSample, holding: frozenset[ContactPair]
    ) -> None:
        """Yield to a load the belief does not explain: a fixed part whose sensor reads more
        than ``LOADED_N`` with none of the step's rows on it and no kept contact ψ reads
        (``holding``; one the course tracks, as soft as the compliant joint, is loaded as
        demonstrated) is touched where the robot does not believe it is (a cap's leg landing
        on a post's chamfer the calibration puts 0.35 mm away): along the load the part is held
        with ``HOLD_FLOOR_N``, the course going on in the other directions, so that it slides
        along what it met (down the chamfer) instead of jamming into it."""
        covered = self._touched([pair for pairs in rows.pairs for pair in pairs] + [*holding])
        for name, force in sorted(observation.forces_n.items()):
            load = np.array([*force, 0.0])
            size = float(np.linalg.norm(load))
            if name in covered or size <= LOADED_N:
                continue
            row = rows.free(load / size)
            if row is None:
                continue
            cap = FORCE_MARGIN * HOLD_FLOOR_N + FORCE_MARGIN_N
            stiffness = self.controller.stiffness_n_m
            rows.add(row, HOLD_FLOOR_N, 0.0, cap, stiffness, float(row @ load), (), "felt")

    def _note_progress(self, context: RunContext, gap_m: float) -> None:
        progress = self._progress
        if progress.entry_s != context.state_entry_time_s:
            progress = self._progress = _Progress(context.state_entry_time_s, at_s=context.time_s)
        cell = self.model.cell
        resolution = min(cell.contact_tolerance_m(name) for name in cell.fixed_names)
        if gap_m <= progress.gap_m - resolution or progress.gap_m == math.inf:
            progress.gap_m, progress.at_s = gap_m, context.time_s

    def leave_broken(
        self,
        broken: frozenset[ContactPair],
        seen: frozenset[ContactPair],
        observation: PlanarSample,
        velocity: Array,
    ) -> Array:
        """``velocity`` (the DEC's units) with no component pressing into a ``broken`` contact
        while ψ reads it (``seen``): one slid off its edge's end holds nothing back (the stem of
        a tee slid off a block's top drops into the gap beside it), one still read is not
        pressed into before it is left (a block slid over a pocket's edge drops only once its
        corner is past it)."""
        cell = self.model.cell
        pairs = sorted(broken & seen, key=sorted)
        directions = cell.press_directions(observation, pairs)
        if not directions:
            return velocity
        stacked = self.generalised(observation, pairs, np.array(directions))
        for row in _span(stacked, stacked.mean(axis=0)):
            velocity = velocity - row * max(float(row @ velocity), 0.0)
        return velocity

    # φ ---------------------------------------------------------------------------------------

    def command(self, context: RunContext, observation: PlanarSample) -> Array:
        course = self.course(context, observation)
        if course is None:
            context.course_error_m = None
            self.controller.previous = self._previous = np.zeros(3)
            return np.zeros(3)
        segment = course.segment
        state = self.state_vector(observation, segment.frame)
        context.course_error_m = segment.distance_from(state)
        time_s, pace = self.advance(context, course, state)
        split = self.split(context, segment, time_s)
        seen = self._seen(observation)
        kept = [] if context.formation.is_free else sorted(split.kept, key=sorted)
        facing = self.model.cell.facing(observation, kept)
        self.about = self.turn_centre(
            observation,
            [pair for pair, on in zip(kept, facing, strict=True) if on],
            sorted(split.made, key=sorted),
        )
        units = self.units(observation)
        self.controller.previous = units @ self._previous
        made_one = bool(split.made & seen)  # the event has begun: close the rest
        pressing = (
            bool(split.made)
            and not course.carried
            and (time_s >= segment.event_s or made_one)
            and self.pressable(
                split,
                observation,
                context.formation.is_free,
                context.formation.unrefined.pairs,
                self._target_pairs(context),
            )
        )
        if pressing:  # the made contacts are closed from the event pose, held
            time_s = course.time_s = segment.event_s
            pace = 0.0
            if course.pressing_from_s is None:
                course.pressing_from_s = context.time_s
        feedforward, correction = self._tracking(
            course, time_s, pace, observation, self._way_round(course, time_s, observation)
        )
        if pressing:
            flush = self.model.cell.flush_turn(observation, self._target_pairs(context))
            if flush is not None:  # a face the event makes: laid flush as the robot believes
                correction[2] = self.gain_per_s * flush
        feedforward, correction = units @ feedforward, units @ correction
        tracking = feedforward + correction
        rows = _Rows()
        if not context.formation.is_free:
            self.kept_rows(rows, split.kept, observation, segment, time_s, feedforward, seen)
        if split.made:
            self.made_rows(
                rows, split.made, observation, segment, pressing, context, seen, tracking
            )
        self.felt_rows(rows, observation, split.kept & seen)
        velocity = rows.tangent(tracking)
        if split.broken:
            velocity = self.leave_broken(split.broken, seen, observation, velocity)
        for row, along in zip(rows.rows, rows.nominal, strict=True):
            velocity = velocity + row * along
        nominal = velocity
        total = np.array([*self._load_on(observation, set(observation.forces_n)), 0.0])
        applied = rows.sensed(total)
        wanted = self.controller(rows.reference(nominal), applied, context.time_s)
        command = np.asarray(np.linalg.solve(units, wanted), dtype=np.float64)
        self._previous = command
        self._remember(context, course, time_s, split, rows, seen, command)
        return command

    def _remember(
        self,
        context: RunContext,
        course: _Course,
        time_s: float,
        split: ContactSplit,
        rows: _Rows,
        seen: frozenset[ContactPair],
        command: Array,
    ) -> None:
        """Keep what this step did, for an explanation of a failure (:attr:`last`; per
        contact in :attr:`notes`, the last step ψ read it, or the latest)."""
        segment = course.segment
        _, rate = segment.pose_at(time_s)
        log_time_s = segment.log_start_s + time_s
        self.last = StepNote(
            context.time_s,
            context.desired_event,
            segment.demonstration,
            log_time_s,
            split,
            course.pressing_from_s is not None,
        )
        speed = float(np.linalg.norm(command[:2]))
        demonstrated = float(np.linalg.norm(rate[:2]))
        for pairs, kind, target, measured in zip(
            rows.pairs, rows.kinds, rows.targets, rows.measured, strict=True
        ):
            for pair in pairs:
                if pair not in seen and pair in self.notes and self.notes[pair].seen:
                    continue  # keep the last step ψ read it: where it was lost
                self.notes[pair] = ContactNote(
                    kind,
                    context.time_s,
                    pair in seen,
                    target,
                    measured,
                    speed,
                    demonstrated,
                    segment.demonstration,
                    log_time_s,
                )

    def _course_pose(self, course: _Course, time_s: float) -> Pose2:
        """Where the course is at ``time_s`` (world; shifted to pass the parts)."""
        segment = course.segment
        pose, _ = segment.pose_at(time_s)
        target = segment.frame.pose(self.model.cell).compose(Pose2(*pose))
        shift = self._shift(course, time_s)
        return Pose2(target.x_m + shift[0], target.y_m + shift[1], target.theta_rad)

    def _way_round(self, course: _Course, time_s: float, observation: PlanarSample) -> Array | None:
        """While the course waits for the robot in free motion: the next point (world x, y) of
        the way round the parts to it, when the straight way runs through one (the route
        found once per wait, keeping the belief's uncertainty and ψ's tolerance from the parts;
        a point is passed within the belief's uncertainty); None otherwise."""
        if not course.waiting:
            course.route = None
            return None
        cell = self.model.cell
        if course.route is None:
            margin = self._room() + max(cell.contact_tolerance_m(name) for name in cell.fixed_names)
            route = free_route(cell, observation.pose, self._course_pose(course, time_s), margin)
            course.route = route[:-1] if route else []  # the last point is the course itself
        position = np.array([observation.pose.x_m, observation.pose.y_m])
        while course.route and np.linalg.norm(course.route[0] - position) <= self._room():
            course.route.pop(0)
        return course.route[0] if course.route else None

    def _tracking(
        self,
        course: _Course,
        time_s: float,
        pace: float,
        observation: PlanarSample,
        aim: Array | None = None,
    ) -> tuple[Array, Array]:
        """The course's rate at ``time_s`` (times ``pace``) and the correction ``gain ×
        (course − pose)``, both in the world frame (the course shifted to pass the parts); the
        position's correction towards ``aim`` (world x, y) instead when given."""
        segment = course.segment
        placed = segment.frame.pose(self.model.cell)
        _, rate = segment.pose_at(time_s)
        feedforward = np.array([*(placed.rotation() @ rate[:2]), rate[2]]) * pace
        target = self._course_pose(course, time_s)
        towards = np.array([target.x_m, target.y_m]) if aim is None else aim
        error = np.array(
            [
                towards[0] - observation.pose.x_m,
                towards[1] - observation.pose.y_m,
                math.remainder(target.theta_rad - observation.pose.theta_rad, math.tau),
            ]
        )
        return feedforward, self.gain_per_s * error

    def admits(self, state: StateId, observation: PlanarSample, context: RunContext) -> bool:
        """Skip-ahead into ``state``: when the states the plan passes over lie between the
        state left and ``state`` (:func:`between`), the contact changes of the steps skipped
        happened together; otherwise only inside its demonstrated entries: the robot's pose and
        channels within the spread of the entries of the segments that leave it (in each
        segment's frame), widened by the scene's ``graze_tube_m``."""
        if context.plan is not None and state in context.plan.states[2:]:
            states = context.plan.states
            passed = states[1 : states.index(state, 2)]
            formation = context.automaton.state
            if all(
                between(
                    formation(states[0]).formation,
                    formation(s).formation,
                    formation(state).formation,
                    self.refinements,
                )
                for s in passed
            ):
                return True
        for frame, low, high in self.entry_regions.get(state, ()):
            vector = self.state_vector(observation, frame)
            if np.all((vector >= low) & (vector <= high)):
                return True
        return False

    def on_the_way(self, state: StateId, observation: PlanarSample, context: RunContext) -> bool:
        """An event into a state that lies :func:`between` the desired event's source and
        target made or broke a part of its contacts first (or, back in the source, undid
        them): the event's course goes on."""
        desired = context.desired_event
        if desired is None:
            return False
        formation = context.automaton.state
        return between(
            formation(desired[0]).formation,
            formation(state).formation,
            formation(desired[1]).formation,
            self.refinements,
        )

    def failure(self, context: RunContext) -> str | None:
        if context.desired_event is None:
            return None
        if not self.options(context):
            return "no-demonstration"
        course = self._course
        if course is None or self._key != (context.state_entry_time_s, context.desired_event):
            return None  # entered now: the next command chooses the course
        if course.carried:
            return None  # the previous course still runs
        if course.pressing_from_s is not None:
            ran_out_s = context.time_s - course.pressing_from_s
        else:
            ran_out_s = self.elapsed(context, course) - course.segment.duration_s
        if ran_out_s <= 0.0:
            return None  # the course still runs
        progress = self._progress
        last = progress.at_s if progress.entry_s == context.state_entry_time_s else -math.inf
        return TIMEOUT if min(context.time_s - last, ran_out_s) > PATIENCE_S else None
