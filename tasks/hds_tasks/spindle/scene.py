"""The spindle insertion cell in PyBullet: a planar (x, y, θ) stage holding the spindle, whose
plunger is a spring in a prismatic joint, and two supports each standing on a force sensor.

The stage is a fixed-base chain (prismatic x, prismatic y, revolute z, the spindle body, the
plunger) driven by ``VELOCITY_CONTROL`` with force limits, which keeps the motion in the plane.
The plunger's default motor is disabled and the spring force ``F = F0 + k q + c q̇`` (towards
extension) applied with ``TORQUE_CONTROL`` every step: a position motor is no spring. Channels a
real cell records: the spindle pose (a pose sensor on the spindle link), the plunger compression
(joint state) and each support's horizontal load (the force sensor under it). The simulator's
contact list is used only for ground truth.
"""

from __future__ import annotations

import hashlib
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hds.contacts import ContactFormation
from hds.io import write_atomic
from hds.planar import Part, Pose2, classify, formation_of
from hds.planar.detector import PlanarObservation
from hds.sim import Box, ForceTorqueSensor, JointStateSensor, LinkPoseSensor, Simulation
from hds_tasks.spindle.geometry import (
    BODY_LENGTH_M,
    BODY_WIDTH_M,
    GAP_M,
    PLUNGER_LENGTH_M,
    PLUNGER_WIDTH_M,
    RECESS_DEPTH_M,
    RECESS_HALF_WIDTH_M,
    STROKE_M,
    SUPPORT_DEPTH_M,
    SUPPORT_WIDTH_M,
    THICKNESS_M,
    moving_parts,
    supports,
)

PHYSICS_DT_S = 1 / 480
HEIGHT_M = 0.05
"""Height of the plane of motion above the world origin."""
SPRING_PRELOAD_N = 2.0
SPRING_STIFFNESS_N_M = 200.0
SPRING_DAMPING_N_S_M = 2.0
DRIVE_FORCE_N = 30.0
DRIVE_TORQUE_NM = 3.0
FRICTION = 0.5
GROUND_TRUTH_DISTANCE_M = 1e-4
FRICTION_RANGE = (0.3, 0.7)
"""Per-trial friction, drawn uniformly (with ``randomise=True``)."""
SUPPORT_OFFSET_M = 0.001
"""Per-trial placement error of each support in x and y, uniform within ±this."""
ACTUATION_NOISE = 0.02
"""Relative noise on every stage velocity command (Gaussian, per step)."""

_URDF = f"""<?xml version="1.0"?>
<robot name="spindle-stage">
  <link name="world"/>
  <joint name="x" type="prismatic"><parent link="world"/><child link="slider_x"/>
    <axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="{DRIVE_FORCE_N}" velocity="1"/>
  </joint>
  <link name="slider_x"><inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0"
    iyy="1e-5" iyz="0" izz="1e-5"/></inertial></link>
  <joint name="y" type="prismatic"><parent link="slider_x"/><child link="slider_y"/>
    <axis xyz="0 1 0"/><limit lower="-0.5" upper="0.5" effort="{DRIVE_FORCE_N}" velocity="1"/>
  </joint>
  <link name="slider_y"><inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0"
    iyy="1e-5" iyz="0" izz="1e-5"/></inertial></link>
  <joint name="theta" type="continuous"><parent link="slider_y"/><child link="spindle"/>
    <axis xyz="0 0 1"/><limit effort="{DRIVE_TORQUE_NM}" velocity="6"/></joint>
  <link name="spindle">
    <inertial><mass value="0.2"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="6e-4" iyz="0"
      izz="6e-4"/></inertial>
    <visual><geometry><box size="{BODY_LENGTH_M} {BODY_WIDTH_M} {THICKNESS_M}"/></geometry>
      <material name="body"><color rgba="0.2 0.4 0.8 1"/></material></visual>
    <collision><geometry><box size="{BODY_LENGTH_M} {BODY_WIDTH_M} {THICKNESS_M}"/></geometry>
    </collision>
  </link>
  <joint name="plunger" type="prismatic"><parent link="spindle"/><child link="plunger"/>
    <origin xyz="{-BODY_LENGTH_M / 2} 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="{STROKE_M}" effort="100" velocity="2"/></joint>
  <link name="plunger">
    <inertial><origin xyz="{-PLUNGER_LENGTH_M / 2} 0 0"/><mass value="0.03"/><inertia
      ixx="1e-6" ixy="0" ixz="0" iyy="5e-6" iyz="0" izz="5e-6"/></inertial>
    <visual><origin xyz="{-PLUNGER_LENGTH_M / 2} 0 0"/><geometry>
      <box size="{PLUNGER_LENGTH_M} {PLUNGER_WIDTH_M} {THICKNESS_M}"/></geometry>
      <material name="plunger"><color rgba="0.9 0.5 0.1 1"/></material></visual>
    <collision><origin xyz="{-PLUNGER_LENGTH_M / 2} 0 0"/><geometry>
      <box size="{PLUNGER_LENGTH_M} {PLUNGER_WIDTH_M} {THICKNESS_M}"/></geometry></collision>
  </link>
</robot>
"""


def _support_boxes(side: int) -> list[Box]:
    """The U-shaped support as three boxes: the back block and the two lips of the recess."""
    half_t = THICKNESS_M / 2
    face = GAP_M / 2
    back_half = (SUPPORT_DEPTH_M - RECESS_DEPTH_M) / 2
    lip_half = RECESS_DEPTH_M / 2
    h, r = SUPPORT_WIDTH_M / 2, RECESS_HALF_WIDTH_M
    lip_width_half = (h - r) / 2
    return [
        Box((back_half, h, half_t), (side * (face + RECESS_DEPTH_M + back_half), 0.0, 0.0)),
        Box((lip_half, lip_width_half, half_t), (side * (face + lip_half), r + lip_width_half, 0)),
        Box((lip_half, lip_width_half, half_t), (side * (face + lip_half), -r - lip_width_half, 0)),
    ]


@dataclass(frozen=True)
class SpindleSample:
    """What the cell's sensors report at one instant."""

    time_s: float
    pose: Pose2
    compression_m: float
    support_forces_n: dict[str, float]

    def planar(self) -> PlanarObservation:
        return PlanarObservation(self.time_s, self.pose, self.support_forces_n)


class SpindleScene:
    """The cell; one instance per trial or worker process."""

    def __init__(
        self,
        *,
        seed: int = 0,
        dt_s: float = PHYSICS_DT_S,
        randomise: bool = False,
        gui: bool = False,
        noise_seed: int | None = None,
    ) -> None:
        """``randomise`` draws friction, support placement and actuation noise from ``seed``
        within the documented ranges, so that executions are not trivially perfect; the
        supports' actual placement is known to the geometric model (a calibrated cell).
        ``noise_seed`` gives the actuation noise its own stream (the same cell, other noise)."""
        self.sim = Simulation(dt_s=dt_s, seed=seed, gui=gui)
        rng = self.sim.rng
        friction = float(rng.uniform(*FRICTION_RANGE)) if randomise else FRICTION
        offsets = {
            name: rng.uniform(-SUPPORT_OFFSET_M, SUPPORT_OFFSET_M, 2) if randomise else np.zeros(2)
            for name in ("left", "right")
        }
        self.actuation_noise = ACTUATION_NOISE if randomise else 0.0
        self.friction = friction
        digest = hashlib.sha256(_URDF.encode()).hexdigest()[:16]
        path = Path(tempfile.gettempdir()) / f"hds-spindle-stage-{digest}.urdf"
        if not path.exists():  # atomic: parallel trials may build their cells at once
            write_atomic(path, _URDF)
        self.robot = self.sim.load_urdf(path, position_m=(0.0, 0.0, HEIGHT_M))
        import pybullet

        self._bullet = pybullet
        client = self.sim.client
        names = {
            pybullet.getJointInfo(self.robot, j, physicsClientId=client)[1].decode(): j
            for j in range(pybullet.getNumJoints(self.robot, physicsClientId=client))
        }
        self.drive = [names["x"], names["y"], names["theta"]]
        self.plunger = names["plunger"]
        pybullet.setJointMotorControl2(
            self.robot, self.plunger, pybullet.VELOCITY_CONTROL, force=0.0, physicsClientId=client
        )
        for link in (names["theta"], self.plunger):
            self.sim.set_friction(self.robot, link, friction)
        self.fixtures = {
            name: self.sim.sensed_fixture(
                _support_boxes(side), position_m=(*offsets[name], HEIGHT_M), friction=friction
            )
            for name, side in (("left", -1), ("right", 1))
        }
        self.force_sensors = {
            name: ForceTorqueSensor(self.sim, body, 0) for name, body in self.fixtures.items()
        }
        self.pose_sensor = LinkPoseSensor(self.sim, self.robot, names["theta"])
        self.support_offsets_m = {
            name: [float(v) for v in offset] for name, offset in offsets.items()
        }
        self.joint_sensor = JointStateSensor(self.sim, self.robot, [*self.drive, self.plunger])
        self.velocity = np.zeros(3)
        self.parts_fixed = supports(self.support_offsets_m)
        self._noise = self.sim.rng if noise_seed is None else np.random.default_rng(noise_seed)

    def close(self) -> None:
        self.sim.close()

    def reset(self, pose: Pose2, compression_m: float = 0.0) -> None:
        """Teleport the spindle (for setting up a trial)."""
        for joint, value in zip(self.drive, (pose.x_m, pose.y_m, pose.theta_rad), strict=True):
            self._bullet.resetJointState(
                self.robot, joint, value, 0.0, physicsClientId=self.sim.client
            )
        self._bullet.resetJointState(
            self.robot, self.plunger, compression_m, 0.0, physicsClientId=self.sim.client
        )
        self.velocity = np.zeros(3)

    def command(self, velocity: np.ndarray) -> None:
        """Stage velocity ``(vx m/s, vy m/s, ω rad/s)`` until the next command."""
        self.velocity = np.asarray(velocity, dtype=np.float64)

    def step(self, count: int = 1) -> float:
        bullet, client = self._bullet, self.sim.client
        for _ in range(count):
            velocity = self.velocity
            if self.actuation_noise:
                velocity = velocity * (1 + self._noise.normal(0.0, self.actuation_noise, 3))
            bullet.setJointMotorControlArray(
                self.robot,
                self.drive,
                bullet.VELOCITY_CONTROL,
                targetVelocities=velocity.tolist(),
                forces=[DRIVE_FORCE_N, DRIVE_FORCE_N, DRIVE_TORQUE_NM],
                physicsClientId=client,
            )
            q, qd = bullet.getJointState(self.robot, self.plunger, physicsClientId=client)[:2]
            spring = SPRING_PRELOAD_N + SPRING_STIFFNESS_N_M * q + SPRING_DAMPING_N_S_M * qd
            bullet.setJointMotorControl2(
                self.robot,
                self.plunger,
                bullet.TORQUE_CONTROL,
                force=-spring,
                physicsClientId=client,
            )
            self.sim.step()
        return self.sim.time_s

    def sense(self) -> SpindleSample:
        joints = self.joint_sensor.read()
        position, quaternion = self.pose_sensor.read()
        x, y, z, w = quaternion
        theta = float(np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))
        forces = {
            name: float(np.linalg.norm(sensor.read()[0][:2]))
            for name, sensor in self.force_sensors.items()
        }
        pose = Pose2(float(position[0]), float(position[1]), theta)
        return SpindleSample(self.sim.time_s, pose, float(joints.position[3]), forces)

    def geometric_formation(self, sample: SpindleSample) -> ContactFormation:
        """ψ from the recorded channels (see :func:`formation_at`) for this cell's supports."""
        return formation_at(sample, self.parts_fixed)

    def ground_truth_formation(self, sample: SpindleSample) -> ContactFormation:
        """The formation from the simulator's contact list (distance ≤ 0.1 mm), each contact
        point named by the nearest vertex and the edge of the other part nearest to it."""
        moving = {p.name: p for p in moving_parts(sample.pose, sample.compression_m)}
        fixed = {p.name: p for p in self.parts_fixed}
        body_names = {body: name for name, body in self.fixtures.items()}
        pairs = set()
        for contact in self.sim.contacts(self.robot):
            if contact.distance_m > GROUND_TRUTH_DISTANCE_M or contact.body_b not in body_names:
                continue
            part = moving["plunger" if contact.link_a == self.plunger else "spindle"]
            support = fixed[body_names[contact.body_b]]
            pairs.add(_nearest_pair(np.array(contact.position_on_a_m[:2]), part, support))
        return ContactFormation.of(pairs)


def formation_at(
    sample: SpindleSample,
    fixed: list[Part],
    tolerance_m: float = 2e-4,
    force_threshold_n: float = 0.05,
) -> ContactFormation:
    """ψ from the recorded channels: the vertex–edge pairs of the spindle and plunger at the
    sensed pose and compression against the ``fixed`` supports whose force sensor is loaded."""
    loaded = [p for p in fixed if sample.support_forces_n[p.name] > force_threshold_n]
    contacts = []
    for part in moving_parts(sample.pose, sample.compression_m):
        contacts += classify(part, loaded, tolerance_m)
    return formation_of(contacts)


def flush_consistent(geometric: ContactFormation, truth: ContactFormation) -> bool:
    """Whether two formations differ only by the near-flush naming rule: the geometric one holds
    every simulator pair, and each extra pair is on an edge the simulator reports a contact on
    (PyBullet often reports one corner of a flush face; geometry names both)."""
    if not truth.pairs <= geometric.pairs:
        return False
    reported = {feature for pair in truth.pairs for feature in pair}
    return all(pair & reported for pair in geometric.pairs - truth.pairs)


def _nearest_pair(point: np.ndarray, a, b) -> tuple[str, str]:  # type: ignore[no-untyped-def]
    """The vertex (of either part) nearest to a contact point, and the other part's edge."""
    best = None
    for vertex_part, edge_part in ((a, b), (b, a)):
        corners = vertex_part.world_vertices()
        index = int(np.argmin(np.linalg.norm(corners - point, axis=1)))
        distance = float(np.linalg.norm(corners[index] - point))
        if best is None or distance < best[0]:
            best = (distance, vertex_part, index, edge_part)
    _, vertex_part, index, edge_part = best
    vertex = vertex_part.world_vertices()[index]
    edge_corners = edge_part.world_vertices()
    distances = []
    for i, j in edge_part.polygon.edges:
        segment = edge_corners[j] - edge_corners[i]
        t = np.clip((vertex - edge_corners[i]) @ segment / (segment @ segment), 0.0, 1.0)
        distances.append(float(np.linalg.norm(vertex - (edge_corners[i] + t * segment))))
    edge = edge_part.polygon.edge_labels[int(np.argmin(distances))]
    return vertex_part.polygon.vertex_labels[index], edge
