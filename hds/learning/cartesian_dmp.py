"""A Cartesian-space DMP: position as three DoFs of :mod:`hds.learning.dmp`, orientation as a
unit-quaternion DMP (Ude et al. 2014).

Quaternions are (x, y, z, w), scalar last, as in SciPy and PyBullet. For the orientation ``q`` with
goal ``g_q``, angular velocity ``ω`` (world frame) and ``η = τ ω``:

- ``τ η̇ = α_z (β_z · 2 log(g_q ∗ q̄) − η) + f(x)``
- ``τ q̇ = ½ η ∗ q``, integrated as ``q ← exp(dt/(2τ) · η) ∗ q``
- ``f(x) = Σ ψ_i w_i / Σ ψ_i · x`` (no goal scaling: rotations have no per-axis ``g − y0``
  that is safe to divide by).

Positions are metres, times seconds.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from hds.learning.alignment import stretch
from hds.learning.dmp import (
    ALPHA_Z,
    PHASE_AT_END,
    Demonstration,
    Dmp,
    DmpFitError,
    fit,
    kernels,
    regression_weights,
)

Array = NDArray[np.float64]


@dataclass(frozen=True)
class Pose:
    """Poses over time: positions (… × T × 3, m) and quaternions (… × T × 4, x y z w)."""

    time_s: Array
    position: Array
    quaternion: Array


def _angular_velocity(quaternion: Array, time_s: Array) -> Array:
    rotations = Rotation.from_quat(quaternion)
    steps = (rotations[1:] * rotations[:-1].inv()).as_rotvec() / np.diff(time_s)[:, None]
    omega = np.vstack([steps, steps[-1:]])
    return np.vstack([omega[:1], (omega[1:] + omega[:-1]) / 2])  # centred, same length


@dataclass(frozen=True)
class CartesianDmp:
    """Position DMP plus quaternion DMP sharing one phase."""

    position: Dmp
    orientation_weights: Array  # K × 3
    q0: Array
    q_goal: Array

    def rollout(
        self,
        start: tuple[Array, Array] | None = None,
        goal: tuple[Array, Array] | None = None,
        *,
        tau_s: float | None = None,
        dt_s: float | None = None,
    ) -> Pose:
        """Positions and orientations from ``start`` to ``goal`` (each ``(position, quaternion)``,
        optionally with a leading goal axis)."""
        p0, q0 = (self.position.y0, self.q0) if start is None else start
        pg, qg = (self.position.goal, self.q_goal) if goal is None else goal
        translation = self.position.rollout(p0, pg, tau_s=tau_s, dt_s=dt_s)
        tau = self.position.tau_s if tau_s is None else tau_s
        dt = self.position.dt_s if dt_s is None else dt_s
        time_s = translation.time_s
        q_goal = np.atleast_2d(np.asarray(qg, dtype=np.float64))
        q_start = np.broadcast_to(np.atleast_2d(np.asarray(q0, dtype=np.float64)), q_goal.shape)
        x = np.exp(-self.position.alpha_x * time_s / tau)
        forcing = self.position.basis(x) @ self.orientation_weights * x[:, None]  # T × 3
        alpha, beta = self.position.alpha_z, self.position.beta_z
        goal_rotation = Rotation.from_quat(q_goal)
        q = Rotation.from_quat(q_start)
        eta = np.zeros((len(q_goal), 3))
        out = np.empty((len(q_goal), len(time_s), 4))
        for k in range(len(time_s)):
            out[:, k] = q.as_quat()
            error = (goal_rotation * q.inv()).as_rotvec()  # rotvec = 2 log(g ∗ q̄)
            eta = eta + (alpha * (beta * error - eta) + forcing[k]) / tau * dt
            q = Rotation.from_rotvec(eta / tau * dt) * q
        batched = np.ndim(qg) == 2 or np.ndim(pg) == 2
        quaternion = out if batched else out[0]
        return Pose(time_s, translation.position, quaternion)


def fit_cartesian(
    time_s: Sequence[Array],
    positions: Sequence[Array],
    quaternions: Sequence[Array],
    *,
    n_kernels: int = 50,
    scaling: str = "per-dof",
    degenerate: Literal["raise", "unscaled"] = "raise",
) -> CartesianDmp:
    """Learn a Cartesian DMP from demonstrations (lists of times, T × 3 positions, T × 4 quats);
    several demonstrations are averaged after uniform stretching."""
    if not (len(time_s) == len(positions) == len(quaternions)) or not time_s:
        raise DmpFitError("give one time, position and quaternion array per demonstration")
    demos = [Demonstration(t, p) for t, p in zip(time_s, positions, strict=True)]
    position = fit(
        demos, n_kernels=n_kernels, scaling=scaling, degenerate=degenerate, names=("x", "y", "z")
    )
    alpha = ALPHA_Z
    beta = alpha / 4
    samples = int(np.median([len(t) for t in time_s]))
    targets = []
    for t, quaternion in zip(time_s, quaternions, strict=True):
        quaternion = np.asarray(quaternion, dtype=np.float64)
        norms = np.linalg.norm(quaternion, axis=1)
        if quaternion.shape[1:] != (4,) or np.any(np.abs(norms - 1) > 1e-3):
            raise DmpFitError("orientations must be unit quaternions (x, y, z, w), T × 4")
        tau = float(t[-1] - t[0])
        omega = _angular_velocity(quaternion, np.asarray(t))
        omega_dot = np.gradient(omega, t, axis=0)
        goal = Rotation.from_quat(quaternion[-1])
        error = (goal * Rotation.from_quat(quaternion).inv()).as_rotvec()
        targets.append(stretch(tau**2 * omega_dot - alpha * (beta * error - tau * omega), samples))
    f_target = np.mean(targets, axis=0)
    alpha_x = -np.log(PHASE_AT_END)
    centers, widths = kernels(n_kernels, alpha_x)
    x = np.exp(-alpha_x * np.linspace(0.0, 1.0, samples))
    weights = regression_weights(x, centers, widths, np.repeat(x[:, None], 3, axis=1), f_target)
    mean_quaternion = [
        Rotation.from_quat([np.asarray(q)[i] for q in quaternions]).mean().as_quat()
        for i in (0, -1)
    ]
    return CartesianDmp(position, weights, mean_quaternion[0], mean_quaternion[1])
