"""Speed of the Gymnasium environment of a planar cell against raw PyBullet stepping of it.

Prints, measured in one run on this machine, for the spindle (by name) or a task file:

- **raw**: the cell's PyBullet world commanded a random twist and stepped one monitor period
  (the same physics steps an env step takes), with nothing read back: the floor;
- **env**: ``hds/Planar-v0`` stepped with the same actions (sensing, ψ's formation, the
  automaton state, ξ's next event and cost to go, the reward), through ``gymnasium.make``'s
  wrappers;

each as environment steps per second and simulated seconds per wall second (median of
``--repeats`` runs of ``--steps`` steps), and the env's rate as a fraction of the raw one.

    python benchmarks/gym_speed.py [--task spindle] [--steps 2000] [--repeats 5]
"""

from __future__ import annotations

import argparse
import statistics
import time

import gymnasium
import hds_tasks.gym  # noqa: F401 (registers hds/Planar-v0)
import numpy as np
from bench_header import machine_line
from hds_tasks.planar.gym_env import PlanarEnv


def raw_rate(env: PlanarEnv, actions: np.ndarray) -> float:
    """Steps per second of the env's own world, commanded and stepped only."""
    env.reset(seed=0)
    world = env.world
    assert world is not None
    started = time.perf_counter()
    for action in actions:
        world.command(action.astype(np.float64))
        world.step(env.steps_per_action)
    return len(actions) / (time.perf_counter() - started)


def env_rate(env: gymnasium.Env[np.ndarray, np.ndarray], actions: np.ndarray) -> float:
    """Steps per second of the registered env (restarted when an episode ends)."""
    env.reset(seed=0)
    started = time.perf_counter()
    for action in actions:
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    return len(actions) / (time.perf_counter() - started)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default="spindle", help="the spindle, or a planar task file")
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    wrapped = gymnasium.make("hds/Planar-v0", task=args.task)
    env: PlanarEnv = wrapped.unwrapped  # type: ignore[assignment]
    rng = np.random.default_rng(0)
    low, high = env.action_space.low, env.action_space.high
    actions = rng.uniform(low, high, (args.steps, 3)).astype(np.float32)
    period = env.steps_per_action * env.task.scene.physics_dt_s
    raw = statistics.median(raw_rate(env, actions) for _ in range(args.repeats))
    full = statistics.median(env_rate(wrapped, actions) for _ in range(args.repeats))
    print(machine_line())
    print(
        f"task: {args.task}  steps: {args.steps} x {args.repeats}  env step: "
        f"{env.steps_per_action} physics steps ({period * 1e3:.1f} ms simulated)"
    )
    for name, rate in (("raw PyBullet", raw), ("hds/Planar-v0", full)):
        print(f"{name:>14}: {rate:8.0f} steps/s  {rate * period:6.1f} simulated s per wall s")
    print(f"env / raw: {full / raw:.2f}")
    wrapped.close()


if __name__ == "__main__":
    main()
