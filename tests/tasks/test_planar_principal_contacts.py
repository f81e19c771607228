"""ψ reads a face slid along a face as the contact it is, whichever corners its pairs name: a
square pin's face down a J slot's wall, past the wall's upper end, is ``{5-B, e-s2}`` by its
pairs and the same face on the same wall as ``{5-B, 5-C}``; a corner on a corner is one
contact, whichever of its pairs ψ reads."""

from __future__ import annotations

from pathlib import Path

from hds.automaton import Automaton, State
from hds.contacts import ContactFormation
from hds.context import RunContext
from hds.planar import Pose2
from hds.planning.planner import EventPath
from hds.refinement import Refiner
from hds.spec import read_task

FILES = Path(__file__).resolve().parents[2] / "benchmarks" / "data" / "newcomer_files"
ON_WALL = ContactFormation.of([("5", "B"), ("5", "C")])  # both pin corners on the wall
PAST_END = ContactFormation.of([("5", "B"), ("e", "s2")])  # the wall's end on the pin's face


def _cell(name: str):  # type: ignore[no-untyped-def]
    from hds_tasks.planar.cell import PlanarCell

    return PlanarCell(read_task(FILES / "held-out" / name, without_automaton=True).scene)


def _sample(x: float, y: float, part: str):  # type: ignore[no-untyped-def]
    from hds_tasks.planar.cell import PlanarSample

    return PlanarSample(0.0, Pose2(x, y, 0.0), 0.0, {part: (1.0, 0.0)})


def test_a_face_slid_past_a_wall_end_keeps_its_name() -> None:
    cell = _cell("j_slot.yaml")
    past = _sample(0.002, -0.0054, "plate")  # the pin's top corner above the wall's end e
    assert cell.contact_formation(past) == PAST_END
    assert cell.named_alike(PAST_END, (ON_WALL,)) == ON_WALL
    down = _sample(0.002, -0.012, "plate")  # the whole face on the wall
    assert cell.contact_formation(down) == ON_WALL
    assert cell.named_alike(ON_WALL, (PAST_END,)) == PAST_END  # the same face
    assert cell.named_alike(ON_WALL, (PAST_END, ON_WALL)) == ON_WALL  # as seen, if named
    corner = ContactFormation.of([("5", "B")])  # one corner on the wall: no face, no other name
    assert cell.named_alike(corner, (ON_WALL, PAST_END)) == corner


def test_a_corner_on_a_corner_is_one_contact_and_no_face() -> None:
    """The drawer's nose corner D on the housing's mouth corner i: named by any of the pairs
    of D on i's two edges (8, 9) and of i on D's (s3, s4), it is one contact. The pairs that
    also name the drawer's underside s3 on the floor 8 name no face there (at one point), and
    28 mm further in, where they do, no corner."""
    cell = _cell("drawer_housing.yaml")
    on_corner = _sample(-0.028, -0.002, "housing")
    seen = cell.contact_formation(on_corner)
    assert seen == ContactFormation.of([("8", "D"), ("9", "D"), ("i", "s3"), ("i", "s4")])
    into_chamfer = ContactFormation.of([("9", "D"), ("i", "s4")])
    flush = ContactFormation.of([("8", "D"), ("i", "s3")])
    assert cell.named_alike(seen, (into_chamfer,)) == into_chamfer
    assert cell.named_alike(seen, (flush,)) == flush  # at one point: the corner
    further_in = _sample(0.0, -0.002, "housing")
    assert cell.contact_formation(further_in) == flush
    assert cell.named_alike(flush, (seen, into_chamfer)) == flush
    across = ContactFormation.of([("8", "D"), ("i", "s4")])  # the floor and the nose: no face
    assert cell.named_alike(flush, (across,)) == flush


def test_psi_reads_the_renamed_face_as_the_desired_state_online() -> None:
    from hds_tasks.planar.monitor import PlanarDetector

    automaton = Automaton(
        [State(1, ContactFormation.free(), 3), State(2, ON_WALL, 1), State(33, PAST_END, 1)], []
    )
    cell = _cell("j_slot.yaml")
    past = _sample(0.002, -0.0054, "plate")
    online = PlanarDetector(automaton, cell, Refiner([], []))
    context = RunContext.starting(automaton, 1, 2)
    context.plan = EventPath((1, 2))
    seen = [online.detect(past, context) for _ in range(6)]
    assert ON_WALL in seen and PAST_END not in seen
    offline = PlanarDetector(automaton, cell, Refiner([], []))
    assert offline.known_formation(past) == PAST_END  # a log is read as it is
