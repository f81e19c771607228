"""Scripted demonstrations from waypoint lists in the task file.

The stage starts at rest at the first waypoint and servos to each next one with a saturated
proportional velocity command, within the segment's speed limit and pushing with at most the
segment's force along its direction of travel (the x and y drives limited to that force's
components, so a push down a wall presses on it only lightly). A segment lasts its
``duration_s`` if given; otherwise it ends when the pose is reached (``REACHED_M``,
``REACHED_RAD``) or when the motion has stalled against a contact for ``STALL_S`` — a waypoint
beyond a contact makes the stage press into it — and at most its travel time at the speed
limit times 1.5 plus ``SETTLE_S``. The recording is a :class:`~hds_tasks.planar.logs.PlanarLog`.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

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


MIN_AXIS_FORCE_N = 0.2
"""Across a pushing segment's direction of travel an axis still pushes with this much."""


@dataclass(frozen=True)
class Segment:
    """Servo to ``target`` for ``duration_s`` (or until reached or stalled, within
    ``timeout_s``), within ``speed_m_s``, each linear axis pushing with at most
    ``force_limits_n`` (None: the stage's limit)."""

    target: Array
    speed_m_s: float
    force_limits_n: Array | None
    duration_s: float | None
    timeout_s: float
    gain_per_s: float = GAIN_PER_S


def axis_force_limits(force_n: float | None, travel: Array) -> Array | None:
    """The x and y drive limits that push with ``force_n`` along the direction of ``travel``
    (the components of that force, each at least ``MIN_AXIS_FORCE_N``)."""
    if force_n is None:
        return None
    norm = float(np.linalg.norm(travel))
    share = np.abs(travel) / norm if norm > 0 else np.ones(2)
    return np.maximum(force_n * share, min(force_n, MIN_AXIS_FORCE_N))


def segments(scene: SceneSpec, waypoints: Sequence[WaypointSpec]) -> list[Segment]:
    """The servo segments between consecutive waypoints."""
    found = []
    robot = scene.robot
    for before, after in itertools.pairwise(waypoints):
        speed = after.speed_m_s or robot.max_speed_m_s
        distance = math.dist(before.as_tuple()[:2], after.as_tuple()[:2])
        turn = abs(after.theta - before.theta) / robot.max_rate_rad_s
        travel_s = max(distance / min(speed, robot.max_speed_m_s), turn)
        travel = np.subtract(after.as_tuple()[:2], before.as_tuple()[:2])
        found.append(
            Segment(
                np.array(after.as_tuple()),
                min(speed, robot.max_speed_m_s),
                axis_force_limits(after.force_n, travel),
                after.duration_s,
                travel_s * 1.5 + SETTLE_S,
            )
        )
    return found


def follow(
    world: PlanarWorld,
    plan: Sequence[Segment],
    on_sample: Callable[[PlanarSample], None] | None = None,
) -> PlanarSample:
    """Servo the stage through ``plan``; call ``on_sample`` after every physics step."""
    sample = world.sense()
    dt = world.sim.dt_s
    limit = world.max_velocity
    for segment in plan:
        speed_limit = np.array([segment.speed_m_s, segment.speed_m_s, limit[2]])
        elapsed = stalled = 0.0
        end = segment.duration_s if segment.duration_s is not None else segment.timeout_s
        while elapsed < end:
            error = segment.target - sample.pose_vector()
            error[2] = math.remainder(error[2], math.tau)
            if segment.duration_s is None:
                if np.linalg.norm(error[:2]) <= REACHED_M and abs(error[2]) <= REACHED_RAD:
                    break
                if stalled >= STALL_S:
                    break
            velocity = np.clip(segment.gain_per_s * error, -speed_limit, speed_limit)
            world.command(velocity, segment.force_limits_n)
            before = sample.pose_vector()
            world.step()
            sample = world.sense()
            if on_sample is not None:
                on_sample(sample)
            elapsed += dt
            moved = np.linalg.norm(sample.pose_vector()[:2] - before[:2]) / dt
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
    demonstration: DemonstrationSpec, scene: SceneSpec, metadata: object
) -> str | None:
    """Why a recording with this metadata no longer fits the demonstration (its scene or its
    waypoints changed since), or None when it fits."""
    recorded = metadata.get("digest") if isinstance(metadata, dict) else None
    if recorded == digest(scene, demonstration):
        return None
    return (
        f"recorded from another version of the scene or of the waypoints of "
        f"{demonstration.name!r}; record it again with 'hds demonstrate FILE --all'"
    )


def record(spec: TaskSpec, demonstration: DemonstrationSpec, seed: int = 0) -> PlanarLog:
    """Execute one waypoint demonstration on the nominal cell and record it at the log rate."""
    scene, waypoints = spec.scene, demonstration.waypoints
    if scene is None or waypoints is None:
        raise PlanarLogError(f"demonstration {demonstration.name!r} has no waypoints on a scene")
    world = PlanarWorld(scene, seed=seed)
    return record_on(
        world,
        Pose2(*waypoints[0].as_tuple()),
        lambda keep: follow(world, segments(scene, waypoints), keep),
        {
            "task": spec.name,
            "demonstration": demonstration.name,
            "seed": seed,
            "digest": digest(scene, demonstration),
        },
    )
