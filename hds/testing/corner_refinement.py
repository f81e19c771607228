"""A toy task for refinement (:mod:`hds.refine_rounds`): the point among walls pushed into the
bottom-left corner of ``point_in_corner.yaml``, with a sticky left wall, so that the most
demonstrated route (free → left → corner) always fails at left → corner (a timeout) and the
other (free → bottom → corner) always works. A ``run`` hook like a task plugin's, through the
real experiment runner: what the refinement loop does can be checked in seconds."""

from __future__ import annotations

import functools
import json
from collections.abc import Mapping
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from hds.automaton import Automaton, Transition
from hds.control import PolicyTable
from hds.executions import ExecutionRecord, attempt_outcomes
from hds.experiments import Runner, Sweep, TrialOutput, canonical_json, digest
from hds.monitor import ProcessMonitor
from hds.planning import LeastCostPlanner, resolve_weights
from hds.plugins import RunRequest
from hds.runtime import HybridSystem
from hds.spec import read_task
from hds.testing.point_plant import ConstantVelocity, PointAmongWalls, WallContactDetector

PUSHES: dict[Transition, tuple[float, float]] = {
    ("free", "left"): (-1.0, 0.0),
    ("free", "bottom"): (0.0, -1.0),
    ("left", "corner"): (0.0, -1.0),
    ("bottom", "corner"): (-1.0, 0.0),
}


@functools.cache
def _planner(job_text: str) -> LeastCostPlanner:
    job = json.loads(job_text)
    spec = read_task(job["task_file"])
    automaton = Automaton.from_spec(spec)
    record = job.get("executions")
    counts = attempt_outcomes(ExecutionRecord(record).read(automaton)) if record else None
    weights = resolve_weights(spec.dispositions, job["disposition"], job["weights"])
    return LeastCostPlanner.for_spec(spec, weights, counts)


def trial(job: Mapping[str, Any], spec: Mapping[str, Any], record: bool) -> TrialOutput:
    """One push into the corner from a start drawn from the trial's seed."""
    planner = _planner(canonical_json(job))
    rng = np.random.default_rng([job["seed"], spec["trial"]])
    policies = {t: ConstantVelocity(*push) for t, push in PUSHES.items()}
    system = HybridSystem(
        planner.automaton, ProcessMonitor(WallContactDetector()), planner, PolicyTable(policies)
    )
    plant = PointAmongWalls(tuple(rng.uniform(0.3, 0.7, 2)), sticky=("left",))
    result = system.run(plant, "free", "corner", max_time_s=3.0, replan=False)
    return TrialOutput(
        {
            "trial": spec["trial"],
            "cell_seed": int(spec["trial"]),
            "success": result.success,
            "reason": result.reason,
            "time_s": result.time_s,
            "attempts": [asdict(a) for a in result.context.attempts],
        }
    )


def run(request: RunRequest, runner: Runner) -> dict[str, Any]:
    """The ``run`` hook of the toy: the plan of the request, ``trials`` times."""
    executions = request.executions
    job = {
        "task_file": str(Path(request.task_file).resolve()),
        "disposition": request.disposition,
        "weights": dict(request.weights),
        "seed": request.seed,
        "executions": str(executions) if executions and executions.exists() else None,
        "executions_sha256": digest([executions]) if executions and executions.exists() else None,
    }
    outcomes = runner.run(
        Sweep("corner", job, [{"trial": k} for k in range(request.trials)], trial)
    )
    times = [o["time_s"] for o in outcomes if o["success"]]
    return {
        "seed": request.seed,
        "path": list(_planner(canonical_json(job)).plan("free", "corner").states),
        "successes": len(times),
        "trials": request.trials,
        "mean_time_s": round(float(np.mean(times)), 3) if times else None,
        "failures": {},
        "trial_attempts": [
            {"trial": o["trial"], "cell_seed": o["cell_seed"], "attempts": o["attempts"]}
            for o in outcomes
        ],
    }
