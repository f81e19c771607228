"""Discrete dynamic movement primitives (DMPs) as in paper 2, equations 1–10.

Notation, per degree of freedom and vectorised over D DoFs (and over G goals in a rollout):

- ``τ ẏ = z``                                           (2)
- ``τ ż = α_z (β_z (g − y) − z) + f``                    (4)
- ``τ ẋ = −α_x x``, so ``x(t) = exp(−α_x t / τ)``         (5)
- ``f(x) = Σ ψ_i w_i / Σ ψ_i · x · (g − y0)``            (6)
- ``ψ_i(x) = exp(−h_i (x − c_i)²)``                      (7)
- ``f_target = τ² ÿ − α_z (β_z (g − y) − τ ẏ)``           (9)
- ``w_i = sᵀ Γ_i f_target / sᵀ Γ_i s``, ``s = x (g − y0)`` (10)

Paper 2 prints ``β_z (y − g)`` in (1), (3) and (4) and ``x (g − y)`` in (6); its (8)–(10) use
``g − y`` and ``g − y0``, the stable, standard forms (Ijspeert et al.) used here. Units follow the
data (radians for joints, metres for positions); times are seconds.

The factor that scales ``f`` with the goal is pluggable (:class:`GoalScaling`): the paper's
per-DoF ``g − y0`` (:class:`PerDofScaling`), Hoffmann/Pastor 2009 (:class:`HoffmannScaling`) and
one global amplitude (:class:`AmplitudeScaling`). The paper's rule divides by ``g − y0``; a DoF
that barely moves from start to goal while moving in between is detected at fit time and
reported (:class:`DmpFitError`) or, with ``degenerate="unscaled"``, left unscaled and listed in
:attr:`Dmp.unscaled` — never NaN, never a silent amplification.

Several demonstrations are learned by averaging their ``f_target`` after time alignment, by
uniform stretching or by dynamic time warping (DTW). Rollouts are vectorised over many goals.
"""

from __future__ import annotations

import json
import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar, Literal

import numpy as np
from numpy.typing import NDArray
from scipy import signal

from hds.errors import HdsError
from hds.io import write_atomic
from hds.learning.alignment import dtw_align, stretch

Array = NDArray[np.float64]

ALPHA_Z = 25.0
"""Default spring gain α_z; β_z = α_z / 4 makes the system critically damped."""
PHASE_AT_END = 0.01
"""x(τ): the phase decays to 1 % at the end of the demonstration, so α_x = −ln(0.01)."""
DEGENERATE_FRACTION = 0.05
"""A DoF whose |g − y0| is below this fraction of its excursion barely moves start to goal."""
RELEVANT_SHARE = 0.01
"""In a weighted fit, the demonstrations that shape the model: those weighing at least this
fraction of the heaviest (all of them with equal weights). Only they set the common time grid
(its sample count, or the DTW reference) and the excursions of the degenerate-DoF test."""


KERNEL_CUTOFF = -36.0
"""Kernel exponents below this (ψ < 2e-16) are taken as zero instead of computed."""


def gaussian_kernels(x: Array, centers: Array, widths: Array) -> Array:
    """``ψ_i(x) = exp(−h_i (x − c_i)²)`` (eq. 7) for every phase value (… × K)."""
    exponent = -widths * (np.asarray(x)[..., None] - centers) ** 2
    psi = np.zeros_like(exponent)
    np.exp(exponent, out=psi, where=exponent > KERNEL_CUTOFF)
    return psi


class DmpFitError(HdsError, ValueError):
    """A DMP cannot be learned from the given demonstrations as asked."""


@dataclass(frozen=True)
class Demonstration:
    """One demonstrated trajectory: sample times (s) and values (T × D)."""

    time_s: Array
    values: Array

    def __post_init__(self) -> None:
        time_s = np.asarray(self.time_s, dtype=np.float64)
        values = np.asarray(self.values, dtype=np.float64)
        if values.ndim == 1:
            values = values[:, None]
        if time_s.ndim != 1 or len(time_s) != len(values) or len(time_s) < 3:
            raise DmpFitError("a demonstration needs at least 3 samples and one time per sample")
        if not np.all(np.diff(time_s) > 0):
            raise DmpFitError("demonstration times must increase strictly")
        if not (np.all(np.isfinite(values)) and np.all(np.isfinite(time_s))):
            raise DmpFitError("a demonstration holds NaN or infinite values")
        object.__setattr__(self, "time_s", time_s)
        object.__setattr__(self, "values", values)

    @property
    def duration_s(self) -> float:
        return float(self.time_s[-1] - self.time_s[0])


class GoalScaling(ABC):
    """How the forcing term scales with start and goal: ``f = offset + factor · x · Σψw/Σψ``."""

    name: ClassVar[str]

    @abstractmethod
    def factor(self, y0: Array, goal: Array, alpha_z: float, beta_z: float) -> Array:
        """The multiplicative factor, shaped like ``goal`` (… × D)."""

    def offset(
        self, x: Array, y0: Array, goal: Array, alpha_z: float, beta_z: float
    ) -> Array | None:
        """An additive term (None: there is none); ``x`` broadcasts against ``goal``."""
        return None


class PerDofScaling(GoalScaling):
    """The paper's rule: ``f ∝ x (g − y0)`` for each DoF separately (eq. 6 and 10)."""

    name = "per-dof"

    def factor(self, y0: Array, goal: Array, alpha_z: float, beta_z: float) -> Array:
        return goal - y0


class HoffmannScaling(GoalScaling):
    """Hoffmann/Pastor 2009: ``τż = K(g − y) − Dz − K(g − y0)x + K f``, with K = α_zβ_z, D = α_z."""

    name = "hoffmann"

    def factor(self, y0: Array, goal: Array, alpha_z: float, beta_z: float) -> Array:
        return np.full(np.shape(goal), alpha_z * beta_z)

    def offset(
        self, x: Array, y0: Array, goal: Array, alpha_z: float, beta_z: float
    ) -> Array | None:
        return -alpha_z * beta_z * (goal - y0) * x


class AmplitudeScaling(GoalScaling):
    """One global factor for all DoFs: the largest start-to-goal displacement, ``max |g − y0|``."""

    name = "amplitude"

    def factor(self, y0: Array, goal: Array, alpha_z: float, beta_z: float) -> Array:
        amplitude = np.max(np.abs(goal - y0), axis=-1, keepdims=True)
        return np.broadcast_to(np.maximum(amplitude, 1e-12), np.shape(goal)).copy()


SCALINGS: dict[str, type[GoalScaling]] = {
    cls.name: cls for cls in (PerDofScaling, HoffmannScaling, AmplitudeScaling)
}


def goal_scaling(name: str) -> GoalScaling:
    """The scaling rule called ``name`` (per-dof, hoffmann, amplitude)."""
    try:
        return SCALINGS[name]()
    except KeyError:
        raise DmpFitError(
            f"unknown goal scaling {name!r}; choose one of {', '.join(SCALINGS)}"
        ) from None


@dataclass(frozen=True)
class Rollout:
    """A generated trajectory: times (T,) and positions, velocities, accelerations (… × T × D)."""

    time_s: Array
    position: Array
    velocity: Array
    acceleration: Array


@dataclass(frozen=True)
class Dmp:
    """A learned multi-DoF discrete DMP; ``weights`` is K × D."""

    weights: Array
    centers: Array
    widths: Array
    y0: Array
    goal: Array
    tau_s: float
    dt_s: float
    alpha_z: float = ALPHA_Z
    beta_z: float = ALPHA_Z / 4
    alpha_x: float = -math.log(PHASE_AT_END)
    scaling: str = PerDofScaling.name
    unscaled: tuple[int, ...] = ()
    names: tuple[str, ...] = field(default_factory=tuple)

    @property
    def dof(self) -> int:
        return int(self.weights.shape[1])

    def basis(self, x: Array) -> Array:
        """Normalised kernels ``ψ_i(x) / Σ ψ_i`` for each phase value (… × K)."""
        psi = gaussian_kernels(x, self.centers, self.widths)
        normalised: Array = psi / np.maximum(psi.sum(axis=-1, keepdims=True), 1e-300)
        return normalised

    def _factor(self, y0: Array, goal: Array) -> Array:
        factor = goal_scaling(self.scaling).factor(y0, goal, self.alpha_z, self.beta_z)
        if self.unscaled:
            factor = np.array(factor, copy=True)
            factor[..., list(self.unscaled)] = 1.0
        return factor

    def rollout(
        self,
        y0: Array | None = None,
        goal: Array | None = None,
        *,
        tau_s: float | None = None,
        dt_s: float | None = None,
        duration_s: float | None = None,
    ) -> Rollout:
        """Integrate (2), (4), (5) from ``y0`` to ``goal``.

        ``goal`` may be D or G × D (G goals at once, all from the same or from G starts); the
        result then has a leading goal axis. ``tau_s`` scales time (default: the demonstration's),
        ``duration_s`` is how long to integrate (default ``tau_s``).
        """
        tau = self.tau_s if tau_s is None else float(tau_s)
        dt = self.dt_s if dt_s is None else float(dt_s)
        if not (tau > 0 and dt > 0):
            raise DmpFitError("tau_s and dt_s must be positive")
        start = self.y0 if y0 is None else np.asarray(y0, dtype=np.float64)
        target = self.goal if goal is None else np.asarray(goal, dtype=np.float64)
        batched = target.ndim == 2 or start.ndim == 2
        start, target = np.broadcast_arrays(np.atleast_2d(start), np.atleast_2d(target))
        if start.shape[-1] != self.dof:
            raise DmpFitError(f"start and goal need {self.dof} values, not {start.shape[-1]}")
        steps = round((tau if duration_s is None else duration_s) / dt) + 1
        time_s = np.arange(steps, dtype=np.float64) * dt
        x = np.exp(-self.alpha_x * time_s / tau)
        shape = self.basis(x) @ self.weights * x[:, None]  # T × D
        factor = self._factor(start, target)  # G × D
        rule = goal_scaling(self.scaling)
        forcing = shape[:, None, :] * factor[None]  # T × G × D
        offset = rule.offset(x[:, None, None], start, target, self.alpha_z, self.beta_z)
        if offset is not None:
            if self.unscaled:
                offset[..., list(self.unscaled)] = 0.0
            forcing += offset
        position, velocity, acceleration = self._integrate(start, target, forcing, tau, dt)
        result = Rollout(
            time_s, *(a.transpose(1, 0, 2) for a in (position, velocity, acceleration))
        )
        if batched:
            return result
        return Rollout(time_s, result.position[0], result.velocity[0], result.acceleration[0])

    def _integrate(
        self, start: Array, target: Array, forcing: Array, tau: float, dt: float
    ) -> tuple[Array, Array, Array]:
        """Semi-implicit Euler on (2) and (4), computed as one linear filter for all channels.

        With ``a = dt/τ`` and ``K = α_zβ_z`` the step ``z ← z + a(K(g − y) − α_z z + f)``,
        ``y ← y + a z`` is the linear system ``s_{k+1} = A s_k + B u_k`` in ``s = (y, z)`` with
        input ``u = K g + f``. Its forced response in ``y`` runs through
        :func:`scipy.signal.lfilter`, its response to the start through the eigenvalues of ``A``,
        and ``z_k = (y_k − y_{k−1}) / a`` follows from the position update.
        """
        a = dt / tau
        gain = self.alpha_z * self.beta_z
        matrix = np.array(
            [[1 - a * a * gain, a * (1 - self.alpha_z * a)], [-a * gain, 1 - self.alpha_z * a]]
        )
        steps, goals, dof = forcing.shape
        inputs = (forcing + gain * target[None]).reshape(steps, goals * dof)
        numerator, denominator = signal.ss2tf(
            matrix, np.array([[a * a], [a]]), np.array([[1.0, 0.0]]), [[0.0]]
        )
        forced = signal.lfilter(numerator[0], denominator, inputs, axis=0)
        eigenvalues, vectors = np.linalg.eig(matrix)
        mix = vectors[0, :] * np.linalg.inv(vectors)[:, 0]  # (A^k)[0, 0] = Σ_i mix_i λ_i^k
        free = (mix[None, :] * eigenvalues[None, :] ** np.arange(steps)[:, None]).sum(1).real
        position = (forced + free[:, None] * start.reshape(1, -1)).reshape(steps, goals, dof)
        z = np.zeros_like(position)
        z[1:] = np.diff(position, axis=0) / a
        acceleration = (gain * (target[None] - position) - self.alpha_z * z + forcing) / tau**2
        return position, z / tau, acceleration

    def save(self, path: str | Path) -> Path:
        """Write the model as JSON (atomically); :meth:`load` reads it back."""
        data = {
            "format": "hds-dmp",
            "version": 1,
            "weights": self.weights.tolist(),
            "centers": self.centers.tolist(),
            "widths": self.widths.tolist(),
            "y0": self.y0.tolist(),
            "goal": self.goal.tolist(),
            "tau_s": self.tau_s,
            "dt_s": self.dt_s,
            "alpha_z": self.alpha_z,
            "beta_z": self.beta_z,
            "alpha_x": self.alpha_x,
            "scaling": self.scaling,
            "unscaled": list(self.unscaled),
            "names": list(self.names),
        }
        return write_atomic(path, json.dumps(data, indent=1) + "\n")

    @classmethod
    def load(cls, path: str | Path) -> Dmp:
        """Read a model written by :meth:`save`; a malformed file gives a clear error."""
        try:
            data = json.loads(Path(path).read_text(encoding="utf-8"))
            if data.get("format") != "hds-dmp":
                raise DmpFitError(f"{path}: not an hds DMP file (format {data.get('format')!r})")
            arrays = {
                k: np.asarray(data[k], dtype=np.float64)
                for k in ("weights", "centers", "widths", "y0", "goal")
            }
            return cls(
                **arrays,
                tau_s=float(data["tau_s"]),
                dt_s=float(data["dt_s"]),
                alpha_z=float(data["alpha_z"]),
                beta_z=float(data["beta_z"]),
                alpha_x=float(data["alpha_x"]),
                scaling=str(data["scaling"]),
                unscaled=tuple(int(i) for i in data["unscaled"]),
                names=tuple(data["names"]),
            )
        except (OSError, ValueError, KeyError, TypeError) as error:
            if isinstance(error, DmpFitError):
                raise
            raise DmpFitError(f"{path}: cannot read the DMP: {error}") from None


def kernels(n_kernels: int, alpha_x: float, overlap: float = 0.5) -> tuple[Array, Array]:
    """Centres spaced evenly in time, ``c_i = exp(−α_x t_i)``, and widths ``h_i`` (eq. 7).

    Neighbouring kernels cross at ``overlap`` of their peak, halfway between their centres:
    ``exp(−h_i (Δc_i/2)²) = overlap``, so ``h_i = −ln(overlap) / (Δc_i/2)²``.
    """
    if n_kernels < 1:
        raise DmpFitError("a DMP needs at least one kernel")
    centers = np.exp(-alpha_x * np.linspace(0.0, 1.0, n_kernels))
    gaps = np.abs(np.diff(centers)) if n_kernels > 1 else np.array([1.0])
    gaps = np.append(gaps, gaps[-1])
    widths = -math.log(overlap) / (gaps / 2) ** 2
    return centers, widths


def regression_weights(x: Array, centers: Array, widths: Array, s: Array, target: Array) -> Array:
    """Equation 10 for every kernel and DoF: ``w_i = sᵀ Γ_i f / sᵀ Γ_i s`` (K × D).

    ``x`` must be monotonic (a phase over time). Each kernel only touches the samples where its
    exponent exceeds :data:`KERNEL_CUTOFF`, found by binary search, so the Gaussian is evaluated
    on a band of samples rather than on all of them.
    """
    ascending = x[::-1]
    reach = np.sqrt(-KERNEL_CUTOFF / widths)
    last = len(x) - np.searchsorted(ascending, centers - reach, side="left")
    first = len(x) - np.searchsorted(ascending, centers + reach, side="right")
    weighted_target = s * target
    weighted_s = s * s
    weights = np.empty((len(centers), s.shape[1]))
    for i, (lo, hi) in enumerate(zip(first, last, strict=True)):
        psi = np.exp(-widths[i] * (x[lo:hi] - centers[i]) ** 2)
        weights[i] = (psi @ weighted_target[lo:hi]) / np.maximum(psi @ weighted_s[lo:hi], 1e-300)
    return weights


def forcing_target(demo: Demonstration, goal: Array, alpha_z: float, beta_z: float) -> Array:
    """Equation 9 on one demonstration, with ``τ`` its duration and numerical derivatives."""
    tau = demo.duration_s
    steps = np.diff(demo.time_s)
    uniform = steps.max() - steps.min() <= 1e-9 * steps[0]
    spacing = steps[0] if uniform else demo.time_s  # a scalar spacing is faster
    velocity = np.gradient(demo.values, spacing, axis=0)
    acceleration = np.gradient(velocity, spacing, axis=0)
    return tau**2 * acceleration - alpha_z * (beta_z * (goal - demo.values) - tau * velocity)


def _uneven(demo: Demonstration) -> Array | None:
    """The demonstration's times when its sampling is uneven (None: even, index = time)."""
    steps = np.diff(demo.time_s)
    return None if steps.max() - steps.min() <= 1e-9 * steps[0] else demo.time_s


def _shares(weights: Sequence[float] | Array | None, count: int) -> Array:
    """Demonstration weights normalised to sum 1 (equal without ``weights``)."""
    if weights is None:
        return np.full(count, 1.0 / count)
    share = np.asarray(weights, dtype=np.float64)
    if share.shape != (count,) or not np.all(np.isfinite(share)) or np.any(share < 0):
        raise DmpFitError(
            f"weights: need {count} finite, non-negative values, one per demonstration"
        )
    if share.sum() <= 0:
        raise DmpFitError("weights: at least one demonstration needs a positive weight")
    normalised: Array = share / share.sum()
    return normalised


def fit(
    demonstrations: Sequence[Demonstration],
    *,
    n_kernels: int = 50,
    alignment: Literal["stretch", "dtw"] = "stretch",
    scaling: str = PerDofScaling.name,
    degenerate: Literal["raise", "unscaled"] = "raise",
    alpha_z: float = ALPHA_Z,
    names: Sequence[str] = (),
    weights: Sequence[float] | Array | None = None,
) -> Dmp:
    """Learn one DMP from one or more demonstrations (eq. 9 averaged, then eq. 10).

    Each demonstration's ``f_target`` is computed on its own time base, aligned to a common one
    (``stretch``: resampled, by each sample's time, to the median length evenly spaced in
    normalised time; ``dtw``: warped onto the median-duration demonstration, whose sample times
    give the phase) and averaged; start, goal and duration are the demonstrations' means. An
    unevenly sampled log (a ROS-bag import) is learned on its ``time_s``, not its sample
    index. ``weights`` (one per demonstration, default equal) make every one of these means a
    weighted mean: a locally weighted fit around a query (:mod:`hds.learning.dmp_library`).
    """
    if not demonstrations:
        raise DmpFitError("fit() needs at least one demonstration")
    share = _shares(weights, len(demonstrations))
    shaping = share >= RELEVANT_SHARE * share.max()  # the demonstrations that shape the model
    shapers = [d for d, k in zip(demonstrations, shaping, strict=True) if k]
    dof = demonstrations[0].values.shape[1]
    if any(demo.values.shape[1] != dof for demo in demonstrations):
        raise DmpFitError("all demonstrations must have the same number of DoFs")
    if names and len(names) != dof:
        raise DmpFitError(f"{len(names)} names for {dof} DoFs")
    beta_z = alpha_z / 4
    alpha_x = -math.log(PHASE_AT_END)
    rule = goal_scaling(scaling)
    targets = [forcing_target(d, d.values[-1], alpha_z, beta_z) for d in demonstrations]
    if alignment == "stretch":  # onto one even grid of normalised time (the phase's)
        samples = int(np.median([len(d.values) for d in shapers]))
        aligned = [
            stretch(f, samples, _uneven(d)) for d, f in zip(demonstrations, targets, strict=True)
        ]
        positions = [stretch(d.values, samples, _uneven(d)) for d in demonstrations]
        time_norm = np.linspace(0.0, 1.0, samples)
    elif alignment == "dtw":  # onto the reference's own samples, at their times
        order = np.argsort([d.duration_s for d in shapers])
        reference = shapers[int(order[len(order) // 2])]
        samples = len(reference.values)
        time_norm = (reference.time_s - reference.time_s[0]) / reference.duration_s
        aligned = [
            dtw_align(reference.values, d.values, f)
            for d, f in zip(demonstrations, targets, strict=True)
        ]
        positions = [dtw_align(reference.values, d.values) for d in demonstrations]
    else:
        raise DmpFitError(f"unknown alignment {alignment!r}; choose 'stretch' or 'dtw'")
    f_target = np.tensordot(share, np.asarray(aligned), axes=1)
    y0 = share @ np.array([d.values[0] for d in demonstrations])
    goal = share @ np.array([d.values[-1] for d in demonstrations])
    tau = float(share @ np.array([d.duration_s for d in demonstrations]))
    excursion = np.max(
        [np.ptp(p, axis=0) for p, k in zip(positions, shaping, strict=True) if k], axis=0
    )
    unscaled: tuple[int, ...] = ()
    if rule.name == PerDofScaling.name:
        weak = np.abs(goal - y0) < np.maximum(DEGENERATE_FRACTION * excursion, 1e-9)
        flagged = [int(i) for i in np.flatnonzero(weak)]
        if flagged and degenerate == "raise":
            which = ", ".join(names[i] if names else f"DoF {i}" for i in flagged)
            raise DmpFitError(
                f"{which}: start and goal nearly coincide (|g - y0| below "
                f"{DEGENERATE_FRACTION:.0%} of the motion), so the paper's per-DoF scaling "
                "x(g - y0) would divide by almost zero and amplify new goals; use "
                "scaling='hoffmann' or 'amplitude', or degenerate='unscaled'"
            )
        unscaled = tuple(flagged)
    centers, widths = kernels(n_kernels, alpha_x)
    x = np.exp(-alpha_x * time_norm)
    factor = rule.factor(y0, goal, alpha_z, beta_z)
    offset = rule.offset(x[:, None], y0, goal, alpha_z, beta_z)
    if unscaled:
        factor = np.array(factor, copy=True)
        factor[list(unscaled)] = 1.0
        if offset is not None:
            offset[:, list(unscaled)] = 0.0
    if offset is not None:
        f_target = f_target - offset
    s = x[:, None] * factor[None, :]  # T × D
    weights = regression_weights(x, centers, widths, s, f_target)
    dt = tau / (samples - 1)
    return Dmp(
        weights,
        centers,
        widths,
        y0,
        goal,
        tau,
        dt,
        alpha_z,
        beta_z,
        alpha_x,
        rule.name,
        unscaled,
        tuple(names),
    )
