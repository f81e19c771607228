"""The spindle cell, declared in spindle.yaml's scene: spring, sensors, the human's way in, and
ψ against the simulator."""

from __future__ import annotations

import numpy as np
import pytest
from hds_tasks.planar.segmentation import flush_consistent
from hds_tasks.planar.world import PlanarWorld
from hds_tasks.spindle.cell import landmarks, scene, seated, world
from hds_tasks.spindle.insertion import Waypoint, follow, pose_for_tip, reference_insertion

from hds.contacts import ContactFormation
from hds.planar import Pose2


@pytest.fixture
def cell():
    simulated = world()
    yield simulated
    simulated.close()


def test_the_plunger_is_a_spring(cell: PlanarWorld) -> None:
    plunger = scene().moving.compliant
    assert plunger is not None
    cell.reset(Pose2(*pose_for_tip((landmarks().face_x_m - 0.005, 0.0), 0.0)))
    plan = reference_insertion()[3:4]  # push the tip against the recess bottom
    sample = follow(cell, plan)
    assert 0.0 < sample.compression_m <= plunger.stroke_m + 1e-4
    spring = plunger.preload_n + plunger.stiffness_n_m * sample.compression_m
    assert sample.support_forces_n["left"] >= spring - 0.5  # the support carries the push
    assert sample.support_forces_n["right"] < 0.05


def test_the_landmarks_come_from_the_declared_geometry() -> None:
    marks = landmarks()
    assert (marks.face_x_m, marks.recess_bottom_x_m) == pytest.approx((-0.1, -0.11))
    assert marks.tip_offset_m == pytest.approx(0.135)


def test_the_human_way_in_seats_both_ends(cell: PlanarWorld) -> None:
    plan = reference_insertion()
    cell.reset(Pose2(*plan[0].pose))
    seen: list[ContactFormation] = []
    exact, consistent = [], []

    def watch(sample):
        formation = cell.cell.formation(sample)
        if not seen or seen[-1] != formation:
            seen.append(formation)
        if sample.support_forces_n["left"] > 0.05 or sample.support_forces_n["right"] > 0.05:
            truth = cell.ground_truth_formation(sample)
            exact.append(formation == truth)
            consistent.append(flush_consistent(formation, truth))

    final = follow(cell, plan, watch)
    assert cell.ground_truth_formation(final) == seated()
    assert cell.cell.formation(final) == seated()
    assert seen[0].is_free and len(seen) >= 4  # several formations on the way
    # ψ from pose and forces against the contact list: exact on most loaded steps, the rest
    # mostly near-flush faces that the simulator names by one corner
    assert np.mean(exact) > 0.6
    assert np.mean(consistent) > 0.85


def test_starting_straight_without_compressing_cannot_insert(cell: PlanarWorld) -> None:
    cell.reset(Pose2(0.0, 0.08, 0.0))
    final = follow(cell, [Waypoint((0.0, 0.0, 0.0), 2.0)])
    assert final.pose.y_m > 0.03  # blocked by the supports' front faces: too long extended


def test_randomised_trials_differ_and_repeat() -> None:
    def outcome(seed: int) -> tuple[float, float, float]:
        simulated = world(seed, randomise=True)
        try:
            plan = reference_insertion()
            simulated.reset(Pose2(*plan[0].pose))
            final = follow(simulated, plan[:4])
            return simulated.friction, simulated.fixed_parts[0].pose.x_m, final.pose.x_m
        finally:
            simulated.close()

    assert outcome(1) == outcome(1)
    assert outcome(1) != outcome(2)
    friction, offset, _ = outcome(3)
    assert 0.3 <= friction <= 0.7 and abs(offset) <= 0.001
