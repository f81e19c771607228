"""The UR5 peg-in-hole plugin: model, scene physics, teacher, logs, bags, DMP trial, CLI."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import numpy as np
import pytest
from hds_tasks.peg_in_hole import plugin
from hds_tasks.peg_in_hole.experiment import PegGeneralizationSettings, Trial, execute
from hds_tasks.peg_in_hole.model import JOINT_NAMES, robot_urdf
from hds_tasks.peg_in_hole.recording import DemonstrationFileError, JointStateLog, read_bag
from hds_tasks.peg_in_hole.scene import (
    HOLE_DIAMETER_M,
    ORIGINAL_HOLE_XY_M,
    PLATE_TOP_Z_M,
    SERVO_RATE_HZ,
    PegScene,
)
from hds_tasks.peg_in_hole.teacher import teach
from typer.testing import CliRunner

from hds.cli import app
from hds.learning.dmp import Demonstration, fit


def test_model_is_the_ur5_description_with_resolved_meshes() -> None:
    text = robot_urdf().read_text()
    assert "package://" not in text
    assert 'name="ft_sensor_joint"' in text and 'radius="0.0051"' in text
    meshes = [
        line.split('filename="')[1].split('"')[0]
        for line in text.splitlines()
        if "<mesh filename=" in line
    ]
    assert meshes and all(Path(mesh).exists() for mesh in meshes)


def _descend(scene: PegScene, offset_m: float) -> None:
    x, y = ORIGINAL_HOLE_XY_M
    heights = np.arange(0.05, 0.004, -0.005 / SERVO_RATE_HZ)
    positions = np.stack(
        [np.full_like(heights, x + offset_m), np.full_like(heights, y), heights], axis=1
    )
    quats = np.tile([1.0, 0.0, 0.0, 0.0], (len(heights), 1))
    joints = scene.arm.track(scene.tip, positions, quats, start=scene.ik(positions[0]))
    scene.place_hole(np.array(ORIGINAL_HOLE_XY_M))
    scene.start_at(joints[0])
    for previous, target in itertools.pairwise(joints):
        scene.servo(target, (target - previous) * SERVO_RATE_HZ)


def test_centred_descent_inserts_and_a_2mm_offset_triggers_the_protective_stop(scene) -> None:
    _descend(scene, 0.0)
    assert scene.inserted() and not scene.stopped and scene.peak_force_n < 5.0
    _descend(scene, 0.002)
    assert scene.stopped and not scene.inserted() and scene.peak_force_n > 150.0
    assert scene.tip_pose()[0][2] > PLATE_TOP_Z_M - 0.002  # caught on the rim


def test_teacher_records_joint_states_that_insert(demo: JointStateLog) -> None:
    assert demo.names == JOINT_NAMES
    assert demo.position.shape == (len(demo.time_s), 6)
    assert 8.0 < demo.duration_s < 14.0
    assert np.allclose(np.diff(demo.time_s), 1 / SERVO_RATE_HZ)
    assert demo.metadata["strategy"] == "overshoot" and demo.metadata["peak_force_n"] < 20


def test_unknown_strategy_is_suggested(scene) -> None:
    with pytest.raises(ValueError, match="did you mean 'hesitant'"):
        teach(scene, "hesitent")


def test_a_dmp_learned_from_a_demonstration_inserts_at_the_original_hole(scene, demo) -> None:
    model = fit(
        [Demonstration(demo.time_s, demo.position)], degenerate="unscaled", names=JOINT_NAMES
    )
    rollout = model.rollout(demo.position[0], demo.position[-1], dt_s=1 / SERVO_RATE_HZ)
    row = execute(
        Trial(0.0, 0.0, 0, ORIGINAL_HOLE_XY_M, rollout.position),
        PegGeneralizationSettings(settle_s=1.0),
        scene,
    )
    assert row["success"] and row["failure"] is None and row["peak_force_n"] < 150


def test_logs_round_trip_and_bad_files_are_clear(demo: JointStateLog, tmp_path: Path) -> None:
    path = demo.save(tmp_path / "demo")
    loaded = JointStateLog.load(path)
    np.testing.assert_array_equal(loaded.position, demo.position)
    assert loaded.metadata["strategy"] == "overshoot"
    assert loaded.select(list(reversed(JOINT_NAMES))).position[0, 0] == demo.position[0, 5]
    with pytest.raises(DemonstrationFileError, match=r"joints \['elbow'\] are not in the log"):
        loaded.select(["elbow"])
    np.savez(tmp_path / "partial.npz", time_s=np.arange(3.0))
    with pytest.raises(DemonstrationFileError, match=r"partial.npz: missing arrays"):
        JointStateLog.load(tmp_path / "partial.npz")
    (tmp_path / "garbage.npz").write_bytes(b"not a zip")
    with pytest.raises(DemonstrationFileError, match=r"garbage\.npz: not a readable"):
        JointStateLog.load(tmp_path / "garbage.npz")
    with pytest.raises(DemonstrationFileError, match=r"nope\.npz: no such file"):
        JointStateLog.load(tmp_path / "nope.npz")
    bad = dict(np.load(path))
    bad["position"] = bad["position"][:, :3]
    np.savez(tmp_path / "shape.npz", **bad)
    with pytest.raises(DemonstrationFileError, match=r"position is \(\d+, 3\), expected"):
        JointStateLog.load(tmp_path / "shape.npz")
    bad = dict(np.load(path))
    bad["time_s"] = bad["time_s"][::-1].copy()
    np.savez(tmp_path / "time.npz", **bad)
    with pytest.raises(DemonstrationFileError, match="increase strictly"):
        JointStateLog.load(tmp_path / "time.npz")
    (tmp_path / "demo.json").write_text("{bad json")
    with pytest.raises(DemonstrationFileError, match=r"demo.json:1:2: invalid JSON"):
        JointStateLog.load(path)


def _write_bags(
    tmp_path: Path, demo: JointStateLog, samples: list[int] | None = None
) -> tuple[Path, Path]:
    """The demonstration as a ROS 2 and a ROS 1 bag (every 10th sample, or ``samples``)."""
    from rosbags.rosbag1 import Writer as Ros1Writer
    from rosbags.rosbag2 import Writer as Ros2Writer
    from rosbags.typesys import Stores, get_typestore

    bags = []
    for store, writer, folder in (
        (Stores.ROS2_HUMBLE, Ros2Writer, tmp_path / "ros2"),
        (Stores.ROS1_NOETIC, Ros1Writer, tmp_path / "demo.bag"),
    ):
        types = get_typestore(store)
        state = types.types["sensor_msgs/msg/JointState"]
        header, stamp = (
            types.types["std_msgs/msg/Header"],
            types.types["builtin_interfaces/msg/Time"],
        )
        options = {"version": 8} if writer is Ros2Writer else {}
        with writer(folder, **options) as bag:
            connection = bag.add_connection("/joint_states", state.__msgtype__, typestore=types)
            for k in range(0, len(demo.time_s), 10) if samples is None else samples:
                ns = 5 * 10**9 + round(demo.time_s[k] * 1e9)
                extra = {"seq": k} if store is Stores.ROS1_NOETIC else {}
                message = state(
                    header=header(
                        **extra, stamp=stamp(sec=ns // 10**9, nanosec=ns % 10**9), frame_id=""
                    ),
                    name=list(demo.names),
                    position=demo.position[k],
                    velocity=demo.velocity[k],
                    effort=demo.effort[k],
                )
                raw = (
                    types.serialize_cdr(message, state.__msgtype__)
                    if writer is Ros2Writer
                    else types.serialize_ros1(message, state.__msgtype__)
                )
                bag.write(connection, ns, raw)
        bags.append(folder)
    return bags[0], bags[1]


def test_ros_bags_import_joint_states(demo: JointStateLog, tmp_path: Path) -> None:
    for bag in _write_bags(tmp_path, demo):
        log = read_bag(bag)
        assert log.names == JOINT_NAMES
        np.testing.assert_allclose(log.position, demo.position[::10])
        np.testing.assert_allclose(log.time_s, demo.time_s[::10] - demo.time_s[0], atol=1e-6)
        with pytest.raises(DemonstrationFileError, match="no topic '/joints'"):
            read_bag(bag, topic="/joints")
    with pytest.raises(DemonstrationFileError, match="no such bag"):
        read_bag(tmp_path / "missing.bag")


def test_a_folder_of_bags_gives_the_demonstrations(demo: JointStateLog, tmp_path: Path) -> None:
    from hds_tasks.peg_in_hole.experiment import demonstrations

    _write_bags(tmp_path / "demos", demo)
    settings = PegGeneralizationSettings(demos=str(tmp_path / "demos"))
    logs = demonstrations(settings)
    assert len(logs) == 2 and all(log.names == JOINT_NAMES for log in logs)
    np.testing.assert_allclose(logs[0].position, logs[1].position)
    elsewhere = PegGeneralizationSettings(demos=str(tmp_path / "demos"), joint_states_topic="/arm")
    with pytest.raises(DemonstrationFileError, match="no topic '/arm'"):
        demonstrations(elsewhere)
    repeated = [0, 10, 20, 20, 30]
    ros2, _ = _write_bags(tmp_path / "repeated", demo, repeated)
    with pytest.raises(DemonstrationFileError, match=r"message 3 is stamped .* must increase"):
        read_bag(ros2)


def test_a_bag_whose_rate_halves_part_way_is_learned_on_its_time(
    demo: JointStateLog, tmp_path: Path
) -> None:
    from hds.learning.dmp import Demonstration, fit

    half = len(demo.time_s) // 2
    samples = {
        "even": list(range(0, len(demo.time_s), 10)),
        "uneven": [*range(0, half, 10), *range(half, len(demo.time_s), 20)],
    }
    start = demo.time_s - demo.time_s[0]
    error = {}
    for name, indices in samples.items():
        ros2, _ = _write_bags(tmp_path / name, demo, indices)
        log = read_bag(ros2)
        model = fit([Demonstration(log.time_s, log.position)], degenerate="unscaled")
        rollout = model.rollout(dt_s=0.008)
        expected = np.stack([np.interp(rollout.time_s, start, q) for q in demo.position.T], 1)
        error[name] = np.abs(rollout.position - expected).max()
    assert error["uneven"] < max(2 * error["even"], 5e-3), error  # 0.14 rad from sample index


def test_settings_validate() -> None:
    settings = PegGeneralizationSettings.model_validate({"radii_mm": "30,60", "angles_deg": "0"})
    assert settings.radii_mm == (30.0, 60.0) and settings.angles_deg == (0.0,)
    assert plugin.experiments[0].settings is PegGeneralizationSettings


def test_cli_demonstrate_then_experiment(demo: JointStateLog, tmp_path: Path) -> None:
    runner = CliRunner()
    demos = tmp_path / "demos"
    demo.save(demos / "overshoot")
    result = runner.invoke(
        app,
        [
            "experiment",
            "peg-generalization",
            "--demos",
            str(demos),
            "--radii-mm",
            "30",
            "--angles-deg",
            "0,180",
            "--workers",
            "1",
            "--settle-s",
            "1",
            "--json",
            "--plot",
            str(tmp_path / "p.png"),
            "--record",
            str(tmp_path / "trials"),
        ],
    )
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    recorded = sorted((tmp_path / "trials").glob("*.npz"))
    assert [p.name for p in recorded] == [
        "hole-r0-a0-trial-0.npz",
        "hole-r30-a0-trial-0.npz",
        "hole-r30-a180-trial-0.npz",
    ]
    from hds.experiments import read_recording

    recording = read_recording(recorded[1], ("time_s", "joint_position", "force_n"))
    assert recording.arrays["joint_position"].shape == (len(recording.arrays["time_s"]), 6)
    assert recording.metadata["outcome"]["radius_mm"] == 30
    assert {
        "experiment",
        "seed",
        "settings",
        "variant",
        "dec",
        "hole_noise_mm",
        "holes",
        "success_rate",
    } <= set(payload)
    assert payload["experiment"] == "peg-generalization" and payload["variant"] == "joint"
    assert [(h["radius_mm"], h["angle_deg"]) for h in payload["holes"]] == [(30, 0), (30, 180)]
    for hole in payload["holes"]:
        assert set(hole) >= {
            "radius_mm",
            "angle_deg",
            "success",
            "failure",
            "failure_location",
            "peak_force_n",
            "time_s",
        }
        location = hole["failure_location"]
        assert (location is None) == hole["success"]
        if location is not None:
            assert location["reason"] == hole["failure"] and len(location["tip_m"]) == 3
    assert set(payload["success_rate"]) == {"30"}
    assert payload["settings"]["protective_stop_n"] == 150.0
    assert (tmp_path / "p.png").read_bytes()[:4] == b"\x89PNG"
    assert json.loads((tmp_path / "p.json").read_text())["holes"] == payload["holes"]
    bad = runner.invoke(app, ["experiment", "peg-generalization", "--variant", "nope"])
    assert bad.exit_code == 2 and "--variant" in bad.output
    bad = runner.invoke(app, ["experiment", "peg-generalisation"])
    assert bad.exit_code == 2 and "did you mean 'peg-generalization'" in bad.output
    bad = runner.invoke(app, ["experiment", "peg-generalization", "--colour", "red"])
    assert bad.exit_code == 2 and "--colour: unknown setting" in bad.output


def test_cli_demonstrate_writes_a_log(tmp_path: Path) -> None:
    result = CliRunner().invoke(
        app, ["demonstrate", "peg_in_hole", "--strategy", "from-left", "-o", str(tmp_path)]
    )
    assert result.exit_code == 0, result.output
    log = JointStateLog.load(tmp_path / "from-left-seed0.npz")
    assert log.metadata["strategy"] == "from-left"
    bad = CliRunner().invoke(app, ["demonstrate", "peg_in_hole", "-s", "fromleft", "-o", "x"])
    assert bad.exit_code == 2 and "did you mean 'from-left'" in bad.output


def test_hole_geometry() -> None:
    from hds_tasks.peg_in_hole.scene import plate_boxes

    boxes = plate_boxes()
    assert len(boxes) == 4 + 24
    assert pytest.approx(0.012) == HOLE_DIAMETER_M
    ring = plate_boxes(0.0106)[4:]  # the 24 segments around the hole
    inner = [math.hypot(*b.position_m[:2]) - b.half_extents_m[0] for b in ring]
    assert inner == pytest.approx([0.0053] * len(inner))  # a 0.2 mm radial clearance


def test_a_tilted_hole_turns_the_plate_about_the_hole_s_top_centre() -> None:
    from scipy.spatial.transform import Rotation

    cell = PegScene(hole_diameter_m=0.0106)
    try:
        hole = np.array(ORIGINAL_HOLE_XY_M) + 0.03
        cell.place_hole(hole, tilt_deg=5.0, towards_deg=90.0)
        origin, quaternion = cell.sim.body_pose(cell.plate)
        rotation = Rotation.from_quat(quaternion)
        top = origin + rotation.apply([0.0, 0.0, PLATE_TOP_Z_M])
        assert top == pytest.approx([*hole, PLATE_TOP_Z_M], abs=1e-9)  # the pivot stays put
        axis = rotation.apply([0.0, 0.0, 1.0])
        assert axis == pytest.approx([0.0, math.sin(math.radians(5)), math.cos(math.radians(5))])
    finally:
        cell.close()


def test_the_fit_and_tilt_settings_reach_the_cell() -> None:
    """One hole at a 0.2 mm radial clearance and a 1° hole-axis error, with the force DEC."""
    result = CliRunner().invoke(
        app,
        [
            *("experiment", "peg-generalization", "--dec", "force", "--workers", "1", "--json"),
            *("--radii-mm", "60", "--angles-deg", "45", "--hole-noise-mm", "2"),
            *("--clearance-mm", "0.2", "--hole-tilt-deg", "1"),
        ],
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    settings = data["settings"]
    assert (settings["clearance_mm"], settings["hole_tilt_deg"]) == (0.2, 1.0)
    assert settings["hole_diameter_mm"] == pytest.approx(10.6)
    [hole] = data["holes"]
    assert hole["success"] and hole["peak_force_n"] <= 60.0, hole


def test_the_clearance_and_the_tilt_reach_the_simulated_cell() -> None:
    """The pure DMP at 60 mm / 225° (seed 0, exact hole) inserts in the 12 mm hole and hits the
    rim of the 10.6 mm one; the worker's cell has that hole, tilted as asked."""
    from hds_tasks.peg_in_hole.experiment import PROTECTIVE_STOP, _worker_scene, sweep, trial

    default = PegGeneralizationSettings(radii_mm=(60.0,), angles_deg=(225.0,))
    tight = default.model_copy(update={"clearance_mm": 0.2, "hole_tilt_deg": 1.0})
    outcomes = []
    for settings in (default, tight):
        holes = sweep(settings)
        outcomes.append(trial(holes.job, holes.trials[1], False).result["failure"])
    assert outcomes == [None, PROTECTIVE_STOP]
    cell = _worker_scene(tight)
    assert cell.hole_diameter_m == pytest.approx(0.0106)
    assert math.degrees(cell.hole_rotation.magnitude()) == pytest.approx(1.0)


@pytest.mark.parametrize(
    ("option", "value", "message"),
    [
        ("--clearance-mm", "0", "--clearance-mm: Input should be greater than 0"),
        ("--hole-tilt-deg", "20", "--hole-tilt-deg: Input should be less than or equal to 10"),
    ],
)
def test_fit_and_tilt_settings_out_of_range_are_refused(
    option: str, value: str, message: str
) -> None:
    result = CliRunner().invoke(app, ["experiment", "peg-generalization", option, value])
    assert result.exit_code == 2 and message in result.output, result.output


def test_hds_run_peg_in_hole_runs_the_planned_path_with_the_force_dec() -> None:
    from hds_tasks.peg_in_hole.force import PATH

    result = CliRunner().invoke(
        app, ["run", "peg_in_hole", "--trials", "1", "--seed", "4", "--json", "--workers", "1"]
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["path"] == list(PATH) and data["dec"] == "force" and data["trials"] == 1
    assert data["successes"] == 1 and data["failures"] == {} and data["failed_trials"] == []
    assert data["executed_paths"] == [list(PATH)]
    [attempts] = data["trial_attempts"]  # what hds refine and --learn record
    assert [(a["source"], a["outcome"]) for a in attempts["attempts"]] == [
        (state, "completed") for state in PATH[:-1]
    ]
    assert data["settings"]["hole_error_mm"] == 2.0


def test_a_hole_far_outside_the_workspace_fails_with_a_named_reason() -> None:
    from hds_tasks.peg_in_hole.experiment import UNREACHABLE, sweep, trial

    settings = PegGeneralizationSettings(radii_mm=(30.0, 1500.0), angles_deg=(0.0,))
    holes = sweep(settings)
    near, far = (trial(holes.job, spec, False).result for spec in holes.trials[1:])
    assert near["success"] and near["failure_location"] is None  # the others still run
    assert (far["radius_mm"], far["success"], far["failure"]) == (1500.0, False, UNREACHABLE)
    location = far["failure_location"]
    assert location["reason"] == UNREACHABLE and location["phase"] == "plan"
    assert "IK did not reach the pose" in location["detail"]


def test_a_small_generalisation_experiment_gives_its_outcomes_and_rates() -> None:
    """Paper 2's experiment on four holes, seed 0 (the committed full run's outcomes there):
    the pure DMP inserts at 30 mm and at 120 mm / 0°, and the arm stops protectively at
    120 mm / 180°; the per-radius rates aggregate exactly those."""
    from hds_tasks.peg_in_hole.experiment import PROTECTIVE_STOP, run

    from hds.experiments import Runner, RunnerOptions

    settings = PegGeneralizationSettings(radii_mm=(30.0, 120.0), angles_deg=(0.0, 180.0))
    result = run(settings, Runner(RunnerOptions(workers=2, progress=False)))
    outcomes = [(h["radius_mm"], h["angle_deg"], h["failure"]) for h in result["holes"]]
    assert outcomes == [
        (30.0, 0.0, None),
        (30.0, 180.0, None),
        (120.0, 0.0, None),
        (120.0, 180.0, PROTECTIVE_STOP),
    ]
    assert [h["success"] for h in result["holes"]] == [True, True, True, False]
    assert result["success_rate"] == {"30": 1.0, "120": 0.5}
    assert result["original"]["success"] is True
    assert result["holes"][3]["peak_force_n"] > result["settings"]["protective_stop_n"]
