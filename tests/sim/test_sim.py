"""The PyBullet layer: reproducibility, sensors, arm kinematics, rendering."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from hds.figures import lettering_px
from hds.sim import Camera, ForceTorqueSensor, Simulation, render_png, write_gif
from hds.sim.render import capture

URDF = """<?xml version="1.0"?>
<robot name="pendulum">
  <link name="base"><inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0"
    izz="0"/></inertial></link>
  <joint name="hinge" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="50" velocity="5"/></joint>
  <link name="arm"><inertial><origin xyz="0 0 0.25"/><mass value="1"/><inertia ixx="0.02"
    ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 0.25"/><geometry><box size="0.02 0.02 0.5"/></geometry>
    </collision></link>
  <joint name="wrist" type="fixed"><parent link="arm"/><child link="tool"/>
    <origin xyz="0 0 0.5"/></joint>
  <link name="tool"><inertial><mass value="0.2"/><inertia ixx="1e-4" ixy="0" ixz="0"
    iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <collision><geometry><sphere radius="0.03"/></geometry></collision></link>
</robot>
"""


@pytest.fixture
def pendulum(tmp_path: Path) -> Path:
    path = tmp_path / "pendulum.urdf"
    path.write_text(URDF)
    return path


def _swing(urdf: Path, seed: int) -> np.ndarray:
    from hds.sim import PositionControlledArm

    with Simulation(dt_s=1e-3, seed=seed) as sim:
        body = sim.load_urdf(urdf, position_m=(0, 0, 1.0))
        arm = PositionControlledArm(sim, body, ["hinge"])
        arm.reset(np.array([0.3 + sim.rng.uniform(-0.1, 0.1)]))
        trace = []
        for k in range(300):
            arm.command(np.array([np.sin(k / 50)]))
            sim.step()
            trace.append(arm.positions()[0])
        return np.array(trace)


def test_two_clients_in_one_process_are_reproducible_bit_for_bit(pendulum: Path) -> None:
    first, second = _swing(pendulum, 3), _swing(pendulum, 3)
    assert np.array_equal(first, second)
    assert not np.array_equal(first, _swing(pendulum, 4))


def test_force_torque_sensor_reads_external_load_in_world_frame(pendulum: Path) -> None:
    from hds.sim import PositionControlledArm

    with Simulation() as sim:
        body = sim.load_urdf(pendulum, position_m=(0, 0, 1.0))
        arm = PositionControlledArm(sim, body, ["hinge"])
        sensor = ForceTorqueSensor(sim, body, arm.link("tool"))
        arm.reset(np.array([np.pi / 2]))  # arm horizontal: the tool frame is rotated 90°
        arm.command(np.array([np.pi / 2]))
        sim.step(200)
        force, _ = sensor.read()  # untared: the tool's weight is an external load downwards
        np.testing.assert_allclose(force, [0.0, 0.0, -0.2 * 9.81], atol=0.02)
        sensor.tare()
        sim.step(5)
        assert np.linalg.norm(sensor.read()[0]) < 0.02


def test_arm_ik_reaches_a_pose_and_tracks_a_path(pendulum: Path) -> None:
    from hds.sim import PositionControlledArm

    with Simulation() as sim:
        body = sim.load_urdf(pendulum, position_m=(0, 0, 1.0))
        arm = PositionControlledArm(sim, body, ["hinge"])
        tool = arm.link("tool")
        arm.reset(np.array([0.4]))
        position, quaternion = arm.link_pose(tool)
        arm.reset(np.array([0.0]))
        q = arm.inverse_kinematics(tool, position, quaternion, rest=np.array([0.1]))
        assert q[0] == pytest.approx(0.4, abs=1e-4)
        assert arm.positions()[0] == pytest.approx(0.0)  # IK restored the state
        with pytest.raises(ValueError, match="joints"):
            PositionControlledArm(sim, body, ["elbow"])


def test_rendering_writes_png_and_gif(pendulum: Path, tmp_path: Path) -> None:
    with Simulation() as sim:
        sim.load_urdf(pendulum, position_m=(0, 0, 1.0))
        camera = Camera(target_m=(0, 0, 1.2), distance_m=1.5, width_px=96, height_px=72)
        image = capture(sim, camera)
        assert image.shape == (72, 96, 3) and image.std() > 0
        render_png(sim, tmp_path / "scene.png", camera)
        write_gif([image, image[::-1]], tmp_path / "run.gif")
    assert (tmp_path / "scene.png").read_bytes()[:4] == b"\x89PNG"
    assert lettering_px((tmp_path / "scene.png").read_bytes()) == math.inf  # a camera: no text
    assert (tmp_path / "run.gif").read_bytes()[:3] == b"GIF"


def test_only_hds_sim_imports_pybullet() -> None:
    root = Path(__file__).resolve().parents[2] / "hds"
    users = {
        p.relative_to(root).parts[0]
        for p in root.rglob("*.py")
        if "import pybullet" in p.read_text()
    }
    assert users == {"sim"}


def test_importing_the_simulator_prints_nothing() -> None:
    """PyBullet's build-time banner (written from C on stderr) is not shown on every command."""
    import subprocess
    import sys

    done = subprocess.run(
        [sys.executable, "-c", "import hds.sim, pybullet"], capture_output=True, text=True
    )
    assert done.returncode == 0 and done.stderr == "" and done.stdout == ""
