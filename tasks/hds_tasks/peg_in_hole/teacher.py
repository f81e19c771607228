"""A scripted kinesthetic teacher: five human-like demonstrations to the original hole.

Each strategy starts from its own configuration and moves the peg tip in three phases, as the
paper's Figure 4 shows a human doing: an **approach** along a curved path that ends a few
millimetres off the hole with the peg still slightly tilted, **alignment** wiggles (decaying
lateral and tilt corrections, with a hesitation) while lowering to just above the rim, and a slow
**final descent** (5 mm/s, as a careful human; faster descents give impact forces over 100 N) to
a depth that varies between demonstrations. The motion is executed on the simulated UR5 and what
is recorded is its joint states at the servo rate, like ``/joint_states`` during free-drive.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation, Slerp

from hds_tasks.peg_in_hole.model import JOINT_NAMES
from hds_tasks.peg_in_hole.recording import JointStateLog
from hds_tasks.peg_in_hole.scene import (
    HOME_JOINTS_RAD,
    PLATE_TOP_Z_M,
    SERVO_RATE_HZ,
    TOOL_DOWN_XYZW,
    PegScene,
)

Array = NDArray[np.float64]

DESCENT_SPEED_M_S = 0.005
ABOVE_RIM_M = 0.004


@dataclass(frozen=True)
class Strategy:
    """Where a demonstration starts (offset from the hole, m; tilt and yaw, deg) and its style."""

    start_offset_m: tuple[float, float, float]
    start_tilt_deg: float
    start_yaw_deg: float
    bulge_m: float
    miss_m: float
    wiggles: float
    hesitation_s: float
    depth_m: float


STRATEGIES: dict[str, Strategy] = {
    "from-left": Strategy((-0.12, 0.06, 0.16), 12.0, -15.0, 0.03, 0.003, 2.5, 0.4, 0.015),
    "from-right": Strategy((0.10, -0.09, 0.14), 9.0, 20.0, -0.025, 0.004, 2.0, 0.3, 0.016),
    "from-front-high": Strategy((0.14, 0.05, 0.22), 15.0, 8.0, 0.04, 0.0025, 3.0, 0.5, 0.014),
    "hesitant": Strategy((-0.06, -0.13, 0.18), 6.0, -25.0, -0.02, 0.0035, 3.5, 0.9, 0.017),
    "overshoot": Strategy((0.04, 0.15, 0.15), 10.0, 12.0, 0.035, 0.005, 2.0, 0.2, 0.015),
}


def _min_jerk(samples: int) -> Array:
    s = np.linspace(0.0, 1.0, samples)
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def tip_path(
    strategy: Strategy, hole_xy_m: Array, rng: np.random.Generator, rate_hz: float = SERVO_RATE_HZ
) -> tuple[Array, Array]:
    """The teacher's tip positions (N × 3, m) and orientations (N × 4, x y z w)."""
    down = Rotation.from_quat(TOOL_DOWN_XYZW)
    hole = np.array([hole_xy_m[0], hole_xy_m[1], PLATE_TOP_Z_M])
    jitter = rng.normal(0.0, 0.01, 3)
    start = hole + np.array(strategy.start_offset_m) + jitter
    tilt_axis = rng.normal(size=3) * np.array([1, 1, 0])
    tilt_axis /= np.linalg.norm(tilt_axis)

    def pose(tilt_deg: float, yaw_deg: float) -> Rotation:
        yaw = Rotation.from_rotvec([0.0, 0.0, np.radians(yaw_deg)])
        return Rotation.from_rotvec(tilt_axis * np.radians(tilt_deg)) * yaw * down

    miss_angle = rng.uniform(0, 2 * np.pi)
    miss = strategy.miss_m * np.array([np.cos(miss_angle), np.sin(miss_angle), 0.0])
    above = hole + np.array([0.0, 0.0, 0.025])
    # 1. approach: curved, ends off the hole and tilted
    n1 = int(rng.uniform(3.0, 4.0) * rate_hz)
    s1 = _min_jerk(n1)
    direction = (above - start) / np.linalg.norm(above - start)
    side = np.cross(direction, [0.0, 0.0, 1.0])
    side /= max(np.linalg.norm(side), 1e-9)
    bump = np.sin(np.pi * s1)[:, None]
    approach = (
        start
        + (above + miss - start) * s1[:, None]
        + bump * (strategy.bulge_m * side + np.array([0.0, 0.0, 0.02]))
    )
    rotations = Slerp(
        [0.0, 1.0],
        Rotation.concatenate(
            [pose(strategy.start_tilt_deg, strategy.start_yaw_deg), pose(3.0, 0.0)]
        ),
    )(s1)
    # 2. alignment: decaying lateral and tilt wiggles, lowering to just above the rim
    n2 = int(rng.uniform(2.0, 3.0) * rate_hz)
    s2 = np.linspace(0.0, 1.0, n2)
    decay = np.exp(-4.0 * s2) * np.cos(2 * np.pi * strategy.wiggles * s2)
    lower = above + (np.array([0.0, 0.0, ABOVE_RIM_M - 0.025])) * _min_jerk(n2)[:, None]
    align = lower + miss * decay[:, None]
    align_rot = [pose(3.0 * d, 0.0) for d in decay]
    hold = int(strategy.hesitation_s * rate_hz)
    # 3. final descent at a careful human's speed, with sub-0.1 mm tremor
    depth = strategy.depth_m + rng.uniform(-0.001, 0.001)
    travel = ABOVE_RIM_M + depth
    n3 = int(travel / DESCENT_SPEED_M_S * rate_hz)
    s3 = np.linspace(0.0, 1.0, n3)
    descent = align[-1] + np.outer(s3, [0.0, 0.0, -travel])
    descent[:, :2] += 5e-5 * np.sin(2 * np.pi * 3.0 * s3)[:, None]
    settle = int(0.5 * rate_hz)
    positions = np.vstack(
        [
            approach,
            align,
            np.repeat(align[-1:], hold, axis=0),
            descent,
            np.repeat(descent[-1:], settle, axis=0),
        ]
    )
    last = align_rot[-1]
    quats = np.vstack(
        [
            rotations.as_quat(),
            [r.as_quat() for r in align_rot],
            np.tile(last.as_quat(), (hold + n3 + settle, 1)),
        ]
    )
    return positions, quats


def teach(scene: PegScene, name: str, seed: int = 0) -> JointStateLog:
    """Record one demonstration with the named strategy; raises if it fails to insert."""
    if name not in STRATEGIES:
        import difflib

        close = difflib.get_close_matches(name, list(STRATEGIES), n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise ValueError(f"unknown strategy {name!r} (known: {', '.join(STRATEGIES)}){hint}")
    rng = np.random.default_rng(seed)
    positions, quats = tip_path(STRATEGIES[name], scene.hole_xy_m, rng)
    q_start = scene.ik(positions[0], quats[0], rest=HOME_JOINTS_RAD)
    joints = scene.arm.track(scene.tip, positions, quats, start=q_start)
    scene.start_at(joints[0])
    samples = [scene.sense()]
    for k in range(1, len(joints)):
        scene.servo(joints[k], (joints[k] - joints[k - 1]) * SERVO_RATE_HZ)
        samples.append(scene.sense())
        if scene.stopped:
            break
    if scene.stopped or not scene.inserted():
        raise RuntimeError(
            f"the scripted demonstration {name!r} (seed {seed}) did not insert "
            f"(peak force {scene.peak_force_n:.0f} N)"
        )
    time_s = np.array([s.time_s for s in samples])
    return JointStateLog(
        JOINT_NAMES,
        time_s - time_s[0],
        np.array([s.joint_position for s in samples]),
        np.array([s.joint_velocity for s in samples]),
        np.array([s.joint_effort for s in samples]),
        {
            "task": "peg_in_hole",
            "strategy": name,
            "seed": seed,
            "hole_xy_m": scene.hole_xy_m.tolist(),
            "rate_hz": SERVO_RATE_HZ,
            "peak_force_n": scene.peak_force_n,
        },
    )
