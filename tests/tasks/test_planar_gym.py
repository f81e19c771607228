"""The Gymnasium environment of a declared planar cell (``hds/Planar-v0``): Gymnasium's checker
on the spindle and both planar examples, the same cell for the same seed, a vectorised run, a
waypoint policy that reaches the goal, potential-based shaping, and bad input."""

from __future__ import annotations

import shutil
from pathlib import Path

import gymnasium
import hds_tasks.gym  # noqa: F401 (registers hds/Planar-v0)
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from hds_tasks.planar.gym_env import PlanarEnv, WaypointPolicy
from typer.testing import CliRunner

from hds.cli import app
from hds.errors import UnknownNameError, UsageError

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture(scope="module")
def examples(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """Both planar examples, discovered and their demonstrations recorded."""
    folder = tmp_path_factory.mktemp("gym")
    found = {}
    for name in ("block_in_corner", "peg_in_slot"):
        source = folder / f"{name}.yaml"
        shutil.copy(EXAMPLES / f"{name}.yaml", source)
        discovered = folder / f"{name}-discovered.yaml"
        runner = CliRunner()
        result = runner.invoke(app, ["discover", str(source), "-o", str(discovered)])
        assert result.exit_code == 0, result.output
        result = runner.invoke(app, ["demonstrate", str(discovered), "--all"])
        assert result.exit_code == 0, result.output
        found[name] = discovered
    return found


@pytest.mark.filterwarnings("ignore:.*Box observation space.*:UserWarning")
@pytest.mark.parametrize("task", ["spindle", "block_in_corner", "peg_in_slot"])
def test_gymnasiums_checker_passes(examples: dict[str, Path], task: str) -> None:
    env = gymnasium.make("hds/Planar-v0", task=str(examples.get(task, task)))
    check_env(env.unwrapped)
    observation, info = env.reset(seed=0)
    assert env.observation_space.contains(observation)
    assert info["state"] == env.unwrapped.start_state and info["next_event"] is not None
    env.close()


def test_the_same_seed_draws_the_same_cell(examples: dict[str, Path]) -> None:
    env = PlanarEnv(examples["block_in_corner"])
    actions = [env.action_space.sample() for _ in range(30)]

    def rollout(seed: int) -> tuple[dict[str, list[float]], np.ndarray]:
        observation, _ = env.reset(seed=seed)
        for action in actions:
            observation, *_ = env.step(action)
        assert env.world is not None
        return env.world.offsets_m(), observation

    first, again, other = rollout(4), rollout(4), rollout(5)
    assert first[0] == again[0] and np.array_equal(first[1], again[1])
    assert first[0] != other[0]
    env.close()


def test_a_waypoint_policy_reaches_the_goal_and_shaping_telescopes(
    examples: dict[str, Path],
) -> None:
    """With γ = 1 the shaping terms of an episode sum to Φ(goal) − Φ(start) = 1: the return of
    an episode that reaches the goal is 2."""
    env = PlanarEnv(examples["block_in_corner"], shaping=True, gamma=1.0)
    for seed in (0, 1):
        observation, info = env.reset(seed=seed)
        policy = WaypointPolicy(env, "down-then-slide")
        total, terminated, truncated = 0.0, False, False
        while not (terminated or truncated):
            observation, reward, terminated, truncated, info = env.step(policy(observation))
            total += reward
        assert terminated and info["goal"] and info["state"] == env.goal_state
        assert total == pytest.approx(2.0)
    env.close()


def test_a_vector_of_environments_steps_in_worker_processes(examples: dict[str, Path]) -> None:
    task = str(examples["peg_in_slot"])
    envs = gymnasium.vector.AsyncVectorEnv(
        [lambda: gymnasium.make("hds/Planar-v0", task=task) for _ in range(2)]
    )
    observations, _ = envs.reset(seed=[0, 1])
    assert observations.shape == (2, *envs.single_observation_space.shape)
    for _ in range(5):
        observations, rewards, terminated, *_ = envs.step(envs.action_space.sample())
    assert rewards.shape == (2,) and not terminated.any()
    envs.close()


def test_bad_input_is_a_clear_error(tmp_path: Path, examples: dict[str, Path]) -> None:
    undiscovered = tmp_path / "corner.yaml"
    shutil.copy(EXAMPLES / "block_in_corner.yaml", undiscovered)
    with pytest.raises(UsageError, match=f"^{undiscovered}: the task has no states yet; run "):
        PlanarEnv(undiscovered)
    unrecorded = tmp_path / "unrecorded.yaml"
    shutil.copy(examples["block_in_corner"], unrecorded)  # its recordings are not beside it
    with pytest.raises(UsageError, match=r"demonstration 'down-then-slide' has not been recorded"):
        PlanarEnv(unrecorded)
    with pytest.raises(UnknownNameError, match=r"unknown task 'spindel'.*did you mean 'spindle'"):
        PlanarEnv("spindel")
    env = PlanarEnv(examples["block_in_corner"])
    with pytest.raises(ValueError, match="no waypoint demonstration 'sideways' \\(there are: "):
        WaypointPolicy(env, "sideways")
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(np.zeros(3, dtype=np.float32))
