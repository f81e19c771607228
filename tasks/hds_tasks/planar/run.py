"""``hds run FILE``: the event path planned for a disposition, executed in simulation.

Trial ``k`` runs on the randomised cell of seed ``cell_seed(seed, k)`` (the scene's
``variation``), starting at rest at the start pose (or a pose drawn from the start region),
with the contact-driven DEC (the default), the feature-frame DEC, paper 1's replay DEC or the
force DEC; the segments come
from the task file's recorded demonstrations (``hds demonstrate FILE --all``). The trials are a
:class:`~hds.experiments.Sweep` run by the caller's :class:`~hds.experiments.Runner`.
"""

from __future__ import annotations

import functools
import json
import time
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hds.automaton import Automaton, StateId, Transition
from hds.errors import UsageError
from hds.executions import ExecutionRecord, TransitionOutcomes, attempt_outcomes
from hds.experiments import Runner, Sweep, TrialOutput, canonical_json, digest
from hds.planning import LeastCostPlanner, resolve_weights
from hds.plugins import RunRequest, resolve_logs, with_demonstration_logs
from hds.spec.loader import read_task_document
from hds_tasks.planar.decs import dec_choice
from hds_tasks.planar.execution import Skills, Trial, run_trial
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.monitors import monitor_choice
from hds_tasks.planar.spec import PlanarSpec, endpoints, planar_spec
from hds_tasks.planar.trial_record import outcome, recording_of
from hds_tasks.planar.world import start_poses

MAX_TIME_S = 30.0
"""Simulated time limit of one trial."""


def cell_seed(seed: int, trial: int) -> int:
    """The randomised cell of trial ``trial``."""
    return int(np.random.SeedSequence([seed, trial]).generate_state(1)[0])


def load(task_file: Path, added: Sequence[Path] = ()) -> tuple[PlanarSpec, dict[str, PlanarLog]]:
    """The task (its logs segmented) and its demonstration logs by name, with the ``added``
    demonstration logs (recorded on demand) after the file's own."""
    document = read_task_document(task_file)
    raw = planar_spec(with_demonstration_logs(document.spec, added), task_file)
    resolved = planar_spec(resolve_logs(raw, task_file.parent, document.source), task_file)
    logs = {
        demo.name: PlanarLog.load(task_file.parent / recording)
        for demo in raw.demonstrations
        if (recording := demo.recording(raw.name)) is not None
    }
    if not logs:
        raise UsageError(
            f"{task_file}: no demonstrations to replay; declare waypoint demonstrations and "
            f"record them with 'hds demonstrate {task_file} --all'"
        )
    return resolved, logs


def inputs_digest(task_file: Path, logs: Mapping[str, PlanarLog]) -> str:
    """The task file's and its logs' content: a result file resumes only trials of these."""
    sources = [Path(str(log.metadata["source"])) for log in logs.values()]
    metadata = [s.with_suffix(".json") for s in sources if s.with_suffix(".json").exists()]
    return digest([task_file, *sources, *metadata])


def load_for(
    job: Mapping[str, Any],
    loader: Callable[[Path, Sequence[Path]], tuple[PlanarSpec, dict[str, PlanarLog]]] = load,
) -> tuple[Path, PlanarSpec, dict[str, PlanarLog]]:
    """The task of a job as a worker reads it (with ``loader``; with the job's added
    demonstrations), checked to be the one the sweep started with (a worker on another machine
    must see the same files at the same path)."""
    task_file = Path(job["task_file"])
    spec, logs = loader(task_file, tuple(Path(p) for p in job.get("demonstrations", ())))
    if inputs_digest(task_file, logs) != job["inputs"]:
        raise UsageError(
            f"{task_file}: this worker's task file or logs differ from those the sweep was "
            "started with; give every worker the same files at the same path"
        )
    return task_file, spec, logs


@dataclass(frozen=True)
class _Prepared:
    spec: PlanarSpec
    automaton: Automaton
    planner: LeastCostPlanner
    skills: Skills
    start: StateId
    goal: StateId
    path: tuple[StateId, ...]


def planner_for(spec: PlanarSpec, automaton: Automaton, job: Mapping[str, Any]) -> LeastCostPlanner:
    """ξ of a job: its disposition, weight overrides and (when it names one) the robot's
    execution record, checked by digest to be the one the sweep started with."""
    disposition = job["disposition"]
    implicit = disposition in (None, "balanced") and "balanced" not in spec.dispositions
    weights = resolve_weights(
        spec.dispositions, None if implicit else disposition, job.get("weights") or {}
    )
    return LeastCostPlanner.for_spec(spec, weights, execution_outcomes(job, automaton))


def execution_outcomes(
    job: Mapping[str, Any], automaton: Automaton
) -> dict[Transition, TransitionOutcomes] | None:
    """The robot's outcomes per transition from the execution record a job names (None: it
    names none), checked by digest to be the record the sweep started with."""
    if not job.get("executions"):
        return None
    record = ExecutionRecord(job["executions"])
    if digest([record.path]) != job["executions_sha256"]:
        raise UsageError(
            f"{record.path}: this worker's execution record differs from the one the sweep "
            "was started with"
        )
    return attempt_outcomes(record.read(automaton))


def monitor_job(request: RunRequest) -> dict[str, Any]:
    """The part of a job that names a monitor of one's own (none without: a job of the
    plugin's monitor is the one it always was, its result files resume)."""
    choice = monitor_choice(request.monitor)
    return {} if choice is None else {"monitor": choice}


def executions_job(request: RunRequest) -> dict[str, Any]:
    """The part of a job that names the weights, the execution record planned with and the
    demonstrations added to the task file's."""
    job: dict[str, Any] = {"weights": dict(request.weights)}
    if request.demonstrations:
        job["demonstrations"] = [str(Path(p).resolve()) for p in request.demonstrations]
    if request.executions is not None and request.executions.exists():
        job["executions"] = str(request.executions.resolve())
        job["executions_sha256"] = digest([request.executions])
    return job


@functools.cache
def _prepare(job_text: str) -> _Prepared:
    """What every trial of a job shares, built once per worker process."""
    job = json.loads(job_text)
    task_file, spec, logs = load_for(job)
    automaton = Automaton.from_spec(spec)
    planner = planner_for(spec, automaton, job)
    start, goal = endpoints(spec, task_file)
    path = planner.plan(start, goal).states
    return _Prepared(
        spec, automaton, planner, Skills.of(spec, logs, automaton), start, goal, tuple(path)
    )


def trial_of(job: Mapping[str, Any], k: int) -> tuple[_Prepared, Trial]:
    """Trial ``k`` of a job on its cell (``cell_seed``), and what every trial shares."""
    prepared = _prepare(canonical_json(job))
    cell = cell_seed(int(job["seed"]), k)
    pose = start_poses(prepared.spec.scene, np.random.default_rng(cell), 1)[0]
    return prepared, Trial(
        cell,
        (pose.x_m, pose.y_m, pose.theta_rad),
        prepared.start,
        prepared.goal,
        float(job["max_time_s"]),
        bool(job["replan"]),
        dec=dec_choice(str(job["dec"])),
        monitor=monitor_choice(job.get("monitor")),
    )


def trial(job: Mapping[str, Any], spec: Mapping[str, Any], record: bool) -> TrialOutput:
    """Trial ``spec["trial"]`` of the job (the runner's trial function)."""
    k = int(spec["trial"])
    prepared, run = trial_of(job, k)
    cell = run.seed
    done = run_trial(
        run,
        prepared.spec,
        prepared.automaton,
        prepared.planner,
        prepared.skills,
        record=record,
        gui=bool(job.get("gui")),
    )
    result = {
        "trial": k,
        "cell_seed": cell,
        **outcome(done),
        "attempts": [asdict(a) for a in done.result.context.attempts],
    }
    recording = None
    if record:
        recording = recording_of(
            done,
            f"{prepared.spec.name}-trial-{k:04d}",
            {
                "task_file": job["task_file"],
                "trial": k,
                "cell_seed": cell,
                "job": dict(job),
                "planned": list(prepared.path),
            },
        )
    return TrialOutput(result, recording)


def sweep(request: RunRequest) -> tuple[Sweep, PlanarSpec]:
    """The trials of ``hds run`` as a sweep (the task and its logs checked here, first)."""
    name = dec_choice(request.dec or "contact")
    task_file = Path(request.task_file).resolve()
    spec, logs = load(task_file, request.demonstrations)
    job = {
        "task_file": str(task_file),
        "inputs": inputs_digest(task_file, logs),
        "disposition": request.disposition,
        "dec": name,
        "replan": request.replan,
        "max_time_s": MAX_TIME_S,
        "seed": request.seed,
        "gui": request.gui,
        **executions_job(request),
        **monitor_job(request),
    }
    return Sweep("run", job, [{"trial": k} for k in range(request.trials)], trial), spec


def run_plan(request: RunRequest, runner: Runner) -> dict[str, object]:
    """Execute the plan of the request's disposition ``trials`` times; successes, times,
    failures (each located)."""
    started = time.perf_counter()
    trials, spec = sweep(request)
    planner = planner_for(spec, Automaton.from_spec(spec), trials.job)  # ξ alone: no segments
    path = planner.plan(*endpoints(spec, request.task_file)).states
    outcomes = runner.run(trials)
    return summary(request, spec, list(path), outcomes) | {
        "executor": runner.executor.description,
        "resumed_trials": runner.resumed,
        "wall_time_s": round(time.perf_counter() - started, 2),
    }


def summary(
    request: RunRequest, spec: PlanarSpec, path: list[StateId], outcomes: list[dict[str, Any]]
) -> dict[str, object]:
    """``hds run``'s JSON object from the trials' outcomes."""
    times = [o["time_s"] for o in outcomes if o["success"]]
    return {
        "task": spec.name,
        "file": str(request.task_file),
        "disposition": request.disposition or "balanced",
        "dec": request.dec or "contact",
        **({"monitor": request.monitor} if request.monitor else {}),
        "replanning": request.replan,
        "seed": request.seed,
        "settings": {
            "max_time_s": MAX_TIME_S,
            "physics_dt_s": spec.scene.physics_dt_s,
            "variation": spec.scene.variation.model_dump(),
            "cell_seeds": [cell_seed(request.seed, k) for k in range(request.trials)],
        },
        "path": path,
        "weights": dict(request.weights),
        "demonstrations": len(spec.demonstrations),
        "successes": len(times),
        "trials": request.trials,
        "mean_time_s": round(float(np.mean(times)), 3) if times else None,
        "failures": dict(Counter(o["reason"] for o in outcomes if not o["success"])),
        "failed_trials": [
            {"trial": o["trial"], **o["failure"]} for o in outcomes if o["failure"] is not None
        ],
        "peak_force_n": round(max(o["peak_force_n"] for o in outcomes), 2),
        "executed_paths": [o["visited"] for o in outcomes],
        "trial_attempts": [
            {"trial": o["trial"], "cell_seed": o["cell_seed"], "attempts": o["attempts"]}
            for o in outcomes
        ],
    }
