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
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator
from scipy.spatial.transform import Rotation

from hds.context import TraceRecord
from hds.control import ForceDEC
from hds.control.force import Solver
from hds.experiments import Runner, Sweep, TrialOutput, TrialRecording, canonical_json
from hds.learning.cartesian_dmp import fit_cartesian
from hds.learning.dmp import Demonstration, Dmp
from hds.learning.dmp_library import DmpLibrary
from hds.plugins import CommaSeparated
from hds.sim.arm import UnreachablePose
from hds_tasks.peg_in_hole.force import dec_choice, insert
from hds_tasks.peg_in_hole.model import JOINT_NAMES, PEG_DIAMETER_M
from hds_tasks.peg_in_hole.recording import JointStateLog
from hds_tasks.peg_in_hole.scene import (
    CONTACT_STIFFNESS_N_M,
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
LIBRARY_BANDWIDTH_MM = 10.0
"""The DMP library's kernel width over hole positions. The holes are 30–92 mm apart, so an
execution's weight at the next hole is about 1 % (e^−4.5 at 30 mm): blending movements to
different holes moves the model's g − y0 away from the hole's, and the paper's per-DoF scaling
then rescales a joint that barely moves by up to a factor two (measured: with 20 mm a hole with
its own execution failed, its neighbour 30 mm away weighing 25 %)."""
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
    dec: str = Field(
        "dmp",
        description="Controller: dmp (the DMP trajectory as is), force (the DMP approach, then "
        "the force DEC of peg.yaml: guarded move, spiral search, compliant insertion), or a "
        "class of one's own for the force phase, module:Class or path/to/file.py:Class.",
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
    contact_stiffness_n_mm: float = Field(
        CONTACT_STIFFNESS_N_M / 1000,
        gt=0,
        le=10_000,
        description="Stiffness of the peg's contacts with the plate, per contact point (N/mm; "
        "10 soft like rubber, 250 stiff like metal), the damping scaled to keep its ratio; the "
        "force DEC's settings do not change with it.",
    )
    n_kernels: int = Field(50, ge=2, description="Gaussian kernels per DoF.")
    settle_s: float = Field(2.0, ge=0, description="Time after the trajectory to insert.")
    demos: str | None = Field(
        None,
        description="Folder of recorded joint-state logs (.npz) or ROS 1/2 bags (.bag, .mcap, "
        ".db3, ROS 2 bag folders) to learn from instead of the scripted teacher.",
    )
    joint_states_topic: str = Field(
        "/joint_states",
        pattern=r"^/\S*$",
        description="The sensor_msgs/JointState topic of the arm in the bags of demos.",
    )
    executions: Annotated[tuple[str, ...], CommaSeparated] = Field(
        (),
        description="Folders of executed insertions (joint-state logs naming their hole; "
        "'hds refine peg_in_hole' writes them), comma-separated: learned with the "
        "demonstrations, each at its own hole (a locally weighted DMP library).",
    )
    library_bandwidth_mm: float = Field(
        LIBRARY_BANDWIDTH_MM,
        gt=0,
        le=1000,
        description="With executions: how far (mm) a demonstration's weight reaches from its hole.",
    )
    radii_mm: Annotated[tuple[float, ...], CommaSeparated] = Field(
        RADII_MM, description="Circle radii, comma-separated."
    )
    angles_deg: Annotated[tuple[float, ...], CommaSeparated] = Field(
        ANGLES_DEG, description="Angles on each circle, comma-separated."
    )

    @field_validator("dec")
    @classmethod
    def _known_dec(cls, value: str) -> str:
        return dec_choice(value)

    @field_validator("demos", "executions")
    @classmethod
    def _absolute(cls, value: str | tuple[str, ...] | None) -> str | tuple[str, ...] | None:
        """Folders as absolute paths: worker processes may run in another folder (joblib's
        loky keeps its workers between runs)."""
        if isinstance(value, tuple):
            return tuple(str(Path(folder).resolve()) for folder in value)
        return None if value is None else str(Path(value).resolve())

    @model_validator(mode="after")
    def _executions_need_joint_space(self) -> PegGeneralizationSettings:
        if self.executions and self.variant == "cartesian":
            raise ValueError(
                "executions are learned in joint space: use a joint variant with --executions"
            )
        return self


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
    radius_m = radius_mm / 1000
    return np.array([radius_m * math.cos(angle), radius_m * math.sin(angle)])


def demonstrations(settings: PegGeneralizationSettings) -> list[JointStateLog]:
    """The logs to learn from: recorded files, or the five scripted strategies."""
    if settings.demos:
        return _logs_in(Path(settings.demos), settings.joint_states_topic)
    return list(_taught(settings.seed))


@functools.cache
def _taught(seed: int) -> tuple[JointStateLog, ...]:
    """The scripted teacher's five demonstrations, recorded once per process and seed."""
    scene = PegScene(seed=seed)
    try:
        return tuple(teach(scene, name, seed=seed + i) for i, name in enumerate(STRATEGIES))
    finally:
        scene.close()


def executions(settings: PegGeneralizationSettings) -> list[JointStateLog]:
    """The executed insertions of ``settings.executions``; each must name its hole."""
    logs = [
        log
        for folder in settings.executions
        for log in _logs_in(Path(folder), settings.joint_states_topic)
    ]
    for log in logs:
        if _hole_of(log) is None:
            from hds_tasks.peg_in_hole.recording import DemonstrationFileError

            raise DemonstrationFileError(
                f"{log.metadata.get('source', 'log')}: an execution needs 'hole_xy_m' (the hole "
                "it inserted into, two numbers in m) in its metadata"
            )
    return logs


def _logs_in(folder: Path, topic: str) -> list[JointStateLog]:
    """The joint-state logs (``.npz``) and ROS bags (``topic`` read) in ``folder``, by name."""
    from hds.bags import is_bag
    from hds_tasks.peg_in_hole.recording import read_bag

    files = sorted(p for p in folder.iterdir() if p.suffix == ".npz" or is_bag(p))
    if not files:
        from hds_tasks.peg_in_hole.recording import DemonstrationFileError

        raise DemonstrationFileError(f"{folder}: no joint-state logs (.npz) or ROS bags")
    return [
        (read_bag(f, topic) if is_bag(f) else JointStateLog.load(f)).select(JOINT_NAMES)
        for f in files
    ]


def _hole_of(log: JointStateLog) -> tuple[float, float] | None:
    """The hole a log inserted into (its metadata's ``hole_xy_m``), None when it names none."""
    hole = log.metadata.get("hole_xy_m")
    if not isinstance(hole, list | tuple) or len(hole) != 2:
        return None
    try:
        x, y = (float(v) for v in hole)
    except (TypeError, ValueError):
        return None
    return (x, y) if math.isfinite(x) and math.isfinite(y) else None


def plan_trials(
    settings: PegGeneralizationSettings,
    scene: PegScene,
    logs: list[JointStateLog],
    executed: list[JointStateLog] | None = None,
) -> tuple[list[Trial], dict[str, object]]:
    """Learn the DMP and generate one joint trajectory per hole (and the original, radius 0).

    The start and the tool's orientation come from the demonstrations ``logs``; in joint space
    the DMP of each hole is the library's locally weighted fit around it, from the
    demonstrations (each at the hole its metadata names, the original by default) and the
    ``executed`` insertions (each at its hole). Without executions every hole gets paper 2's
    one DMP averaged over all demonstrations."""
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
        paths, unreachable, central = _joint_paths(
            settings, scene, [*logs, *(executed or [])], start, believed, final_rotation
        )
        info["tau_s"] = central.tau_s
        info["unscaled_joints"] = [JOINT_NAMES[i] for i in central.unscaled]
        info["executions"] = len(executed or [])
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


def _joint_paths(
    settings: PegGeneralizationSettings,
    scene: PegScene,
    logs: list[JointStateLog],
    start: Array,
    believed: list[Array],
    rotation: Rotation,
) -> tuple[list[Array], dict[int, str], Dmp]:
    """Joint trajectories from ``start`` to every believed hole, each from the library's DMP
    around that hole, ending at the weighted depth of the demonstrations' final tips; the holes
    the arm cannot reach (index → why); the DMP at the original hole."""
    scaling = {"joint-hoffmann": "hoffmann", "joint-amplitude": "amplitude"}.get(
        settings.variant, "per-dof"
    )
    library = DmpLibrary(
        [Demonstration(log.time_s, log.position) for log in logs],
        np.array([_hole_of(log) or ORIGINAL_HOLE_XY_M for log in logs]),
        settings.library_bandwidth_mm / 1000,
        {
            "n_kernels": settings.n_kernels,
            "alignment": "dtw" if settings.variant == "joint-dtw" else "stretch",
            "scaling": scaling,
            "degenerate": "unscaled",
            "names": JOINT_NAMES,
        },
    )
    final_z = np.array([scene.arm.forward(scene.tip, log.position[-1:])[0][0, 2] for log in logs])
    unreachable: dict[int, str] = {}
    groups: dict[int, tuple[Dmp, list[int], list[Array]]] = {}
    for index, b in enumerate(believed):
        model = library.model(b)
        depth = float(library.weights(b) @ final_z)
        try:
            goal = scene.ik([*b, depth], rotation.as_quat(), rest=model.goal)
        except UnreachablePose as problem:  # its trial fails, named; the others run
            unreachable[index] = str(problem)
            goal = start
        _, members, goals = groups.setdefault(id(model), (model, [], []))
        members.append(index)
        goals.append(goal)
    paths: list[Array] = [start] * len(believed)
    for model, members, goals in groups.values():
        rollout = model.rollout(start, np.array(goals), dt_s=1.0 / SERVO_RATE_HZ)
        for index, path in zip(members, rollout.position, strict=True):
            paths[index] = path
    return paths, unreachable, library.model(np.array(ORIGINAL_HOLE_XY_M))


_scenes: dict[tuple[float, float], PegScene] = {}


def _worker_scene(settings: PegGeneralizationSettings) -> PegScene:
    """This process's cell with the holes and contacts of ``settings``, built once."""
    key = (hole_diameter_m(settings), settings.contact_stiffness_n_mm * 1000)
    if key not in _scenes:
        _scenes[key] = PegScene(hole_diameter_m=key[0], contact_stiffness_n_m=key[1])
    return _scenes[key]


def execute(
    trial: Trial, settings: PegGeneralizationSettings, scene: PegScene | None = None
) -> dict[str, object]:
    """Run one trajectory on the simulated cell (with ``dec=force``, its approach and then the
    force DEC); return its outcome row."""
    return _executed(trial, settings, scene or _worker_scene(settings))[0]


def approach(
    trial: Trial, settings: PegGeneralizationSettings, scene: PegScene
) -> tuple[float, float | None]:
    """The trial's hole placed and its DMP trajectory servoed from the start (with a force
    phase to follow, until the tip is ``approach_clearance_m`` above the plate); when it
    started (simulated s), and when the peg was inserted (None: not by the trajectory)."""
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
        if settings.dec != "dmp" and scene.tip_pose()[0][2] <= handover:
            break
        if inserted_at is None and scene.inserted():
            inserted_at = scene.sim.time_s - started
    return started, inserted_at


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
    started, inserted_at = approach(trial, settings, scene)
    row: dict[str, object] = {}
    if settings.dec != "dmp" and not scene.stopped:
        result, dec = insert(
            scene,
            np.array(trial.believed_xy_m or trial.hole_xy_m),
            np.array(trial.quaternion),
            max_time_s=settings.force_time_s,
            solver=settings.solver,
            dec=settings.dec,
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
                "fallbacks": len(dec.controller.fallbacks) if isinstance(dec, ForceDEC) else 0,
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
def prepare(job_text: str) -> tuple[list[Trial], dict[str, object]]:
    """The DMP learned and every hole's trajectory, once per worker process (deterministic in
    the settings)."""
    settings = PegGeneralizationSettings.model_validate(json.loads(job_text))
    scene = PegScene(seed=settings.seed)
    try:
        return plan_trials(settings, scene, demonstrations(settings), executions(settings))
    finally:
        scene.close()


def trial(job: Mapping[str, Any], spec: Mapping[str, Any], record: bool) -> TrialOutput:
    """Hole ``spec["index"]`` of the job (the runner's trial function); each worker keeps one
    scene (a trial's outcome does not depend on the trials before it: ``start_at`` resets the
    arm, the sensor and the force filter)."""
    trials, _ = prepare(canonical_json(job))
    settings = PegGeneralizationSettings.model_validate(job)
    scene = _worker_scene(settings)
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
        "joint_effort": np.array([s.joint_effort for s in samples]).reshape(-1, 6),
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
        "joint_effort": "UR5 joint torques (N·m)",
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


def run(settings: PegGeneralizationSettings, runner: Runner) -> dict[str, Any]:
    """The experiment's JSON object (DESIGN §5, experiment outputs)."""
    started = time.perf_counter()
    trials = sweep(settings)
    planned, info = prepare(canonical_json(trials.job))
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
