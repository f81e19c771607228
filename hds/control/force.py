"""The force/impedance controller behind the force DEC φ: one small QP per control step (CasADi).

The command is a velocity ``v`` in the task's command frame (a tool's linear velocity, a planar
stage's ``(vx, vy, ω)``). Every step a :class:`ForceReference` gives the nominal velocity
``v_nom`` (the replayed demonstration, a DMP rollout, a strategy's motion), the constrained
directions ``C`` (orthonormal rows), the target contact force ``f_d`` along them, a speed
cap and a force cap along them. With the measured applied force ``f`` (the force the robot
exerts on the environment, in the command frame), admittance dynamics give the velocity wanted
along ``C``: the nominal motion's component plus a force-error term::

    v_c = C v_nom + K_a (f_d − C f)                           (K_a in m/s per N)

and the controller solves::

    min_v  w_t ‖P (v − v_nom)‖² + w_f ‖C v − v_c‖² + w_s ‖v − v_prev‖²      P = I − CᵀC
    s.t.   |v| ≤ v_max,  |v − v_prev| ≤ a_max dt,  |C v| ≤ speed cap,
           |C f̂| ≤ f_cap ≤ f_max,   u·f̂ ≤ f_mag                (the force one step ahead)

    f̂ = f + k_e dt v + c_e (v − v_prev)

``k_e`` and ``c_e`` are estimates of the contact's stiffness and damping (the force read now
already holds ``c_e v_prev``); a reference may give ``k_e`` per normal (a contact through a
spring). For a stable force loop keep ``k_e·dt·K_a`` and ``c_e·K_a`` well
under 1: a command that reacts to force within one step, against a contact whose force is mostly
damping, oscillates at half the control rate. ``f_max`` caps the force along the reference's
normals; the optional ``f_mag`` (:attr:`ForceLimits.magnitude_n`) caps the whole applied force,
along the direction ``u = f/|f|`` it acts in now, so that loads the nominal motion builds in
the unconstrained directions (a tip dragged against a rim) are bounded too; that row is relaxed
to what the acceleration limit can reach, so it never makes a step infeasible by itself.
The QP is built once as a CasADi function of
its numeric data (the solver — DAQP, OSQP, qpOASES, … — chosen by name) and warm-started with
the previous command. A solution that is not finite or violates the constraints counts as a
solver failure: the controller then holds still for ``hold_steps`` and then backs off against
the pushing direction, records why in :attr:`ForceController.fallbacks`, and never returns NaN.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Literal, get_args

import numpy as np
from numpy.typing import NDArray

from hds.errors import UsageError

if TYPE_CHECKING:
    import casadi

Array = NDArray[np.float64]

Solver = Literal["daqp", "osqp", "qpoases", "proxqp", "highs"]
"""The QP solvers that ship with CasADi and suit the per-step problem (typed settings use this)."""
SOLVERS: tuple[str, ...] = get_args(Solver)
_SOLVER_OPTIONS: dict[str, dict[str, str | dict[str, float]]] = {
    "osqp": {"osqp": {"verbose": False, "eps_abs": 1e-7, "eps_rel": 1e-7}},
    "qpoases": {"printLevel": "none"},
    "highs": {"highs": {"output_flag": False}},
}
FEASIBILITY_TOLERANCE = 1e-6


@dataclass(frozen=True)
class ForceReference:
    """What one control step should do: the nominal motion, and the force along ``normals``."""

    nominal_velocity: Array  # (n,)
    normals: Array = field(default_factory=lambda: np.zeros((0, 0)))  # (m, n) orthonormal rows
    target_force_n: Array = field(default_factory=lambda: np.zeros(0))  # (m,)
    speed_limit: Array = field(default_factory=lambda: np.zeros(0))  # (m,) cap of |C v|
    force_limit_n: Array = field(default_factory=lambda: np.zeros(0))  # (m,) cap, or the limit
    magnitude_limit_n: float | None = None
    """This step's cap of the whole applied force's magnitude (with the controller's
    :attr:`ForceLimits.magnitude_n`, the lower of the two); None: the controller's."""
    stiffness_n_m: Array = field(default_factory=lambda: np.zeros(0))
    """(m,) the stiffness ``k_e`` met along each normal (a contact through a spring is softer
    than a rigid one); empty: the controller's ``stiffness_n_m`` along every normal."""


@dataclass(frozen=True)
class ForceLimits:
    """Limits of the command: velocity, acceleration (per command axis) and applied force."""

    velocity: Array
    acceleration: Array
    force_n: float
    """Cap of the applied force along the reference's normals."""
    magnitude_n: float | None = None
    """Cap of the magnitude of the whole applied force (every command axis); None: no cap
    beyond the normals'. Meaningful when the command axes share one unit (all linear)."""


@dataclass(frozen=True)
class Fallback:
    """A step where the QP failed and the safe command was sent instead."""

    time_s: float
    reason: str
    command: Array


class ForceController:
    """The per-step QP; see the module docstring for the problem it solves."""

    def __init__(
        self,
        dof: int,
        dt_s: float,
        limits: ForceLimits,
        *,
        solver: str = "daqp",
        admittance_m_s_n: float = 0.002,
        stiffness_n_m: float = 2e4,
        damping_n_s_m: float = 0.0,
        tracking_weight: float = 1.0,
        force_weight: float = 1.0,
        smoothing_weight: float = 1e-3,
        hold_steps: int = 10,
        back_off_m_s: float = 0.005,
    ) -> None:
        import casadi as ca

        if solver not in SOLVERS or not ca.has_conic(solver):
            available = ", ".join(s for s in SOLVERS if ca.has_conic(s))
            raise UsageError(f"unknown QP solver {solver!r}; available: {available}")
        self.dof, self.dt_s, self.limits, self.solver = dof, dt_s, limits, solver
        self.admittance_m_s_n, self.stiffness_n_m = admittance_m_s_n, stiffness_n_m
        self.damping_n_s_m = damping_n_s_m
        self.weights = (tracking_weight, force_weight, smoothing_weight)
        self.hold_steps, self.back_off_m_s = hold_steps, back_off_m_s
        self.fallbacks: list[Fallback] = []
        self.previous = np.zeros(dof)
        self._failed_steps = 0
        self._solve = _build(dof, solver)
        self._eye = np.eye(dof)

    def in_units(self, scale: Array) -> ForceController:
        """This controller for commands stated as ``scale * v`` (per command axis): the same QP
        with its velocity and acceleration limits in those units, its previous command too. A
        caller whose rows mix a linear and an angular axis states the turn as the speed of a
        point at a characteristic length, so that one metric measures both (orthonormal rows,
        the tracking's projector and the smoothing then weigh a turn as the motion it makes)."""
        scale = np.asarray(scale, dtype=np.float64)
        scaled = copy.copy(self)
        scaled.limits = replace(
            self.limits,
            velocity=self.limits.velocity * scale,
            acceleration=self.limits.acceleration * scale,
        )
        scaled.previous = self.previous * scale
        scaled.fallbacks = []
        return scaled

    def reset(self) -> None:
        """Forget the previous command (a new run, at rest)."""
        self.previous = np.zeros(self.dof)
        self._failed_steps = 0

    def __call__(self, reference: ForceReference, force_n: Array, time_s: float = 0.0) -> Array:
        """The velocity command for this step; the safe command if the QP fails."""
        force_n = np.asarray(force_n, dtype=np.float64)
        solution = np.full(self.dof, np.nan)
        data = self._problem(reference, force_n)
        packed = data.pack()
        if not np.isfinite(packed).all():
            reason: str | None = "non-finite input (force reading or reference)"
        else:
            try:
                solution = np.asarray(self._solve(packed), dtype=np.float64).ravel()
                reason = data.violation(solution)
            except RuntimeError as error:
                lines = [line for line in str(error).splitlines() if "failed" in line]
                reason = f"solver error: {(lines or [str(error)])[-1][:200]}"
        if reason is None:
            self._failed_steps = 0
            self.previous = solution
            return solution
        velocity = self.limits.velocity
        command = np.asarray(self.safe_command(reference, self._failed_steps), dtype=np.float64)
        command = np.clip(np.nan_to_num(command, nan=0.0), -velocity, velocity)  # never NaN
        self.fallbacks.append(Fallback(time_s, reason, command))
        self._failed_steps += 1
        self.previous = command
        return command

    def safe_command(self, reference: ForceReference, failed_steps: int) -> Array:
        """The command after ``failed_steps`` failed steps in a row (0 for the first): hold,
        then back off against the direction the reference pushes in. Override to change the
        fallback; whatever it returns is made finite and clipped to the velocity limits."""
        if failed_steps < self.hold_steps or reference.normals.size == 0:
            return np.zeros(self.dof)
        pushing = reference.normals.T @ np.sign(np.nan_to_num(reference.target_force_n))
        norm = float(np.linalg.norm(pushing))
        if norm == 0.0:
            return np.zeros(self.dof)
        return -self.back_off_m_s * pushing / norm

    def _problem(self, reference: ForceReference, force_n: Array) -> _QP:
        n, dt = self.dof, self.dt_s
        w_t, w_f, w_s = self.weights
        C = np.zeros((n, n))
        normals = np.asarray(reference.normals, dtype=np.float64).reshape(-1, n)
        m = len(normals)
        C[:m] = normals
        constrained = C.T @ C
        projector = self._eye - constrained
        v_nom = np.asarray(reference.nominal_velocity, dtype=np.float64)
        target = np.zeros(n)
        target[:m] = reference.target_force_n
        along = C @ force_n
        v_c = C @ v_nom + self.admittance_m_s_n * (target - along)
        hessian = 2 * (w_t * projector + w_f * constrained + w_s * self._eye)
        gradient = -2 * (w_t * projector @ v_nom + w_f * C.T @ v_c + w_s * self.previous)
        v_max, a_max = self.limits.velocity, self.limits.acceleration * dt
        lower = np.maximum(-v_max, self.previous - a_max)
        upper = np.minimum(v_max, self.previous + a_max)
        lower, upper = np.minimum(lower, upper), np.maximum(lower, upper)
        speed = np.full(n, np.inf)
        speed[:m] = reference.speed_limit if len(reference.speed_limit) else np.inf
        speed[m:] = 0.0  # padding rows: C v = 0 there anyway
        f_max = np.full(n, self.limits.force_n)
        if len(reference.force_limit_n):
            f_max[:m] = np.minimum(reference.force_limit_n, self.limits.force_n)
        k, c = self.stiffness_n_m * dt, self.damping_n_s_m
        k_rows = np.full(n, k)
        if len(reference.stiffness_n_m):
            k_rows[:m] = np.asarray(reference.stiffness_n_m, dtype=np.float64) * dt
        held = along - _damping_share(c * (C @ self.previous), along)  # f̂ at v = 0
        used = np.arange(n) < m
        u, bound = self._magnitude_row(reference, force_n, lower, upper, k + c)
        constraint = np.vstack([C, (k_rows + c)[:, None] * C, (k + c) * u[None]])
        row_lower = np.concatenate([-speed, np.where(used, -f_max - held, -1.0), [-np.inf]])
        row_upper = np.concatenate([speed, np.where(used, f_max - held, 1.0), [bound]])
        return _QP(hessian, gradient, constraint, lower, upper, row_lower, row_upper, self.previous)

    def _magnitude_row(
        self, reference: ForceReference, force_n: Array, lower: Array, upper: Array, gain: float
    ) -> tuple[Array, float]:
        """The cap of the whole force one step ahead, along its present direction ``u``, as a
        row ``gain·u·v ≤ bound``, relaxed to the least ``u·v`` the box lets this step reach."""
        caps = [c for c in (self.limits.magnitude_n, reference.magnitude_limit_n) if c is not None]
        cap = min(caps, default=None)
        size = float(np.linalg.norm(force_n))
        if cap is None or size < 1e-9:
            return np.zeros(self.dof), np.inf
        u = force_n / size
        held = size - float(_damping_share(self.damping_n_s_m * (u @ self.previous), size))
        reachable = float(np.minimum(u * lower, u * upper).sum()) * gain
        return u, max(cap - held, reachable)


def _damping_share(damping_force: Array | float, force: Array | float) -> Array:
    """The part of the force read that is the contact's damping of the last command, ``c·v``
    (negative while moving out of the contact), never more than the force read; none out of
    contact (no force read)."""
    return np.where(np.asarray(force) > 0, np.minimum(damping_force, force), 0.0)


@dataclass(frozen=True)
class _QP:
    hessian: Array
    gradient: Array
    constraint: Array
    lower: Array
    upper: Array
    row_lower: Array
    row_upper: Array
    warm_start: Array

    def pack(self) -> Array:
        big = 1e9  # the solvers take finite bounds more reliably than inf
        return np.concatenate(
            [
                self.hessian.ravel(order="F"),
                self.gradient,
                self.constraint.ravel(order="F"),
                self.lower,
                self.upper,
                np.clip(self.row_lower, -big, big),
                np.clip(self.row_upper, -big, big),
                self.warm_start,
            ]
        )

    def violation(self, v: Array) -> str | None:
        """Why ``v`` is not an acceptable solution, or None."""
        if not np.isfinite(v).all():
            return "the solver returned non-finite values"
        tolerance = FEASIBILITY_TOLERANCE * (1 + np.abs(v).max())
        if (v < self.lower - tolerance).any() or (v > self.upper + tolerance).any():
            return "the solution violates the velocity or acceleration limits"
        rows = self.constraint @ v
        scale = tolerance * (1 + np.minimum(np.abs(self.row_upper), 1e3))
        if (rows < self.row_lower - scale).any() or (rows > self.row_upper + scale).any():
            return "the solution violates the force or speed limits (infeasible step)"
        return None


def _build(n: int, solver: str) -> casadi.Function:
    """The QP as one CasADi function of its packed numeric data, returning the solution."""
    import casadi as ca

    rows = 2 * n + 1
    p = ca.MX.sym("qp", n * n + n + rows * n + 2 * n + 2 * rows + n)
    offset = 0

    def take(rows: int, columns: int = 1) -> ca.MX:
        nonlocal offset
        block = p[offset : offset + rows * columns]
        offset += rows * columns
        return ca.reshape(block, rows, columns) if columns > 1 else block

    hessian, gradient, constraint = take(n, n), take(n), take(rows, n)
    lower, upper, row_lower, row_upper, warm = take(n), take(n), take(rows), take(rows), take(n)
    conic = ca.conic(
        "force_qp",
        solver,
        {"h": ca.Sparsity.dense(n, n), "a": ca.Sparsity.dense(rows, n)},
        {"error_on_fail": False, **_SOLVER_OPTIONS.get(solver, {})},
    )
    result = conic(
        h=hessian,
        g=gradient,
        a=constraint,
        lbx=lower,
        ubx=upper,
        lba=row_lower,
        uba=row_upper,
        x0=warm,
    )
    return ca.Function("force_step", [p], [result["x"]])
