"""The force DEC on the UR5 peg-in-hole cell: holding a force on the plate, inserting with an
error in the believed hole position, and the experiment's --dec force switch."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hds_tasks.peg_in_hole.force import (
    FORCE_LIMIT_N,
    PATH,
    TASK_FILE,
    PegDetector,
    PegObservation,
    PegPlant,
    force_dec,
    insert,
)
from hds_tasks.peg_in_hole.scene import (
    ORIGINAL_HOLE_XY_M,
    PLATE_TOP_Z_M,
    PROTECTIVE_STOP_N,
    TOOL_DOWN_XYZW,
    PegScene,
    Sample,
)
from typer.testing import CliRunner

from hds.cli import app
from hds.contacts import ContactFormation
from hds.control.strategies import GuardedMove
from hds.spec import read_task

HOLE = np.array(ORIGINAL_HOLE_XY_M)


@pytest.fixture()
def scene():
    cell = PegScene()
    yield cell
    cell.close()


def _above(scene: PegScene, xy: np.ndarray, height_m: float) -> None:
    scene.start_at(scene.ik([*xy, PLATE_TOP_Z_M + height_m]))


def test_holds_a_normal_force_on_the_plate_within_half_a_newton(scene) -> None:
    spot = HOLE + np.array([0.05, 0.0])  # on the plate, away from the hole
    _above(scene, spot, 0.003)
    dec = force_dec(read_task(TASK_FILE), np.array([*spot, PLATE_TOP_Z_M]))
    press = GuardedMove(np.array([0.0, 0.0, -1.0]), 0.005, 10.0)
    plant = PegPlant(scene, np.array(TOOL_DOWN_XYZW))
    entry = plant.sense().contact
    forces = []
    for _ in range(int(3.0 * 125)):
        state = plant.sense().contact
        plant.command(dec.controller(press.reference(state, entry, None), state.force_n))
        plant.step()
        forces.append(-state.force_n[2])
    settled = np.array(forces[-125:])  # the last second
    assert abs(settled.mean() - 10.0) < 0.5 and np.abs(settled - 10.0).max() < 1.0
    assert not scene.stopped and len(dec.controller.fallbacks) <= 5  # at the impact at most


def test_inserts_with_a_two_millimetre_error_in_the_believed_hole(scene) -> None:
    scene.place_hole(HOLE + np.array([0.0015, -0.0015]))  # the robot believes it is at HOLE
    _above(scene, HOLE, 0.01)
    result, _ = insert(scene, HOLE, np.array(TOOL_DOWN_XYZW), max_time_s=30.0)
    assert result.success, (result.reason, result.path)
    assert result.path == list(PATH)  # the strategies switched on each event
    assert scene.inserted() and not scene.stopped
    assert scene.peak_force_n < PROTECTIVE_STOP_N


@pytest.mark.parametrize(("radius_mm", "angle_deg"), [(2.0, 0.0), (1.6, 240.0), (2.5, 240.0)])
def test_the_search_keeps_the_force_cap_where_the_tip_catches_the_rim(
    scene, radius_mm: float, angle_deg: float
) -> None:
    """Holes where the spiral's path crosses the rim. Before the cell's contact damping was made
    physical and a tip over the rim counted as in the hole, these peaked at 117, 118 and 93 N
    (the 8 ms average) against the DEC's 60 N cap, with QP fallbacks."""
    angle = np.radians(angle_deg)
    scene.place_hole(HOLE + radius_mm / 1000 * np.array([np.cos(angle), np.sin(angle)]))
    _above(scene, HOLE, 0.01)
    result, dec = insert(scene, HOLE, np.array(TOOL_DOWN_XYZW), max_time_s=30.0)
    assert result.success, (result.reason, result.path)
    assert scene.peak_force_n <= FORCE_LIMIT_N and not dec.controller.fallbacks


def test_a_tip_whose_edge_dropped_over_the_rim_is_in_the_hole() -> None:
    def formation(depth_m: float, force_z_n: float) -> ContactFormation:
        tip = np.array([*HOLE, PLATE_TOP_Z_M - depth_m])
        zero = np.zeros(6)
        sample = Sample(0.0, zero, zero, zero, np.array([0.0, 0.0, force_z_n]), tip)
        return PegDetector.formation(PegObservation(sample))

    assert formation(0.0005, 5.0) == ContactFormation.of([("tip", "bore")])
    assert formation(0.0001, 12.0) == ContactFormation.of([("tip", "top")])  # sunk, pressing
    assert formation(-0.002, 0.0) == ContactFormation.free()


def test_a_strategy_timeout_ends_the_run(scene) -> None:
    _above(scene, HOLE + np.array([0.05, 0.0]), 0.01)  # no hole below: the search cannot succeed
    result, _ = insert(
        scene, HOLE + np.array([0.05, 0.0]), np.array(TOOL_DOWN_XYZW), max_time_s=60.0
    )
    assert not result.success and result.reason == "timeout"
    assert result.path == ["free", "on-surface"]


def _force_experiment(*options: str) -> dict:
    """``peg-generalization --dec force`` on one worker with ``options``; its JSON."""
    command = ["experiment", "peg-generalization", "--dec", "force", "--workers", "1", "--json"]
    result = CliRunner().invoke(app, [*command, *options])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def test_peg_generalization_with_the_force_dec() -> None:
    data = _force_experiment(
        "--hole-noise-mm",
        "2",
        "--radii-mm",
        "120",
        "--angles-deg",
        "225",
    )
    assert data["dec"] == "force" and data["settings"]["solver"] == "daqp"
    hole = data["holes"][0]
    assert hole["success"], hole
    assert hole["force_phase"]["states"] == list(PATH)
    assert data["success_rate"] == {"120": 1.0}


def test_an_unknown_solver_is_refused_before_anything_runs() -> None:
    result = CliRunner().invoke(app, ["experiment", "peg-generalization", "--solver", "gurobi"])
    assert (
        result.exit_code == 2 and "'daqp', 'osqp', 'qpoases', 'proxqp' or 'highs'" in result.output
    )


def test_the_force_phase_options_take_effect() -> None:
    data = _force_experiment(
        "--radii-mm",
        "30",
        "--angles-deg",
        "0",
        "--approach-clearance-m",
        "0.03",
        "--force-time-s",
        "0.5",
    )
    hole = data["holes"][0]
    assert data["settings"]["approach_clearance_m"] == 0.03
    assert not hole["success"] and hole["failure"] == "timeout"  # 0.5 s cannot cover 30 mm
    assert hole["force_phase"]["states"] == ["free"]


@pytest.mark.parametrize("stiffness_n_mm", [10.0, 50.0])
def test_the_same_force_dec_inserts_on_softer_contacts(stiffness_n_mm: float) -> None:
    import pybullet

    soft = PegScene(contact_stiffness_n_m=stiffness_n_mm * 1000)
    try:
        info = pybullet.getDynamicsInfo(soft.robot, soft.peg, physicsClientId=soft.sim.client)
        damping, stiffness = info[8:10]  # the same damping ratio as the default 100 N/mm's
        assert stiffness == pytest.approx(stiffness_n_mm * 1000)
        assert damping == pytest.approx(100.0 * (stiffness_n_mm / 100.0) ** 0.5)
        soft.place_hole(HOLE + np.array([0.0015, -0.0015]))  # the robot believes it is at HOLE
        _above(soft, HOLE, 0.01)
        result, _ = insert(soft, HOLE, np.array(TOOL_DOWN_XYZW), max_time_s=30.0)
        assert result.success, (result.reason, result.path)
        assert soft.inserted() and not soft.stopped
    finally:
        soft.close()


def test_the_contact_stiffness_is_checked_before_anything_runs() -> None:
    result = CliRunner().invoke(
        app, ["experiment", "peg-generalization", "--contact-stiffness-n-mm", "0"]
    )
    assert result.exit_code == 2 and "--contact-stiffness-n-mm: Input should be greater than 0" in (
        result.output
    )
