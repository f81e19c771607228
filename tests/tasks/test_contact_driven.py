"""The contact-driven DEC's rules, each on a small case: the split of an event's contacts, the
generalised rows, the guarded speed, the stiffness met through a compliant joint, the passage
shift of a free course, the belief's reading of which contacts carry a load, and which
formations ψ counts only once they last (a corner passing over a corner)."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from hds_tasks.planar.calibration import CellModel, _labels
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.contact_driven import (
    HOLD_FLOOR_N,
    ContactDrivenController,
    ContactSplit,
    _Rows,
)
from hds_tasks.planar.passage import Near, crowded, near_samples, shift
from planar_dec import contact_dec

from hds.automaton import Automaton
from hds.contacts import ContactFormation, ContactPair
from hds.planar import Part, Polygon, Pose2
from hds.spec import TaskSpec, parse_task, read_task
from hds.spec.refinement import RefinementSpec

TASKS = Path(__file__).resolve().parents[2] / "tasks" / "hds_tasks"

BAR_IN_SLOT = """
hds: 1
name: bar-in-slot
scene:
  fixed:
  - name: plate
    vertices: [[-0.05335, -0.0204], [0.05335, -0.0204], [0.05335, 0.0], [0.03515, 0.0],
               [0.03515, -0.0023], [-0.03515, -0.0023], [-0.03515, 0.0], [-0.05335, 0.0]]
  moving:
    name: bar
    vertices: [[-0.0339, -0.0037], [0.0339, -0.0037], [0.0339, 0.0037], [-0.0339, 0.0037]]
  start:
    pose: {x_m: -0.0042, y_m: 0.04738, theta_deg: 25}
  goal:
    contacts: [[A, '5'], [B, '5']]
states:
  - {id: 1, label: free, contacts: [], dof: 3}
  - {id: 2, contacts: [['5', A]], dof: 2}
  - {id: 3, label: goal, contacts: [['5', A], ['5', B]], dof: 1}
  - {id: 4, contacts: [['5', A], [g, s4]], dof: 1}
  - {id: 5, contacts: [['5', A], ['6', A], [f, s1], [f, s4]], dof: 0}
transitions: [[1, 2], [2, 3], [4, 3], [5, 3], [2, 5]]
start: 1
goal: 3
"""
"""A 67.8 mm bar tilted into a slot 70.3 mm long and 2.3 mm deep (plate vertices a–h, edges
1–8; bar vertices A–D, edges s1–s4): its corner A on the slot floor 5, its end s4 near the
slot's top corner g, and at the slot's bottom corner f (a vertex–vertex contact)."""


def _spec() -> TaskSpec:
    return parse_task(BAR_IN_SLOT).spec


def _pairs(*pairs: tuple[str, str]) -> frozenset[ContactPair]:
    return frozenset(frozenset(pair) for pair in pairs)


def _split(spec: TaskSpec, source: int, target: int) -> ContactSplit:
    automaton = Automaton.from_spec(spec)
    formation = automaton.state(source).formation  # in the event's source state
    context = SimpleNamespace(
        desired_event=(source, target), automaton=automaton, formation=formation
    )
    cell = PlanarCell(spec.scene, {})  # type: ignore[arg-type]
    return ContactSplit.of(context, cell)  # type: ignore[arg-type]


def test_an_event_splits_its_contacts_into_kept_made_and_broken() -> None:
    spec = _spec()
    pivot = _split(spec, 2, 3)  # the far end laid down on the floor: A stays where it is
    assert pivot == ContactSplit(_pairs(("A", "5")), _pairs(("B", "5")), frozenset())
    leave = _split(spec, 4, 3)  # the end leaves the slot's corner as the far end lands
    assert leave.kept == _pairs(("A", "5")) and leave.made == _pairs(("B", "5"))
    assert leave.broken == _pairs(("g", "s4"))


def test_a_vertex_vertex_contact_has_no_normal_to_hold_and_is_left_to_the_course() -> None:
    spec = _spec()
    cell = PlanarCell(spec.scene, {})  # type: ignore[arg-type]
    corner = _pairs(("A", "5"), ("A", "6"), ("f", "s1"), ("f", "s4"))
    assert cell.corner_pairs(corner) == corner  # A in the corner f: a point on a point
    assert cell.corner_pairs(_pairs(("A", "5"), ("g", "s4"))) == frozenset()
    split = _split(spec, 5, 3)
    assert split.kept == frozenset() and split.broken == frozenset()
    assert split.made == _pairs(("B", "5"))


def test_a_corner_on_a_corner_that_sticks_out_is_only_passed_through() -> None:
    """ψ counts a visit of free motion or of a convex corner on a convex corner only once it
    has lasted the passing dwell (both parts' faces are clear of each other there); a corner
    seated in an inside corner, or on a face, is a state like any other."""
    cell = PlanarCell(_spec().scene, {})  # type: ignore[arg-type]
    on_mouth = ContactFormation(_pairs(("A", "6"), ("A", "7"), ("g", "s1"), ("g", "s4")))
    assert cell.vertex_contacts(on_mouth.pairs) == {("A", "g"), ("g", "A")}
    assert cell.passing(on_mouth)  # A over the slot's top corner g
    assert cell.passing(ContactFormation.free())
    assert not cell.passing(ContactFormation(_pairs(("A", "5"), ("A", "6"), ("f", "s1"))))
    assert not cell.passing(ContactFormation(_pairs(("A", "5"), ("g", "s4"))))
    with_floor = on_mouth.pairs | _pairs(("B", "3"))
    assert cell.passing(ContactFormation(with_floor))  # whatever else holds meanwhile


def test_a_contact_the_event_drops_is_held_while_the_demonstrator_holds_it() -> None:
    """The bar's end at the slot's corner g (s4) leaves it as the far end lands: while the
    demonstrator still pressed on that corner, the contact is held like a kept one (a contact
    broken by sliding off its edge's end is pressed on until it drops off); from the moment
    the demonstration let go of it, it is broken."""
    spec = _spec()
    automaton = Automaton.from_spec(spec)
    context = SimpleNamespace(
        desired_event=(4, 3), automaton=automaton, formation=automaton.state(4).formation
    )
    corner, floor = _pairs(("g", "s4")), _pairs(("A", "5"))
    segment = SimpleNamespace(
        held=(floor | corner, floor | corner, floor, floor | _pairs(("B", "5"))),
        time_s=np.array([0.0, 0.1, 0.2, 0.3]),
        event_index=3,
        index_at=lambda time_s: int(np.searchsorted([0.0, 0.1, 0.2, 0.3], time_s, "right")) - 1,
    )
    cell = PlanarCell(spec.scene, {})  # type: ignore[arg-type]
    held = ContactSplit.of(context, cell, segment, 0.15)  # type: ignore[arg-type]
    assert held.kept == floor | corner and held.broken == frozenset()
    left = ContactSplit.of(context, cell, segment, 0.25)  # type: ignore[arg-type]
    assert left.kept == floor and left.broken == corner


def _controller(spec: TaskSpec) -> ContactDrivenController:
    assert spec.scene is not None
    return contact_dec(spec.scene)


def test_a_contacts_row_moves_its_point_along_the_normal_a_turn_included() -> None:
    """A contact's row times a command (vx, vy, ω) is how fast the contact point moves along
    the normal (v + ω × r, r from the bar's origin to the point), up to the row's norm: a turn
    about the bar's centre moves its end on the floor too."""
    dec = _controller(_spec())
    sample = PlanarSample(0.0, Pose2(-0.004, 0.012, math.radians(25)), 0.0)
    pair = frozenset({"A", "5"})
    down = np.array([0.0, -1.0])
    (row,) = dec.generalised(sample, [pair], down[None, :])
    (point,) = dec.model.cell.pair_points(sample, [pair])
    arm = point - np.array([-0.004, 0.012])
    reach = dec.length_m  # the turn is stated as ω · reach (about the origin here)
    norm = math.hypot(1.0, arm[0] / reach)  # |(d, r × d / L)| with d = (0, -1): r × d = -r_x
    assert np.linalg.norm(row) == pytest.approx(1.0)
    for command in (np.array([0.0, -0.01, 0.0]), np.array([0.003, 0.0, 0.2])):
        moved = command[:2] + command[2] * np.array([-arm[1], arm[0]])
        assert row @ (dec.units(sample) @ command) * norm == pytest.approx(moved @ down)


def test_the_guarded_speed_raises_the_force_by_at_most_the_cap_in_one_step() -> None:
    dec = _controller(_spec())
    dt = dec.controller.dt_s
    stiffness = 4e5
    speed = dec.guard_speed(2.0, stiffness)
    assert speed * dt * stiffness == pytest.approx(2.0)
    assert dec.guard_speed(1e6, stiffness) == pytest.approx(0.08)  # never past the stage's


def test_a_contact_on_the_compliant_part_meets_the_spring_in_series_along_its_axis() -> None:
    """The spindle's plunger (P–S) slides on a 200 N/m spring along x: pressed along x, a
    contact of the plunger meets the spring and the contact in series; across the axis, or on
    the spindle itself, the contact alone."""
    spec = read_task(TASKS / "spindle" / "spindle.yaml")
    dec = _controller(spec)
    sample = PlanarSample(0.0, Pose2(0.0, 0.0, 0.0), 0.0)
    contact = dec.controller.stiffness_n_m
    along, across = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    plunger, spindle = frozenset({"P", "9"}), frozenset({"A", "9"})
    assert dec.pair_stiffness(plunger, along, sample) == pytest.approx(
        1 / (1 / contact + 1 / 200.0)
    )
    assert dec.pair_stiffness(plunger, across, sample) == pytest.approx(contact)
    assert dec.pair_stiffness(spindle, along, sample) == pytest.approx(contact)


def _box(name: str, left: float, right: float, bottom: float, top: float, labels: str) -> Part:
    corners = np.array([[left, bottom], [right, bottom], [right, top], [left, top]])
    vertices = tuple(labels[:4])
    return Part(name, Polygon(corners, vertices, tuple(f"{name}{k}" for k in range(4))))


def _descent(fixed: list[Part], meant: frozenset[ContactPair] = frozenset()) -> list[Near]:
    """A 20 mm peg lowered from 30 mm to 0.2 mm above y = 0: the nears of its course."""
    peg = _box("peg", -0.01, 0.01, 0.0, 0.02, "ABCD")
    course = [[peg.at(Pose2(0.0, height, 0.0))] for height in np.linspace(0.03, 0.0002, 30)]
    room = {part.name: 6e-4 for part in fixed}
    found = near_samples(course, fixed, [meant] * len(course), room, 1e-3)
    return [near for _, near in found]


def test_a_free_course_between_two_parts_is_shifted_to_the_middle_of_the_passage() -> None:
    """Two blocks 21 mm apart with the right one believed 0.8 mm to the left: the peg's course
    would go 0.3 mm into it; shifted sideways, it goes down the middle (0.1 mm a side, less
    than the room wanted, the most there is)."""
    left = _box("left", -0.03, -0.0105, 0.0, 0.015, "abcd")
    right = _box("right", 0.0097, 0.03, 0.0, 0.015, "efgh")
    sideways = np.array([[1.0], [0.0]])
    found = shift(_descent([left, right]), 1e-3, sideways)
    assert found == pytest.approx([-4e-4, 0.0], abs=2e-5)
    assert any(crowded(near) for near in _descent([left, right]))


def test_a_free_course_near_one_part_keeps_the_room_and_goes_no_farther() -> None:
    wall = _box("wall", 0.0102, 0.03, 0.0, 0.015, "efgh")  # 0.2 mm from the peg's side
    found = shift(_descent([wall]), 1e-3, np.eye(2))
    assert found == pytest.approx([-4e-4, 0.0], abs=2e-5)  # 0.6 mm of room, not more
    far = _box("far", 0.02, 0.03, 0.0, 0.015, "efgh")
    assert shift(_descent([far]), 1e-3, np.eye(2)) == pytest.approx([0.0, 0.0])
    assert shift(_descent([wall]), 1e-3, np.zeros((2, 0))) == pytest.approx([0.0, 0.0])


def test_the_contacts_a_course_goes_to_make_want_no_room() -> None:
    """The peg lowered to 0.2 mm over a floor: the floor is what the course
    goes to touch, so its course is not lifted away from it."""
    floor = _box("floor", -0.03, 0.03, -0.01, 0.0, "efgh")
    meant = frozenset({frozenset({"A", "floor2"}), frozenset({"B", "floor2"})})
    assert shift(_descent([floor], meant), 1e-3, np.eye(2)) == pytest.approx([0.0, 0.0])
    assert shift(_descent([floor]), 1e-3, np.eye(2))[1] > 0  # unmeant, it would be


def test_the_belief_takes_a_second_contact_only_where_the_first_cannot_carry_the_load() -> None:
    """The bar's corner A slides on the slot floor while its end s4 passes 0.75 mm from the
    slot's top corner g (inside the belief's gate): a load the slide's friction explains is
    the floor's alone and tells nothing of where the plate is along x (a split of it over
    both contacts had the plate moved 0.56 mm in x); one no friction cone of the floor holds is
    the corner's too."""
    spec = _spec()
    assert spec.scene is not None
    model = CellModel(spec.scene, {"plate": [0.328e-3, -1.112e-3, -5.389e-3]})
    pose = Pose2(-3.73e-3, 14.28e-3, math.radians(24.68))
    floor = frozenset({frozenset({"5", "A"})})
    fixed = model._part("plate", model.estimate["plate"])

    def taken(force: tuple[float, float]) -> list[list[str]]:
        sample = PlanarSample(0.0, pose, 0.0, {"plate": force})
        return [sorted(_labels(pair, fixed)) for pair in model._pairs("plate", sample, floor)]

    assert taken((-1.53, -2.89)) == [["5", "A"]]  # within the floor's friction cone
    assert taken((-2.9, -1.0)) == [["5", "A"], ["g", "s4"]]  # beyond it: the corner pushes
    model.observe(PlanarSample(0.0, pose, 0.0, {"plate": (-1.53, -2.89)}), floor)
    assert model.offsets_m()["plate"][0] == pytest.approx(0.328e-3, abs=1e-6)


def test_a_load_the_belief_does_not_explain_is_yielded_to() -> None:
    """A load on the plate with no contact of the step on it (the belief has the plate
    elsewhere): held along the load at the floor force, not pushed into; a load the step's own
    rows are on, a kept contact psi reads (one the course tracks, as soft as the compliant
    joint: the spindle's tip on the left chamfer), or one within the sensors' noise, is left
    to them."""
    dec = _controller(_spec())
    sample = PlanarSample(0.0, Pose2(0.0, 0.004, 0.0), 0.0, {"plate": (3.0, -3.0)})
    rows = _Rows()
    dec.felt_rows(rows, sample, frozenset())
    assert rows.kinds == ["felt"] and rows.targets == [HOLD_FLOOR_N] and rows.nominal == [0.0]
    assert rows.rows[0] == pytest.approx([math.sqrt(0.5), -math.sqrt(0.5), 0.0])
    held = _Rows()
    held.add(np.array([0.0, -1.0, 0.0]), 2.0, 0.0, 4.0, 1e5, 3.0, (frozenset({"A", "5"}),))
    dec.felt_rows(held, sample, frozenset())
    assert held.kinds == ["kept"]
    tracked = _Rows()
    dec.felt_rows(tracked, sample, frozenset({frozenset({"A", "5"})}))
    assert tracked.rows == []
    quiet = _Rows()
    dec.felt_rows(quiet, replace(sample, forces_n={"plate": (0.2, -0.2)}), frozenset())
    assert quiet.rows == []


def test_a_contact_made_opposite_the_kept_ones_is_left_to_the_course_not_pressed() -> None:
    """The bar flat on the slot floor (A and B on 5): a contact made above it (its top edge s3
    up to the corner g, a key slid under a lip) cannot be pressed closed without leaving the
    floor; the far corner B made while A alone is held lays the bar's face flush on the floor
    (the plate reads one resultant, so the turn about A is no direction of its force)."""
    dec = _controller(_spec())
    flat = PlanarSample(0.0, Pose2(0.0, 0.0014, 0.0), 0.0)
    floor = frozenset({frozenset({"A", "5"}), frozenset({"B", "5"})})
    under = ContactSplit(floor, frozenset({frozenset({"g", "s3"})}), frozenset())
    assert not dec.pressable(under, flat, free=False)
    tilted = PlanarSample(0.0, Pose2(0.0, 0.0014 + 0.0339 * math.sin(0.1), 0.1), 0.0)
    pivot = ContactSplit(
        frozenset({frozenset({"A", "5"})}), frozenset({frozenset({"B", "5"})}), frozenset()
    )
    source, target = frozenset({frozenset({"A", "5"})}), floor
    assert dec.pressable(pivot, tilted, False, source, target)
    assert not dec.pressable(pivot, tilted, False, source, source)  # no face: turned by the course
    assert dec.pressable(under, flat, free=True)  # nothing kept in free motion


BAR_ON_TWO_PINS = """
hds: 1
name: bar-on-two-pins
scene:
  fixed:
  - name: tall
    vertices: [[-0.035, -0.02], [-0.025, -0.02], [-0.025, 0.004], [-0.035, 0.004]]
  - name: short
    vertices: [[0.025, -0.02], [0.035, -0.02], [0.035, 0.0], [0.025, 0.0]]
  moving:
    name: bar
    vertices: [[-0.03, 0.0], [0.03, 0.0], [0.03, 0.006], [-0.03, 0.006]]
  start:
    pose: {x_m: 0.0, y_m: 0.03}
  goal:
    contacts: [[A, '3'], [B, '7']]
states:
  - {id: 1, label: free, contacts: [], dof: 3}
  - {id: 2, contacts: [[A, '3']], dof: 2}
  - {id: 3, label: goal, contacts: [[A, '3'], [B, '7']], dof: 1}
transitions: [[1, 2], [2, 3]]
start: 1
goal: 3
"""
"""A 60 mm bar (vertices A–D) set down on two pins of different height, each its own part
(the tall one's top edge 3, 4 mm above the short one's, 7)."""


def test_a_broken_contact_holds_the_motion_back_only_while_psi_reads_it() -> None:
    """The bar's end A broken from the tall pin's top 3: moving down into it is taken out of
    the command while ψ reads the contact; once it no longer does (A slid off the top's end),
    the bar goes down past the pin (a tee's stem dropping into the gap beside a block)."""
    dec = _controller(parse_task(BAR_ON_TWO_PINS).spec)
    broken = frozenset({frozenset({"A", "3"})})
    down = np.array([0.0, -0.01, 0.0])
    over = PlanarSample(0.0, Pose2(0.0, 0.004, 0.0), 0.0)  # A at x = -0.030, on the top
    dec.about = None
    (into,) = dec.generalised(over, sorted(broken, key=sorted), np.array([[0.0, -1.0]]))
    assert into @ down > 1e-3  # the command would move A down into the top
    held = dec.leave_broken(broken, broken, over, down)
    assert into @ held == pytest.approx(0.0, abs=1e-12)
    assert dec.leave_broken(broken, frozenset(), over, down) == pytest.approx(down)


def test_a_face_is_laid_flush_by_a_turn_only_where_one_of_its_ends_is_on_its_edge() -> None:
    """The bar tilted with its corner A on the slot floor: turning it lays its underside
    flush, B onto the floor, so a press can close the face; the same tilt 2 mm above the floor
    is reached along the course, not by turning (a stepped pin's head above the step it
    seats on)."""
    dec = _controller(_spec())
    face = _pairs(("A", "5"), ("B", "5"))
    tilt = 0.05
    lift = 0.0339 * math.sin(tilt) + 0.0037 * math.cos(tilt)
    on_corner = PlanarSample(0.0, Pose2(0.0, -0.0023 + lift, tilt), 0.0)
    above = PlanarSample(0.0, Pose2(0.0, 0.0 + lift, tilt), 0.0)
    assert dec.turns_flush(on_corner, face)
    assert not dec.turns_flush(above, face)


def test_a_contact_only_a_turn_about_a_kept_one_closes_is_pressed_when_on_another_part() -> None:
    """The bar's end A on the tall pin, B to be set down on the short one: each pin's sensor
    reads its own load, so the turn about A that closes B is a direction of its own (the turn
    stated as the speed of the bar's end: in rad/s its share was the lever in metres, 0.05,
    and B seemed held by A already). On one part (the bar in the slot) it is not."""
    spec = parse_task(BAR_ON_TWO_PINS).spec
    dec = _controller(spec)
    tilted = PlanarSample(0.0, Pose2(0.0, 0.004 - 0.03 * math.sin(0.05), -0.05), 0.0)
    kept, made = frozenset({frozenset({"A", "3"})}), frozenset({frozenset({"B", "7"})})
    assert dec.pressable(ContactSplit(kept, made, frozenset()), tilted, False, kept, kept)
    down = np.array([[0.0, -1.0]])
    dec.about = dec.turn_centre(tilted, sorted(kept, key=sorted), [])  # about A, as it is held
    (on_tall,) = dec.generalised(tilted, sorted(kept, key=sorted), down)
    assert on_tall == pytest.approx([0.0, -1.0, 0.0])  # a translation about its own point
    (on_short,) = dec.generalised(tilted, sorted(made, key=sorted), down)
    assert np.linalg.norm(on_short - on_tall * float(on_tall @ on_short)) > 0.8  # mostly the turn


def test_a_kept_contact_psi_misses_is_approached_again_unless_it_carries_the_load() -> None:
    """Corner A on the slot floor, kept: where psi does not read it and the plate's sensor reads
    nothing along its normal, the row approaches it again at the guarded speed; where the plate
    carries the demonstrated load along it (psi reading the contact on and off), it is held at
    the course's own speed, not driven in."""
    dec = _controller(_spec())
    floor = frozenset({frozenset({"A", "5"})})
    segment = SimpleNamespace(
        time_s=np.array([0.0, 1.0]), part_names=("plate",), loads_n=np.array([[[0.0, -3.0]]] * 2)
    )
    pose = Pose2(0.0339, 0.0014 + 0.0037, 0.0)

    def nominal(force: tuple[float, float]) -> float:
        rows = _Rows()
        sample = PlanarSample(0.0, pose, 0.0, {"plate": force})
        dec.kept_rows(rows, floor, sample, segment, 0.5, np.zeros(3), frozenset())  # type: ignore[arg-type]
        assert rows.kinds == ["kept"]
        return float(rows.nominal[0])

    assert nominal((0.0, 0.0)) > 1e-3  # lost: approached again
    assert nominal((0.0, -3.0)) == pytest.approx(0.0)  # loaded along it: held


def test_in_free_motion_the_course_waits_for_the_robot_to_come_onto_it() -> None:
    """A free segment entered 20 mm from its samples (a seat step the demonstrator began low in
    a passage, the robot high above it): its time stands while the robot is off it by more than
    the clearance, and runs at the demonstrated pace once the robot is on it; a course shifted
    to pass the parts is measured as shifted (the robot on the shifted course is on it)."""

    dec = _controller(_spec())
    segment = SimpleNamespace(
        event_s=1.0,
        index_at=lambda time_s: 0,
        pose_at=lambda time_s: (np.array([0.0, 0.05, 0.0]), None),
        channels=np.zeros((1, 1)),
        frame=SimpleNamespace(pose=lambda cell: Pose2(0.0, 0.0, 0.0)),
    )
    context = SimpleNamespace(time_s=0.1, formation=ContactFormation.free())

    def advanced(y_m: float, shift_y_m: float = 0.0) -> float:
        course = SimpleNamespace(
            segment=segment,
            time_s=0.2,
            at_s=0.0,
            clear_until_s=None,
            shift_m=np.array([0.0, shift_y_m]),
            shifted_by_s=0.0,
            entered_s=0.0,
        )
        time_s, _ = dec.advance(context, course, np.array([0.0, y_m, 0.0, 0.0]))  # type: ignore[arg-type]
        return time_s

    assert advanced(0.07) == pytest.approx(0.2)  # 20 mm above it: the course waits
    assert advanced(0.0502) == pytest.approx(0.3)  # on it: the demonstrated pace
    assert advanced(0.0702, shift_y_m=0.02) == pytest.approx(0.3)  # on the shifted course
    assert advanced(0.0502, shift_y_m=0.02) == pytest.approx(0.2)  # off it by the shift


def test_a_state_passed_over_lies_between_when_its_contacts_come_from_both_ends() -> None:
    from hds_tasks.planar.contact_driven import between

    def formation(*pairs: str, bands: tuple[str, ...] = ()) -> ContactFormation:
        return ContactFormation.of((pair.split("-") for pair in pairs), bands)

    seated = formation("4-B", "5-B", "e-s1", "e-s2")  # the peg's corner B in the slot's corner
    off_the_chamfer = formation("5-B", "e-s2")
    # breaking 4-B then e-s1 (through {5-B, e-s1, e-s2}), or both in one sample
    assert between(seated, formation("5-B", "e-s1", "e-s2"), off_the_chamfer)
    assert between(formation("4-B", "e-s1"), seated, off_the_chamfer)
    # a contact neither end holds, or one both hold and the state passed over lacks, is not
    assert not between(seated, formation("5-B", "e-s2", "h-s4"), off_the_chamfer)
    assert not between(seated, formation("e-s1", "e-s2"), off_the_chamfer)
    # a channel that splits all three puts the state passed over in the band of an end
    compression = RefinementSpec(channel="compression", bands_m=[0.015])
    heading = RefinementSpec(channel="theta", bands_deg=[18.0], states="contact")
    refinements = [compression, heading]
    low, high = formation("4-B", bands=("c0", "t1")), formation("4-B", "5-B", bands=("c1", "t1"))
    assert between(low, formation("4-B", bands=("c1", "t1")), high, refinements)
    assert not between(low, formation("4-B", bands=("c1", "t0")), high, refinements)
    # one that does not split all three says nothing of the way between
    region = RefinementSpec(channel="region", regions={"gap": {"x_m": [0, 1], "y_m": [0, 1]}})
    moved = formation("5-B", bands=("c1", "t1"))
    assert between(low, formation(bands=("c1",)), moved, refinements)  # free: no heading band
    on_edge, on_wall = formation("7-B", "h-s1"), formation("2-A", "c-s8")
    assert between(on_edge, formation(bands=("elsewhere",)), on_wall, [region])
    assert between(on_edge, formation(bands=("gap",)), on_wall, [region])
    free_in_gap, free_elsewhere = formation(bands=("gap",)), formation(bands=("elsewhere",))
    assert not between(free_in_gap, free_elsewhere, formation(bands=("gap",)), [region])
