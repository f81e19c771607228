"""Automaton discovery for the spindle cell: the planar plugin's exploration
(:mod:`hds_tasks.planar.discovery`), with the spindle's own scripted sweeps — the human's way in
at a random tilt and offset, or one of the demonstrator's strategies with fresh variation —
after reading any recorded demonstration logs.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from hds.planar import Pose2
from hds.spec.loader import read_task
from hds.spec.models import TaskSpec
from hds_tasks.planar.discovery import Discovery, discovered_spec, explore
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.spec import PlanarSpec, planar_spec
from hds_tasks.planar.waypoints import Segment
from hds_tasks.spindle.cell import TASK_FILE, scene
from hds_tasks.spindle.demonstrator import STRATEGIES, strategy_program
from hds_tasks.spindle.insertion import Waypoint, reference_insertion, segments


def _sweep(rng: np.random.Generator, episode: int) -> tuple[Pose2, list[Segment]]:
    if episode % 2 == 0:
        jitter = rng.normal(0.0, 0.002, 2)
        plan = [
            Waypoint(
                (w.pose[0] + jitter[0], w.pose[1] + jitter[1], w.pose[2]),
                w.duration_s,
                w.gain_per_s,
            )
            for w in reference_insertion(float(rng.uniform(0.25, 0.45)))
        ]
    else:
        plan = strategy_program(STRATEGIES[episode // 2 % len(STRATEGIES)], rng)
    return Pose2(*plan[0].pose), segments(plan, scene().robot.max_speed_m_s)


def task_without_automaton() -> PlanarSpec:
    """The shipped task file's scene and dispositions, before any automaton."""
    shipped = read_task(TASK_FILE, without_automaton=True)
    task = TaskSpec.model_validate(
        {
            "hds": 1,
            "name": "spindle",
            "description": "Spindle insertion (paper 1): automaton discovered by exploration in "
            "simulation (hds discover spindle).",
            "task": "spindle",
            "scene": scene().model_dump(mode="json", exclude_unset=True),
            "dispositions": shipped.dispositions,
            "refine": [r.model_dump(mode="json", exclude_unset=True) for r in shipped.refine],
        }
    )
    return planar_spec(task, TASK_FILE)


def discover(
    budget_s: float = 300.0,
    seed: int = 0,
    logs: Sequence[PlanarLog] = (),
    progress: Callable[[float], None] | None = None,
) -> tuple[TaskSpec, Discovery]:
    """Explore for ``budget_s`` simulated seconds (deterministic for a seed) after reading the
    formations and transitions of recorded demonstration ``logs`` (``progress`` is told the
    simulated seconds spent); the task with the discovered automaton, and what exploration
    found. Raises ``NoPathError`` when it misses the goal."""
    spec = task_without_automaton()
    found = explore(spec, budget_s, seed, logs=logs, sweep=_sweep, progress=progress)
    return discovered_spec(spec, found, budget_s), found
