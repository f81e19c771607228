"""ψ online for a planar cell (:class:`~hds_tasks.planar.monitor.PlanarDetector`): a formation
no state names that holds every contact of the desired event's target, and none of those the
event breaks, is read as the target."""

from __future__ import annotations

from hds_tasks.planar.calibration import CellModel
from hds_tasks.planar.cell import PlanarSample
from hds_tasks.planar.monitor import PlanarDetector

from hds.automaton import Automaton
from hds.contacts import ContactFormation
from hds.planar import Pose2
from hds.refinement import Refiner
from hds.spec import parse_task

PEG_IN_BORE = """
hds: 1
name: peg-in-bore
scene:
  fixed:
  - name: plate
    vertices: [[-0.05, -0.03], [0.05, -0.03], [0.05, 0.0], [0.0052, 0.0], [0.0052, -0.015],
               [-0.0052, -0.015], [-0.0052, 0.0], [-0.05, 0.0]]
  moving:
    name: peg
    vertices: [[-0.005, -0.015], [0.005, -0.015], [0.005, 0.015], [-0.005, 0.015]]
  start:
    pose: {x_m: 0.0, y_m: 0.05}
  goal:
    contacts: [[A, '5'], [B, '5']]
  contact_tolerance_m: 0.0005
states:
  - {id: 1, label: free, contacts: [], dof: 3}
  - {id: 2, contacts: [['6', A], [g, s4]], dof: 1}
  - {id: 3, contacts: [['6', A]], dof: 2}
  - {id: 4, label: goal, contacts: [['5', A], ['5', B]], dof: 1}
transitions: [[1, 2], [2, 3], [2, 4], [3, 4]]
start: 1
goal: 4
"""
"""A 10 mm peg in a 10.4 mm bore (plate vertices a–h, edges 1–8: 4 the right wall, 5 the
bottom, 6 the left wall; peg vertices A–D, edges s1–s4), ψ's tolerance 0.5 mm: a peg on the
left wall reads the right one too, which no demonstration did."""


def test_a_formation_no_state_names_that_holds_the_desired_target_is_the_target() -> None:
    spec = parse_task(PEG_IN_BORE).spec
    assert spec.scene is not None
    automaton = Automaton.from_spec(spec)
    detector = PlanarDetector(automaton, CellModel(spec.scene, {}), Refiner(()))
    on_the_left = PlanarSample(0.0, Pose2(-0.0002, 0.005, 0.0), 0.0, {"plate": (-2.0, 0.0)})
    read = detector.model.cell.contact_formation(on_the_left)
    wall = automaton.state(2).formation
    assert wall.pairs < read.pairs and automaton.by_formation(read) is None  # both walls

    def pairs(state: int) -> frozenset[frozenset[str]]:
        return automaton.state(state).formation.unrefined.pairs

    assert detector.known_formation(on_the_left) is None  # no event expected: a transient
    assert detector.known_formation(on_the_left, expected=(pairs(1), pairs(2))) == wall
    # an event that breaks g-s4, which is read: not that event
    assert detector.known_formation(on_the_left, expected=(pairs(2), pairs(3))) is None
    # one whose target is not all read: not it either
    assert detector.known_formation(on_the_left, expected=(pairs(2), pairs(4))) is None
    free = ContactFormation.free().pairs
    assert detector.known_formation(on_the_left, expected=(pairs(1), free)) is None
