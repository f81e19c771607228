"""A failed planar trial in words: for each way a trial fails, what :func:`explain` says happened
and the change to the task file it suggests, from what the trial left (how it ended, the last
sample, the belief, the contact-driven DEC's notes and the recording's waypoint timing)."""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import replace

import pytest
from hds_tasks.planar.calibration import CellModel
from hds_tasks.planar.cell import COLLISION_ROUNDING_M, PlanarSample
from hds_tasks.planar.contact_driven import ContactNote, ContactSplit, StepNote
from hds_tasks.planar.explain import Explanation, Failure, explain

from hds.automaton import Automaton, StateId
from hds.contacts import ContactFormation, ContactPair
from hds.context import RunContext
from hds.planar import Pose2
from hds.planning.planner import EventPath, PlannedTransition
from hds.runtime import NO_PATH, TIMEOUT, UNEXPECTED_EVENT, UNKNOWN_FORMATION, RunResult
from hds.spec import TaskSpec, parse_task

TASK = """
hds: 1
name: bar-in-slot
scene:
  fixed:
  - name: plate
    vertices: [[-0.05335, -0.0204], [0.05335, -0.0204], [0.05335, 0.0], [0.03515, 0.0],
               [0.03515, -0.0023], [-0.03515, -0.0023], [-0.03515, 0.0], [-0.05335, 0.0]]
  moving:
    name: bar
    vertices: %s
  start:
    pose: {x_m: -0.0042, y_m: 0.04738, theta_deg: 25}
  goal:
    %s
states:
  - {id: 1, label: free, contacts: [], dof: 3}
  - {id: 2, contacts: [['5', A]], dof: 2}
  - {id: 3, label: goal, contacts: [['5', A], ['5', B]], dof: 1}
  - {id: 4, contacts: [['5', A], [g, s4]], dof: 1}
transitions: [[1, 2], [2, 3], [2, 4], [4, 3]]
start: 1
goal: 3
demonstrations:
- name: end-in-then-pivot
  waypoints:
  - {x_m: -0.0042, y_m: 0.04738, theta_deg: 25}
  - {x_m: -0.0042, y_m: 0.01138, theta_deg: 25, speed_m_s: 0.02, force_n: 4}
  - {x_m: 0.00054, y_m: -0.0026, speed_m_s: 0.01, force_n: 4}
"""
"""A bar tilted into a slot and pivoted down (the plate, non-convex, is built of three boxes):
state 2 holds its corner A on the slot floor 5, the goal adds its far corner B."""
CONTACTS = "contacts: [[A, '5'], [B, '5']]"
BAR = "[[-0.0339, -0.0037], [0.0339, -0.0037], [0.0339, 0.0037], [-0.0339, 0.0037]]"
CHAMFERED_BAR = (
    "[[-0.0339, -0.0037], [0.0339, -0.0037], [0.0339, 0.0027], [0.0329, 0.0037], "
    "[-0.0329, 0.0037], [-0.0339, 0.0027]]"
)
"""The bar with its top corners chamfered 1 mm: a convex piece that is no rectangle, which the
simulator builds as a mesh with rounded corners."""
STARTS = {"end-in-then-pivot": [0.0, 1.5]}
"""When the recording set off towards its second and third waypoints."""
FLOOR, FAR = frozenset({"A", "5"}), frozenset({"B", "5"})
PIVOT = ContactSplit(frozenset({FLOOR}), frozenset({FAR}), frozenset())


TILTED = Pose2(0.0, 0.004, math.radians(10))


def _spec(goal: str = CONTACTS, bar: str = BAR) -> TaskSpec:
    return parse_task(TASK % (bar, goal)).spec


def _failure(
    spec: TaskSpec,
    reason: str,
    *,
    state: StateId = 2,
    path: tuple[StateId, ...] = (2, 3),
    formation: ContactFormation | None = None,
    pose: Pose2 = TILTED,
    forces: Mapping[str, tuple[float, float]] | None = None,
    notes: Mapping[ContactPair, ContactNote] | None = None,
    **extra: float,
) -> Failure:
    automaton = Automaton.from_spec(spec)
    context = RunContext.starting(automaton, state, 3)
    context.plan = EventPath(path)
    if formation is not None:
        context.formation = formation
    context.time_s = 2.4
    assert spec.scene is not None
    model = CellModel(spec.scene, {})
    sample = PlanarSample(2.4, pose, 0.0, forces or {"plate": (0.0, 0.0)})
    step = StepNote(2.3, (2, 3), "end-in-then-pivot", 2.0, PIVOT, reason == TIMEOUT)
    return Failure(RunResult(False, reason, 2.4, context), sample, model, step, notes, **extra)


def _note(demonstrated_n: float) -> ContactNote:
    return ContactNote(
        "kept", 2.2, True, demonstrated_n, 0.3, 0.012, 0.01, "end-in-then-pivot", 2.0
    )


def _explained(failure: Failure, spec: TaskSpec) -> Explanation:
    explanation = explain(failure, spec, STARTS)
    assert explanation.what and explanation.change
    return explanation


def test_a_contact_lost_where_the_demonstration_barely_pressed_asks_for_force_n() -> None:
    spec = _spec()
    lost = _failure(
        spec, UNEXPECTED_EVENT, formation=ContactFormation.free(), notes={FLOOR: _note(1.0)}
    )
    explanation = _explained(lost, spec)
    assert explanation.kind == "contact-lost"
    assert "5-A" in explanation.what and "1.0 N wanted" in explanation.what
    assert "give waypoint 3 of 'end-in-then-pivot' force_n" in explanation.change


def test_a_contact_lost_though_pressed_as_demonstrated_asks_for_a_slower_waypoint() -> None:
    spec = _spec()
    lost = _failure(
        spec, UNEXPECTED_EVENT, formation=ContactFormation.free(), notes={FLOOR: _note(4.0)}
    )
    explanation = _explained(lost, spec)
    assert explanation.kind == "contact-lost"
    assert explanation.change.startswith("slow waypoint 3 of 'end-in-then-pivot': speed_m_s: 0.005")


def test_a_contact_lost_where_the_demonstration_stood_still_asks_to_press_on_it_too() -> None:
    spec = _spec()
    still = replace(_note(4.0), demonstrated_speed_m_s=0.0005, speed_m_s=0.0)
    lost = _failure(spec, UNEXPECTED_EVENT, formation=ContactFormation.free(), notes={FLOOR: still})
    explanation = _explained(lost, spec)
    assert explanation.kind == "contact-lost"
    assert explanation.change.startswith("it was not sliding there")
    assert "waypoint 3 of 'end-in-then-pivot' 2–3 mm beyond this surface" in explanation.change


def test_a_contact_met_instead_asks_for_more_clearance_than_the_beliefs_uncertainty() -> None:
    spec = _spec()
    met = _failure(spec, UNEXPECTED_EVENT, formation=ContactFormation.of([("A", "5"), ("g", "s4")]))
    explanation = _explained(met, spec)
    assert explanation.kind == "contact-met"
    assert "g-s4" in explanation.what and "instead of making 5-B" in explanation.what
    assert "knows where 'plate' is to about ±0.60 mm" in explanation.change
    assert "waypoint 3 of 'end-in-then-pivot' farther from 'plate'" in explanation.change


def test_a_contact_met_by_a_part_of_mesh_pieces_names_the_collision_rounding() -> None:
    spec = _spec(bar=CHAMFERED_BAR)
    met = _failure(spec, UNEXPECTED_EVENT, formation=ContactFormation.of([("A", "5"), ("g", "s6")]))
    explanation = _explained(met, spec)
    assert explanation.kind == "contact-met"
    assert f"larger than {COLLISION_ROUNDING_M * 1e3:.2f} mm" in explanation.change


def test_a_made_contact_far_from_the_part_asks_for_a_waypoint_beyond_it() -> None:
    spec = _spec()
    short = _failure(spec, TIMEOUT, pose=Pose2(0.0, 0.006, math.radians(10)))
    explanation = _explained(short, spec)
    assert explanation.kind == "contact-not-made" and "5-B" in explanation.what
    assert "waypoint 3 of 'end-in-then-pivot'" in explanation.change
    assert "beyond the contact with force_n" in explanation.change


def test_a_made_contact_pressed_just_outside_the_tolerance_asks_for_a_larger_one() -> None:
    """The bar flat 0.1 mm above the slot floor, the plate's sensor loaded: pressed where ψ's
    0.2 mm tolerance (with the bar's 33.9 mm arm, at a slight tilt) does not count it."""
    spec = _spec()
    tilt = math.asin(0.0005 / 0.0678)  # B 0.5 mm higher than A
    above = Pose2(0.0, 0.0014 + 0.00025, tilt)
    pressed = _failure(spec, TIMEOUT, pose=above, forces={"plate": (0.0, -3.0)})
    explanation = _explained(pressed, spec)
    assert explanation.kind == "tolerance"
    assert "give the scene contact_tolerance_m: " in explanation.change


def test_a_goal_formation_reached_off_the_goal_pose_moves_the_goal_pose() -> None:
    spec = _spec("pose: {x_m: 0.0025, y_m: 0.0014, theta_deg: 0}")
    seated = Pose2(0.0, 0.0014, 0.0)
    off = _failure(spec, "goal-pose", state=3, path=(3,), pose=seated)
    explanation = _explained(off, spec)
    assert explanation.kind == "goal-pose-off-seat"
    assert "2.50 mm from the goal pose" in explanation.what
    assert "move the goal pose to x_m: 0.0000, y_m: 0.0014" in explanation.change


def test_the_seat_is_measured_from_the_goal_pose_where_the_trials_cell_put_it() -> None:
    """The plate placed 1 mm to the right: the final check's goal pose is 1 mm right of the
    declared one, the distance is from there, and the pose to write is in the nominal cell."""
    spec = _spec("pose: {x_m: 0.0025, y_m: 0.0014, theta_deg: 0}")
    seated = Pose2(0.001, 0.0014, 0.0)
    failure = _failure(spec, "goal-pose", state=3, path=(3,), pose=seated)
    off = replace(failure, goal_pose=Pose2(0.0035, 0.0014, 0.0))
    explanation = _explained(off, spec)
    assert "2.50 mm from the goal pose" in explanation.what
    assert "move the goal pose to x_m: 0.0000, y_m: 0.0014" in explanation.change


def test_a_part_stopped_short_of_a_pose_goal_on_the_way_in_asks_for_clearance() -> None:
    """The bar 3.6 mm above its seat, the goal pose along the demonstrations' last direction of
    travel (down): jammed on the way in, not resting in a seat the goal pose misses."""
    spec = _spec("pose: {x_m: 0.0, y_m: 0.0014, theta_deg: 0}")
    short = _failure(spec, "goal-pose", state=3, path=(3,), pose=Pose2(0.0, 0.005, 0.0))
    explanation = _explained(short, spec)
    assert explanation.kind == "stopped-short"
    assert "stopped 3.60 mm short of the goal pose" in explanation.what
    assert "more clearance per side than the robot's uncertainty" in explanation.change
    assert "0.90 mm here" in explanation.change  # 3 σ of 0.2 mm + ψ's 0.3 mm


def test_an_overload_asks_for_less_force_on_the_waypoint() -> None:
    spec = _spec()
    overload = _failure(spec, "force-limit", peak_force_n=160.0, limit_n=150.0)
    explanation = _explained(overload, spec)
    assert explanation.kind == "force-limit" and "160 N (limit 150 N)" in explanation.what
    assert (
        explanation.change
        == "lower force_n on waypoint 3 of 'end-in-then-pivot', or slow it (speed_m_s)"
    )


def test_the_trials_time_limit_is_told_apart_from_the_decs_timeout() -> None:
    spec = _spec()
    late = _failure(spec, TIMEOUT, max_time_s=2.0)
    explanation = _explained(late, spec)
    assert explanation.kind == "time-limit" and "time limit of 2 s" in explanation.what
    assert "speed_m_s" in explanation.change


def _timed(*states: StateId, time_s: float = 0.3) -> EventPath:
    """A plan over ``states`` whose every step the demonstrations took ``time_s``."""
    steps = tuple(
        PlannedTransition(a, b, 1.0, {"time": time_s}) for a, b in itertools.pairwise(states)
    )
    return EventPath(states, steps)


def test_a_time_limit_run_out_in_free_motion_on_a_short_plan_says_the_robot_stalled() -> None:
    spec = _spec()
    stuck = _failure(spec, TIMEOUT, state=1, formation=ContactFormation.free(), max_time_s=2.0)
    stuck.result.context.plan = _timed(1, 2, 3)  # 0.6 s of the 2 s limit
    explanation = _explained(stuck, spec)
    assert explanation.kind == "stalled"
    assert "stayed 2.4 s in state 1" in explanation.what and "took 0.3 s" in explanation.what
    assert "demonstrate that step again starting from about there" in explanation.change
    stuck.result.context.plan = _timed(1, 2, 3, time_s=0.6)  # the path takes about that long
    assert _explained(stuck, spec).kind == "time-limit"


def test_a_stall_held_by_a_load_psi_does_not_read_asks_for_a_tolerance() -> None:
    """The bar flat 0.4 mm above the slot floor as the robot believes it, the plate's sensor
    loaded, ψ reading free motion: the time ran out there."""
    spec = _spec()
    above = Pose2(0.0, 0.0014 + 0.0004, 0.0)
    held = _failure(
        spec,
        TIMEOUT,
        state=1,
        formation=ContactFormation.free(),
        pose=above,
        forces={"plate": (0.0, -3.0)},
        max_time_s=2.0,
    )
    held.result.context.plan = _timed(1, 2, 3)
    explanation = _explained(held, spec)
    assert explanation.kind == "stalled" and "held there by 'plate' (3.0 N)" in explanation.what
    assert "0.40 mm from 'plate'" in explanation.what
    assert "give the scene contact_tolerance_m: 0.0005" in explanation.change


def test_a_time_limit_run_out_in_contact_on_a_short_plan_names_the_contact_not_made() -> None:
    spec = _spec()
    short = _failure(spec, TIMEOUT, pose=Pose2(0.0, 0.006, math.radians(10)), max_time_s=2.0)
    short.result.context.plan = _timed(2, 3)
    explanation = _explained(short, spec)
    assert explanation.kind == "contact-not-made" and "stayed 2.4 s in state 2" in explanation.what
    assert "beyond the contact with force_n" in explanation.change


def test_a_made_contact_within_the_tolerance_but_not_read_is_not_given_a_tolerance() -> None:
    """The bar flat 0.05 mm above the slot floor, pressing: ψ's tolerance already counts B on
    the floor, so a tolerance is not what is missing (the load must be explained by it)."""
    spec = _spec()
    flat = Pose2(0.0, 0.0014 + 0.00005, 0.0)
    pressed = _failure(spec, TIMEOUT, pose=flat, forces={"plate": (0.0, -3.0)})
    explanation = _explained(pressed, spec)
    assert explanation.kind == "contact-not-read" and "5-B" in explanation.what
    assert "contact_tolerance_m" not in explanation.change


@pytest.mark.parametrize(
    ("reason", "kind", "change"),
    [
        (UNKNOWN_FORMATION, "unknown-formation", "--budget-s"),
        (NO_PATH, "no-path", "give a demonstration that goes on from state 2"),
        ("no-demonstration", "no-demonstration", "hds demonstrate FILE --all"),
    ],
)
def test_the_automatons_gaps_say_what_to_explore_or_demonstrate(
    reason: str, kind: str, change: str
) -> None:
    spec = _spec()
    explanation = _explained(_failure(spec, reason), spec)
    assert explanation.kind == kind and change in explanation.change


SHELF = """
hds: 1
name: plate-under-shelf
scene:
  fixed:
  - name: floor
    vertices: [[-0.08, -0.01], [0.02, -0.01], [0.02, 0.0], [-0.08, 0.0]]
  - name: shelf
    vertices: [[-0.01, 0.0045], [0.03, 0.0045], [0.03, 0.02], [-0.01, 0.02]]
  moving:
    name: plate
    vertices: [[-0.012, -0.002], [0.012, -0.002], [0.012, 0.002], [-0.012, 0.002]]
  start:
    pose: {x_m: -0.05, y_m: 0.02}
  goal:
    contacts: [[A, '3'], [B, '3']]
states:
  - {id: 1, label: free, contacts: [], dof: 3}
  - {id: 2, label: goal, contacts: [['3', A], ['3', B]], dof: 2}
transitions: [[1, 2]]
start: 1
goal: 2
"""
"""A 4 mm plate slid along a floor under a shelf 4.5 mm above it (0.5 mm clearance), the two
placed independently with the default 1 mm error."""


def test_a_stall_caught_between_parts_the_cell_placed_closer_names_the_placement_error() -> None:
    """The floor believed 0.4 mm higher and the shelf 0.3 mm lower than declared: the plate,
    pressed down on the floor and against the shelf's front corner, stalls in free motion as
    ψ reads it. Two loads the same way (the shelf pushed down too) are no passage closed."""
    spec = parse_task(SHELF).spec
    assert spec.scene is not None
    offsets = {"floor": [0.0002, 0.0004, 0.0], "shelf": [-0.0001, -0.0003, 0.0]}
    context = RunContext.starting(Automaton.from_spec(spec), 1, 2)
    context.plan = _timed(1, 2)
    context.time_s = 2.4
    caught = PlanarSample(
        2.4, Pose2(-0.022, 0.0024, 0.0), 0.0, {"floor": (0.0, -1.1), "shelf": (0.7, 0.4)}
    )
    failure = Failure(
        RunResult(False, TIMEOUT, 2.4, context),
        caught,
        CellModel(spec.scene, offsets),
        max_time_s=2.0,
    )
    explanation = explain(failure, spec, {})
    assert explanation.kind == "passage-closed"
    assert "caught between 'floor' and 'shelf'" in explanation.what
    assert "0.70 mm closer together across the passage" in explanation.what  # 0.4 + 0.3 in y
    assert "'floor' moved by (+0.20, +0.40) mm" in explanation.what
    assert "placement_error_m: 1.00 mm" in explanation.change and "2.00 mm" in explanation.change
    apart = replace(caught, forces_n={"floor": (0.0, -1.1), "shelf": (0.7, -0.4)})
    assert explain(replace(failure, last=apart), spec, {}).kind != "passage-closed"
