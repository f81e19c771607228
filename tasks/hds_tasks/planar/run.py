"""``hds run FILE``: the event path planned for a disposition, executed in simulation.

Trial ``k`` runs on the randomised cell of seed ``cell_seed(seed, k)`` (the scene's
``variation``), starting at rest at the start pose (or a pose drawn from the start region),
with the feature-frame DEC (the default), paper 1's replay DEC or the force DEC; the segments come
from the task file's recorded demonstrations (``hds demonstrate FILE --all``).
"""

from __future__ import annotations

import time
from collections import Counter
from pathlib import Path

import numpy as np

from hds.automaton import Automaton
from hds.errors import UsageError
from hds.planning import LeastCostPlanner, resolve_weights
from hds.plugins import resolve_logs
from hds.spec.loader import read_task_document
from hds_tasks.planar.execution import Skills, Trial, dec_name, execute
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.spec import PlanarSpec, endpoints, planar_spec
from hds_tasks.planar.world import start_poses

MAX_TIME_S = 30.0
"""Simulated time limit of one trial."""


def cell_seed(seed: int, trial: int) -> int:
    """The randomised cell of trial ``trial``."""
    return int(np.random.SeedSequence([seed, trial]).generate_state(1)[0])


def load(task_file: Path) -> tuple[PlanarSpec, dict[str, PlanarLog]]:
    """The task (its logs segmented) and its demonstration logs by name."""
    document = read_task_document(task_file)
    raw = planar_spec(document.spec, task_file)
    resolved = planar_spec(resolve_logs(raw, task_file.parent, document.source), task_file)
    logs = {
        demo.name: PlanarLog.load(task_file.parent / recording)
        for demo in raw.demonstrations
        if (recording := demo.recording(raw.name)) is not None
    }
    if not logs:
        raise UsageError(
            f"{task_file}: no demonstrations to replay; declare waypoint demonstrations and "
            "record them with 'hds demonstrate FILE --all'"
        )
    return resolved, logs


def run_plan(
    task_file: Path, disposition: str | None, dec: str, trials: int, seed: int, replan: bool
) -> dict[str, object]:
    """Execute the plan of ``disposition`` ``trials`` times; successes, times, failures."""
    name = dec_name(dec)
    started = time.perf_counter()
    spec, logs = load(Path(task_file))
    automaton = Automaton.from_spec(spec)
    implicit = disposition in (None, "balanced") and "balanced" not in spec.dispositions
    weights = resolve_weights(spec.dispositions, None if implicit else disposition)
    planner = LeastCostPlanner.for_spec(spec, weights)
    start, goal = endpoints(spec, task_file)
    path = planner.plan(start, goal).states
    skills = Skills.of(spec, logs, automaton)
    outcomes = []
    for k in range(trials):
        cell = cell_seed(seed, k)
        pose = start_poses(spec.scene, np.random.default_rng(cell), 1)[0]
        trial = Trial(
            cell, (pose.x_m, pose.y_m, pose.theta_rad), start, goal, MAX_TIME_S, replan, dec=name
        )
        result, peak = execute(trial, spec, automaton, planner, skills)
        outcomes.append((result, peak))
    times = [result.time_s for result, _ in outcomes if result.success]
    return {
        "task": spec.name,
        "file": str(task_file),
        "disposition": disposition or "balanced",
        "dec": dec,
        "replanning": replan,
        "seed": seed,
        "settings": {
            "max_time_s": MAX_TIME_S,
            "physics_dt_s": spec.scene.physics_dt_s,
            "variation": spec.scene.variation.model_dump(),
            "cell_seeds": [cell_seed(seed, k) for k in range(trials)],
        },
        "path": list(path),
        "successes": len(times),
        "trials": trials,
        "mean_time_s": round(float(np.mean(times)), 3) if times else None,
        "failures": dict(Counter(result.reason for result, _ in outcomes if not result.success)),
        "peak_force_n": round(max(peak for _, peak in outcomes), 2),
        "executed_paths": [list(result.path) for result, _ in outcomes],
        "wall_time_s": round(time.perf_counter() - started, 2),
    }
