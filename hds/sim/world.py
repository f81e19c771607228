"""One PyBullet physics client with a fixed step, seeded randomness and helpers to build scenes."""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from types import TracebackType

import numpy as np
import pybullet
from numpy.typing import NDArray

GRAVITY_M_S2 = (0.0, 0.0, -9.81)


@dataclass(frozen=True)
class Box:
    """A box of a compound static body: half extents and pose in the body frame."""

    half_extents_m: tuple[float, float, float]
    position_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quaternion: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Contact:
    """One contact point between two bodies, as the simulator reports it (world frame)."""

    body_a: int
    body_b: int
    link_a: int
    link_b: int
    position_on_a_m: tuple[float, float, float]
    normal_on_b: tuple[float, float, float]
    distance_m: float
    normal_force_n: float


class Simulation:
    """A physics client: ``DIRECT`` (headless) unless ``gui``; stepped at ``dt_s``."""

    def __init__(
        self,
        *,
        dt_s: float = 1e-3,
        seed: int = 0,
        gui: bool = False,
        gravity_m_s2: Sequence[float] = GRAVITY_M_S2,
        solver_iterations: int = 100,
    ) -> None:
        if dt_s <= 0:
            raise ValueError(f"dt_s must be positive, not {dt_s}")
        self.client = pybullet.connect(pybullet.GUI if gui else pybullet.DIRECT)
        self.dt_s = dt_s
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.steps = 0
        pybullet.resetSimulation(physicsClientId=self.client)
        pybullet.setPhysicsEngineParameter(
            fixedTimeStep=dt_s,
            numSolverIterations=solver_iterations,
            deterministicOverlappingPairs=1,
            physicsClientId=self.client,
        )
        pybullet.setGravity(*gravity_m_s2, physicsClientId=self.client)

    @property
    def time_s(self) -> float:
        return self.steps * self.dt_s

    def step(self, count: int = 1) -> float:
        """Advance ``count`` fixed steps; return the simulated time."""
        for _ in range(count):
            pybullet.stepSimulation(physicsClientId=self.client)
        self.steps += count
        return self.time_s

    def close(self) -> None:
        if self.client >= 0 and pybullet.isConnected(self.client):
            pybullet.disconnect(self.client)
        self.client = -1

    def __enter__(self) -> Simulation:
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()

    def load_urdf(
        self,
        path: str | os.PathLike[str],
        *,
        position_m: Sequence[float] = (0.0, 0.0, 0.0),
        quaternion: Sequence[float] = (0.0, 0.0, 0.0, 1.0),
        fixed_base: bool = True,
        implicit_cylinders: bool = True,
    ) -> int:
        """Load a URDF; cylinders stay exact cylinders (not ~1 mm fatter convex hulls)."""
        flags = pybullet.URDF_USE_INERTIA_FROM_FILE
        if implicit_cylinders:
            flags |= pybullet.URDF_USE_IMPLICIT_CYLINDER
        body: int = pybullet.loadURDF(
            os.fspath(path),
            list(position_m),
            list(quaternion),
            useFixedBase=fixed_base,
            flags=flags,
            physicsClientId=self.client,
        )
        return body

    def _box_shapes(self, boxes: Sequence[Box]) -> tuple[int, int]:
        """Compound collision and visual shapes of boxes (colour is set on the body later:
        ``rgbaColors`` in ``createVisualShapeArray`` crashes PyBullet 3.2.7 with many shapes)."""
        shapes = {
            "shapeTypes": [pybullet.GEOM_BOX] * len(boxes),
            "halfExtents": [list(b.half_extents_m) for b in boxes],
            "physicsClientId": self.client,
        }
        collision = pybullet.createCollisionShapeArray(
            **shapes,
            collisionFramePositions=[list(b.position_m) for b in boxes],
            collisionFrameOrientations=[list(b.quaternion) for b in boxes],
        )
        visual = pybullet.createVisualShapeArray(
            **shapes,
            visualFramePositions=[list(b.position_m) for b in boxes],
            visualFrameOrientations=[list(b.quaternion) for b in boxes],
        )
        return collision, visual

    def static_compound(
        self,
        boxes: Sequence[Box],
        *,
        position_m: Sequence[float] = (0.0, 0.0, 0.0),
        rgba: Sequence[float] = (0.6, 0.6, 0.65, 1.0),
        friction: float = 0.5,
    ) -> int:
        """A fixed body made of boxes (for example a plate with a hole)."""
        collision, visual = self._box_shapes(boxes)
        body: int = pybullet.createMultiBody(
            baseMass=0.0,
            baseCollisionShapeIndex=collision,
            baseVisualShapeIndex=visual,
            basePosition=list(position_m),
            physicsClientId=self.client,
        )
        pybullet.changeDynamics(body, -1, lateralFriction=friction, physicsClientId=self.client)
        pybullet.changeVisualShape(body, -1, rgbaColor=list(rgba), physicsClientId=self.client)
        return body

    def sensed_fixture(
        self,
        boxes: Sequence[Box],
        *,
        position_m: Sequence[float] = (0.0, 0.0, 0.0),
        mass_kg: float = 1.0,
        rgba: Sequence[float] = (0.6, 0.6, 0.65, 1.0),
        friction: float = 0.5,
    ) -> int:
        """A fixture made of boxes, held to the world through a fixed joint (joint 0) on which a
        force-torque sensor can be enabled: a part standing on a load cell."""
        collision, visual = self._box_shapes(boxes)
        identity = [0.0, 0.0, 0.0, 1.0]
        body: int = pybullet.createMultiBody(
            baseMass=0.0,
            basePosition=list(position_m),
            linkMasses=[mass_kg],
            linkCollisionShapeIndices=[collision],
            linkVisualShapeIndices=[visual],
            linkPositions=[[0.0, 0.0, 0.0]],
            linkOrientations=[identity],
            linkInertialFramePositions=[[0.0, 0.0, 0.0]],
            linkInertialFrameOrientations=[identity],
            linkParentIndices=[0],
            linkJointTypes=[pybullet.JOINT_FIXED],
            linkJointAxis=[[0.0, 0.0, 1.0]],
            physicsClientId=self.client,
        )
        pybullet.changeDynamics(body, 0, lateralFriction=friction, physicsClientId=self.client)
        pybullet.changeVisualShape(body, 0, rgbaColor=list(rgba), physicsClientId=self.client)
        return body

    def move_body(
        self,
        body: int,
        position_m: Sequence[float],
        quaternion: Sequence[float] = (0.0, 0.0, 0.0, 1.0),
    ) -> None:
        pybullet.resetBasePositionAndOrientation(
            body, list(position_m), list(quaternion), physicsClientId=self.client
        )

    def set_friction(self, body: int, link: int, friction: float) -> None:
        """Set a link's lateral friction coefficient. PyBullet's coefficient of a contact is the
        product of the two links' (measured: 0.3, 0.5 and 0.8 on both sides gave 0.09, 0.25 and
        0.64): to simulate a contact coefficient μ, give one side μ and the other 1."""
        pybullet.changeDynamics(body, link, lateralFriction=friction, physicsClientId=self.client)

    def set_contact_compliance(
        self, body: int, link: int, stiffness_n_m: float, damping_n_s_m: float
    ) -> None:
        """Make contacts of a link compliant: a spring–damper instead of a hard constraint
        (the compliance of a real tool, force sensor and part that a rigid model lacks)."""
        pybullet.changeDynamics(
            body,
            link,
            contactStiffness=stiffness_n_m,
            contactDamping=damping_n_s_m,
            physicsClientId=self.client,
        )

    def joint_indices(self, body: int) -> dict[str, int]:
        """Every joint of ``body``, by name."""
        count = pybullet.getNumJoints(body, physicsClientId=self.client)
        return {
            pybullet.getJointInfo(body, j, physicsClientId=self.client)[1].decode(): j
            for j in range(count)
        }

    def reset_joint(self, body: int, joint: int, position: float, velocity: float = 0.0) -> None:
        """Teleport a joint to ``position`` (m or rad) with ``velocity``."""
        pybullet.resetJointState(body, joint, position, velocity, physicsClientId=self.client)

    def joint_state(self, body: int, joint: int) -> tuple[float, float]:
        """A joint's position and velocity."""
        position, velocity = pybullet.getJointState(body, joint, physicsClientId=self.client)[:2]
        return float(position), float(velocity)

    def drive_velocities(
        self, body: int, joints: Sequence[int], velocities: Sequence[float], forces: Sequence[float]
    ) -> None:
        """Velocity-control ``joints`` towards ``velocities`` with at most ``forces`` (N or N·m)
        each, until changed."""
        pybullet.setJointMotorControlArray(
            body,
            list(joints),
            pybullet.VELOCITY_CONTROL,
            targetVelocities=list(velocities),
            forces=list(forces),
            physicsClientId=self.client,
        )

    def release_joint(self, body: int, joint: int) -> None:
        """Switch off a joint's default motor, so it moves freely (or under
        :meth:`apply_joint_force`)."""
        pybullet.setJointMotorControl2(
            body, joint, pybullet.VELOCITY_CONTROL, force=0.0, physicsClientId=self.client
        )

    def apply_joint_force(self, body: int, joint: int, force: float) -> None:
        """Apply ``force`` (N on a prismatic joint, N·m on a revolute one) for the next step."""
        pybullet.setJointMotorControl2(
            body, joint, pybullet.TORQUE_CONTROL, force=force, physicsClientId=self.client
        )

    def contacts(self, body_a: int, body_b: int | None = None) -> list[Contact]:
        """Contact points involving ``body_a`` (and ``body_b``), oriented so ``body_a`` is A."""
        kwargs = {"bodyA": body_a, "physicsClientId": self.client}
        if body_b is not None:
            kwargs["bodyB"] = body_b
        return [
            Contact(c[1], c[2], c[3], c[4], tuple(c[5]), tuple(c[7]), c[8], c[9])
            for c in pybullet.getContactPoints(**kwargs)
        ]

    def body_pose(self, body: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        position, quaternion = pybullet.getBasePositionAndOrientation(
            body, physicsClientId=self.client
        )
        return np.array(position), np.array(quaternion)
