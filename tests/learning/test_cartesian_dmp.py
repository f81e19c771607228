"""The Cartesian DMP: positions and unit quaternions."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from hds.learning.cartesian_dmp import fit_cartesian
from hds.learning.dmp import DmpFitError


def _pose_demo():
    t = np.linspace(0, 2, 800)
    s = t / 2
    mj = 10 * s**3 - 15 * s**4 + 6 * s**5
    position = np.stack(
        [0.3 * mj, 0.1 * mj + 0.02 * np.sin(2 * np.pi * s) ** 2, 0.5 - 0.2 * mj], axis=1
    )
    quaternion = Rotation.from_rotvec(np.stack([0.3 * mj, -0.2 * mj, 0.5 * mj], 1)).as_quat()
    return t, position, quaternion


def test_reproduces_position_and_orientation() -> None:
    t, position, quaternion = _pose_demo()
    pose = fit_cartesian([t], [position], [quaternion]).rollout()
    assert np.sqrt(np.mean((pose.position - position) ** 2)) < 1e-3
    error = Rotation.from_quat(pose.quaternion) * Rotation.from_quat(quaternion).inv()
    assert error.magnitude().max() < 5e-3
    assert np.allclose(np.linalg.norm(pose.quaternion, axis=1), 1.0)


def test_reaches_new_goal_poses() -> None:
    t, position, quaternion = _pose_demo()
    model = fit_cartesian([t], [position], [quaternion])
    goals = (
        np.array([[0.35, 0.1, 0.3], [0.2, -0.1, 0.35]]),
        Rotation.from_rotvec([[0.5, 0, 0.5], [0.0, 0.2, 0.1]]).as_quat(),
    )
    pose = model.rollout(goal=goals)
    assert pose.position.shape == (2, len(t), 3)
    np.testing.assert_allclose(pose.position[:, -1], goals[0], atol=2e-3)
    last = Rotation.from_quat(pose.quaternion[:, -1]) * Rotation.from_quat(goals[1]).inv()
    assert last.magnitude().max() < 5e-3


def test_non_unit_quaternions_are_rejected() -> None:
    t, position, quaternion = _pose_demo()
    with pytest.raises(DmpFitError, match="unit quaternions"):
        fit_cartesian([t], [position], [quaternion * 2])
