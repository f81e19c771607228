"""DMP speed against the movement_primitives package, plus the peg simulation's speed.

Measures, in one run on this machine (medians of repeats):

- fit: learning a 6-DoF DMP with 50 kernels from one 2000-sample demonstration;
- rollout: one trajectory (2000 samples) to one goal;
- batch: 32 trajectories to 32 goals (hds: one vectorised call; movement_primitives: a loop);
- the same with ``movement_primitives.dmp.DMP`` (``imitate``, ``configure`` + ``open_loop``);
- the simulation real-time factor of one peg-in-hole trial (simulated s / wall s);
- with ``--experiment``, the wall time of the whole 32-hole ``peg-generalization`` experiment.

Goals (issue 4): fit under 2 ms, 32 goals under 25 ms, 50x faster than movement_primitives on
the batch.

    pip install -e ".[bench]"; python benchmarks/dmp_speed.py [--experiment]
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import statistics
import time
from collections.abc import Callable

import numpy as np

from hds.learning.dmp import Demonstration, fit

DOF, KERNELS, SAMPLES, GOALS = 6, 50, 2000, 32
DURATION_S = 2.0


def _median_s(action: Callable[[], object], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        action()
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def demonstration() -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, DURATION_S, SAMPLES)
    s = t / DURATION_S
    minimum_jerk = 10 * s**3 - 15 * s**4 + 6 * s**5
    y = np.stack(
        [k * minimum_jerk + 0.1 * k * np.sin(2 * np.pi * s) ** 2 for k in range(1, DOF + 1)], axis=1
    )
    return t, y


def measure_hds(t: np.ndarray, y: np.ndarray, goals: np.ndarray) -> dict[str, float]:
    demo = Demonstration(t, y)
    model = fit([demo], n_kernels=KERNELS)
    return {
        "fit": _median_s(lambda: fit([demo], n_kernels=KERNELS), 50),
        "rollout": _median_s(lambda: model.rollout(goal=goals[0]), 20),
        "batch": _median_s(lambda: model.rollout(goal=goals), 10),
    }


def measure_movement_primitives(
    t: np.ndarray, y: np.ndarray, goals: np.ndarray
) -> dict[str, float] | None:
    try:
        from movement_primitives.dmp import DMP
    except ImportError:
        return None
    dt = t[1] - t[0]

    def make() -> DMP:
        dmp = DMP(
            n_dims=DOF, execution_time=DURATION_S, dt=dt, n_weights_per_dim=KERNELS, int_dt=dt
        )
        dmp.imitate(t, y)
        return dmp

    dmp = make()

    def one(goal: np.ndarray) -> None:
        dmp.configure(start_y=y[0], goal_y=goal)
        dmp.open_loop()

    return {
        "fit": _median_s(make, 10),
        "rollout": _median_s(lambda: one(goals[0]), 5),
        "batch": _median_s(lambda: [one(goal) for goal in goals], 2),
    }


def simulation_speed() -> dict[str, float]:
    from hds_tasks.peg_in_hole.experiment import PegGeneralizationSettings, Trial, execute
    from hds_tasks.peg_in_hole.scene import ORIGINAL_HOLE_XY_M, SERVO_RATE_HZ, PegScene
    from hds_tasks.peg_in_hole.teacher import teach

    scene = PegScene()
    try:
        demo = teach(scene, "overshoot", seed=0)
        model = fit([Demonstration(demo.time_s, demo.position)], degenerate="unscaled")
        joints = model.rollout(demo.position[0], demo.position[-1], dt_s=1 / SERVO_RATE_HZ).position
        started = time.perf_counter()
        before = scene.sim.time_s
        row = execute(
            Trial(0.0, 0.0, 0, ORIGINAL_HOLE_XY_M, joints),
            PegGeneralizationSettings(settle_s=1.0),
            scene,
        )
        wall = time.perf_counter() - started
        simulated = scene.sim.time_s - before
    finally:
        scene.close()
    return {
        "simulated_s": simulated,
        "wall_s": wall,
        "rtf": simulated / wall,
        "steps_per_s": simulated / 1e-3 / wall,
        "success": float(row["success"]),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--experiment",
        action="store_true",
        help="also time the whole 32-hole experiment (about a minute)",
    )
    args = parser.parse_args()
    print(
        f"date: {datetime.date.today()}  machine: {platform.machine()}, {os.cpu_count()} "
        f"cores, {platform.system()} {platform.release()}, python {platform.python_version()}, "
        f"numpy {np.__version__}"
    )
    t, y = demonstration()
    goals = y[-1] + np.random.default_rng(0).normal(0.0, 0.3, (GOALS, DOF))
    ours = measure_hds(t, y, goals)
    theirs = measure_movement_primitives(t, y, goals)
    print(f"DMP: {DOF} DoF, {KERNELS} kernels, {SAMPLES} samples, {GOALS} goals in the batch")
    print(f"{'':>10} {'hds ms':>10} {'movement_primitives ms':>24} {'ratio':>8}")
    for key in ("fit", "rollout", "batch"):
        other = theirs[key] * 1e3 if theirs else float("nan")
        ratio = f"{theirs[key] / ours[key]:,.0f}x" if theirs else "n/a"
        print(f"{key:>10} {ours[key] * 1e3:>10.2f} {other:>24.2f} {ratio:>8}")
    if theirs is None:
        print("movement_primitives is not installed (pip install -e '.[bench]'): no baseline")
    sim = simulation_speed()
    print(
        f"peg trial: {sim['simulated_s']:.2f} s simulated in {sim['wall_s']:.2f} s wall: "
        f"real-time factor {sim['rtf']:.1f}, {sim['steps_per_s']:,.0f} physics steps/s "
        f"(1 kHz, with sensing and the protective stop)"
    )
    if args.experiment:
        from hds_tasks.peg_in_hole.experiment import PegGeneralizationSettings, run

        from hds.experiments import Runner, RunnerOptions

        runner = Runner(RunnerOptions(progress=False))
        started = time.perf_counter()
        result = run(PegGeneralizationSettings(), runner)
        print(
            f"peg-generalization (joint, 33 trials, {runner.options.workers} workers): "
            f"{time.perf_counter() - started:.1f} s wall, success {result['success_rate']}"
        )


if __name__ == "__main__":
    main()
