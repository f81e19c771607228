"""The peg-in-hole cell in PyBullet: the UR5 with its peg, and a plate with a 12 mm hole.

Frames: world z up, the UR5 base at the origin. The plate lies on the floor, top face at
``PLATE_TOP_Z_M``; its hole goes through it (depth = plate thickness, 20 mm) and is a 24-sided
polygon with an inscribed diameter of 12 mm by default (a 0.9 mm radial clearance around the
10.2 mm peg; ``hole_diameter_m`` makes it tighter), built from boxes (a compound shape): the rim
is sharp and unchamfered, as a drilled hole. The plate can be tilted about its hole's top centre
(the hole axis error of a fixture). Physics runs at 1 kHz (contact at 240 Hz chatters); the arm
takes new joint targets at the servo rate and interpolates linearly in between, like UR's servo
interface. A protective stop halts the arm when the filtered contact force on the peg exceeds
``PROTECTIVE_STOP_N``.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from hds.sim import Box, ForceTorqueSensor, JointStateSensor, PositionControlledArm, Simulation
from hds_tasks.peg_in_hole.model import JOINT_NAMES, TIP_LINK, robot_urdf

Array = NDArray[np.float64]

PHYSICS_DT_S = 1e-3
SERVO_RATE_HZ = 125.0
HOLE_DIAMETER_M = 0.012
PLATE_THICKNESS_M = 0.02
PLATE_TOP_Z_M = PLATE_THICKNESS_M
PLATE_HALF_WIDTH_M = 0.15
"""The plate moves with its hole and must stay clear of the robot's base: at 0.25 m, a hole
120 mm towards the base put the plate's corner under the base and shoulder, and a 1° tilt
lifted it into them (a 17 mm penetration, 5·10⁵ N at the first step)."""
HOLE_SIDES = 24
RING_OUTER_M = 0.036
SQUARE_OPENING_HALF_M = 0.025
INSERTION_DEPTH_M = 0.010
"""A trial succeeds when the peg tip is this far below the plate's top face, inside the hole."""
PROTECTIVE_STOP_N = 150.0
"""UR's default protective-stop force limit."""
FORCE_FILTER_S = 0.008
"""Moving-average window of the force used by the protective stop (debounces transients)."""
FRICTION = 0.4
CONTACT_STIFFNESS_N_M = 1e5
CONTACT_DAMPING_N_S_M = 100.0
"""The peg's contacts are a spring–damper, not a hard constraint: the compliance of a real
tool, wrist force sensor and plate (about 2.5e5 N/m at the tip with several contact points).
Rigid, a 0.01 mm penetration in one 1 ms step gave 400 N, which no force loop can regulate.
Both values are per contact point, and the peg's face on the hole's ring of segments makes up
to 10 points. The damping was 2e3 N·s/m (2e4 on the ring, a damping ratio near 10): the
force read was then mostly the velocity just commanded (a 4 mm/s step gave 50 N), and any
control loop that reacts to force within one servo period oscillated at half the servo rate."""
TOOL_DOWN_XYZW = (1.0, 0.0, 0.0, 0.0)
"""The tool pointing straight down: a half turn about x."""
ORIGINAL_HOLE_XY_M = (0.40, 0.20)
HOME_JOINTS_RAD = (0.0, -1.57, 1.57, -1.57, -1.57, 0.0)


def plate_boxes(hole_diameter_m: float = HOLE_DIAMETER_M) -> list[Box]:
    """The plate as boxes: four slabs around a square opening, a ring of segments inside it."""
    half_t = PLATE_THICKNESS_M / 2
    outer, opening = PLATE_HALF_WIDTH_M, SQUARE_OPENING_HALF_M
    slab = (outer - opening) / 2
    boxes = [
        Box((outer, slab, half_t), (0.0, opening + slab, half_t)),
        Box((outer, slab, half_t), (0.0, -(opening + slab), half_t)),
        Box((slab, opening, half_t), (opening + slab, 0.0, half_t)),
        Box((slab, opening, half_t), (-(opening + slab), 0.0, half_t)),
    ]
    inner = hole_diameter_m / 2
    radial_half = (RING_OUTER_M - inner) / 2
    tangential_half = RING_OUTER_M * math.tan(math.pi / HOLE_SIDES) * 1.05
    for side in range(HOLE_SIDES):
        angle = 2 * math.pi * side / HOLE_SIDES
        centre = inner + radial_half
        quaternion = (0.0, 0.0, math.sin(angle / 2), math.cos(angle / 2))
        boxes.append(
            Box(
                (radial_half, tangential_half, half_t),
                (centre * math.cos(angle), centre * math.sin(angle), half_t),
                quaternion,
            )
        )
    return boxes


@dataclass(frozen=True)
class Sample:
    """One servo-rate sample of what the cell's sensors report."""

    time_s: float
    joint_position: Array
    joint_velocity: Array
    joint_effort: Array
    force_n: Array
    tip_position_m: Array


class PegScene:
    """The cell: simulation, arm, wrist F/T sensor, plate; one instance per process or trial."""

    def __init__(
        self,
        *,
        seed: int = 0,
        gui: bool = False,
        hole_diameter_m: float = HOLE_DIAMETER_M,
        contact_stiffness_n_m: float = CONTACT_STIFFNESS_N_M,
    ) -> None:
        """``contact_stiffness_n_m``: the peg's contacts per point, the damping scaled with its
        square root from ``CONTACT_DAMPING_N_S_M`` (the same damping ratio)."""
        self.sim = Simulation(dt_s=PHYSICS_DT_S, seed=seed, gui=gui)
        self.robot = self.sim.load_urdf(robot_urdf())
        self.arm = PositionControlledArm(self.sim, self.robot, JOINT_NAMES)
        self.tip = self.arm.link(TIP_LINK)
        self.peg = self.arm.link("peg_link")
        self.force_sensor = ForceTorqueSensor(self.sim, self.robot, self.arm.link("peg_link"))
        self.joint_sensor = JointStateSensor(self.sim, self.robot, self.arm.joints)
        self.hole_diameter_m = hole_diameter_m
        self.plate = self.sim.static_compound(plate_boxes(hole_diameter_m), friction=FRICTION)
        self.sim.set_friction(self.robot, self.peg, FRICTION)
        damping = CONTACT_DAMPING_N_S_M * math.sqrt(contact_stiffness_n_m / CONTACT_STIFFNESS_N_M)
        self.sim.set_contact_compliance(self.robot, self.peg, contact_stiffness_n_m, damping)
        self.hole_xy_m = np.array(ORIGINAL_HOLE_XY_M)
        self.hole_rotation = Rotation.identity()
        self.place_hole(self.hole_xy_m)
        self._forces: deque[float] = deque(maxlen=max(1, round(FORCE_FILTER_S / PHYSICS_DT_S)))
        self.stopped = False
        self.peak_force_n = 0.0
        self.recorded: list[Sample] | None = None
        """Every servo period's sample while a trial is recorded (None: not recording)."""

    def close(self) -> None:
        self.sim.close()

    def place_hole(self, xy_m: Array, tilt_deg: float = 0.0, towards_deg: float = 0.0) -> None:
        """Move the plate so its hole's top is centred at ``xy_m``; with ``tilt_deg``, the
        plate turns about that point so the hole's axis leans ``tilt_deg`` from vertical,
        its top towards the azimuth ``towards_deg`` (world, from x)."""
        self.hole_xy_m = np.asarray(xy_m, dtype=np.float64)
        azimuth = math.radians(towards_deg)
        axis = np.array([-math.sin(azimuth), math.cos(azimuth), 0.0])  # horizontal, ⊥ azimuth
        self.hole_rotation = Rotation.from_rotvec(math.radians(tilt_deg) * axis)
        top = np.array([*self.hole_xy_m, PLATE_TOP_Z_M])
        origin = top + self.hole_rotation.apply([0.0, 0.0, -PLATE_TOP_Z_M])
        self.sim.move_body(self.plate, tuple(origin), tuple(self.hole_rotation.as_quat()))

    def tip_pose(self) -> tuple[Array, Array]:
        return self.arm.link_pose(self.tip)

    def ik(
        self,
        tip_position_m: Array | Sequence[float],
        quaternion: Array | Sequence[float] = TOOL_DOWN_XYZW,
        rest: Array | Sequence[float] = HOME_JOINTS_RAD,
    ) -> Array:
        """Joint angles putting the peg tip at a pose (offline IK)."""
        return self.arm.inverse_kinematics(
            self.tip, np.asarray(tip_position_m), np.asarray(quaternion), rest=np.asarray(rest)
        )

    def start_at(self, joints: Array) -> None:
        """Teleport the arm to ``joints`` at rest and tare the force sensor there."""
        self.arm.reset(joints)
        self.arm.command(joints)
        self.sim.step(10)
        self.force_sensor.tare()
        self._forces.clear()
        self.stopped = False
        self.peak_force_n = 0.0

    def sense(self) -> Sample:
        state = self.joint_sensor.read()
        force, _ = self.force_sensor.read()
        return Sample(
            self.sim.time_s, state.position, state.velocity, state.effort, force, self.tip_pose()[0]
        )

    def servo(self, target: Array, velocity: Array, next_target: Array | None = None) -> None:
        """One servo period: interpolate towards the target(s) at 1 kHz, watching the force."""
        steps = max(1, round(1.0 / SERVO_RATE_HZ / PHYSICS_DT_S))
        start = self.arm.positions() if next_target is None else target
        end = target if next_target is None else next_target
        for step in range(1, steps + 1):
            if self.stopped:
                self.arm.hold()
            else:
                self.arm.command(start + (end - start) * step / steps, velocity)
            self.sim.step()
            force = float(np.linalg.norm(self.force_sensor.read()[0]))
            self._forces.append(force)
            filtered = sum(self._forces) / len(self._forces)
            self.peak_force_n = max(self.peak_force_n, filtered)
            if filtered > PROTECTIVE_STOP_N and not self.stopped:
                self.stopped = True
        if self.recorded is not None:
            self.recorded.append(self.sense())

    def inserted(self) -> bool:
        """The peg tip is at least the insertion depth below the top face, inside the hole
        (both in the hole's frame: along and across its axis)."""
        top = np.array([*self.hole_xy_m, PLATE_TOP_Z_M])
        tip = self.hole_rotation.inv().apply(self.tip_pose()[0] - top)
        lateral = float(np.linalg.norm(tip[:2]))
        return tip[2] <= -INSERTION_DEPTH_M and lateral < self.hole_diameter_m / 2
