"""Why a planar trial failed, in words, and what would likely fix it.

From what the trial left — how it ended (:class:`~hds.runtime.RunResult`), the last
observation, the robot's belief of the cell and, with the contact-driven DEC, what it last did
with every contact it held or made (:class:`~hds_tasks.planar.contact_driven.ContactNote`) —
and from the task file (its scene, its waypoint demonstrations and when each recording set off
towards each waypoint), :func:`explain` says which contact was lost, met instead or never made,
where and when, the force and speed the demonstration and the robot had there, and one concrete
change to the task file: ``force_n`` on a waypoint, a slower waypoint, a chamfer or clearance
larger than the simulator's collision rounding, a goal pose where the part rests, ψ's
``contact_tolerance_m``, a longer exploration.
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import shapely
import shapely.ops

from hds.automaton import StateId
from hds.contacts import ContactPair
from hds.planar import Pose2
from hds.runtime import NO_PATH, TIMEOUT, UNEXPECTED_EVENT, UNKNOWN_FORMATION, RunResult
from hds.spec.models import TaskSpec
from hds_tasks.planar.calibration import GATE_SIGMAS, LOADED_N, CellModel
from hds_tasks.planar.cell import COLLISION_ROUNDING_M, PlanarSample, has_mesh_pieces
from hds_tasks.planar.contact_driven import HOLD_FLOOR_N, ContactNote, ContactSplit, StepNote

TOLERANCE_BAND = 3.0
"""A load the robot believes within this many contact tolerances of the part is taken as ψ's
tolerance being too tight (the suggestion: a larger ``contact_tolerance_m``); farther, as the
part being elsewhere than believed (the suggestion: more clearance)."""

SHORT_COS = math.cos(math.radians(45.0))
"""A part that ends off a pose goal with the goal within 45° of the demonstrations' last
direction of travel stopped short of its seat on the way in (jammed), rather than resting in a
seat the goal pose misses."""
STILL_M_S = 0.002
"""A kept contact lost where the demonstration moved along it slower than this was not slid
off (a slower waypoint would not help): the event's other contacts pushed the part off it."""


STALLED_FRACTION = 0.5
"""A trial whose time ran out though the rest of its plan, at the demonstrations' mean times
from when it entered its last state, would have ended within this fraction of the limit lost
that time in the state, not to a long path."""


@dataclass(frozen=True)
class Explanation:
    """A failed trial in words: what happened, and what to change (``kind`` names the case:
    ``contact-lost``, ``contact-met``, ``contact-not-made``, ``contact-not-read``,
    ``goal-pose-off-seat``, ``tolerance``, ``force-limit``, ``time-limit``, ``stalled``,
    ``passage-closed``,
    ``unknown-formation``, ``no-path``, ``no-demonstration``, ``other``)."""

    kind: str
    what: str
    change: str

    def as_dict(self) -> dict[str, str]:
        return {"kind": self.kind, "what": self.what, "change": self.change}


@dataclass(frozen=True)
class Failure:
    """What a failed trial left, as :func:`explain` reads it."""

    result: RunResult
    last: PlanarSample | None
    model: CellModel
    step: StepNote | None = None
    notes: Mapping[ContactPair, ContactNote] | None = None
    peak_force_n: float = 0.0
    limit_n: float = math.inf
    max_time_s: float = math.inf
    """The trial's time limit."""
    goal_pose: Pose2 | None = None
    """A pose goal where the trial's cell put it (the final check's), if known; else where the
    robot believes it is."""


def _pair_text(pair: ContactPair) -> str:
    return "-".join(sorted(pair))  # as a formation prints it


def _mm(metres: float) -> str:
    return f"{metres * 1e3:.2f} mm"


def waypoint_at(
    spec: TaskSpec, demonstration: str, log_time_s: float, starts: Mapping[str, Sequence[float]]
) -> str:
    """``waypoint k of 'name'`` (1-based, as written) the demonstration was heading for at
    ``log_time_s`` of its recording, or ``the demonstration 'name' at t = … s`` without the
    recording's timing."""
    times = starts.get(demonstration)
    demo = next((d for d in spec.demonstrations if d.name == demonstration), None)
    if not times or demo is None or demo.waypoints is None:
        return f"the demonstration {demonstration!r} at t = {log_time_s:.2f} s of its recording"
    segment = max(bisect.bisect_right(list(times), log_time_s) - 1, 0)
    number = min(segment + 2, len(demo.waypoints))
    return f"waypoint {number} of {demonstration!r}"


def _parts_of(model: CellModel, pair: ContactPair) -> str:
    names = model.scene.part_labels()
    owners = [name for name, (vertices, edges) in names.items() if pair & {*vertices, *edges}]
    fixed = [name for name in owners if name not in model.scene.moving_names()]
    return fixed[0] if fixed else owners[0]


def _lost(
    failure: Failure,
    lost: Sequence[ContactPair],
    spec: TaskSpec,
    starts: Mapping[str, Sequence[float]],
) -> Explanation:
    notes = failure.notes or {}
    pair = next((p for p in lost if p in notes), lost[0])
    where = _where(failure)
    part = _parts_of(failure.model, pair)
    note = notes.get(pair)
    if note is None:
        return Explanation(
            "contact-lost",
            f"the contact {_pair_text(pair)} with {part!r} was lost {where}",
            "demonstrate that step pressing on the contact: give its waypoint force_n and put "
            "the waypoint 2–3 mm beyond the surface",
        )
    waypoint = waypoint_at(spec, note.demonstration, note.log_time_s, starts)
    what = (
        f"the contact {_pair_text(pair)} with {part!r} was lost {where}: last held at "
        f"t = {note.time_s:.2f} s, pressed with {note.robot_n:.1f} N for {note.demonstrated_n:.1f}"
        f" N wanted, sliding at {note.speed_m_s * 1e3:.0f} mm/s (demonstrated "
        f"{note.demonstrated_speed_m_s * 1e3:.0f} mm/s)"
    )
    if note.demonstrated_n <= 2 * HOLD_FLOOR_N:
        change = (
            f"the demonstration barely pressed on it there: give {waypoint} force_n (3–5 N) and "
            "put its line 2–3 mm beyond the surface, so that the demonstration presses on the "
            "contact while it slides along it"
        )
    elif note.demonstrated_speed_m_s < STILL_M_S:
        change = (
            f"it was not sliding there: the press on the event's other contacts moved the part "
            f"off it; put the line of {waypoint} 2–3 mm beyond this surface too (force_n 3–5 N), "
            "so that the demonstration presses on this contact while it makes the others"
        )
    else:
        slower = max(note.demonstrated_speed_m_s / 2, 0.002)
        change = f"slow {waypoint}: speed_m_s: {slower:.3f} (it slid at "
        change += f"{note.demonstrated_speed_m_s * 1e3:.0f} mm/s there)"
    return Explanation("contact-lost", what, change)


def _met(
    failure: Failure,
    met: Sequence[ContactPair],
    made: frozenset[ContactPair],
    spec: TaskSpec,
    starts: Mapping[str, Sequence[float]],
) -> Explanation:
    pair = met[0]
    part = _parts_of(failure.model, pair)
    model = failure.model
    moving = model.scene.moving
    fixed = next(p for p in model.scene.fixed if p.name == part) if part != moving.name else None
    wanted = ", ".join(sorted(_pair_text(p) for p in made)) or "the next contacts"
    what = f"met {_pair_text(pair)} on {part!r} {_where(failure)} instead of making {wanted}"
    step = failure.step
    waypoint = (
        "the step's waypoint"
        if step is None
        else waypoint_at(spec, step.demonstration, step.log_time_s, starts)
    )
    rounded = has_mesh_pieces(moving.vertices) or (
        fixed is not None and has_mesh_pieces(fixed.vertices)
    )
    sigma = max(model.sigmas_m().values(), default=0.0)
    if rounded:
        rounding = _mm(COLLISION_ROUNDING_M)
        change = (
            f"the simulator rounds the corners of {part!r} or of the moving part by about "
            f"{rounding} (a part with a non-rectangular convex piece): a chamfer smaller than "
            f"that does not guide the part; make the chamfer larger than {rounding}, or pass "
            f"farther from {part!r} in {waypoint}"
        )
    else:
        change = (
            f"the robot knows where {part!r} is to about ±{_mm(3 * sigma)}: give the passage "
            f"more clearance than that, or demonstrate {waypoint} farther from {part!r} (or "
            "more slowly)"
        )
    return Explanation("contact-met", what, change)


def _where(failure: Failure) -> str:
    pose = None if failure.last is None else failure.last.pose
    at = f"at t = {failure.result.time_s:.2f} s"
    if pose is None:
        return at
    return f"{at}, pose ({pose.x_m:.4f} m, {pose.y_m:.4f} m, {math.degrees(pose.theta_rad):.1f}°)"


def _off_seat(failure: Failure, spec: TaskSpec) -> Explanation:
    """The goal's contacts reached away from a pose goal (where the trial's cell put it,
    :meth:`~hds_tasks.planar.cell.PlanarCell.goal_pose`): short of it on the way in (jammed), or
    beside it (the goal pose off the seat; the pose to write instead given in the task file's
    nominal cell)."""
    declared = None if spec.scene is None else spec.scene.goal.pose
    placed = failure.goal_pose or failure.model.cell.goal_pose()
    last = failure.last
    if declared is None or placed is None or last is None:
        return Explanation(
            "goal-pose-off-seat", f"ended away from the goal pose {_where(failure)}", ""
        )
    x, y = placed.x_m, placed.y_m
    off = math.hypot(last.pose.x_m - x, last.pose.y_m - y)
    way_in = _way_in(spec)
    if way_in is not None and off > 0.0:
        along = ((x - last.pose.x_m) * way_in[0] + (y - last.pose.y_m) * way_in[1]) / off
        if along >= SHORT_COS:
            model = failure.model
            uncertainty = max(
                model.uncertainty_m(name, prior=True) for name in model.cell.fixed_names
            )
            return Explanation(
                "stopped-short",
                f"stopped {_mm(off)} short of the goal pose on the way in {_where(failure)}",
                "the part jammed before its seat: give the fit more clearance per side than the "
                f"robot's uncertainty of the parts ({_mm(uncertainty)} here: {GATE_SIGMAS:g} σ "
                "of calibration_error_m plus contact_tolerance_m), a chamfer wider than that to "
                "guide it in, or, for a fixture the robot knows better, a smaller "
                "calibration_error_m",
            )
    nominal_x = last.pose.x_m + declared.x_m - x
    nominal_y = last.pose.y_m + declared.y_m - y
    nominal_theta = last.pose.theta_rad + declared.theta - placed.theta_rad
    return Explanation(
        "goal-pose-off-seat",
        f"reached the goal's contacts {_mm(off)} from the goal pose {_where(failure)}",
        "if the part rests in the seat there, the goal pose is off it: move the goal pose to "
        f"x_m: {nominal_x:.4f}, y_m: {nominal_y:.4f}, theta_deg: "
        f"{math.degrees(nominal_theta):.1f}, or give tolerance_m: "
        f"{math.ceil(off * 1e4 + 1) / 1e4:g}",
    )


def _way_in(spec: TaskSpec) -> tuple[float, float] | None:
    """The direction the waypoint demonstrations last moved in towards the goal (the mean of
    their last steps' unit directions), or None without any."""
    total = [0.0, 0.0]
    for demonstration in spec.demonstrations:
        waypoints = demonstration.waypoints or []
        if len(waypoints) < 2:
            continue
        dx = waypoints[-1].x_m - waypoints[-2].x_m
        dy = waypoints[-1].y_m - waypoints[-2].y_m
        length = math.hypot(dx, dy)
        if length > 0.0:
            total = [total[0] + dx / length, total[1] + dy / length]
    norm = math.hypot(*total)
    return None if norm == 0.0 else (total[0] / norm, total[1] / norm)


def _not_made(
    failure: Failure,
    split: ContactSplit | None,
    goal: StateId,
    target: StateId | None,
    spec: TaskSpec,
    starts: Mapping[str, Sequence[float]],
) -> Explanation:
    model = failure.model
    scene = model.scene
    last = failure.last
    made = sorted(split.made, key=sorted) if split is not None else []
    if last is None or not made:
        return Explanation(
            "other",
            f"the demonstrated motion ran out {_where(failure)} without the event",
            "demonstrate that step again, going on a little past the event",
        )
    reached = failure.result.context.formation.unrefined.pairs
    made = [pair for pair in made if pair not in reached] or made
    gaps = model.cell.gaps(last, made)
    widest = max(range(len(made)), key=lambda k: gaps[k][0])  # the pair that held it back
    (gap, _, part), pair = gaps[widest], made[widest]
    what = (
        f"pressed on without making {_pair_text(pair)} with {part!r} {_where(failure)}: the "
        f"robot believes it {_mm(gap)} away"
    )
    tolerance = model.cell.contact_tolerance_m(part)
    if target == goal and scene.goal.pose is not None and not model.cell.at_goal_pose(last.pose):
        off_seat = _off_seat(failure, spec)
        return Explanation(off_seat.kind, what, off_seat.change)
    kept_parts = {_parts_of(model, pair) for pair in split.kept} if split is not None else set()
    load = last.support_forces_n.get(part, 0.0)
    felt = load > LOADED_N and part not in kept_parts  # touched, but not where ψ counts it
    if gap <= tolerance:
        change = (
            f"ψ reads a contact while the sensed load is explained by it; the part presses on "
            f"{part!r} with {load:.1f} N and the robot believes {_pair_text(pair)} closed, so "
            "another contact of that part takes the load: widen what "
            f"guides the part onto {_pair_text(pair)} (a larger chamfer or clearance), or pass "
            "farther from the other features of that part in the demonstration"
        )
        return Explanation("contact-not-read", what, change)
    if gap <= TOLERANCE_BAND * tolerance or felt:
        change = (
            f"the part presses on {part!r} ({load:.1f} N) {_mm(gap)} from where ψ counts it as "
            f"touching (contact_tolerance_m {_mm(tolerance)}): give the scene "
            f"contact_tolerance_m: {math.ceil(gap * 1e4 + 1) / 1e4:g}"
        )
        return Explanation("tolerance", what, change)
    step = failure.step
    waypoint = (
        "the step's waypoint"
        if step is None
        else waypoint_at(spec, step.demonstration, step.log_time_s, starts)
    )
    change = (
        f"{waypoint} may end short of the contact: put it 2–3 mm beyond the contact with "
        "force_n, so that the demonstration presses it closed"
    )
    return Explanation("contact-not-made", what, change)


def _held_unseen(failure: Failure) -> tuple[str, float, float] | None:
    """In free motion: the fixed part whose sensor reads a load (over ``LOADED_N``) though ψ
    reads no contact, that load (N) and the gap the robot believes is between them (m)."""
    last = failure.last
    if last is None:
        return None
    forces = last.support_forces_n
    part = max(forces, key=lambda name: forces[name], default=None)
    if part is None or forces[part] <= LOADED_N:
        return None
    fixed = next(p for p in failure.model.cell.fixed if p.name == part)
    outline = shapely.Polygon(fixed.world_vertices())
    gap = min(
        float(shapely.distance(shapely.Polygon(moving.world_vertices()), outline))
        for moving in failure.model.cell.moving_parts(last.pose, last.compression_m)
    )
    return part, forces[part], gap


def _squeezed(failure: Failure) -> tuple[str, str, float] | None:
    """Two fixed parts the part presses from opposite sides (their sensors loaded over
    ``LOADED_N`` along directions more than 90° apart), and how much closer together across the
    passage between them the robot's belief of this cell places them than the task declares
    them (m; the most closed pair): a passage between independently placed parts that the
    placement error closed. Across the passage is from the one part's nearest point to the
    other's where they face the moving part (within ψ's tolerance of its nearest approach to
    either), whatever direction the loads take (a corner on a corner pushes any way)."""
    last = failure.last
    if last is None:
        return None
    loads = {
        name: np.asarray(force, dtype=np.float64)
        for name, force in last.forces_n.items()
        if math.hypot(*force) > LOADED_N
    }
    cell = failure.model.cell
    offsets = {name: np.array(value[:2]) for name, value in failure.model.offsets_m().items()}
    outlines = {part.name: shapely.Polygon(part.world_vertices()) for part in cell.fixed}
    moving = shapely.union_all(
        [
            shapely.Polygon(part.world_vertices())
            for part in cell.moving_parts(last.pose, last.compression_m)
        ]
    )
    closest: tuple[str, str, float] | None = None
    for first, second in itertools.combinations(sorted(loads), 2):
        if float(loads[first] @ loads[second]) >= 0.0:
            continue  # pressed the same way: no passage between them
        reach = max(
            float(shapely.distance(moving, outlines[name])) + cell.contact_tolerance_m(name)
            for name in (first, second)
        )
        near = moving.buffer(reach)
        facing = [outlines[name].intersection(near) for name in (first, second)]
        if any(side.is_empty for side in facing):
            continue
        start, end = (np.array(point.coords[0]) for point in shapely.ops.nearest_points(*facing))
        width = float(np.linalg.norm(end - start))
        if width == 0.0:
            continue  # the parts touch there: no passage between them
        across = (end - start) / width  # from the first part's side to the second's
        closed = float((offsets[first] - offsets[second]) @ across)
        if closed > 0.0 and (closest is None or closed > closest[2]):
            closest = (first, second, closed)
    return closest


def _stalled(
    failure: Failure,
    split: ContactSplit | None,
    spec: TaskSpec,
    starts: Mapping[str, Sequence[float]],
) -> Explanation | None:
    """A time limit run out in one state: the rest of the plan, at the demonstrations' mean
    times (the database's T) from the state's entry, would have ended well within the limit
    (``STALLED_FRACTION``); None when the path itself takes about that long."""
    context = failure.result.context
    plan = context.plan
    if plan is None or not plan.steps or any("time" not in step.terms for step in plan.steps):
        return None
    planned_s = sum(step.terms["time"] for step in plan.steps)
    if context.state_entry_time_s + planned_s > STALLED_FRACTION * failure.max_time_s:
        return None
    step = plan.steps[0]
    spent_s = failure.result.time_s - context.state_entry_time_s
    what = (
        f"the trial's time limit of {failure.max_time_s:g} s ran out {_where(failure)}: it "
        f"stayed {spent_s:.1f} s in state {context.state} ({context.formation}) on the step "
        f"{step.source} → {step.target}, which the demonstrations took {step.terms['time']:.1f} s"
    )
    if split is not None and split.made and not context.formation.is_free:
        made = _not_made(failure, split, context.goal, step.target, spec, starts)
        return Explanation(made.kind, f"{what}; {made.what}", made.change)
    held = _held_unseen(failure)
    squeezed = _squeezed(failure)
    if held is not None and squeezed is not None:
        first, second, closed = squeezed
        error_m = spec.scene.variation.placement_error_m if spec.scene is not None else 0.0
        moved = {
            name: ", ".join(f"{v * 1e3:+.2f}" for v in failure.model.offsets_m()[name][:2])
            for name in (first, second)
        }
        what += (
            f"; the part is caught between {first!r} and {second!r}, which this cell places "
            f"{_mm(closed)} closer together across the passage between them than the task file "
            f"declares them ({first!r} moved by ({moved[first]}) mm, {second!r} by "
            f"({moved[second]}) mm)"
        )
        change = (
            "the passage between them leaves less room than their placement error takes away "
            f"(variation.placement_error_m: {_mm(error_m)} per part and axis, so two parts may "
            f"come {_mm(2 * error_m)} closer): give the passage more clearance than that, or "
            "declare the placement error the cell really has"
        )
        return Explanation("passage-closed", what, change)
    if held is not None:
        part, load, gap = held
        tolerance = failure.model.cell.contact_tolerance_m(part)
        what += (
            f"; the part was held there by {part!r} ({load:.1f} N) where ψ reads no contact: "
            f"the robot believes it {_mm(gap)} from {part!r}"
        )
        if gap <= TOLERANCE_BAND * tolerance:
            change = (
                f"ψ counts a contact within contact_tolerance_m ({_mm(tolerance)}) of where the "
                f"robot believes {part!r} is: give the scene contact_tolerance_m: "
                f"{math.ceil(gap * 1e4 + 1) / 1e4:g}, or more clearance than the belief's "
                "uncertainty where the part passes it"
            )
        else:
            change = (
                f"the part caught on {part!r} far from where the robot believes it: give the "
                "passage more clearance (or a chamfer larger than the simulator's collision "
                "rounding)"
            )
        return Explanation("stalled", what, change)
    waypoint = (
        "the step"
        if failure.step is None
        else waypoint_at(spec, failure.step.demonstration, failure.step.log_time_s, starts)
    )
    return Explanation(
        "stalled",
        what,
        f"the robot did not get along the course of {waypoint} from where it entered state "
        f"{context.state}: demonstrate that step again starting from about there, and watch "
        "the trial (hds run FILE --trials 1 --record DIR, then hds render FILE --trace NPZ)",
    )


def explain(failure: Failure, spec: TaskSpec, starts: Mapping[str, Sequence[float]]) -> Explanation:
    """The failed trial ``failure`` in words, and what in the task file ``spec`` to change
    (``starts``: per demonstration, when its recording set off towards each waypoint)."""
    result = failure.result
    context = result.context
    automaton = context.automaton
    desired = context.desired_event
    reason = result.reason
    step = failure.step
    split = step.split if step is not None and step.desired == desired else None
    if reason == "force-limit":
        what = (
            f"a fixed part's load reached {failure.peak_force_n:.0f} N (limit "
            f"{failure.limit_n:.0f} N) {_where(failure)}"
        )
        waypoint = (
            "the waypoint there"
            if step is None
            else waypoint_at(spec, step.demonstration, step.log_time_s, starts)
        )
        change = f"lower force_n on {waypoint}, or slow it (speed_m_s)"
        return Explanation("force-limit", what, change)
    if reason == TIMEOUT and result.time_s >= failure.max_time_s:
        stalled = _stalled(failure, split, spec, starts)
        if stalled is not None:
            return stalled
        what = f"the trial's time limit of {failure.max_time_s:g} s ran out {_where(failure)}"
        if desired is not None:
            what += f", on the step {desired[0]} → {desired[1]}"
        return Explanation(
            "time-limit",
            what,
            "the demonstrated path takes about that long: demonstrate its slow waypoints faster "
            "(a higher speed_m_s), or plan a faster path (hds run FILE --disposition fast)",
        )
    if reason == UNKNOWN_FORMATION:
        return Explanation(
            "unknown-formation",
            f"met the formation {context.formation} {_where(failure)}, which exploration never saw",
            "explore longer (hds discover FILE --budget-s with more seconds), or give a "
            "demonstration that goes through it",
        )
    if reason == NO_PATH:
        return Explanation(
            "no-path",
            f"no demonstrated way on from state {context.state} {_where(failure)}",
            f"give a demonstration that goes on from state {context.state} "
            f"({context.formation}) to the goal",
        )
    if reason == "no-demonstration":
        return Explanation(
            "no-demonstration",
            f"no demonstration of the planned step {desired}",
            "record the demonstrations again (hds demonstrate FILE --all)",
        )
    if reason == "goal-pose":
        return _off_seat(failure, spec)
    if desired is None:
        return Explanation("other", f"the trial ended: {reason}", "")
    source = automaton.state(desired[0]).formation.unrefined.pairs
    target = automaton.state(desired[1]).formation.unrefined.pairs
    if reason == UNEXPECTED_EVENT:
        reached = context.formation.unrefined.pairs
        kept = split.kept if split is not None else source & target
        lost = sorted(kept - reached, key=sorted)
        met = sorted(reached - source - target, key=sorted)
        if met:
            made = split.made if split is not None else target - source
            return _met(failure, met, made, spec, starts)
        if lost:
            return _lost(failure, lost, spec, starts)
        gone = sorted(source - reached, key=sorted)
        if gone:
            return _lost(failure, gone, spec, starts)
    if reason in (TIMEOUT, UNEXPECTED_EVENT):
        return _not_made(failure, split, context.goal, desired[1], spec, starts)
    return Explanation("other", f"the trial ended: {reason} {_where(failure)}", "")
