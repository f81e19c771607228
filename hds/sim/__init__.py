"""A task-agnostic PyBullet layer: simulations, sensors, arms, contacts and rendering.

This package is the only place in hds that imports :mod:`pybullet`. Each :class:`Simulation` owns
its own physics client (DIRECT by default, so two can run in one process), a fixed time step and
a seeded random generator, so a run is reproducible bit for bit. Quaternions are (x, y, z, w) as in
PyBullet; positions are metres, forces newtons, times seconds.
"""

from hds.sim.quiet import import_pybullet_quietly

import_pybullet_quietly()  # before any module below imports it

from hds.sim.arm import PositionControlledArm  # noqa: E402
from hds.sim.render import Camera, render_png, write_gif  # noqa: E402
from hds.sim.sensors import ForceTorqueSensor, JointStateSensor, LinkPoseSensor  # noqa: E402
from hds.sim.world import Box, Contact, Simulation  # noqa: E402

__all__ = [
    "Box",
    "Camera",
    "Contact",
    "ForceTorqueSensor",
    "JointStateSensor",
    "LinkPoseSensor",
    "PositionControlledArm",
    "Simulation",
    "render_png",
    "write_gif",
]
