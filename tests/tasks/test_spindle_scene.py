"""The spindle cell: spring, sensors, the human's way in, and ψ against the simulator."""

from __future__ import annotations

import numpy as np
import pytest
from hds_tasks.spindle.geometry import STROKE_M
from hds_tasks.spindle.insertion import follow, pose_for_tip, reference_insertion
from hds_tasks.spindle.scene import (
    SPRING_PRELOAD_N,
    SPRING_STIFFNESS_N_M,
    SpindleScene,
    flush_consistent,
)

from hds.contacts import ContactFormation
from hds.planar import Pose2

SEATED = ContactFormation.of([("P", "2"), ("S", "2"), ("B", "14"), ("C", "14")])


@pytest.fixture
def scene():
    cell = SpindleScene()
    yield cell
    cell.close()


def test_the_plunger_is_a_spring(scene: SpindleScene) -> None:
    scene.reset(Pose2(*pose_for_tip((-0.105, 0.0), 0.0)))
    plan = reference_insertion()[3:4]  # push the tip against the recess bottom
    sample = follow(scene, plan)
    assert 0.0 < sample.compression_m <= STROKE_M + 1e-4
    spring = SPRING_PRELOAD_N + SPRING_STIFFNESS_N_M * sample.compression_m
    assert sample.support_forces_n["left"] >= spring - 0.5  # the support carries the push
    assert sample.support_forces_n["right"] < 0.05


def test_the_human_way_in_seats_both_ends(scene: SpindleScene) -> None:
    plan = reference_insertion()
    scene.reset(Pose2(*plan[0].pose))
    seen: list[ContactFormation] = []
    exact, consistent = [], []

    def watch(sample):
        formation = scene.geometric_formation(sample)
        if not seen or seen[-1] != formation:
            seen.append(formation)
        if sample.support_forces_n["left"] > 0.05 or sample.support_forces_n["right"] > 0.05:
            truth = scene.ground_truth_formation(sample)
            exact.append(formation == truth)
            consistent.append(flush_consistent(formation, truth))

    final = follow(scene, plan, watch)
    assert scene.ground_truth_formation(final) == SEATED
    assert scene.geometric_formation(final) == SEATED
    assert seen[0].is_free and len(seen) >= 4  # several formations on the way
    # ψ from pose and forces against the contact list: exact on about 3/4 of the loaded steps,
    # the rest mostly near-flush faces that the simulator names by one corner
    assert np.mean(exact) > 0.7
    assert np.mean(consistent) > 0.9


def test_starting_straight_without_compressing_cannot_insert(scene: SpindleScene) -> None:
    scene.reset(Pose2(0.0, 0.08, 0.0))
    final = follow(scene, [reference_insertion()[0].__class__((0.0, 0.0, 0.0), 2.0)])
    assert final.pose.y_m > 0.03  # blocked by the supports' front faces: too long extended


def test_randomised_trials_differ_and_repeat() -> None:
    def outcome(seed: int) -> tuple[float, float, float]:
        cell = SpindleScene(seed=seed, randomise=True)
        try:
            plan = reference_insertion()
            cell.reset(Pose2(*plan[0].pose))
            final = follow(cell, plan[:4])
            return cell.friction, cell.parts_fixed[0].pose.x_m, final.pose.x_m
        finally:
            cell.close()

    assert outcome(1) == outcome(1)
    assert outcome(1) != outcome(2)
    friction, offset, _ = outcome(3)
    assert 0.3 <= friction <= 0.7 and abs(offset) <= 0.001
