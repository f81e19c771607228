"""Planar contact formations: geometry, classification, dof, and ψ from pose and forces."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hds import Automaton, ContactFormation, RunContext, State
from hds.planar import (
    Part,
    PlanarContactDetector,
    PlanarObservation,
    Polygon,
    Pose2,
    classify,
    formation_dof,
    formation_of,
)
from hds.planar.geometry import letters

TABLE = Part("table", Polygon.box(1.0, 0.1), Pose2(0.0, -0.05))  # top face at y = 0
WALL = Part(
    "wall",
    Polygon.box(0.1, 1.0, vertex_labels=("e", "f", "g", "h"), edge_labels=("5", "6", "7", "8")),
    Pose2(-0.15, 0.5),
)
BLOCK = Polygon.box(
    0.2, 0.1, vertex_labels=("A", "B", "C", "D"), edge_labels=("n1", "n2", "n3", "n4")
)


def block_at(x: float, y: float, theta: float, tilt: float = 0.0) -> Part:
    if tilt:  # rest the lower-left corner at (x - 0.1, 0) and rotate about it
        corner = np.array([-0.1, -0.05])
        rotated = np.array([[math.cos(tilt), -math.sin(tilt)], [math.sin(tilt), math.cos(tilt)]])
        centre = np.array([x - 0.1, 0.0]) - rotated @ corner
        return Part("block", BLOCK, Pose2(centre[0], centre[1], tilt))
    return Part("block", BLOCK, Pose2(x, y, theta))


def test_labels_follow_the_papers_style_and_bad_polygons_are_rejected() -> None:
    assert letters(28)[:3] == ["a", "b", "c"] and letters(28)[26:] == ["aa", "ab"]
    polygon = Polygon(np.array([[0, 0], [0, 1], [1, 0]]))  # clockwise: reordered
    assert Polygon.signed_area(polygon.vertices) > 0
    assert polygon.edge_labels == ("1", "2", "3")
    with pytest.raises(ValueError, match="self-intersecting"):
        Polygon(np.array([[0, 0], [1, 1], [1, 0], [0, 1]]))
    with pytest.raises(ValueError, match="labels must all differ"):
        Polygon.box(1, 1, vertex_labels=("a", "b", "c", "d"), edge_labels=("a", "2", "3", "4"))
    assert Polygon.box(1, 1).contains(np.array([0.1, 0.1]))
    assert not Polygon.box(1, 1).contains(np.array([0.6, 0.1]))


def test_free_corner_and_flush_contacts() -> None:
    free = block_at(0.0, 0.2, 0.0)
    assert classify(free, [TABLE]) == []
    assert formation_dof(free, [TABLE], []) == 3
    tilted = block_at(0.0, 0.0, 0.0, tilt=0.3)
    contacts = classify(tilted, [TABLE])
    assert [c.pair for c in contacts] == [("A", "3")]
    assert formation_dof(tilted, [TABLE], contacts) == 2
    flush = block_at(0.0, 0.05, 0.0)
    contacts = classify(flush, [TABLE])
    assert formation_of(contacts) == ContactFormation.of([("A", "3"), ("B", "3")])
    assert formation_dof(flush, [TABLE], contacts) == 1  # slides along the table


def test_a_block_in_a_corner_keeps_no_freedom() -> None:
    cornered = block_at(0.0, 0.05, 0.0)  # bottom on the table, left face on the wall (x = -0.1)
    contacts = classify(cornered, [TABLE, WALL])
    pairs = formation_of(contacts)
    assert ContactFormation.of([("A", "3"), ("B", "3")]).pairs <= pairs.pairs
    assert any(c.edge_part == "wall" or c.vertex_part == "wall" for c in contacts)
    assert formation_dof(cornered, [TABLE, WALL], contacts) == 0


def test_tolerance_bounds_the_contact() -> None:
    assert classify(block_at(0.0, 0.05 + 1e-4, 0.0), [TABLE], tolerance_m=2e-4)
    assert not classify(block_at(0.0, 0.05 + 1e-3, 0.0), [TABLE], tolerance_m=2e-4)


def test_a_rounded_corner_touches_from_inside_by_its_rounding() -> None:
    """A simulator rounding corners by r lets a right-angled corner pressed along its bisector
    lie 0.41 r inside the edge it touches; more than that (or without rounding) is no contact."""
    from hds.planar.contacts import corner_sinks

    r = 1e-3
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    assert corner_sinks(square, r) == pytest.approx([(math.sqrt(2) - 1) * r] * 4)
    notch = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [1.0, 1.0], [0.0, 2.0]])
    assert corner_sinks(notch, r)[3] == 0.0  # a reflex corner is not rounded away
    assert corner_sinks(notch, r)[2] == pytest.approx(r * (1 / math.sin(math.pi / 8) - 1))
    half = 0.05 * math.sqrt(2)  # a 0.1 m square on its corner: the corner at y = -depth

    def diamond(depth: float) -> Part:
        return Part("block", Polygon.box(0.1, 0.1), Pose2(0.0, half - depth, math.pi / 4))

    assert not classify(diamond(3e-4), [TABLE], tolerance_m=1e-4)
    assert classify(diamond(3e-4), [TABLE], tolerance_m=1e-4, rounding_m=r)
    assert classify(diamond(5e-4), [TABLE], tolerance_m=1e-4, rounding_m=r)  # 0.41 + 0.1 mm
    assert not classify(diamond(6e-4), [TABLE], tolerance_m=1e-4, rounding_m=r)


def test_detector_uses_pose_and_forces_only() -> None:
    detector = PlanarContactDetector(Part("block", BLOCK), [TABLE, WALL])
    observation = PlanarObservation(0.0, Pose2(0.0, 0.05, 0.0), {"table": 2.0, "wall": 0.0})
    assert detector.formation(observation) == ContactFormation.of([("A", "3"), ("B", "3")])
    unloaded = PlanarObservation(0.0, Pose2(0.0, 0.05, 0.0), {"table": 0.01, "wall": 0.0})
    assert detector.formation(unloaded).is_free  # geometry says touching, the sensor says not
    automaton = Automaton(
        [
            State("free", ContactFormation.free(), 3),
            State("flat", ContactFormation.of([("A", "3"), ("B", "3")]), 1),
        ],
        [("free", "flat")],
    )
    event = detector(observation, RunContext.starting(automaton, "free", "flat"))
    assert event is not None and automaton.by_formation(event.formation).id == "flat"


def test_a_polygons_corners_that_stick_out_are_told_from_its_inside_corners() -> None:
    ell = Polygon(np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], dtype=float))
    assert ell.convex_vertices == (True, True, True, False, True, True)
    clockwise = Polygon(np.array([[0, 2], [1, 2], [1, 1], [2, 1], [2, 0], [0, 0]], dtype=float))
    assert clockwise.convex_vertices == (True, True, True, False, True, True)  # reordered
