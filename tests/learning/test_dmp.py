"""DMPs against paper 2's equations: reproduction, convergence, hand-computed weights."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from hds.learning.alignment import dtw_align, dtw_path, stretch
from hds.learning.dmp import Demonstration, Dmp, DmpFitError, fit, forcing_target, kernels


def _demo(
    duration_s: float = 2.0,
    samples: int = 1000,
    dof: int = 6,
    wiggle: float = 0.1,
    start: float = 0.0,
) -> Demonstration:
    t = np.linspace(0.0, duration_s, samples)
    s = t / duration_s
    minimum_jerk = 10 * s**3 - 15 * s**4 + 6 * s**5
    values = np.stack(
        [
            start + k * minimum_jerk + wiggle * k * np.sin(2 * np.pi * s) ** 2
            for k in range(1, dof + 1)
        ],
        axis=1,
    )
    return Demonstration(t, values)


def test_reproduces_a_demonstration() -> None:
    demo = _demo()
    rollout = fit([demo]).rollout()
    rmse = np.sqrt(np.mean((rollout.position - demo.values) ** 2, axis=0))
    assert np.all(rmse / np.ptp(demo.values, axis=0) < 2e-3)
    assert rollout.position.shape == demo.values.shape


def test_converges_to_new_goals_batched() -> None:
    demo = _demo()
    model = fit([demo])
    goals = demo.values[-1] + np.random.default_rng(0).normal(0.0, 0.3, (32, 6))
    rollout = model.rollout(goal=goals, duration_s=model.tau_s * 3)
    assert rollout.position.shape == (32, 3 * 999 + 1, 6)
    amplitude = np.abs(goals - demo.values[0])
    assert np.max(np.abs(rollout.position[:, -1] - goals) / amplitude) < 1e-3
    single = model.rollout(goal=goals[3], duration_s=model.tau_s * 3)
    np.testing.assert_allclose(single.position, rollout.position[3], atol=1e-9)


def test_temporal_scaling_keeps_the_shape() -> None:
    demo = _demo()
    model = fit([demo])
    slow = model.rollout(tau_s=2 * model.tau_s, dt_s=2 * model.dt_s)
    np.testing.assert_allclose(slow.position, model.rollout().position, atol=1e-9)


def test_weights_match_equation_10_on_a_hand_computed_case() -> None:
    # one DoF, 3 samples, 2 kernels: compute eq. 5, 7, 9 and 10 by hand
    t = np.array([0.0, 0.5, 1.0])
    y = np.array([0.0, 0.4, 1.0])
    demo = Demonstration(t, y[:, None])
    model = fit([demo], n_kernels=2)
    alpha_z, beta_z, alpha_x, tau = 25.0, 6.25, -math.log(0.01), 1.0
    yd = np.gradient(y, t)
    ydd = np.gradient(yd, t)
    f_target = tau**2 * ydd - alpha_z * (beta_z * (1.0 - y) - tau * yd)  # eq. 9
    np.testing.assert_allclose(
        forcing_target(demo, np.array([1.0]), alpha_z, beta_z)[:, 0], f_target
    )
    x = np.exp(-alpha_x * t / tau)  # eq. 5 solved
    c = np.exp(-alpha_x * np.array([0.0, 1.0]))
    h = -math.log(0.5) / ((c[0] - c[1]) / 2) ** 2
    s = x * (1.0 - 0.0)  # s = x (g - y0)
    for i in range(2):
        gamma = np.exp(-h * (x - c[i]) ** 2)  # eq. 7 on the diagonal of Γ_i
        w = (s * gamma) @ f_target / ((s * gamma) @ s)  # eq. 10
        assert model.weights[i, 0] == pytest.approx(w)


def test_rollout_integrates_equations_2_4_5() -> None:
    demo = _demo(dof=2)
    model = fit([demo], n_kernels=10)
    rollout = model.rollout()
    tau, dt = model.tau_s, model.dt_s
    y, z = model.y0.copy(), np.zeros(2)
    for k, time_s in enumerate(rollout.time_s):
        x = math.exp(-model.alpha_x * time_s / tau)
        f = model.basis(np.array(x)) @ model.weights * x * (model.goal - model.y0)
        zd = (model.alpha_z * (model.beta_z * (model.goal - y) - z) + f) / tau
        np.testing.assert_allclose(rollout.position[k], y, atol=1e-7)
        z = z + zd * dt
        y = y + z / tau * dt


def test_several_demonstrations_average_after_alignment() -> None:
    demos = [_demo(2.0, 1000), _demo(2.6, 1300, wiggle=0.12), _demo(1.7, 850, wiggle=0.08)]
    for alignment in ("stretch", "dtw"):
        model = fit(demos, alignment=alignment)
        assert model.tau_s == pytest.approx(np.mean([d.duration_s for d in demos]))
        reference = fit([demos[0]]).rollout().position
        produced = model.rollout(duration_s=2.0, tau_s=2.0, dt_s=2.0 / 999).position
        assert np.sqrt(np.mean((produced - reference) ** 2)) < 0.05


def test_a_joint_that_barely_moves_is_reported_not_amplified() -> None:
    t = np.linspace(0.0, 1.0, 200)
    bump = np.sin(np.pi * t) * 0.5  # moves, but ends where it started
    values = np.stack([t, bump], axis=1)
    with pytest.raises(DmpFitError, match=r"elbow: start and goal nearly coincide"):
        fit([Demonstration(t, values)], names=("shoulder", "elbow"))
    model = fit([Demonstration(t, values)], degenerate="unscaled", names=("shoulder", "elbow"))
    assert model.unscaled == (1,)
    rollout = model.rollout(goal=np.array([1.0, 0.01]))
    assert np.all(np.isfinite(rollout.position))
    assert np.abs(rollout.position[:, 1]).max() < 0.6  # the bump, not a 100x amplification
    for scaling in ("hoffmann", "amplitude"):
        other = fit([Demonstration(t, values)], scaling=scaling)
        assert np.all(np.isfinite(other.rollout(goal=np.array([1.0, 0.01])).position))


def test_save_and_load_round_trip(tmp_path: Path) -> None:
    model = fit([_demo(dof=3)], names=("a", "b", "c"))
    loaded = Dmp.load(model.save(tmp_path / "m.json"))
    np.testing.assert_array_equal(loaded.weights, model.weights)
    assert loaded.names == ("a", "b", "c")
    (tmp_path / "bad.json").write_text('{"format": "other"}')
    with pytest.raises(DmpFitError, match="not an hds DMP file"):
        Dmp.load(tmp_path / "bad.json")
    with pytest.raises(DmpFitError, match="cannot read"):
        Dmp.load(tmp_path / "missing.json")


@pytest.mark.parametrize(
    ("times", "values", "message"),
    [
        ([0.0, 1.0], [[0.0], [1.0]], "at least 3 samples"),
        ([0.0, 1.0, 1.0], [[0.0], [1.0], [2.0]], "increase strictly"),
        ([0.0, 1.0, 2.0], [[0.0], [np.nan], [2.0]], "NaN"),
    ],
)
def test_bad_demonstrations_are_clear_errors(times, values, message) -> None:
    with pytest.raises(DmpFitError, match=message):
        Demonstration(np.array(times), np.array(values))


def test_kernels_and_alignment_helpers() -> None:
    centers, widths = kernels(5, 4.6)
    assert centers[0] == 1.0 and np.all(np.diff(centers) < 0) and np.all(widths > 0)
    ramp = np.linspace(0, 1, 50)[:, None]
    assert stretch(ramp, 20).shape == (20, 1)
    slow = np.concatenate([np.zeros((10, 1)), ramp])
    i, j = dtw_path(ramp, slow)
    assert i[0] == 0 and j[-1] == len(slow) - 1 and np.all(np.diff(i) >= 0)
    np.testing.assert_allclose(dtw_align(ramp, slow)[-1], ramp[-1])


def test_an_unevenly_sampled_log_is_learned_on_its_time_not_its_sample_index() -> None:
    """A log whose sample rate halves part way (as ROS-bag imports have): the phase comes from
    ``time_s``, so the reproduction matches the motion, not a motion squeezed in time."""
    duration = 2.0
    t = np.concatenate([np.arange(0.0, 1.0, 0.002), np.arange(1.0, duration + 1e-9, 0.004)])

    def motion(times: np.ndarray) -> np.ndarray:
        s = times / duration
        return np.stack([k * (10 * s**3 - 15 * s**4 + 6 * s**5) for k in (1, 2)], axis=1)

    for alignment in ("stretch", "dtw"):
        model = fit([Demonstration(t, motion(t))], alignment=alignment)  # type: ignore[arg-type]
        rollout = model.rollout(dt_s=0.002)
        error = np.abs(rollout.position - motion(rollout.time_s)).max()
        assert error < 0.01, (alignment, error)
        assert rollout.time_s[-1] == pytest.approx(duration, abs=0.003)


def test_neighbouring_kernels_cross_at_the_overlap_as_documented() -> None:
    centers, widths = kernels(10, 4.6, overlap=0.5)
    middle = (centers[3] + centers[4]) / 2
    for i in (3, 4):
        assert np.exp(-widths[3] * (middle - centers[i]) ** 2) == pytest.approx(0.5, rel=1e-9)


def test_weights_make_every_mean_of_the_fit_a_weighted_mean() -> None:
    low, high = _demo(wiggle=0.1), _demo(wiggle=0.3, start=0.5)
    assert np.allclose(fit([low, high]).weights, fit([low, high], weights=[2.0, 2.0]).weights)
    alone = fit([high])
    dominated = fit([low, high], weights=[0.0, 1.0])
    assert np.allclose(dominated.weights, alone.weights)
    assert np.allclose(dominated.y0, high.values[0]) and np.allclose(dominated.goal, alone.goal)
    quarter = fit([low, high], weights=[3.0, 1.0])
    assert np.allclose(quarter.y0, 0.75 * low.values[0] + 0.25 * high.values[0])


@pytest.mark.parametrize(
    ("weights", "message"),
    [
        ([1.0], "need 2 finite, non-negative values"),
        ([1.0, -1.0], "need 2 finite, non-negative values"),
        ([1.0, math.nan], "need 2 finite, non-negative values"),
        ([0.0, 0.0], "at least one demonstration needs a positive weight"),
    ],
)
def test_bad_demonstration_weights_are_refused(weights: list[float], message: str) -> None:
    with pytest.raises(DmpFitError, match=message):
        fit([_demo(), _demo(wiggle=0.2)], weights=weights)


def test_a_demonstration_that_weighs_nothing_does_not_decide_which_dofs_are_scaled() -> None:
    """A DoF is left unscaled when its |g - y0| is small against its excursion; a far-off
    demonstration with a wild excursion but no weight must not make that call."""
    t = np.linspace(0.0, 1.0, 300)
    s = 10 * t**3 - 15 * t**4 + 6 * t**5
    reach = Demonstration(t, np.stack([s, 2 * s], axis=1))
    wild = Demonstration(t, np.stack([s + 100 * np.sin(np.pi * t), 2 * s], axis=1))
    assert fit([reach, wild], degenerate="unscaled").unscaled == (0,)  # equal weights: it counts
    alone = fit([reach, wild], weights=[1.0, 0.0], degenerate="unscaled")
    assert alone.unscaled == fit([reach]).unscaled == ()


def test_a_demonstration_that_weighs_nothing_does_not_set_the_time_grid() -> None:
    short, long_ = _demo(samples=300), _demo(samples=3000, wiggle=0.3)
    alone = fit([short])
    for alignment in ("stretch", "dtw"):
        weighted = fit([long_, long_, short], weights=[0.0, 0.0, 1.0], alignment=alignment)
        assert weighted.dt_s == pytest.approx(alone.dt_s)
        assert np.allclose(weighted.weights, fit([short], alignment=alignment).weights)
