"""A position-controlled serial arm, like a UR servo interface, with offline IK and Jacobians."""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from contextlib import contextmanager

import numpy as np
import pybullet
from numpy.typing import NDArray

from hds.sim.world import Simulation

Array = NDArray[np.float64]


class UnreachablePose(ValueError):
    """Inverse kinematics found no joint angles that put the link at the pose."""


class PositionControlledArm:
    """The named revolute joints of ``body``, driven by ``POSITION_CONTROL`` at their limits."""

    def __init__(self, sim: Simulation, body: int, joint_names: Sequence[str]) -> None:
        self.sim, self.body = sim, body
        infos = [
            pybullet.getJointInfo(body, j, physicsClientId=sim.client)
            for j in range(pybullet.getNumJoints(body, physicsClientId=sim.client))
        ]
        by_name = {info[1].decode(): info for info in infos}
        self.links: dict[str, int] = {info[12].decode(): info[0] for info in infos}
        missing = [name for name in joint_names if name not in by_name]
        if missing:
            raise ValueError(f"joints {missing} are not in the model (has {sorted(by_name)})")
        self.names = tuple(joint_names)
        self.joints = [by_name[name][0] for name in joint_names]
        self.effort_limits = np.array([by_name[name][10] for name in joint_names])
        self.velocity_limits = np.array([by_name[name][11] for name in joint_names])
        self.lower = np.array([by_name[name][8] for name in joint_names])
        self.upper = np.array([by_name[name][9] for name in joint_names])
        self._movable = [info[0] for info in infos if info[2] != pybullet.JOINT_FIXED]

    @contextmanager
    def preserved_state(self) -> Iterator[None]:
        """Run offline computations that teleport joints, then restore the simulation exactly."""
        saved = pybullet.saveState(physicsClientId=self.sim.client)
        try:
            yield
        finally:
            pybullet.restoreState(saved, physicsClientId=self.sim.client)
            pybullet.removeState(saved, physicsClientId=self.sim.client)

    def link(self, name: str) -> int:
        """The index of a link by its URDF name."""
        try:
            return self.links[name]
        except KeyError:
            raise ValueError(f"link {name!r} is not in the model") from None

    def reset(self, positions: Array) -> None:
        """Teleport the joints (wipes velocities): for setting up, never during a run."""
        for joint, q in zip(self.joints, positions, strict=True):
            pybullet.resetJointState(
                self.body, joint, float(q), 0.0, physicsClientId=self.sim.client
            )

    def positions(self) -> Array:
        states = pybullet.getJointStates(self.body, self.joints, physicsClientId=self.sim.client)
        return np.array([s[0] for s in states])

    def command(self, positions: Array, velocities: Array | None = None) -> None:
        """Position targets with velocity feed-forward, at the model's effort limits."""
        velocities = np.zeros(len(self.joints)) if velocities is None else velocities
        pybullet.setJointMotorControlArray(
            self.body,
            self.joints,
            pybullet.POSITION_CONTROL,
            targetPositions=[float(q) for q in positions],
            targetVelocities=[float(v) for v in velocities],
            forces=self.effort_limits.tolist(),
            physicsClientId=self.sim.client,
        )

    def hold(self) -> None:
        """Stop where the arm is (a protective stop)."""
        self.command(self.positions())

    def link_pose(self, link: int) -> tuple[Array, Array]:
        state = pybullet.getLinkState(
            self.body, link, computeForwardKinematics=True, physicsClientId=self.sim.client
        )
        return np.array(state[4]), np.array(state[5])

    def jacobian(self, link: int, positions: Array | None = None) -> Array:
        """The 6 × n geometric Jacobian (linear rows first) of ``link``'s frame origin."""
        q_all = [
            pybullet.getJointState(self.body, j, physicsClientId=self.sim.client)[0]
            for j in self._movable
        ]
        if positions is not None:
            for joint, q in zip(self.joints, positions, strict=True):
                q_all[self._movable.index(joint)] = float(q)
        zero = [0.0] * len(q_all)
        linear, angular = pybullet.calculateJacobian(
            self.body, link, [0.0, 0.0, 0.0], q_all, zero, zero, physicsClientId=self.sim.client
        )
        columns = [self._movable.index(j) for j in self.joints]
        return np.vstack([np.array(linear)[:, columns], np.array(angular)[:, columns]])

    def resolved_rate(
        self,
        link: int,
        linear_velocity: Array,
        quaternion: Array,
        *,
        orientation_gain_per_s: float = 5.0,
        damping: float = 1e-4,
    ) -> Array:
        """Joint velocities giving ``link`` the linear velocity (world frame, m/s) while its
        orientation servos to ``quaternion`` (x y z w): damped least squares on the Jacobian
        at the current joint positions (online: nothing is reset)."""
        orientation = self.link_pose(link)[1]
        twist = np.concatenate(
            [linear_velocity, orientation_gain_per_s * _orientation_error(orientation, quaternion)]
        )
        return _damped_least_squares(self.jacobian(link), twist, damping)

    def track(
        self,
        link: int,
        positions_m: Array,
        quaternions: Array,
        *,
        start: Array,
        iterations: int = 3,
        damping: float = 1e-4,
    ) -> Array:
        """Joint angles following a sequence of link poses (N × 3, N × 4) from ``start``.

        Damped least-squares Newton steps on the geometric Jacobian, warm-started from the
        previous sample: a smooth path is followed to well under 0.1 mm. Offline (it teleports
        the joints and restores the simulation state afterwards).
        """
        with self.preserved_state():
            q = np.array(start, dtype=np.float64)
            out = np.empty((len(positions_m), len(q)))
            for k, (position, quaternion) in enumerate(zip(positions_m, quaternions, strict=True)):
                for _ in range(iterations):
                    self.reset(q)
                    reached, orientation = self.link_pose(link)
                    error = np.concatenate(
                        [position - reached, _orientation_error(orientation, quaternion)]
                    )
                    q = q + _damped_least_squares(self.jacobian(link, q), error, damping)
                out[k] = q
            return out

    def forward(self, link: int, joint_path: Array) -> tuple[Array, Array]:
        """Link poses (N × 3 positions, N × 4 quaternions) along a joint path; offline."""
        with self.preserved_state():
            poses = []
            for q in joint_path:
                self.reset(q)
                poses.append(self.link_pose(link))
            return np.array([p for p, _ in poses]), np.array([o for _, o in poses])

    def inverse_kinematics(
        self,
        link: int,
        position_m: Array,
        quaternion: Array,
        *,
        rest: Array,
        iterations: int = 200,
        tolerance_m: float = 1e-6,
    ) -> Array:
        """Offline IK: iterate PyBullet's solver with ``resetJointState`` from ``rest``.

        Restores the simulation state afterwards; raises :class:`UnreachablePose` (a
        ``ValueError``) when the pose is not reached within ``tolerance_m`` and 1e-4 rad.
        """
        with self.preserved_state():
            self.reset(rest)
            q = np.array(rest, dtype=np.float64)
            for _ in range(iterations):
                solution = pybullet.calculateInverseKinematics(
                    self.body,
                    link,
                    list(position_m),
                    list(quaternion),
                    lowerLimits=self.lower.tolist(),
                    upperLimits=self.upper.tolist(),
                    jointRanges=(self.upper - self.lower).tolist(),
                    restPoses=list(q),
                    maxNumIterations=50,
                    residualThreshold=1e-9,
                    physicsClientId=self.sim.client,
                )
                q = np.array([solution[self._movable.index(j)] for j in self.joints])
                self.reset(q)
                reached, orientation = self.link_pose(link)
                error = np.linalg.norm(reached - position_m)
                angle = _angle_between(orientation, quaternion)
                if error < tolerance_m and angle < 1e-4:
                    return q
            raise UnreachablePose(
                f"IK did not reach the pose (error {error * 1e3:.3f} mm, "
                f"{np.degrees(angle):.3f} deg)"
            )


def _damped_least_squares(jacobian: Array, twist: Array, damping: float) -> Array:
    """Joint step ``Jᵀ (J Jᵀ + λ I)⁻¹ twist``: the least-squares step, damped near singularities."""
    rows = jacobian.shape[0]
    return jacobian.T @ np.linalg.solve(jacobian @ jacobian.T + damping * np.eye(rows), twist)


def _orientation_error(current: Sequence[float] | Array, target: Sequence[float] | Array) -> Array:
    """Rotation vector taking ``current`` to ``target`` (world frame), quaternions x y z w."""
    x1, y1, z1, w1 = (float(value) for value in target)
    x2, y2, z2, w2 = (-float(current[0]), -float(current[1]), -float(current[2]), float(current[3]))
    w = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2
    v = np.array(
        [
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )
    if w < 0:
        w, v = -w, -v
    norm = float(np.linalg.norm(v))
    return np.zeros(3) if norm < 1e-12 else v / norm * 2 * math.atan2(norm, w)


def _angle_between(a: Sequence[float] | Array, b: Sequence[float] | Array) -> float:
    dot = abs(float(np.dot(a, b))) / float(np.linalg.norm(a) * np.linalg.norm(b))
    return 2 * math.acos(min(1.0, dot))
