"""The feature-frame DEC on the spindle and the planar cell model: segments placed in the frame
of the parts they touch reproduce a demonstration on a shifted cell, the controller acts on
the robot's calibrated belief (never the simulator's placement), skip-ahead needs the entry
region, a graze near the demonstrated course is no event, contacts localise a part, and the
simulated friction is the declared one."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hds_tasks.planar import execution
from hds_tasks.planar.calibration import CellModel, calibrate
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.feature_frame import WORLD, FeatureFrameController
from hds_tasks.planar.force_replay import planar_force_controller
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.monitor import OFF_PLAN_DWELL_S, PlanarDetector
from hds_tasks.planar.segmentation import segment, task_refiner
from hds_tasks.planar.world import PlanarWorld
from hds_tasks.spindle.experiment import TASK_FILE, SpindleTableSettings, build_rows

from hds.planar import Pose2
from hds.plugins import resolve_logs
from hds.runtime import RunContext
from hds.spec import read_task

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
DEMO = "tilt-in-seed0"


@pytest.fixture(scope="module")
def table():
    raw = read_task(TASK_FILE)
    spec = resolve_logs(raw, TASK_FILE.parent)
    logs = {d.name: PlanarLog.load(TASK_FILE.parent / d.log) for d in raw.demonstrations}
    settings = SpindleTableSettings(trials=1, dispositions=("reliable",))
    automaton, skills, rows = build_rows(spec, logs, settings)
    return spec, logs, automaton, skills, rows


def _copy_on(table, placement, calibration):  # type: ignore[no-untyped-def]
    """The demonstration copied with the feature-frame DEC on a nominal cell (no noise) whose
    parts are at ``placement``, the robot believing them at ``calibration``."""
    spec, _, automaton, skills, rows = table
    row = next(r for r in rows if r.name == DEMO and not r.replanning)
    trial = execution.Trial(
        0,
        row.start_pose,
        row.path[0],
        row.path[-1],
        20.0,
        False,
        dec="feature",
        randomise=False,
        placement_m=tuple((name, *offset) for name, offset in placement.items()),
        calibration_m=tuple((name, *offset) for name, offset in calibration.items()),
    )
    result, _ = execution.execute(trial, spec, automaton, row.planner, skills, row.demonstration)
    return result


def _shifted(table, left=(0.0008, -0.0007), right=(-0.0009, 0.0006)):  # type: ignore[no-untyped-def]
    """The demonstration's recording cell with its parts moved by about a millimetre."""
    recorded = table[1][DEMO].offsets_m
    shift = {"left": left, "right": right}
    return {name: (x + shift[name][0], y + shift[name][1]) for name, (x, y) in recorded.items()}


def _exactly(placement):  # type: ignore[no-untyped-def]
    return {name: (x, y, 0.0) for name, (x, y) in placement.items()}


def _in_order(path: list, within: list) -> bool:
    """Whether ``path`` visits states of ``within`` only, in its order (skipping some)."""
    position = 0
    for state in path:
        try:
            position = within.index(state, position)
        except ValueError:
            return False
    return True


def test_a_segment_in_its_feature_frame_reproduces_the_log_on_a_shifted_cell(table) -> None:
    spec, logs = table[0], table[1]
    demonstrated = segment(logs[DEMO], spec).path
    own = _shifted(table, (0.0, 0.0), (0.0, 0.0))
    on_its_cell = _copy_on(table, own, _exactly(own))
    assert on_its_cell.success and _in_order(on_its_cell.path, demonstrated)
    # both supports moved alike: the copy is the same relative to them, formation by formation
    moved = _shifted(table, (0.0008, -0.0007), (0.0008, -0.0007))
    assert _copy_on(table, moved, _exactly(moved)).path == on_its_cell.path
    # moved apart: the parts' relative placement changed by 1.7 and 1.3 mm, still seated along
    # the demonstrated formations
    apart = _shifted(table)
    result = _copy_on(table, apart, _exactly(apart))
    assert result.success and _in_order(result.path, demonstrated), result.path


def test_the_controller_acts_on_the_belief_not_on_the_true_placement(table) -> None:
    placement = _shifted(table)
    wrong = {n: (x, y + (0.004 if n == "left" else 0.0), 0.0) for n, (x, y) in placement.items()}
    result = _copy_on(table, placement, wrong)  # believes the left support 4 mm higher
    assert not result.success and result.reason != "goal"


def test_calibration_draws_the_declared_error_about_the_truth() -> None:
    scene = read_task(TASK_FILE).scene
    truth = {"left": [0.001, -0.0005], "right": [0.0, 0.0]}
    rng = np.random.default_rng(0)
    draws = np.array([calibrate(scene, truth, rng)["left"] for _ in range(400)])
    assert draws[:, :2].mean(axis=0) == pytest.approx(truth["left"], abs=3e-5)
    sigma = scene.variation.calibration_error_m
    assert draws[:, :2].std(axis=0) == pytest.approx([sigma, sigma], rel=0.15)
    assert math.degrees(draws[:, 2].std()) == pytest.approx(
        scene.variation.calibration_error_deg, rel=0.15
    )


def _controller(table) -> FeatureFrameController:  # type: ignore[no-untyped-def]
    spec, _, _, skills, _ = table
    segments, _ = execution.every_and_own(skills.feature, None)
    scene = spec.scene
    limits = np.array([0.08, 0.08, 0.8])
    return FeatureFrameController(
        segments,
        model=CellModel.known(PlanarCell(scene)),
        controller=planar_force_controller(limits, scene.physics_dt_s, 150.0, 1e5),
        max_velocity=limits,
    )


def _at_entry(controller: FeatureFrameController, segment, dx_m: float = 0.0) -> PlanarSample:  # type: ignore[no-untyped-def]
    world = segment.frame.pose(controller.model.cell).compose(Pose2(*segment.pose[0]))
    pose = Pose2(world.x_m + dx_m, world.y_m, world.theta_rad)
    return PlanarSample(0.0, pose, float(segment.channels[0][0]), {"left": (0, 0), "right": (0, 0)})


def test_skip_ahead_is_refused_outside_the_demonstrated_entries(table) -> None:
    spec, _, automaton, _, _ = table
    controller = _controller(table)
    segment = next(  # a contact state's (its entries spread little)
        s
        for candidates in controller.candidates.values()
        for s in candidates
        if s.frame.position != WORLD and not automaton.state(s.source).formation.is_free
    )
    context = RunContext.starting(automaton, spec.start, spec.goal)
    assert controller.admits(segment.source, _at_entry(controller, segment), context)
    far = _at_entry(controller, segment, dx_m=0.01)  # 10 mm beside every demonstrated entry
    assert not controller.admits(segment.source, far, context)
    assert not controller.admits(spec.goal, far, context)  # no segment leaves the goal


def test_a_graze_near_the_demonstrated_course_is_no_event(table) -> None:
    spec, _, automaton, _, _ = table
    detector = PlanarDetector(automaton, PlanarCell(spec.scene), task_refiner(spec))
    plan_state = spec.state(spec.start)
    off_plan = next(s for s in automaton if s.id not in (spec.start, spec.goal))
    context = RunContext.starting(automaton, spec.start, spec.goal)
    from hds.planning.planner import EventPath

    context.plan = EventPath((spec.start, spec.goal))
    detector.watch(context)
    dwell = detector.debouncer.dwell_s
    scene = spec.scene
    context.course_error_m = scene.graze_tube_m / 2  # on course
    assert dwell(off_plan.formation) == scene.graze_dwell_s
    context.course_error_m = 2 * scene.graze_tube_m  # off course
    assert dwell(off_plan.formation) == OFF_PLAN_DWELL_S
    context.course_error_m = None
    assert dwell(off_plan.formation) == OFF_PLAN_DWELL_S
    assert dwell(plan_state.formation) == 0.3  # on the plan: the free dwell of segmentation

    def confirmed(error_m: float, lasting_s: float) -> bool:
        context.course_error_m = error_m
        detector.debouncer.current, detector.debouncer.candidate = plan_state.formation, None
        steps = int(lasting_s * 48)
        visits = [detector.debouncer.update(off_plan.formation, k / 48, k) for k in range(steps)]
        return any(v is not None for v in visits)

    assert not confirmed(scene.graze_tube_m / 2, 0.4)  # a 0.4 s graze inside the tube
    assert confirmed(scene.graze_tube_m * 2, 0.4)  # the same outside it is an event
    assert confirmed(scene.graze_tube_m / 2, scene.graze_dwell_s + 0.1)  # a graze that lasts


def test_contacts_localise_a_fixed_part() -> None:
    spec = read_task(EXAMPLES / "block_in_corner.yaml")
    scene = spec.scene
    believed = {"corner": [0.0002, 0.0003, 0.0]}  # 0.3 mm too high, 0.2 mm to the right
    model = CellModel(scene, believed)
    assert model.localise  # the scene's default
    resting = PlanarSample(0.0, Pose2(-0.06, 0.015, 0.0), 0.0, {"corner": (0.0, -5.0)})
    for _ in range(20):
        model.observe(resting)
    dx, dy, turn = model.offsets_m()["corner"]
    assert abs(dy) < 3e-5  # the floor the block rests on is located
    assert dx == pytest.approx(0.0002) and turn == 0.0  # not observable from this contact
    assert model.cell.formation(resting) == PlanarCell(scene).formation(resting)
    frozen = CellModel(scene, believed, localise=False)
    frozen.observe(resting)
    assert frozen.offsets_m()["corner"] == pytest.approx(believed["corner"])
    light = CellModel(scene, believed)
    light.observe(replace(resting, forces_n={"corner": (0.0, -0.1)}))  # no firm contact
    assert light.offsets_m()["corner"] == pytest.approx(believed["corner"])


@pytest.mark.parametrize("friction", [0.3, 0.8])
def test_the_simulated_friction_is_the_declared_one(friction: float) -> None:
    spec = read_task(EXAMPLES / "block_in_corner.yaml")
    scene = spec.scene.model_copy(
        update={"friction": friction, "contact_stiffness_n_m": None, "force_filter_s": 0.0}
    )
    world = PlanarWorld(scene)
    try:
        world.reset(Pose2(-0.08, 0.0152, 0.0))  # just above the floor
        ratios = []
        for step in range(360):  # press down with 5 N at most while sliding along x
            world.command(np.array([0.01, -0.02, 0.0]), [30.0, 5.0])
            world.step()
            fx, fy = world.sense().forces_n["corner"]
            if step > 120 and abs(fy) > 0.5:
                ratios.append(abs(fx / fy))
        assert len(ratios) > 100 and np.mean(ratios) == pytest.approx(friction, abs=0.01)
    finally:
        world.close()


SNIPPET = """
from hds.contacts import ContactFormation
from hds.planar import Pose2
from hds.spec import read_task
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.feature_frame import feature_part, fixed_part_of_features
from hds_tasks.spindle.experiment import TASK_FILE
spec = read_task(TASK_FILE)
both = ContactFormation.of([("4", "S"), ("l", "s1"), ("d", "p3"), ("2", "P")])
print(feature_part([ContactFormation.free(), both], 0, fixed_part_of_features(spec.scene)))
cell = PlanarCell(spec.scene)
pose = Pose2(0.02, 0.045, 0.33)
sample = PlanarSample(0.0, pose, 0.0)
print([d.round(12).tolist() for d in cell.press_directions(sample, both.pairs)])
"""


def test_what_the_controller_derives_from_contacts_does_not_depend_on_str_hashes() -> None:
    """Formations are sets of labels: the part a segment moves with (a tie between two parts)
    and the order of the press directions must not change with Python's hash seed, or the same
    experiment seed gives different trials in different processes."""
    import os
    import subprocess
    import sys

    outputs = {
        subprocess.run(
            [sys.executable, "-c", SNIPPET],
            env={**os.environ, "PYTHONHASHSEED": str(seed)},
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        for seed in range(6)
    }
    assert len(outputs) == 1, outputs
    assert outputs.pop().splitlines()[0] == "left"


def test_the_push_on_a_contact_slid_along_is_force_held(table) -> None:
    """Where the demonstrator pressed on a contact the state keeps while sliding along it (its
    motion along the normal slower than ``HOLD_SPEED_M_S``), the DEC does not just track the
    demonstrated motion: with no load sensed it drives into the contact to hold the push."""
    from hds_tasks.planar.feature_frame import HOLD_SPEED_M_S

    from hds.planning.planner import EventPath

    spec, _, automaton, _, _ = table
    template = _controller(table)
    held = 0
    for piece in (s for candidates in template.candidates.values() for s in candidates):
        if piece.frame.position == WORLD or automaton.state(piece.source).formation.is_free:
            continue
        controller = FeatureFrameController(
            [piece],
            model=template.model,
            controller=template.controller,
            max_velocity=template.max_velocity,
        )
        placed = piece.frame.pose(controller.model.cell)
        for k in range(0, piece.event_index, 6):
            at = float(piece.time_s[k])
            world = placed.compose(Pose2(*piece.pose[k]))
            observation = PlanarSample(
                at, world, float(piece.channels[k][0]), {"left": (0, 0), "right": (0, 0)}
            )
            context = RunContext.starting(automaton, piece.source, spec.goal)
            context.plan = EventPath((piece.source, piece.target))
            context.time_s = context.state_entry_time_s = at
            context.state_entry_observation = observation
            command = controller.command(context, observation)
            normals = controller.held_contacts(context, observation, piece)
            demonstrated = placed.rotation() @ piece.pose_at(at)[1][:2]
            for normal in normals:
                slid_along = abs(normal @ demonstrated) <= HOLD_SPEED_M_S
                held += slid_along and abs(normal @ command[:2]) > 2.5 * HOLD_SPEED_M_S
    assert held >= 10, held


def test_clear_until_ends_each_run_of_clear_samples_at_its_last() -> None:
    from hds_tasks.planar.feature_frame import clear_until

    times = np.arange(7, dtype=float)
    clear = np.array([True, True, False, True, True, True, False])
    assert clear_until(times, clear).tolist() == [1, 1, 1, 5, 5, 5, 5]
    assert clear_until(times, np.ones(7, dtype=bool)).tolist() == [6] * 7


def _followed(table, segment, scene, seconds: float):  # type: ignore[no-untyped-def]
    """A stage that moves exactly as commanded, driven by the feature DEC along ``segment``
    from its first sample in its source state for ``seconds``: the segment time after each
    control step, how far the moving part was from the fixed parts then, and where the clear
    course from the first sample ends (None: no clear course)."""
    from hds.planning.planner import EventPath

    _, _, automaton, _, _ = table
    limits = np.array([0.08, 0.08, 0.8])
    model = CellModel.known(PlanarCell(scene))
    controller = FeatureFrameController(
        [segment],
        model=model,
        controller=planar_force_controller(limits, scene.physics_dt_s, 150.0, 1e5),
        max_velocity=limits,
    )
    context = RunContext.starting(automaton, segment.source, segment.target)
    context.plan = EventPath((segment.source, segment.target))
    observation = _at_entry(controller, segment)
    context.state_entry_observation = observation
    pose = observation.pose_vector()
    dt = scene.physics_dt_s
    times, clearances = [], []
    for step in range(int(seconds / dt)):
        context.time_s = step * dt
        observation = PlanarSample(context.time_s, Pose2(*pose), 0.0, observation.forces_n)
        pose = pose + controller.command(context, observation) * dt
        times.append(controller.elapsed(context))
        clearances.append(model.cell.clearances_m(pose[None, :], np.zeros(1))[0])
    until = controller._entry.clear_until_s  # type: ignore[union-attr]
    return np.array(times), np.array(clearances), None if until is None else float(until[0])


def test_free_motion_passes_a_clear_course_at_the_stages_speed(table) -> None:
    """``wasteful-loop`` waits 0.4 s at the start, descends, then settles 0.5 s on a waypoint
    1.5 mm above the left support before it drives into contact (2.75 s): in free motion the
    DEC passes the course at up to the stage's speed wherever it keeps ``free_clearance_m`` from
    the parts (the robot never closer to them than that), the drive into contact at the
    demonstrated pace; with no clearance declared, the demonstrator's pace throughout."""
    spec, _, automaton, skills, _ = table
    segment = next(
        s
        for s in skills.feature["wasteful-loop-seed0"]
        if automaton.state(s.source).formation.is_free
    )
    assert segment.event_s > 2.8
    scene = spec.scene
    dt = scene.physics_dt_s
    times, clearances, clear_end = _followed(table, segment, scene, 1.6)
    assert clear_end == pytest.approx(2.75, abs=0.03)
    assert times[-1] > clear_end  # the demonstrated 2.75 s passed in 1.6 s
    assert np.all(clearances[times <= clear_end] >= 0.9 * scene.free_clearance_m)
    steps = np.diff(times)
    crossing = (times[:-1] <= clear_end) & (times[1:] > clear_end)
    assert crossing.any() and np.all(steps[crossing] <= dt * 1.001)  # not paced into contact
    paced = scene.model_copy(update={"free_clearance_m": None})
    times, _, clear_end = _followed(table, segment, paced, 1.6)
    assert clear_end is None and times[-1] == pytest.approx(1.6, abs=0.01)


def test_the_closing_press_gives_way_to_the_tail_once_the_kept_contacts_are_lost(table) -> None:
    """``tilt-in``'s 2 → 3 adds the lip's contact ``d-p4`` while ``4-S`` stays: past the event
    time the DEC presses for it while ``4-S`` holds; with ``4-S`` lost no press on ``d-p4``
    brings it back, and the DEC follows the demonstrated motion on past the event instead."""
    from hds.planning.planner import EventPath

    spec, _, automaton, skills, _ = table
    template = _controller(table)
    segment = next(
        s
        for s in skills.feature[DEMO]
        if automaton.state(s.target).formation.pairs - automaton.state(s.source).formation.pairs
        and automaton.state(s.source).formation.pairs & automaton.state(s.target).formation.pairs
    )
    placed = segment.frame.pose(template.model.cell)
    loaded = {"left": (0.0, -5.0), "right": (0.0, -5.0)}

    controller = FeatureFrameController(
        [segment],
        model=template.model,
        controller=template.controller,
        max_velocity=template.max_velocity,
    )
    pressed = []
    press = controller.press
    controller.press = lambda *args: pressed.append(args[0].time_s) or press(*args)  # type: ignore[method-assign]
    world = placed.compose(Pose2(*segment.pose[segment.event_index]))
    compression = float(segment.channels[segment.event_index][0])
    context = RunContext.starting(automaton, segment.source, spec.goal)
    context.plan = EventPath((segment.source, segment.target))

    def step(time_s: float, aside_m: float) -> None:
        context.time_s = time_s
        pose = Pose2(world.x_m + aside_m, world.y_m, world.theta_rad)
        observation = PlanarSample(time_s, pose, compression, loaded)
        context.state_entry_observation = context.state_entry_observation or observation
        controller.command(context, observation)

    step(0.0, 0.0)  # entered at the event sample: past its time, 4-S held
    assert pressed == [0.0] and controller.press_can_close(context, context.state_entry_observation)
    step(0.1, 0.005)  # 5 mm aside: 4-S lost, no press on d-p4 brings it back
    assert pressed == [0.0]
    step(0.2, 0.0)  # back on it
    assert pressed == [0.0, 0.2]

    kept = automaton.state(segment.source).formation.pairs
    event_pose = placed.compose(Pose2(*segment.pose[segment.event_index]))
    compression = float(segment.channels[segment.event_index][0])
    at_event = template.model.cell.contact_formation(
        PlanarSample(0.0, event_pose, compression, loaded)
    )
    assert kept & at_event.pairs  # the kept contact holds at the demonstrated event pose
