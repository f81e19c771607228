"""The force DEC's approach to the contacts a segment expects: aimed inside the edges' ends by the
robot's uncertainty, and at the seat the parts will make, not at its linearisation."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hds_tasks.planar.calibration import CellModel
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.force_replay import LINES_RCOND, SEAT_SIGMAS, seat_step

from hds.planar import Pose2
from hds.spec import read_task

SHAPES = Path(__file__).resolve().parents[1] / "data" / "shapes"


def test_an_approach_aims_inside_the_end_of_an_edge_by_the_inset() -> None:
    """A bar 1.05 mm right of a slot 2 mm wider than it: its corner B is beyond the slot
    floor's end, so the nearest point is the corner under the wall; with an inset the point
    aimed at is that far inside, and a vertex already touching is not moved along."""
    spec = read_task(SHAPES / "bar_pivoted_into_slot.yaml")
    cell = PlanarCell(spec.scene, {})  # type: ignore[arg-type]
    above = PlanarSample(0.0, Pose2(0.00105, 0.010, 0.0), 0.0)
    corner_b = np.array([0.03105, 0.006])
    floor = [frozenset({"B", "5"})]
    ((gap, direction, part),) = cell.gaps(above, floor)
    assert part == "plate"
    assert corner_b + gap * direction == pytest.approx([0.031, -0.008])
    ((gap, direction, _),) = cell.gaps(above, floor, {"plate": 4e-4})
    assert corner_b + gap * direction == pytest.approx([0.0306, -0.008])
    seated = PlanarSample(0.0, Pose2(0.0008, -0.004, 0.0), 0.0)  # B within the inset
    ((gap, _, _),) = cell.gaps(seated, floor, {"plate": 4e-4})
    assert gap == 0.0


def test_the_inset_is_the_beliefs_uncertainty() -> None:
    spec = read_task(SHAPES / "bar_pivoted_into_slot.yaml")
    belief = CellModel(spec.scene, {})  # type: ignore[arg-type]
    sigma = spec.scene.variation.calibration_error_m  # type: ignore[union-attr]
    assert belief.sigmas_m() == {"plate": pytest.approx(sigma)}
    assert SEAT_SIGMAS * sigma == pytest.approx(4e-4)
    belief.covariance["plate"] = np.diag([1e-10, 9e-10])  # localised: 10 µm and 30 µm
    assert belief.sigmas_m() == {"plate": pytest.approx(3e-5)}


def test_the_seat_between_two_flanks_is_where_both_faces_touch() -> None:
    """A wedge above two posts 1.6 mm closer than declared, 0.4 mm off centre: its top corners
    are beyond the flanks' upper ends, so the step linearised at its pose aims them at the
    posts' corners and stops 0.7 mm short of both flanks; the refined step seats both faces."""
    spec = read_task(SHAPES / "wedge_between_posts.yaml")
    offsets = {"left": [0.00075, 0.00008], "right": [-0.00088, 0.00016]}
    cell = PlanarCell(spec.scene, offsets)  # type: ignore[arg-type]
    sample = PlanarSample(0.0, Pose2(0.00039, 0.015, 0.0), 0.0)
    goal = [frozenset({"A", "2"}), frozenset({"D", "2"}), frozenset({"B", "8"})]
    pairs = sorted([*goal, frozenset({"C", "8"})], key=sorted)
    gaps = cell.gaps(sample, pairs)
    lines = np.array([direction for _, direction, _ in gaps])
    linear = np.linalg.lstsq(lines, np.array([gap for gap, _, _ in gaps]), rcond=LINES_RCOND)[0]
    seat = seat_step(cell, sample, pairs, [False] * 4, [], linear, {})

    def left_after(step: np.ndarray) -> list[float]:
        pose = Pose2(sample.pose.x_m + step[0], sample.pose.y_m + step[1], 0.0)
        return [gap for gap, _, _ in cell.gaps(replace(sample, pose=pose), pairs)]

    assert min(left_after(linear)) > 5e-4
    assert max(left_after(seat)) < 1e-5
