"""Scripted demonstrations from waypoint lists in the task file.

The stage starts at rest at the first waypoint and moves along each **straight line** to the
next one at the segment's ``speed_m_s`` (its heading turning in proportion): a reference point
runs along the line at that speed, and the stage servos to it (its velocity feed-forward plus
``GAIN_PER_S`` times the error, the linear velocity at most the segment's speed, the rotation
at most the stage's rate). Where the line runs into a contact, the stage presses: with
``force_n`` it pushes with at most that force **in the direction its motion is held back**
(the x and y drive limits are that force's components along the unmet velocity), so a
waypoint held beyond a surface across the travel presses on it with ``force_n`` while the
segment slides along it, and one ahead of it pushes into it with ``force_n``; without
``force_n``, with the stage's limit on each axis. A segment lasts its ``duration_s`` if given;
otherwise it ends once the reference has reached its waypoint and the pose is reached
(``REACHED_M``, ``REACHED_RAD``) or the motion has stalled against a contact for ``STALL_S``,
and at most its travel time at its speed times 1.5 plus ``SETTLE_S``. The recording is a
:class:`~hds_tasks.planar.logs.PlanarLog`.

A plugin's own programs (the spindle's demonstrator) may give segments without a line
(:attr:`Segment.start` None): the stage then servos straight at the target pose, each axis
within the speed limit, for the segment's time.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hds.planar import Pose2
from hds.spec.models import DemonstrationSpec, TaskSpec, WaypointSpec
from hds.spec.scene import SceneSpec
from hds_tasks.planar.cell import Array, PlanarSample
from hds_tasks.planar.logs import PlanarLog, PlanarLogError, record_on
from hds_tasks.planar.world import PlanarWorld

GAIN_PER_S = 5.0
REACHED_M = 2e-4
REACHED_RAD = 0.005
STALL_S = 0.3
STALL_SPEED_M_S = 5e-4
SETTLE_S = 1.0
"""Added to a segment's travel time at its speed limit to give its timeout."""
HELD_BACK_M_S = 1e-3
"""An unmet velocity (commanded minus achieved) of this much or more says the motion is held
back in its direction: the push ``force_n`` is split along it; below it, in proportion (no
direction to push in)."""


@dataclass(frozen=True)
class Segment:
    """Servo to ``target`` for ``duration_s`` (or until reached or stalled, within
    ``timeout_s``), within ``speed_m_s``: along the straight line from ``start`` (a waypoint
    segment), or straight at the target (``start`` None, a plugin's program). ``force_n``
    caps the push where the motion is held back (None: the stage's limit on each axis)."""

    target: Array
    speed_m_s: float
    force_n: float | None
    duration_s: float | None
    timeout_s: float
    gain_per_s: float = GAIN_PER_S
    start: Array | None = None
    travel_s: float = 0.0
    """The time the line takes at the segment's speed (and the stage's rate)."""

    def reference(self, elapsed_s: float) -> tuple[Array, Array]:
        """The point on the line ``elapsed_s`` into the segment and its rate (the target, at
        rest, without a line or once it is reached)."""
        if self.start is None or elapsed_s >= self.travel_s:
            return self.target, np.zeros(3)
        rate = (self.target - self.start) / self.travel_s
        return self.start + rate * elapsed_s, rate


def push_limits(force_n: float, unmet: Array) -> Array:
    """The x and y drive limits that push with at most ``force_n`` along the unmet linear
    velocity ``unmet`` (commanded minus achieved, m/s): that force's components, in proportion
    to the unmet velocity below ``HELD_BACK_M_S``."""
    size = float(np.linalg.norm(unmet))
    limits: Array = force_n * np.abs(unmet) / max(size, HELD_BACK_M_S)
    return limits


def segments(scene: SceneSpec, waypoints: Sequence[WaypointSpec]) -> list[Segment]:
    """The straight-line servo segments between consecutive waypoints."""
    found = []
    robot = scene.robot
    for before, after in itertools.pairwise(waypoints):
        speed = min(after.speed_m_s or robot.max_speed_m_s, robot.max_speed_m_s)
        distance = math.dist(before.as_tuple()[:2], after.as_tuple()[:2])
        turn = abs(math.remainder(after.theta - before.theta, math.tau)) / robot.max_rate_rad_s
        travel_s = max(distance / speed, turn)
        start = np.array(before.as_tuple())
        target = np.array(after.as_tuple())
        target[2] = start[2] + math.remainder(target[2] - start[2], math.tau)
        found.append(
            Segment(
                target,
                speed,
                after.force_n,
                after.duration_s,
                travel_s * 1.5 + SETTLE_S,
                start=start,
                travel_s=travel_s,
            )
        )
    return found


def reached(segment: Segment, pose: Array) -> bool:
    """Whether ``pose`` is at the segment's target (within ``REACHED_M`` and ``REACHED_RAD``)."""
    error = segment.target - pose
    turn = abs(math.remainder(float(error[2]), math.tau))
    return bool(np.linalg.norm(error[:2]) <= REACHED_M and turn <= REACHED_RAD)


def servo_velocity(
    segment: Segment, elapsed_s: float, pose: Array, speed_limit_m_s: float, rate_limit: float
) -> Array:
    """The servo's velocity command: the reference's rate plus the gain times the error (the
    linear part within the segment's speed per axis without a line; on a line within
    ``speed_limit_m_s``, so that a stage held back by friction catches up with the reference),
    the turn at most ``rate_limit``."""
    reference, rate = segment.reference(elapsed_s)
    error = reference - pose
    error[2] = math.remainder(error[2], math.tau)
    velocity = rate + segment.gain_per_s * error
    if segment.start is None:
        linear = np.clip(velocity[:2], -segment.speed_m_s, segment.speed_m_s)
    else:
        size = float(np.linalg.norm(velocity[:2]))
        linear = velocity[:2] * min(1.0, speed_limit_m_s / max(size, 1e-12))
    return np.array([*linear, float(np.clip(velocity[2], -rate_limit, rate_limit))])


def follow(
    world: PlanarWorld,
    plan: Sequence[Segment],
    on_sample: Callable[[PlanarSample], None] | None = None,
    starts_s: list[float] | None = None,
) -> PlanarSample:
    """Servo the stage through ``plan``; call ``on_sample`` after every physics step, and
    append the simulated time each segment starts at to ``starts_s``."""
    sample = world.sense()
    dt = world.sim.dt_s
    speed_limit, rate_limit = float(world.max_velocity[0]), float(world.max_velocity[2])
    achieved = np.zeros(2)
    for segment in plan:
        if starts_s is not None:
            starts_s.append(round(world.sim.time_s, 6))
        elapsed = stalled = 0.0
        end = segment.duration_s if segment.duration_s is not None else segment.timeout_s
        while elapsed < end:
            pose = sample.pose_vector()
            if segment.duration_s is None and elapsed >= segment.travel_s:
                if reached(segment, pose):
                    break
                if stalled >= STALL_S:
                    break
            velocity = servo_velocity(segment, elapsed, pose, speed_limit, rate_limit)
            limits = (
                None
                if segment.force_n is None
                else push_limits(segment.force_n, velocity[:2] - achieved)
            )
            world.command(velocity, limits)
            world.step()
            sample = world.sense()
            if on_sample is not None:
                on_sample(sample)
            elapsed += dt
            achieved = (sample.pose_vector()[:2] - pose[:2]) / dt
            moved = float(np.linalg.norm(achieved))
            stalled = stalled + dt if moved < STALL_SPEED_M_S else 0.0
    world.command(np.zeros(3))
    return sample


def digest(scene: SceneSpec, demonstration: DemonstrationSpec) -> str:
    """What a recording depends on: the scene (but its
    :attr:`~hds.spec.scene.SceneSpec.EXECUTION_SETTINGS`) and the waypoints."""
    data = {
        "scene": scene.model_dump(mode="json", exclude=set(scene.EXECUTION_SETTINGS)),
        "waypoints": [w.model_dump(mode="json") for w in demonstration.waypoints or []],
    }
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:16]


def stale_message(
    demonstration: DemonstrationSpec,
    scene: SceneSpec,
    metadata: object,
    task_file: Path | None = None,
) -> str | None:
    """Why a recording with this metadata no longer fits the demonstration (its scene or its
    waypoints changed since), or None when it fits; the fix names ``task_file`` when given."""
    recorded = metadata.get("digest") if isinstance(metadata, dict) else None
    if recorded == digest(scene, demonstration):
        return None
    command = f"hds demonstrate {task_file or 'FILE'} --all"
    return (
        f"recorded from another version of the scene or of the waypoints of "
        f"{demonstration.name!r}; record it again with '{command}' (recordings are kept by "
        "the task's name: files of the same name, such as a task and its discovered file, "
        "record into the same folder)"
    )


def record(spec: TaskSpec, demonstration: DemonstrationSpec, seed: int = 0) -> PlanarLog:
    """Execute one waypoint demonstration on the nominal cell and record it at the log rate;
    its metadata's ``waypoint_starts_s`` says when the stage set off towards each waypoint
    after the first (log time, s: what an explanation of a failure points at)."""
    scene, waypoints = spec.scene, demonstration.waypoints
    if scene is None or waypoints is None:
        raise PlanarLogError(f"demonstration {demonstration.name!r} has no waypoints on a scene")
    world = PlanarWorld(scene, seed=seed)
    starts: list[float] = []
    log = record_on(
        world,
        Pose2(*waypoints[0].as_tuple()),
        lambda keep: follow(world, segments(scene, waypoints), keep, starts),
        {
            "task": spec.name,
            "demonstration": demonstration.name,
            "seed": seed,
            "digest": digest(scene, demonstration),
        },
    )
    log.metadata["waypoint_starts_s"] = starts
    return log
