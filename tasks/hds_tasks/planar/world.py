"""A declared planar cell in PyBullet: the stage holding the moving part, the fixed parts each
standing on a force sensor, and the compliant joint as a spring.

The stage is a fixed-base chain — prismatic x, prismatic y, revolute z, the moving part, and the
compliant part on a prismatic joint — driven by ``VELOCITY_CONTROL`` with force limits, which
keeps the motion in the plane (DESIGN §7). The compliant joint's motor is disabled and the
spring force ``F0 + k q + c q̇`` applied with ``TORQUE_CONTROL`` every step (a position motor is
no spring). Each fixed part hangs from the world on a fixed joint whose force-torque sensor is
its load cell; its reading is averaged over the scene's ``force_filter_s`` (an anti-aliasing
filter ahead of the 48 Hz process monitor). Polygons are cut into convex pieces
(:mod:`hds.planar.decompose`): rectangles as boxes, other pieces as convex meshes inset by the
mesh collision margin. The URDF and mesh files
are written once per geometry, atomically, to the temporary folder. The simulator's contact list
serves only as ground truth.
"""

from __future__ import annotations

import hashlib
import math
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from hds.contacts import ContactFormation
from hds.io import write_atomic
from hds.planar import Part, Pose2
from hds.planar.contacts import vertex_edge_distances
from hds.planar.decompose import as_rectangle, convex_pieces, inset_at_most
from hds.sim import ForceTorqueSensor, JointStateSensor, LinkPoseSensor, Simulation
from hds.spec.scene import SceneSpec
from hds_tasks.planar.cell import COLLISION_ROUNDING_M, Array, PlanarCell, PlanarSample

HEIGHT_M = 0.05
"""Height of the plane of motion above the world origin."""
MESH_INSET_M = COLLISION_ROUNDING_M
"""How far convex mesh pieces are inset: by the collision margin PyBullet gives a convex mesh
loaded from URDF (1 mm; ``changeDynamics(collisionMargin=...)`` changes it for a body's base
only, not for the links parts are). The margin dilates the inset piece by 1 mm all round, so
every face collides where the polygon has it (a clearance between two faces is simulated as
declared, however small) and only the corners are rounded, by the margin (ψ allows for it:
:data:`hds_tasks.planar.cell.COLLISION_ROUNDING_M`). Rectangles are exact boxes."""
GROUND_TRUTH_DISTANCE_M = 1e-4
MOVING_FRICTION = 1.0
"""PyBullet's contact friction is the product of the two bodies' coefficients (measured: 0.3,
0.5, 0.8 set on both gave 0.09, 0.25, 0.64). The moving part's links carry 1 and each fixed part
its declared coefficient, so the simulated coefficient is the declared one."""
SLIDER_MASS_KG = 0.05


def _inertia(vertices: Array, mass_kg: float) -> tuple[Array, float]:
    """Centroid and polar moment of inertia about it of a uniform polygon."""
    x, y = vertices[:, 0], vertices[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area = cross.sum() / 2
    centroid = np.array([((x + xn) * cross).sum(), ((y + yn) * cross).sum()]) / (6 * area)
    polar = ((x * x + x * xn + xn * xn + y * y + y * yn + yn * yn) * cross).sum() / 12
    polar_centroid = polar - area * float(centroid @ centroid)
    return centroid, mass_kg * polar_centroid / area


def _obj(piece: Array, thickness_m: float) -> str:
    """A convex prism as Wavefront OBJ text."""
    half = thickness_m / 2
    n = len(piece)
    lines = [f"v {x:.9g} {y:.9g} {z:.9g}" for z in (-half, half) for x, y in piece]
    lines.append("f " + " ".join(str(i + 1) for i in reversed(range(n))))
    lines.append("f " + " ".join(str(n + i + 1) for i in range(n)))
    lines += [f"f {i + 1} {(i + 1) % n + 1} {n + (i + 1) % n + 1} {n + i + 1}" for i in range(n)]
    return "\n".join(lines) + "\n"


class _Files:
    """URDF and mesh files of one geometry, in a folder named by their content."""

    def __init__(self, key: str) -> None:
        digest = hashlib.sha256(key.encode()).hexdigest()[:16]
        self.folder = Path(tempfile.gettempdir()) / f"hds-planar-{digest}"
        self.folder.mkdir(exist_ok=True)

    def write(self, name: str, text: str) -> Path:
        path = self.folder / name
        if not path.exists() or path.read_text() != text:  # atomic: parallel cells
            write_atomic(path, text)
        return path


def _collisions(vertices: Array, thickness_m: float, files: _Files, stem: str) -> str:
    """URDF collision (and visual) elements of a polygon: boxes and inset convex meshes."""
    elements = []
    for index, piece in enumerate(convex_pieces(vertices)):
        rectangle = as_rectangle(piece)
        if rectangle is not None:
            (cx, cy), (hx, hy), angle = (
                rectangle.centre_m,
                rectangle.half_extents_m,
                rectangle.angle_rad,
            )
            origin = f'<origin xyz="{cx:.9g} {cy:.9g} 0" rpy="0 0 {angle:.9g}"/>'
            geometry = f'<box size="{2 * hx:.9g} {2 * hy:.9g} {thickness_m:.9g}"/>'
        else:
            shrunk, _ = inset_at_most(piece, MESH_INSET_M)  # a sliver: as much as it takes
            path = files.write(f"{stem}-{index}.obj", _obj(shrunk, thickness_m))
            origin, geometry = "", f'<mesh filename="{path}"/>'
        elements.append(f"<collision>{origin}<geometry>{geometry}</geometry></collision>")
        elements.append(f"<visual>{origin}<geometry>{geometry}</geometry></visual>")
    return "\n    ".join(elements)


def _inertial(vertices: Array, mass_kg: float) -> str:
    centroid, izz = _inertia(vertices, mass_kg)
    return (
        f'<inertial><origin xyz="{centroid[0]:.9g} {centroid[1]:.9g} 0"/><mass value="{mass_kg}"/>'
        f'<inertia ixx="{izz:.9g}" ixy="0" ixz="0" iyy="{izz:.9g}" iyz="0" izz="{izz:.9g}"/>'
        "</inertial>"
    )


def stage_urdf(scene: SceneSpec, files: _Files) -> Path:
    """The stage chain holding the moving part (and its compliant part)."""
    robot, moving = scene.robot, scene.moving
    body = np.asarray(moving.vertices, dtype=np.float64)
    slider = (
        f'<inertial><mass value="{SLIDER_MASS_KG}"/><inertia ixx="1e-5" ixy="0" ixz="0" '
        'iyy="1e-5" iyz="0" izz="1e-5"/></inertial>'
    )
    linear = f'effort="{robot.max_force_n}" velocity="{robot.max_speed_m_s}"'
    compliant = ""
    if moving.compliant is not None:
        part = moving.compliant
        outline = np.asarray(part.vertices, dtype=np.float64)
        compliant = f"""
  <joint name="compliant" type="prismatic"><parent link="moving"/><child link="compliant"/>
    <axis xyz="{part.axis[0]:.9g} {part.axis[1]:.9g} 0"/>
    <limit lower="0" upper="{part.stroke_m}" effort="1000" velocity="10"/></joint>
  <link name="compliant">{_inertial(outline, part.mass_kg)}
    {_collisions(outline, scene.thickness_m, files, "compliant")}
  </link>"""
    text = f"""<?xml version="1.0"?>
<robot name="planar-stage">
  <link name="world"/>
  <joint name="x" type="prismatic"><parent link="world"/><child link="slider_x"/>
    <axis xyz="1 0 0"/><limit lower="-5" upper="5" {linear}/></joint>
  <link name="slider_x">{slider}</link>
  <joint name="y" type="prismatic"><parent link="slider_x"/><child link="slider_y"/>
    <axis xyz="0 1 0"/><limit lower="-5" upper="5" {linear}/></joint>
  <link name="slider_y">{slider}</link>
  <joint name="theta" type="continuous"><parent link="slider_y"/><child link="moving"/>
    <axis xyz="0 0 1"/><limit effort="{robot.max_torque_nm}" velocity="{robot.max_rate_rad_s}"/>
  </joint>
  <link name="moving">{_inertial(body, moving.mass_kg)}
    {_collisions(body, scene.thickness_m, files, "moving")}
  </link>{compliant}
</robot>
"""
    return files.write("stage.urdf", text)


def fixture_urdf(scene: SceneSpec, index: int, files: _Files) -> Path:
    """A fixed part hanging from the world on its load cell (a fixed joint)."""
    part = scene.fixed[index]
    outline = np.asarray(part.vertices, dtype=np.float64)
    text = f"""<?xml version="1.0"?>
<robot name="fixed-{index}">
  <link name="world"/>
  <joint name="load_cell" type="fixed"><parent link="world"/><child link="part"/></joint>
  <link name="part">{_inertial(outline, 1.0)}
    {_collisions(outline, scene.thickness_m, files, f"fixed{index}")}
  </link>
</robot>
"""
    return files.write(f"fixed-{index}.urdf", text)


class PlanarWorld:
    """The simulated cell; one instance per trial or worker process."""

    def __init__(
        self,
        scene: SceneSpec,
        *,
        seed: int = 0,
        randomise: bool = False,
        noise_seed: int | None = None,
        offsets_m: Mapping[str, Sequence[float]] | None = None,
        gui: bool = False,
    ) -> None:
        """``randomise`` draws friction, placement errors of the fixed parts and actuation noise
        from ``seed`` within the scene's ``variation``; ``offsets_m`` (``(dx, dy)`` per part)
        places the parts instead. ``noise_seed`` gives the actuation noise its own stream.
        :attr:`cell` is the cell as it is (the simulator's truth): what the robot knows of it
        is :mod:`hds_tasks.planar.calibration`'s."""
        self.scene = scene
        self.sim = Simulation(dt_s=scene.physics_dt_s, seed=seed, gui=gui)
        rng = self.sim.rng
        variation = scene.variation
        self.friction = float(rng.uniform(*variation.friction)) if randomise else scene.friction
        error = variation.placement_error_m
        offsets = {
            part.name: rng.uniform(-error, error, 2) if randomise else np.zeros(2)
            for part in scene.fixed
        }
        if offsets_m is not None:
            offsets = {name: np.asarray(offsets_m.get(name, (0.0, 0.0))) for name in offsets}
        self.actuation_noise = variation.actuation_noise if randomise else 0.0
        self.cell = PlanarCell(scene, offsets)
        files = _Files(scene.model_dump_json())
        self.robot = self.sim.load_urdf(stage_urdf(scene, files), position_m=(0.0, 0.0, HEIGHT_M))
        names = self.sim.joint_indices(self.robot)
        self.drive = [names["x"], names["y"], names["theta"]]
        self.compliant = names.get("compliant")
        joints = list(self.drive)
        if self.compliant is not None:
            self.sim.release_joint(self.robot, self.compliant)
            joints.append(self.compliant)
        for link in [names["theta"], *([self.compliant] if self.compliant is not None else [])]:
            self.sim.set_friction(self.robot, link, MOVING_FRICTION)
            if scene.contact_stiffness_n_m is not None:
                self.sim.set_contact_compliance(
                    self.robot, link, scene.contact_stiffness_n_m, scene.contact_damping_n_s_m
                )
        self.fixtures: dict[str, int] = {}
        for index, part in enumerate(scene.fixed):
            body = self.sim.load_urdf(
                fixture_urdf(scene, index, files), position_m=(*offsets[part.name], HEIGHT_M)
            )
            friction = part.friction if part.friction is not None else self.friction
            self.sim.set_friction(body, 0, friction)
            self.fixtures[part.name] = body
        self.force_sensors = {
            name: ForceTorqueSensor(self.sim, body, 0) for name, body in self.fixtures.items()
        }
        self.pose_sensor = LinkPoseSensor(self.sim, self.robot, names["theta"])
        self.joint_sensor = JointStateSensor(self.sim, self.robot, joints)
        self.velocity = np.zeros(3)
        robot = scene.robot
        self.drive_limits = np.array([robot.max_force_n, robot.max_force_n, robot.max_torque_nm])
        self.force_limits = self.drive_limits.copy()
        self.max_velocity = np.array(
            [robot.max_speed_m_s, robot.max_speed_m_s, robot.max_rate_rad_s]
        )
        self._noise = self.sim.rng if noise_seed is None else np.random.default_rng(noise_seed)
        window = max(1, round(scene.force_filter_s / scene.physics_dt_s))
        self._force_window = np.zeros((window, len(self.force_sensors), 2))
        self._force_samples = 0
        spring = scene.moving.compliant
        self._spring = (
            None
            if spring is None
            else (spring.preload_n, spring.stiffness_n_m, spring.damping_n_s_m)
        )

    @property
    def fixed_parts(self) -> list[Part]:
        return self.cell.fixed

    def offsets_m(self) -> dict[str, list[float]]:
        return self.cell.offsets_m()

    def close(self) -> None:
        self.sim.close()

    def reset(self, pose: Pose2, compression_m: float = 0.0) -> None:
        """Teleport the moving part (for setting up a trial)."""
        for joint, value in zip(self.drive, (pose.x_m, pose.y_m, pose.theta_rad), strict=True):
            self.sim.reset_joint(self.robot, joint, value)
        if self.compliant is not None:
            self.sim.reset_joint(self.robot, self.compliant, compression_m)
        self.velocity = np.zeros(3)
        self._force_samples = 0

    def command(
        self, velocity: Array, force_limit_n: float | Sequence[float] | Array | None = None
    ) -> None:
        """Stage velocity ``(vx m/s, vy m/s, ω rad/s)`` until the next command; the linear axes
        push with at most ``force_limit_n`` (one limit, or one per axis x, y; default: the
        stage's limit)."""
        self.velocity = np.clip(
            np.asarray(velocity, dtype=np.float64), -self.max_velocity, self.max_velocity
        )
        self.force_limits = self.drive_limits.copy()
        if force_limit_n is not None:
            self.force_limits[:2] = np.minimum(
                np.broadcast_to(force_limit_n, 2), self.drive_limits[:2]
            )

    def step(self, count: int = 1) -> float:
        for _ in range(count):
            velocity = self.velocity
            if self.actuation_noise:
                velocity = velocity * (1 + self._noise.normal(0.0, self.actuation_noise, 3))
            self.sim.drive_velocities(
                self.robot, self.drive, velocity.tolist(), self.force_limits.tolist()
            )
            if self._spring is not None and self.compliant is not None:
                preload, stiffness, damping = self._spring
                q, qd = self.sim.joint_state(self.robot, self.compliant)
                self.sim.apply_joint_force(
                    self.robot, self.compliant, -(preload + stiffness * q + damping * qd)
                )
            self.sim.step()
            if len(self._force_window) > 1:
                self._record_forces()
        return self.sim.time_s

    def _readings(self) -> Array:
        return np.array([sensor.read()[0][:2] for sensor in self.force_sensors.values()])

    def _record_forces(self) -> None:
        self._force_window[self._force_samples % len(self._force_window)] = self._readings()
        self._force_samples += 1

    def _forces(self) -> Array:
        """Each fixed part's horizontal force, averaged over the filter window."""
        if len(self._force_window) == 1:
            return self._readings()
        if self._force_samples == 0:
            self._record_forces()
        filled = min(self._force_samples, len(self._force_window))
        mean: Array = self._force_window[:filled].mean(axis=0)
        return mean

    def sense(self) -> PlanarSample:
        joints = self.joint_sensor.read()
        position, quaternion = self.pose_sensor.read()
        x, y, z, w = quaternion
        theta = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
        forces = {
            name: (float(force[0]), float(force[1]))
            for name, force in zip(self.force_sensors, self._forces(), strict=True)
        }
        compression = float(joints.position[3]) if self.compliant is not None else 0.0
        pose = Pose2(float(position[0]), float(position[1]), theta)
        return PlanarSample(self.sim.time_s, pose, compression, forces)

    def ground_truth_formation(self, sample: PlanarSample) -> ContactFormation:
        """The formation from the simulator's contact list (distance ≤ 0.1 mm), each contact
        point named by the nearest vertex and the edge of the other part nearest to it."""
        moving = self.cell.moving_parts(sample.pose, sample.compression_m)
        fixed = {part.name: part for part in self.cell.fixed}
        body_names = {body: name for name, body in self.fixtures.items()}
        pairs = set()
        for contact in self.sim.contacts(self.robot):
            if contact.distance_m > GROUND_TRUTH_DISTANCE_M or contact.body_b not in body_names:
                continue
            part = moving[1] if contact.link_a == self.compliant else moving[0]
            support = fixed[body_names[contact.body_b]]
            pairs.add(nearest_pair(np.array(contact.position_on_a_m[:2]), part, support))
        return ContactFormation.of(pairs)


def _segment_distances(point: Array, part: Part) -> Array:
    """The distance of ``point`` from each edge of ``part``."""
    distances: Array = vertex_edge_distances(
        point[None, :], part.world_vertices(), part.polygon.edges
    )[:, 0]
    return distances


def _feature_vertex(point: Array, part: Part) -> tuple[float, int]:
    """The vertex of ``part`` a point on (or near) its outline belongs to, and its distance: the
    nearer end of the outline edge the point lies on. Not merely the nearest vertex: a convex
    piece of a non-convex part touches with corners that are no vertex of the part (where it
    was cut), and the nearest vertex to such a corner can be across the part (the inner corner
    of an L above its foot)."""
    corners = part.world_vertices()
    i, j = part.polygon.edges[int(np.argmin(_segment_distances(point, part)))]
    ends = [(float(np.linalg.norm(corners[k] - point)), k) for k in (i, j)]
    return min(ends)


def nearest_pair(point: Array, a: Part, b: Part) -> tuple[str, str]:
    """The vertex (of either part) a contact point belongs to, and the other part's edge
    nearest to that vertex."""
    candidates = [
        (*_feature_vertex(point, vertex_part), vertex_part, edge_part)
        for vertex_part, edge_part in ((a, b), (b, a))
    ]
    _, index, vertex_part, edge_part = min(candidates, key=lambda candidate: candidate[0])
    vertex = vertex_part.world_vertices()[index]
    edge = edge_part.polygon.edge_labels[int(np.argmin(_segment_distances(vertex, edge_part)))]
    return vertex_part.polygon.vertex_labels[index], edge


def start_poses(scene: SceneSpec, rng: np.random.Generator, count: int) -> list[Pose2]:
    """``count`` start poses: the start pose, or draws from the start region."""
    start = scene.start
    if start.pose is not None:
        return [Pose2(*start.pose.as_tuple())] * count
    region = start.region
    if region is None:
        raise ValueError("a start is a pose or a region (validated on load)")
    poses = []
    for _ in range(count):
        x = float(rng.uniform(*region.x_m))
        y = float(rng.uniform(*region.y_m))
        theta = math.radians(float(rng.uniform(*region.theta_deg)))
        poses.append(Pose2(x, y, theta))
    return poses
