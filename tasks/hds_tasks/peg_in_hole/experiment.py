"""``peg-generalization``: paper 2's experiment — DMP trajectories to 32 new holes.

Five scripted demonstrations go to the original hole; one DMP is learned from them (the variant
chooses joint or Cartesian space, the alignment and the goal-scaling rule); from a start directly
above the original hole, trajectories are generated to the 32 holes on 4 circles (30/60/90/120 mm,
8 angles 45° apart), goals from inverse kinematics, and each is executed in simulation. A trial
fails on a protective stop (filtered contact force over the limit) or when the peg is not inserted
to the documented depth by the end of the trajectory plus a settling time. The original hole is
run too, as a control. Everything that changes the result is in ``settings``.
"""

from __future__ import annotations

import functools
import json
import math
import time
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field
from scipy.spatial.transform import Rotation

from hds.context import TraceRecord
from hds.control.force import Solver
from hds.experiments import Runner, Sweep, TrialOutput, TrialRecording, canonical_json
from hds.learning.cartesian_dmp import fit_cartesian
from hds.learning.dmp import Demonstration, fit
from hds.plugins import CommaSeparated
from hds.sim.arm import UnreachablePose
from hds_tasks.peg_in_hole.force import insert
from hds_tasks.peg_in_hole.model import JOINT_NAMES, PEG_DIAMETER_M
from hds_tasks.peg_in_hole.recording import JointStateLog
from hds_tasks.peg_in_hole.scene import (
    FORCE_FILTER_S,
    INSERTION_DEPTH_M,
    ORIGINAL_HOLE_XY_M,
    PHYSICS_DT_S,
    PLATE_TOP_Z_M,
    PROTECTIVE_STOP_N,
    SERVO_RATE_HZ,
    TOOL_DOWN_XYZW,
    PegScene,
    Sample,
)
from hds_tasks.peg_in_hole.teacher import STRATEGIES, teach

Array = NDArray[np.float64]

RADII_MM = (30, 60, 90, 120)
ANGLES_DEG = tuple(range(0, 360, 45))
START_HEIGHT_M = 0.10
"""The start is this far above the plate, directly over the original hole."""
PROTECTIVE_STOP = "protective-stop"
NOT_INSERTED = "not-inserted"
UNREACHABLE = "unreachable"
"""The arm cannot reach the believed hole: the trial fails before it moves."""

Variant = Literal["joint", "joint-dtw", "joint-hoffmann", "joint-amplitude", "cartesian"]


class PegGeneralizationSettings(BaseModel):
    """Knobs of the experiment (``hds experiment peg-generalization --NAME VALUE``)."""

    model_config = ConfigDict(extra="forbid")

    seed: int = Field(0, description="Seed of the teacher's variation and of hole noise.")
    trials: int = Field(1, ge=1, description="Repetitions per hole (differ only with noise).")
    variant: Variant = Field(
        "joint",
        description="DMP: joint (paper), joint-dtw, joint-hoffmann, joint-amplitude or cartesian.",
    )
    dec: Literal["dmp", "force"] = Field(
        "dmp",
        description="Controller: the DMP trajectory as is, or the DMP approach then the force "
        "DEC of peg.yaml (guarded move, spiral search, compliant insertion).",
    )
    approach_clearance_m: float = Field(
        0.01,
        gt=0,
        description="With dec=force: hand over when the tip is this far above the plate.",
    )
    force_time_s: float = Field(30.0, gt=0, description="With dec=force: time allowed to insert.")
    solver: Solver = Field("daqp", description="With dec=force: the QP solver.")
    hole_noise_mm: float = Field(0.0, ge=0, description="Error of the believed hole position.")
    clearance_mm: float = Field(
        0.9,
        gt=0,
        le=5,
        description="Radial clearance of the holes around the 10.2 mm peg (0.9: a 12 mm hole).",
    )
    hole_tilt_deg: float = Field(
        0.0,
        ge=0,
        le=10,
        description="Hole axis error: each hole's plate tilted this much, towards a direction "
        "drawn per hole.",
    )
    n_kernels: int = Field(50, ge=2, description="Gaussian kernels per DoF.")
    settle_s: float = Field(2.0, ge=0, description="Time after the trajectory to insert.")
    demos: str | None = Field(
        None,
        description="Folder of recorded .npz joint-state logs to "
        "learn from instead of the scripted teacher.",
    )
    radii_mm: Annotated[tuple[float, ...], CommaSeparated] = Field(
        RADII_MM, description="Circle radii, comma-separated."
    )
    angles_deg: Annotated[tuple[float, ...], CommaSeparated] = Field(
        ANGLES_DEG, description="Angles on each circle, comma-separated."
    )


@dataclass(frozen=True)
class Trial:
    """One hole to try: where it is, where the robot believes it is, the joint trajectory."""

    radius_mm: float
    angle_deg: float
    trial: int
    hole_xy_m: tuple[float, float]
    joints: Array
    believed_xy_m: tuple[float, float] | None = None
    """Where the robot believes the hole is (default: where it is)."""
    quaternion: tuple[float, float, float, float] = TOOL_DOWN_XYZW
    """The tool orientation the force DEC holds."""
    unreachable: str | None = None
    """Why no trajectory goes to the believed hole (the arm cannot reach it), else None."""
    tilt_towards_deg: float = 0.0
    """The azimuth the hole's axis leans towards (with ``hole_tilt_deg``)."""


def hole_diameter_m(settings: PegGeneralizationSettings) -> float:
    """The diameter of the holes: the peg's plus twice the radial clearance."""
    return PEG_DIAMETER_M + 2 * settings.clearance_mm / 1000


def hole_positions(settings: PegGeneralizationSettings) -> list[tuple[float, float]]:
    """(radius mm, angle deg) of the holes, ring by ring (32 by default)."""
    return [(float(r), float(a)) for r in settings.radii_mm for a in settings.angles_deg]


def _offset(radius_mm: float, angle_deg: float) -> Array:
    angle = math.radians(angle_deg)
    return radius_mm / 1000 * np.array([math.cos(angle), math.sin(angle)])


def demonstrations(settings: PegGeneralizationSettings, scene: PegScene) -> list[JointStateLog]:
    """The logs to learn from: recorded files, or the five scripted strategies."""
    if settings.demos:
        files = sorted(Path(settings.demos).glob("*.npz"))
        if not files:
            from hds_tasks.peg_in_hole.recording import DemonstrationFileError

            raise DemonstrationFileError(f"{settings.demos}: no .npz joint-state logs")
        return [JointStateLog.load(f).select(JOINT_NAMES) for f in files]
    return [teach(scene, name, seed=settings.seed + i) for i, name in enumerate(STRATEGIES)]


def plan_trials(
    settings: PegGeneralizationSettings, scene: PegScene, logs: list[JointStateLog]
) -> tuple[list[Trial], dict[str, object]]:
    """Learn the DMP and generate one joint trajectory per hole (and the original, radius 0)."""
    rng = np.random.default_rng(settings.seed)
    original = np.array(ORIGINAL_HOLE_XY_M)
    goals_joint = np.mean([log.position[-1] for log in logs], axis=0)
    tips = [scene.arm.forward(scene.tip, log.position) for log in logs]
    final_z = float(np.mean([p[-1, 2] for p, _ in tips]))
    final_rotation = Rotation.from_quat([q[-1] for _, q in tips]).mean()
    start = scene.ik(
        [*original, PLATE_TOP_Z_M + START_HEIGHT_M], final_rotation.as_quat(), rest=goals_joint
    )
    places = [(0.0, 0.0, 0)] + [
        (r, a, t) for r, a in hole_positions(settings) for t in range(settings.trials)
    ]
    towards = np.random.default_rng([settings.seed, 1]).uniform(0, 360, len(places))
    believed, actual = [], []
    for radius, angle, _ in places:
        hole = original + _offset(radius, angle)
        noise_angle = rng.uniform(0, 2 * math.pi)
        noise = (
            settings.hole_noise_mm / 1000 * np.array([math.cos(noise_angle), math.sin(noise_angle)])
        )
        actual.append(hole)
        believed.append(hole + noise)
    info: dict[str, object] = {"final_tip_z_m": final_z, "demonstrations": len(logs)}
    unreachable: dict[int, str] = {}
    if settings.variant == "cartesian":
        cartesian = fit_cartesian(
            [log.time_s for log in logs],
            [p for p, _ in tips],
            [q for _, q in tips],
            n_kernels=settings.n_kernels,
            degenerate="unscaled",
        )
        start_pose = scene.arm.forward(scene.tip, start[None])
        goal_positions = np.array([[*b, final_z] for b in believed])
        goal_quats = np.tile(final_rotation.as_quat(), (len(believed), 1))
        poses = cartesian.rollout(
            (start_pose[0][0], start_pose[1][0]),
            (goal_positions, goal_quats),
            dt_s=1.0 / SERVO_RATE_HZ,
        )
        paths = [
            scene.arm.track(scene.tip, poses.position[i], poses.quaternion[i], start=start)
            for i in range(len(believed))
        ]
        info["tau_s"] = cartesian.position.tau_s
        info["unscaled_axes"] = [("x", "y", "z")[i] for i in cartesian.position.unscaled]
    else:
        scaling = {"joint-hoffmann": "hoffmann", "joint-amplitude": "amplitude"}.get(
            settings.variant, "per-dof"
        )
        alignment: Literal["stretch", "dtw"] = (
            "dtw" if settings.variant == "joint-dtw" else "stretch"
        )
        model = fit(
            [Demonstration(log.time_s, log.position) for log in logs],
            n_kernels=settings.n_kernels,
            alignment=alignment,
            scaling=scaling,
            degenerate="unscaled",
            names=JOINT_NAMES,
        )
        reachable = []
        for index, b in enumerate(believed):
            try:
                reachable.append(
                    scene.ik([*b, final_z], final_rotation.as_quat(), rest=goals_joint)
                )
            except UnreachablePose as problem:  # its trial fails, named; the others run
                unreachable[index] = str(problem)
                reachable.append(start)
        goals = np.array(reachable)
        rollout = model.rollout(start, goals, dt_s=1.0 / SERVO_RATE_HZ)
        paths = list(rollout.position)
        info["tau_s"] = model.tau_s
        info["unscaled_joints"] = [JOINT_NAMES[i] for i in model.unscaled]
    qx, qy, qz, qw = (float(v) for v in final_rotation.as_quat())
    quaternion = (qx, qy, qz, qw)
    trials = [
        Trial(
            r,
            a,
            t,
            (float(h[0]), float(h[1])),
            np.asarray(path),
            (float(b[0]), float(b[1])),
            quaternion,
            unreachable.get(index),
            float(towards[index]),
        )
        for index, ((r, a, t), h, b, path) in enumerate(
            zip(places, actual, believed, paths, strict=True)
        )
    ]
    return trials, info


_scenes: dict[float, PegScene] = {}


def _worker_scene(hole_diameter: float) -> PegScene:
    """This process's cell with holes of ``hole_diameter`` (m), built once."""
    if hole_diameter not in _scenes:
        _scenes[hole_diameter] = PegScene(hole_diameter_m=hole_diameter)
    return _scenes[hole_diameter]


def execute(
    trial: Trial, settings: PegGeneralizationSettings, scene: PegScene | None = None
) -> dict[str, object]:
    """Run one trajectory on the simulated cell (with ``dec=force``, its approach and then the
    force DEC); return its outcome row."""
    return _executed(trial, settings, scene or _worker_scene(hole_diameter_m(settings)))[0]


def _executed(
    trial: Trial, settings: PegGeneralizationSettings, scene: PegScene
) -> tuple[dict[str, object], list[TraceRecord]]:
    """The outcome row and (with ``dec=force``) the force phase's HDS trace."""
    trace: list[TraceRecord] = []
    attempts: list[dict[str, Any]] = []
    phase: dict[str, object] = {"phase": "dmp"}
    if trial.unreachable is not None:
        offset = [
            round(1000 * (b - h), 2)
            for b, h in zip(trial.believed_xy_m or trial.hole_xy_m, trial.hole_xy_m, strict=True)
        ]
        return {
            "radius_mm": trial.radius_mm,
            "angle_deg": trial.angle_deg,
            "trial": trial.trial,
            "success": False,
            "failure": UNREACHABLE,
            "peak_force_n": 0.0,
            "time_s": 0.0,
            "failure_location": {
                "reason": UNREACHABLE,
                "phase": "plan",
                "detail": trial.unreachable,
                "believed_offset_mm": offset,
            },
            "attempts": attempts,
        }, trace
    scene.place_hole(np.array(trial.hole_xy_m), settings.hole_tilt_deg, trial.tilt_towards_deg)
    scene.start_at(trial.joints[0])
    started = scene.sim.time_s
    handover = PLATE_TOP_Z_M + settings.approach_clearance_m
    previous = trial.joints[0]
    settle = [trial.joints[-1]] * int(settings.settle_s * SERVO_RATE_HZ)
    inserted_at: float | None = None
    for target in [*trial.joints[1:], *settle]:
        scene.servo(target, (target - previous) * SERVO_RATE_HZ)
        previous = target
        if scene.stopped:
            break
        if settings.dec == "force" and scene.tip_pose()[0][2] <= handover:
            break
        if inserted_at is None and scene.inserted():
            inserted_at = scene.sim.time_s - started
    row: dict[str, object] = {}
    if settings.dec == "force" and not scene.stopped:
        result, dec = insert(
            scene,
            np.array(trial.believed_xy_m or trial.hole_xy_m),
            np.array(trial.quaternion),
            max_time_s=settings.force_time_s,
            solver=settings.solver,
        )
        inserted_at = scene.sim.time_s - started if result.success else None
        trace = result.context.trace
        attempts = [asdict(a) for a in result.context.attempts]
        desired = result.context.desired_event
        phase = {
            "phase": "force",
            "state": str(result.context.state),
            "desired": None if desired is None else f"{desired[0]}->{desired[1]}",
        }
        row = {
            "force_phase": {
                "reason": result.reason,
                "states": [str(s) for s in result.path],
                "time_s": round(result.time_s, 3),
                "fallbacks": len(dec.controller.fallbacks),
            }
        }
        failure = None if result.success else result.reason
    else:
        success = inserted_at is not None and not scene.stopped and scene.inserted()
        failure = None if success else (PROTECTIVE_STOP if scene.stopped else NOT_INSERTED)
    success = failure is None
    tip = scene.tip_pose()[0]
    location = None
    if failure is not None:
        location = {
            "reason": failure,
            **phase,
            "time_s": round(scene.sim.time_s - started, 3),
            "tip_m": [round(float(v), 5) for v in tip],
            "hole_offset_mm": [round(1000 * float(v), 2) for v in tip[:2] - trial.hole_xy_m],
        }
    return {
        "radius_mm": trial.radius_mm,
        "angle_deg": trial.angle_deg,
        "trial": trial.trial,
        "success": bool(success),
        "failure": failure,
        "peak_force_n": round(scene.peak_force_n, 2),
        "time_s": round(
            inserted_at if inserted_at is not None and success else scene.sim.time_s - started, 3
        ),
        "failure_location": location,
        "attempts": attempts,
        **row,
    }, trace


@functools.cache
def _prepare(job_text: str) -> tuple[list[Trial], dict[str, object]]:
    """The DMP learned and every hole's trajectory, once per worker process (deterministic in
    the settings)."""
    settings = PegGeneralizationSettings.model_validate(json.loads(job_text))
    scene = PegScene(seed=settings.seed)
    try:
        return plan_trials(settings, scene, demonstrations(settings, scene))
    finally:
        scene.close()


def trial(job: Mapping[str, Any], spec: Mapping[str, Any], record: bool) -> TrialOutput:
    """Hole ``spec["index"]`` of the job (the runner's trial function); each worker keeps one
    scene (a trial's outcome does not depend on the trials before it: ``start_at`` resets the
    arm, the sensor and the force filter)."""
    trials, _ = _prepare(canonical_json(job))
    settings = PegGeneralizationSettings.model_validate(job)
    scene = _worker_scene(hole_diameter_m(settings))
    scene.recorded = [] if record else None
    try:
        row, trace = _executed(trials[int(spec["index"])], settings, scene)
        samples = scene.recorded or []
    finally:
        scene.recorded = None
    recording = None
    if record:
        name = f"hole-r{spec['radius_mm']:g}-a{spec['angle_deg']:g}-trial-{spec['trial']}"
        recording = _recording(
            name, samples, trace, {"job": dict(job), "trial": dict(spec), "outcome": row}
        )
    return TrialOutput(row, recording)


def _recording(
    name: str, samples: list[Sample], trace: list[TraceRecord], metadata: dict[str, Any]
) -> TrialRecording:
    """The servo samples of the whole trial and the force phase's HDS trace."""
    commands = [np.zeros(3) if r.command is None else np.asarray(r.command) for r in trace]
    arrays = {
        "time_s": np.array([s.time_s for s in samples]),
        "joint_position": np.array([s.joint_position for s in samples]).reshape(-1, 6),
        "joint_velocity": np.array([s.joint_velocity for s in samples]).reshape(-1, 6),
        "force_n": np.array([s.force_n for s in samples]).reshape(-1, 3),
        "tip_position_m": np.array([s.tip_position_m for s in samples]).reshape(-1, 3),
        "trace_time_s": np.array([r.time_s for r in trace]),
        "trace_state": np.array([str(r.state) for r in trace]),
        "trace_desired": np.array(
            ["" if r.desired is None else f"{r.desired[0]}->{r.desired[1]}" for r in trace]
        ),
        "trace_command": np.array(commands).reshape(-1, 3),
    }
    channels = {
        "time_s": "servo period time (s, simulator clock)",
        "joint_position": "UR5 joint angles (rad)",
        "joint_velocity": "UR5 joint velocities (rad/s)",
        "force_n": "wrist force (N, tared at the start)",
        "tip_position_m": "peg tip position (m, world)",
        "trace_time_s": "force DEC control step time (s from hand-over)",
        "trace_state": "the discrete state γ(k) of the force phase",
        "trace_desired": "the desired event τ_d(k+1) 'i->j' ('' none)",
        "trace_command": "the tip velocity commanded (m/s)",
    }
    return TrialRecording(name, arrays, {**metadata, "channels": channels})


def sweep(settings: PegGeneralizationSettings) -> Sweep:
    """The original hole and every hole × repetition as a sweep."""
    places = [(0.0, 0.0, 0)] + [
        (r, a, t) for r, a in hole_positions(settings) for t in range(settings.trials)
    ]
    return Sweep(
        "peg-generalization",
        settings.model_dump(mode="json"),
        [
            {"index": i, "radius_mm": r, "angle_deg": a, "trial": t}
            for i, (r, a, t) in enumerate(places)
        ],
        trial,
    )


def run(settings: PegGeneralizationSettings, runner: Runner) -> dict[str, object]:
    """The experiment's JSON object (DESIGN §5, experiment outputs)."""
    started = time.perf_counter()
    trials = sweep(settings)
    planned, info = _prepare(canonical_json(trials.job))
    rows = runner.run(trials)
    original, holes = rows[0], rows[1:]
    rate = {
        f"{r:g}": float(np.mean([h["success"] for h in holes if h["radius_mm"] == r]))
        for r in settings.radii_mm
    }
    return {
        "experiment": "peg-generalization",
        "seed": settings.seed,
        "settings": {
            **settings.model_dump(),
            **info,
            "hole_diameter_mm": round(hole_diameter_m(settings) * 1000, 4),
            "peg_diameter_mm": PEG_DIAMETER_M * 1000,
            "insertion_depth_mm": INSERTION_DEPTH_M * 1000,
            "protective_stop_n": PROTECTIVE_STOP_N,
            "force_filter_s": FORCE_FILTER_S,
            "physics_dt_s": PHYSICS_DT_S,
            "servo_rate_hz": SERVO_RATE_HZ,
            "start_height_m": START_HEIGHT_M,
            "original_hole_xy_m": list(ORIGINAL_HOLE_XY_M),
        },
        "variant": settings.variant,
        "dec": settings.dec,
        "hole_noise_mm": settings.hole_noise_mm,
        "original": original,
        "holes": holes,
        "success_rate": rate,
        "trajectories_tip_xy_m": _tip_paths(planned),
        "executor": runner.executor.description,
        "resumed_trials": runner.resumed,
        "wall_time_s": round(time.perf_counter() - started, 2),
    }


def _tip_paths(trials: list[Trial]) -> list[list[list[float]]]:
    """Generated trajectories as tip x, y (every 10th sample), for the Figure 5 analog."""
    scene = PegScene()
    try:
        paths = []
        for trial in trials:
            positions, _ = scene.arm.forward(scene.tip, trial.joints[::10])
            paths.append(np.round(positions[:, :2], 5).tolist())
        return paths
    finally:
        scene.close()
