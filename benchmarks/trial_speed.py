"""A spindle trial's wall time against the physics it drives, and the set-up around it.

Prints, from one interleaved run on this machine, per trial of ``hds run spindle`` (the
balanced EPP path, contact-driven DEC, randomised cells of seed 0, trial k on the same cell as
the command's trial k), the wall time per simulated second of:

- the trial: the whole hybrid system loop (sense, ψ/α, φ, command, step);
- the replay of the trial's own stage commands on a fresh copy of its cell, with the sensing
  a controller needs (``sense`` every step), and without it;
- raw ``stepSimulation`` of the same cell for as many steps, no commands;

the medians and the trial's ratio to each; then the median wall time of the whole command
``hds run spindle --trials 1`` the first time (an empty cache) and the second time (warm).

    python benchmarks/trial_speed.py [--trials 5] [--repeats 3]
"""

from __future__ import annotations

import argparse
import contextlib
import math
import statistics
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np
from bench_header import machine_line
from hds_tasks.planar.execution import Trial, run_trial
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.world import PlanarWorld
from hds_tasks.spindle.experiment import (
    TASK_FILE,
    SpindleTableSettings,
    build_rows,
    cell_seed,
)
from segment_cache import print_first_and_second

from hds.planar import Pose2
from hds.plugins import resolve_logs
from hds.spec.loader import read_task
from hds.spec.scene import SceneSpec

MAX_TIME_S = 40.0
"""The trials' time limit (``hds run``'s default)."""


@dataclass(frozen=True)
class Timing:
    """One way of running a trial's steps: its wall time, the simulated time it covered and
    where the moving part ended."""

    wall_s: float
    simulated_s: float
    end: Pose2 | None = None

    @property
    def per_simulated_s(self) -> float:
        return self.wall_s / self.simulated_s


@contextlib.contextmanager
def fresh_cell(trial: Trial, scene: SceneSpec) -> Iterator[PlanarWorld]:
    """A new copy of the trial's cell, the moving part at the trial's start."""
    world = PlanarWorld(scene, seed=trial.seed, randomise=trial.randomise)
    try:
        world.reset(Pose2(*trial.start_pose))
        yield world
    finally:
        world.close()


def replayed(trial: Trial, scene: SceneSpec, commands: Sequence[np.ndarray], sense: bool) -> Timing:
    """The trial's stage commands on a fresh copy of its cell, one per step."""
    with fresh_cell(trial, scene) as world:
        started = time.perf_counter()
        for command in commands:
            world.command(command)
            world.step()
            if sense:
                world.sense()
        wall = time.perf_counter() - started
        return Timing(wall, world.sim.time_s, world.sense().pose)


def stepped(trial: Trial, scene: SceneSpec, steps: int) -> Timing:
    """Raw physics steps of the trial's cell, no commands, no sensing."""
    with fresh_cell(trial, scene) as world:
        started = time.perf_counter()
        for _ in range(steps):
            world.sim.step()
        return Timing(time.perf_counter() - started, world.sim.time_s)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=5, help="trials (cells) to time")
    parser.add_argument("--repeats", type=int, default=3, help="first/second command runs")
    args = parser.parse_args()
    raw = read_task(TASK_FILE)
    logs = {d.name: PlanarLog.load(TASK_FILE.parent / d.log) for d in raw.demonstrations if d.log}
    spec = resolve_logs(raw, TASK_FILE.parent)
    scene = spec.scene
    if scene is None:
        raise SystemExit(f"{TASK_FILE} declares no scene")
    settings = SpindleTableSettings(
        trials=1, demonstrated=False, dispositions=("balanced",), dec=("contact",)
    )
    automaton, skills, rows = build_rows(spec, logs, settings)
    row = next(r for r in rows if not r.replanning)
    ways: dict[str, list[Timing]] = {"trial": [], "replay+sense": [], "replay": [], "raw": []}
    apart_m: list[float] = []
    for k in range(args.trials):
        trial = Trial(cell_seed(0, k), row.start_pose, row.path[0], row.path[-1], MAX_TIME_S, False)
        started = time.perf_counter()
        done = run_trial(trial, spec, automaton, row.planner, skills)
        wall = time.perf_counter() - started
        commands = [record.command for record in done.result.context.trace]
        commands = [c for c in commands if c is not None]
        ways["trial"].append(Timing(wall, done.result.time_s))
        ways["replay+sense"].append(replayed(trial, scene, commands, sense=True))
        ways["replay"].append(replayed(trial, scene, commands, sense=False))
        ways["raw"].append(stepped(trial, scene, len(commands)))
        if done.last is not None and (end := ways["replay+sense"][-1].end) is not None:
            apart_m.append(math.hypot(end.x_m - done.last.pose.x_m, end.y_m - done.last.pose.y_m))
        print(
            f"trial {k}: {done.result.reason}, {done.result.time_s:.2f} s simulated, "
            f"{len(commands)} steps, {wall:.2f} s wall"
        )
    print(machine_line())
    trial_median = statistics.median(t.per_simulated_s for t in ways["trial"])
    print(f"spindle, balanced EPP path, contact DEC, {args.trials} trials (medians)")
    for name, timings in ways.items():
        median = statistics.median(t.per_simulated_s for t in timings)
        ratio = "" if name == "trial" else f"   trial / this: {trial_median / median:5.1f}x"
        print(f"  {name:>13}: {median:.4f} s wall per simulated s{ratio}")
    print(f"  the replays end {max(apart_m) * 1e3:.3f} mm at most from where the trials ended")
    print_first_and_second(args.repeats)


if __name__ == "__main__":
    main()
