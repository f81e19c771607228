"""DMP speed against the movement_primitives package, plus the peg simulation's speed.

Measures, in one run on this machine, both libraries interleaved in one process (``--repeats``,
at least 10, of every action; min and median printed, with the installed versions):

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
Action = Callable[[], object]


def demonstration() -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, DURATION_S, SAMPLES)
    s = t / DURATION_S
    minimum_jerk = 10 * s**3 - 15 * s**4 + 6 * s**5
    y = np.stack(
        [k * minimum_jerk + 0.1 * k * np.sin(2 * np.pi * s) ** 2 for k in range(1, DOF + 1)], axis=1
    )
    return t, y


def hds_actions(t: np.ndarray, y: np.ndarray, goals: np.ndarray) -> dict[str, Action]:
    """hds's fit, one rollout, and the batch of ``GOALS`` rollouts (one vectorised call)."""
    demo = Demonstration(t, y)
    model = fit([demo], n_kernels=KERNELS)
    return {
        "fit": lambda: fit([demo], n_kernels=KERNELS),
        "rollout": lambda: model.rollout(goal=goals[0]),
        "batch": lambda: model.rollout(goal=goals),
    }


def movement_primitives_actions(
    t: np.ndarray, y: np.ndarray, goals: np.ndarray
) -> dict[str, Action] | None:
    """The same with ``movement_primitives.dmp.DMP`` (``imitate``; ``configure`` +
    ``open_loop`` per goal, so the batch is a loop)."""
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
        "fit": make,
        "rollout": lambda: one(goals[0]),
        "batch": lambda: [one(goal) for goal in goals],
    }


def interleaved(
    libraries: dict[str, dict[str, Action]], repeats: int
) -> dict[str, dict[str, list[float]]]:
    """Every action of every library once per repeat, the libraries' order alternating, so that
    a drift of the machine's speed affects both alike; the wall times in seconds."""
    times: dict[str, dict[str, list[float]]] = {
        name: {key: [] for key in actions} for name, actions in libraries.items()
    }
    names = list(libraries)
    for repeat in range(repeats):
        for name in names if repeat % 2 == 0 else names[::-1]:
            for key, action in libraries[name].items():
                started = time.perf_counter()
                action()
                times[name][key].append(time.perf_counter() - started)
    return times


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


def _version(name: str) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(name.replace("_", "-"))
    except PackageNotFoundError:
        return "?"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--experiment",
        action="store_true",
        help="also time the whole 32-hole experiment (about a minute)",
    )
    parser.add_argument("--repeats", type=int, default=10, help="Repeats of every action.")
    args = parser.parse_args()
    print(
        f"date: {datetime.date.today()}  machine: {platform.machine()}, {os.cpu_count()} "
        f"cores, {platform.system()} {platform.release()}, python {platform.python_version()}, "
        f"numpy {np.__version__}"
    )
    t, y = demonstration()
    goals = y[-1] + np.random.default_rng(0).normal(0.0, 0.3, (GOALS, DOF))
    libraries = {"hds": hds_actions(t, y, goals)}
    theirs = movement_primitives_actions(t, y, goals)
    if theirs is not None:
        libraries["movement_primitives"] = theirs
    versions = ", ".join(f"{name} {_version(name)}" for name in libraries)
    print(f"DMP: {DOF} DoF, {KERNELS} kernels, {SAMPLES} samples, {GOALS} goals in the batch")
    print(f"interleaved in one process, {args.repeats} repeats each ({versions})")
    times = interleaved(libraries, args.repeats)
    print(
        f"{'':>8} {'hds min/median ms':>20} {'movement_primitives min/median ms':>36} "
        f"{'ratio of medians':>17}"
    )
    for key in ("fit", "rollout", "batch"):
        ours = times["hds"][key]
        line = f"{key:>8} {min(ours) * 1e3:>9.2f} / {statistics.median(ours) * 1e3:<8.2f}"
        if theirs is not None:
            other = times["movement_primitives"][key]
            ratio = statistics.median(other) / statistics.median(ours)
            line += (
                f" {min(other) * 1e3:>22.2f} / {statistics.median(other) * 1e3:<11.2f}"
                f" {ratio:>14,.0f}x"
            )
        print(line)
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
