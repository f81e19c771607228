"""The UR5 with a wrist force-torque sensor and a 10.2 mm peg, as one URDF.

Source: the UR5 description (``ur5_robot.urdf``, Universal Robots' kinematic and inertial
parameters) shipped by the ``example-robot-data`` package; its ``package://`` mesh paths are
resolved to the installed files. Added to it: a fixed joint ``ft_sensor_joint`` at the tool flange
(``tool0``) carrying the peg, so the sensor sees every contact load on the peg, and a frame
``peg_tip`` at the peg's end. The tool's z axis points out of the flange, along the peg.
"""

from __future__ import annotations

import hashlib
import tempfile
from importlib.metadata import PackageNotFoundError, distribution
from pathlib import Path

from hds.errors import PluginError

JOINT_NAMES = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
PEG_DIAMETER_M = 0.0102
PEG_LENGTH_M = 0.08
PEG_MASS_KG = 0.05
FT_JOINT = "ft_sensor_joint"
TIP_LINK = "peg_tip"
PACKAGE_PREFIX = "package://example-robot-data/"

_PEG = f"""
  <joint name="{FT_JOINT}" type="fixed">
    <parent link="tool0"/>
    <child link="peg_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="peg_link">
    <inertial>
      <mass value="{PEG_MASS_KG}"/>
      <origin xyz="0 0 {PEG_LENGTH_M / 2}"/>
      <inertia ixx="2.7e-5" ixy="0" ixz="0" iyy="2.7e-5" iyz="0" izz="6.5e-7"/>
    </inertial>
    <visual>
      <origin xyz="0 0 {PEG_LENGTH_M / 2}"/>
      <geometry><cylinder radius="{PEG_DIAMETER_M / 2}" length="{PEG_LENGTH_M}"/></geometry>
      <material name="peg"><color rgba="0.85 0.55 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 {PEG_LENGTH_M / 2}"/>
      <geometry><cylinder radius="{PEG_DIAMETER_M / 2}" length="{PEG_LENGTH_M}"/></geometry>
    </collision>
  </link>
  <joint name="peg_tip_joint" type="fixed">
    <parent link="peg_link"/>
    <child link="{TIP_LINK}"/>
    <origin xyz="0 0 {PEG_LENGTH_M}" rpy="0 0 0"/>
  </joint>
  <link name="{TIP_LINK}">
    <inertial><mass value="0.001"/><inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0"
      izz="1e-9"/></inertial>
  </link>
"""


def example_robot_data_root() -> Path:
    """The installed ``share/example-robot-data`` folder."""
    try:
        root = Path(
            str(
                distribution("example-robot-data").locate_file(
                    "cmeel.prefix/share/example-robot-data"
                )
            )
        )
    except PackageNotFoundError:
        raise PluginError(
            "the peg-in-hole task needs the 'example-robot-data' package: "
            "pip install example-robot-data"
        ) from None
    if not (root / "robots" / "ur_description" / "urdf" / "ur5_robot.urdf").exists():
        raise PluginError(f"example-robot-data at {root} has no UR5 description")
    return root


def robot_urdf() -> Path:
    """Write (once per content) the UR5-with-peg URDF to a cache folder; return its path."""
    root = example_robot_data_root()
    source = (root / "robots" / "ur_description" / "urdf" / "ur5_robot.urdf").read_text()
    text = source.replace(PACKAGE_PREFIX, f"{root}/").replace("</robot>", _PEG + "</robot>")
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    path = Path(tempfile.gettempdir()) / f"hds-ur5-peg-{digest}.urdf"
    if not path.exists():
        from hds.io import write_atomic

        write_atomic(path, text)
    return path
