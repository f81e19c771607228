"""A Gymnasium environment of a declared planar cell: any planar task file, or the spindle by
name (``gymnasium.make("hds/Planar-v0", task="corner.yaml")`` after ``import hds_tasks.gym``).

- **Observation**: the pose ``(x m, y m, θ rad)``, the stage's velocity ``(vx, vy, ω)``, the
  compliant joint's compression (0 without one) and each fixed part's horizontal force
  ``(fx, fy)`` in N, in the order the scene declares the parts: what the cell records.
- **Action**: the stage's twist ``(vx m/s, vy m/s, ω rad/s)``, bounded by the stage's speed and
  rate limits; each step commands it for one period of the process monitor (``LOG_RATE_HZ``).
- **Info**: ψ's ``formation``, the automaton ``state`` it is (None off the automaton), ξ's
  ``next_event`` towards the goal and its ``cost_to_go`` for the env's disposition (None and inf
  where the demonstrations do not reach the goal).
- **Reward**: 1 on reaching the goal (``terminated``); with ``shaping``, plus the potential-based
  term γ Φ(s′) − Φ(s), Φ = −cost to go / cost to go from the start (Ng, Harada and Russell 1999:
  it leaves the optimal policy unchanged). ``truncated`` once ``max_time_s`` simulated seconds
  have passed.
- ``reset(seed=…)`` draws the cell's variation (friction, placement errors, actuation noise)
  from the seed: the same cell for the same seed.

The task file must be discovered (it has states) and its demonstrations recorded
(``hds demonstrate FILE --all``): ξ plans over them.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from hds.automaton import Automaton, StateId
from hds.plugins import load_task
from hds.refinement import Refiner
from hds.spec.loader import read_task
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.logs import LOG_RATE_HZ
from hds_tasks.planar.run import MAX_TIME_S, load, planner_for
from hds_tasks.planar.spec import endpoints
from hds_tasks.planar.waypoints import Segment, reached, segments, servo_velocity
from hds_tasks.planar.world import PlanarWorld, start_poses

Observation = NDArray[np.float32]


def task_path(task: str | Path) -> Path:
    """A task file's path, or the file an installed plugin ships when ``task`` names one."""
    path = Path(task)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return path
    plugin = load_task(str(task))
    if plugin.task_file is None:
        raise ValueError(f"task plugin {task!r} ships no task file to build an environment of")
    return plugin.task_file


class PlanarEnv(gymnasium.Env[Observation, NDArray[np.float32]]):
    """The simulated planar cell of a task file, stepped at the process monitor's rate."""

    metadata: dict[str, Any] = {"render_modes": []}  # noqa: RUF012 (Gymnasium's attribute)

    def __init__(
        self,
        task: str | Path,
        *,
        disposition: str = "balanced",
        shaping: bool = False,
        gamma: float = 0.99,
        max_time_s: float = MAX_TIME_S,
    ) -> None:
        self.task_file = task_path(task)
        self.task, _ = load(self.task_file)  # (``spec`` is Gymnasium's EnvSpec)
        self.start_state, self.goal_state = endpoints(self.task, self.task_file)
        self.automaton = Automaton.from_spec(self.task)
        self.planner = planner_for(self.task, self.automaton, {"disposition": disposition})
        self.shaping, self.gamma, self.max_time_s = shaping, gamma, max_time_s
        scene = self.task.scene
        self.cell = PlanarCell(scene)
        self.fixed_names = [part.name for part in scene.fixed]
        self.refiner = Refiner(self.task.refine, [self.cell.goal_formation()])
        robot = scene.robot
        limits = np.array(
            [robot.max_speed_m_s, robot.max_speed_m_s, robot.max_rate_rad_s], dtype=np.float32
        )
        self.action_space = spaces.Box(-limits, limits, dtype=np.float32)
        size = 7 + 2 * len(self.fixed_names)
        self.observation_space = spaces.Box(-np.inf, np.inf, (size,), dtype=np.float32)
        self.steps_per_action = max(1, round(1.0 / (LOG_RATE_HZ * scene.physics_dt_s)))
        start_cost = self.planner.cost_to_go(self.start_state, self.goal_state)
        self._cost_scale = start_cost if math.isfinite(start_cost) and start_cost > 0 else 1.0
        finite = [
            cost
            for state in self.automaton
            if math.isfinite(cost := self.planner.cost_to_go(state.id, self.goal_state))
        ]
        self._lowest_potential = -max(finite, default=0.0) / self._cost_scale
        self.world: PlanarWorld | None = None
        self._potential = 0.0

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Observation, dict[str, Any]]:
        super().reset(seed=seed)
        if self.world is not None:
            self.world.close()
        cell_seed = int(self.np_random.integers(2**31))
        self.world = PlanarWorld(self.task.scene, seed=cell_seed, randomise=True)
        self.cell = self.world.cell
        self.world.reset(start_poses(self.task.scene, self.np_random, 1)[0])
        self.refiner.reset()
        sample = self.world.sense()
        observation, info = self._observe(sample)
        self._potential = self._potential_of(info["state"])
        return observation, info

    def step(
        self, action: NDArray[np.float32]
    ) -> tuple[Observation, float, bool, bool, dict[str, Any]]:
        world = self.world
        if world is None:
            raise RuntimeError("call reset() before step()")
        world.command(np.asarray(action, dtype=np.float64))
        world.step(self.steps_per_action)
        sample = world.sense()
        observation, info = self._observe(sample)
        terminated = bool(info["goal"])
        reward = 1.0 if terminated else 0.0
        if self.shaping:
            potential = 0.0 if terminated else self._potential_of(info["state"])
            reward += self.gamma * potential - self._potential
            self._potential = potential
        truncated = not terminated and sample.time_s >= self.max_time_s
        return observation, reward, terminated, truncated, info

    def close(self) -> None:
        if self.world is not None:
            self.world.close()
            self.world = None

    def _observe(self, sample: PlanarSample) -> tuple[Observation, dict[str, Any]]:
        assert self.world is not None
        velocity = self.world.joint_sensor.read().velocity[:3]
        forces = [sample.forces_n.get(name, (0.0, 0.0)) for name in self.fixed_names]
        observation = np.concatenate(
            [sample.pose_vector(), velocity, [sample.compression_m], np.ravel(forces)]
        ).astype(np.float32)
        formation = self.cell.formation(sample, self.refiner)
        state = self.automaton.by_formation(formation)
        state_id = None if state is None else state.id
        cost = math.inf if state_id is None else self.planner.cost_to_go(state_id, self.goal_state)
        following = None
        if state_id is not None and math.isfinite(cost) and state_id != self.goal_state:
            following = self.planner.next_event(state_id, self.goal_state)
        info = {
            "time_s": sample.time_s,
            "formation": str(formation),
            "state": state_id,
            "next_event": following,
            "cost_to_go": cost,
            "goal": self.cell.reaches_goal(formation, sample.pose),
        }
        return observation, info

    def _potential_of(self, state: StateId | None) -> float:
        """Φ: minus the cost to go, scaled by the start's (the lowest where it is unknown)."""
        if state is None:
            return self._lowest_potential
        cost = self.planner.cost_to_go(state, self.goal_state)
        return -cost / self._cost_scale if math.isfinite(cost) else self._lowest_potential


class WaypointPolicy:
    """A baseline policy for :class:`PlanarEnv`: the servo of a waypoint demonstration's
    straight segments (as ``hds demonstrate`` follows them, without their push limits: the
    action is a twist), one segment after another by the time each takes or until its target
    is reached."""

    def __init__(self, env: PlanarEnv, demonstration: str) -> None:
        written = read_task(env.task_file).demonstrations  # as written: waypoints, not logs
        demo = next((d for d in written if d.name == demonstration), None)
        if demo is None or not demo.waypoints:
            names = [d.name for d in written if d.waypoints]
            raise ValueError(
                f"{env.task_file}: no waypoint demonstration {demonstration!r} (there are: "
                f"{', '.join(names) or 'none'})"
            )
        robot = env.task.scene.robot
        self.plan = segments(env.task.scene, demo.waypoints)
        self.period_s = env.steps_per_action * env.task.scene.physics_dt_s
        self.limits = (robot.max_speed_m_s, robot.max_rate_rad_s)
        self.segment, self.elapsed_s = 0, 0.0

    def __call__(self, observation: Observation) -> NDArray[np.float32]:
        pose = np.asarray(observation[:3], dtype=np.float64)
        while self.segment < len(self.plan) and self._done(self.plan[self.segment], pose):
            self.segment, self.elapsed_s = self.segment + 1, 0.0
        if self.segment == len(self.plan):
            return np.zeros(3, dtype=np.float32)
        velocity = servo_velocity(self.plan[self.segment], self.elapsed_s, pose, *self.limits)
        self.elapsed_s += self.period_s
        return velocity.astype(np.float32)

    def _done(self, segment: Segment, pose: NDArray[np.float64]) -> bool:
        end = segment.duration_s if segment.duration_s is not None else segment.timeout_s
        if self.elapsed_s >= end:
            return True
        if segment.duration_s is not None or self.elapsed_s < segment.travel_s:
            return False
        return reached(segment, pose)
