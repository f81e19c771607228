"""Sensors as a real cell would have them: joint states, a wrist force-torque sensor, poses."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pybullet
from numpy.typing import NDArray

from hds.sim.world import Simulation

Array = NDArray[np.float64]


@dataclass(frozen=True)
class JointState:
    """Positions (rad or m), velocities and efforts (N·m or N) of a set of joints."""

    position: Array
    velocity: Array
    effort: Array


class JointStateSensor:
    """Reads joints like a ``/joint_states`` topic."""

    def __init__(self, sim: Simulation, body: int, joints: Sequence[int]) -> None:
        self.sim, self.body, self.joints = sim, body, list(joints)

    def read(self) -> JointState:
        states = pybullet.getJointStates(self.body, self.joints, physicsClientId=self.sim.client)
        return JointState(
            np.array([s[0] for s in states]),
            np.array([s[1] for s in states]),
            np.array([s[3] for s in states]),
        )


class ForceTorqueSensor:
    """A force-torque sensor in a fixed joint: the external wrench on the tool side, world frame.

    PyBullet reports the joint's reaction wrench (what the parent, the flange, exerts on the
    child, the tool) in the joint frame. This sensor rotates it to the world frame and, like a
    real sensor, subtracts the bias recorded by :meth:`tare` (the tool's own weight when it
    touches nothing), so :meth:`read` is the external load on the tool: a peg pushed onto a
    surface from above reads a force along +z.
    """

    def __init__(self, sim: Simulation, body: int, joint: int) -> None:
        self.sim, self.body, self.joint = sim, body, joint
        pybullet.enableJointForceTorqueSensor(body, joint, True, physicsClientId=sim.client)
        self.bias = np.zeros(6)

    def _reaction_world(self) -> Array:
        wrench = np.array(
            pybullet.getJointState(self.body, self.joint, physicsClientId=self.sim.client)[2]
        )
        orientation = pybullet.getLinkState(self.body, self.joint, physicsClientId=self.sim.client)[
            5
        ]
        rotation = np.array(pybullet.getMatrixFromQuaternion(orientation)).reshape(3, 3)
        return np.concatenate([rotation @ wrench[:3], rotation @ wrench[3:]])

    def tare(self) -> None:
        """Record the present reading as zero load (call with the tool in free space)."""
        self.bias = self._reaction_world()

    def read(self) -> tuple[Array, Array]:
        """``(force_n, torque_nm)`` of the external load on the tool, world frame."""
        external = -(self._reaction_world() - self.bias)
        return external[:3], external[3:]


class LinkPoseSensor:
    """The world pose of a link frame (a pose tracker on a part)."""

    def __init__(self, sim: Simulation, body: int, link: int) -> None:
        self.sim, self.body, self.link = sim, body, link

    def read(self) -> tuple[Array, Array]:
        """``(position_m, quaternion_xyzw)``."""
        state = pybullet.getLinkState(
            self.body, self.link, computeForwardKinematics=True, physicsClientId=self.sim.client
        )
        return np.array(state[4]), np.array(state[5])
