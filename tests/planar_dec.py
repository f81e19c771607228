"""A contact-driven DEC on a scene, for tests of its rules on small cases: the stage's limits
of the shipped cell, its 240 Hz control step and the scene's contact stiffness, the belief
exactly the nominal placement."""

from __future__ import annotations

import numpy as np
from hds_tasks.planar.calibration import CellModel
from hds_tasks.planar.contact_driven import ContactDrivenController
from hds_tasks.planar.force_replay import planar_force_controller

from hds.spec.scene import SceneSpec

LIMITS = np.array([0.08, 0.08, 1.0])
"""The stage's speed limits (m/s, m/s, rad/s)."""


def contact_dec(scene: SceneSpec) -> ContactDrivenController:
    """The contact-driven DEC of ``scene`` with no demonstrated segments."""
    return ContactDrivenController(
        [],
        model=CellModel(scene, {}),
        controller=planar_force_controller(LIMITS, 1 / 240, 30.0, scene.contact_stiffness_n_m),
        max_velocity=LIMITS,
    )
