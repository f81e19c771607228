"""Executing an event path on the simulated cell through :class:`~hds.runtime.HybridSystem`:
the plant (stage velocity in, sensor channels out, a force limit), ψ/α online, ξ and the DEC φ
(the paper's replay, or the replay with the push force-controlled). A trial ends in success
(the goal state reached) or a failure reason: an unexpected event (without replanning), a
formation the automaton lacks, no path after replanning, the replayed motion running out
(``timeout``), or a support force over the limit (``force-limit``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from hds.automaton import Automaton, StateId
from hds.monitor import ProcessMonitor
from hds.planar import Pose2
from hds.planning import EventPathPlanner
from hds.runtime import HybridSystem, Plant, RunResult
from hds_tasks.spindle.demonstrator import LOG_RATE_HZ
from hds_tasks.spindle.force_replay import ForceReplayController
from hds_tasks.spindle.monitor import SpindleDetector
from hds_tasks.spindle.replay import Array, ReplayController, ReplaySegment
from hds_tasks.spindle.scene import SpindleSample, SpindleScene

FORCE_LIMIT_N = 150.0
"""A support force (moving average over ``FORCE_FILTER_S``) above this ends a trial."""
FORCE_FILTER_S = 0.05
FORCE_LIMIT = "force-limit"


class SpindlePlant(Plant[SpindleSample, Array]):
    """The cell as a plant: one physics step per control period."""

    def __init__(self, scene: SpindleScene) -> None:
        self.scene = scene
        window = max(1, round(FORCE_FILTER_S / scene.sim.dt_s))
        self._forces = np.zeros(window)
        self._steps = 0
        self.peak_force_n = 0.0

    def sense(self) -> SpindleSample:
        sample = self.scene.sense()
        self._forces[self._steps % len(self._forces)] = max(sample.support_forces_n.values())
        self.peak_force_n = max(self.peak_force_n, float(self._forces.mean()))
        return sample

    def command(self, command: Array) -> None:
        self.scene.command(command)

    def step(self) -> float:
        self._steps += 1
        return self.scene.step()

    def fault(self) -> str | None:
        return FORCE_LIMIT if self._forces.mean() > FORCE_LIMIT_N else None


@dataclass(frozen=True)
class Trial:
    """One execution: the cell's seed, the start pose, and what drives it."""

    seed: int
    start_pose: tuple[float, float, float]
    start: StateId
    goal: StateId
    max_time_s: float
    replan: bool
    skip_ahead: bool = True
    noise_seed: int | None = None
    """Its own actuation-noise stream on the cell of ``seed`` (None: the cell's stream)."""
    dec: Literal["replay", "force"] = "replay"
    """φ: the paper's replay, or the replay with the push force-controlled."""


def execute(
    trial: Trial,
    automaton: Automaton,
    planner: EventPathPlanner,
    segments: Sequence[ReplaySegment],
    schedule: Sequence[ReplaySegment] = (),
) -> tuple[RunResult, float]:
    """Run one trial on a fresh randomised cell; the result and the peak filtered force (N)."""
    scene = SpindleScene(seed=trial.seed, randomise=True, noise_seed=trial.noise_seed)
    try:
        scene.reset(Pose2(*trial.start_pose))
        every = max(1, round(1 / LOG_RATE_HZ / scene.sim.dt_s))
        monitor = ProcessMonitor(SpindleDetector(automaton, scene.parts_fixed, every))
        kind = ForceReplayController if trial.dec == "force" else ReplayController
        system = HybridSystem(automaton, monitor, planner, kind(segments, schedule))
        plant = SpindlePlant(scene)
        result = system.run(
            plant,
            trial.start,
            trial.goal,
            max_time_s=trial.max_time_s,
            replan=trial.replan,
            skip_ahead=trial.skip_ahead,
        )
        return result, plant.peak_force_n
    finally:
        scene.close()
