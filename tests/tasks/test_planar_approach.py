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


def test_the_inset_and_the_straight_approach_act_only_in_free_motion_past_the_replay(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The force DEC aims inside the edges' ends (and goes straight to the seat) only in free
    motion once the replayed motion has run out: in contact, or while the replay runs, the
    replay's own course is kept (applied in contact they broke the peg in the chamfered slot,
    7/20 against 13/20 on seed 11)."""
    from hds_tasks.planar.force_replay import ForceReplayController, _Rows, planar_force_controller
    from hds_tasks.planar.logs import PlanarLog
    from hds_tasks.planar.replay import TAIL_S
    from hds_tasks.spindle.experiment import TASK_FILE, SpindleTableSettings, build_rows

    from hds.plugins import resolve_logs
    from hds.runtime import RunContext

    raw = read_task(TASK_FILE)
    spec = resolve_logs(raw, TASK_FILE.parent)
    logs = {d.name: PlanarLog.load(TASK_FILE.parent / d.log) for d in raw.demonstrations}
    settings = SpindleTableSettings(trials=1, dispositions=("reliable",))
    automaton, skills, _ = build_rows(spec, logs, settings)
    segments = [segment for own in skills.replay.values() for segment in own]
    limits = np.array([0.08, 0.08, 0.8])
    model = CellModel(spec.scene, {})  # type: ignore[arg-type]
    dec = ForceReplayController(
        segments,
        max_velocity=limits,
        controller=planar_force_controller(limits, spec.scene.physics_dt_s, 150.0, 1e5),
        cell=model,
    )
    insets: list[object] = []
    monkeypatch.setattr(
        model.cell, "gaps", lambda sample, pairs, inset=None: insets.append(inset) or []
    )
    segment = segments[0]
    past, replaying = segment.duration_s, segment.duration_s - TAIL_S - 0.1
    free = next(s.id for s in automaton if s.formation.is_free)
    contact = next(s.id for s in automaton if not s.formation.is_free)
    sample = PlanarSample(0.0, Pose2(0.03, 0.1, 0.3), 0.0)
    expected = frozenset({frozenset({"4", "S"})})
    for state, elapsed in ((free, past), (free, replaying), (contact, past)):
        context = RunContext.starting(automaton, state, spec.goal)
        dec._approach_step(context, sample, segment, elapsed, expected, _Rows(), np.zeros(3))
    onwards, while_replaying, in_contact = insets
    assert onwards == {"left": pytest.approx(SEAT_SIGMAS * 2e-4), "right": pytest.approx(4e-4)}
    assert while_replaying is None and in_contact is None
