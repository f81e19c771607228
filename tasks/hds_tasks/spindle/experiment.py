"""``spindle-table``: paper 1's Table 1 in simulation — demonstrated and planned paths executed
by the robot, each ``trials`` times, with the DECs of ``dec`` side by side: the feature-frame
DEC (the default), the paper's entry-relative replay and the force DEC (the baselines).

Rows: every demonstration's own state path (kind ``demonstrated``: the plan is the demonstrated
path, each state copied from that demonstration), and the EPP path of every disposition (kind
``epp``: each state copied from the demonstration whose segment the DEC finds nearest the
robot's state). With ``replanning`` the same rows run again replanning after an unexpected event
(with the row's disposition, ``balanced`` for demonstrated rows). Trial ``k`` of every row runs
on the same randomised cell (seed derived from ``seed`` and ``k``), so rows are compared on
equal cells. A trial starts at rest at the start pose of the demonstration that is replayed
first, in the first state of the row's path. With ``cells=recorded`` every trial runs on the
cell that demonstration was recorded on instead, the actuation noise and the robot's
calibration drawn anew per trial: the paper's condition, one rig for demonstration and
execution.
"""

from __future__ import annotations

import itertools
import os
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Annotated, Literal, TypedDict

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from hds.automaton import Automaton, StateId
from hds.errors import UnknownNameError
from hds.planning import EventPathPlanner, FixedPathPlanner, LeastCostPlanner, resolve_weights
from hds.plugins import CommaSeparated, resolve_logs
from hds.spec.loader import read_task_document
from hds_tasks.planar.execution import (
    FORCE_FILTER_S,
    FORCE_LIMIT_FACTOR,
    DecName,
    Skills,
    Trial,
    dec_name,
    execute,
)
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.monitor import OFF_PLAN_DWELL_S
from hds_tasks.planar.replay import HOLD_S, TAIL_S, TRACKING_GAIN_PER_S
from hds_tasks.planar.spec import PlanarSpec, endpoints, planar_spec
from hds_tasks.spindle.cell import TASK_FILE


class SpindleTableSettings(BaseModel):
    """Knobs of the experiment (``hds experiment spindle-table --NAME VALUE``)."""

    model_config = ConfigDict(extra="forbid")

    seed: int = Field(
        0, description="Seed of the randomised cells (trial k: same cell in every row)."
    )
    trials: int = Field(20, ge=1, description="Executions per row.")
    dec: Annotated[tuple[DecName, ...], CommaSeparated] = Field(
        ("feature",),
        min_length=1,
        description="Controllers, comma-separated, side by side: feature (the feature-frame "
        "DEC, the default), replay (paper 1's entry-relative replay, the baseline), force "
        "(the replay with the push force-controlled).",
    )
    replanning: Literal["off", "on", "both"] = Field(
        "both", description="Rows without replanning (the paper), with it, or both."
    )
    skip_ahead: bool = Field(
        True, description="An event into a later state of the plan advances the plan."
    )
    dispositions: Annotated[tuple[str, ...], CommaSeparated] | None = Field(
        None, description="EPP rows, comma-separated (default: every disposition of the file)."
    )
    task_file: str | None = Field(None, description="Task file (default: the shipped one).")
    max_time_s: float = Field(40.0, gt=0, description="Simulated time limit of a trial.")
    cells: Literal["randomised", "recorded"] = Field(
        "randomised",
        description="Trial k on a new randomised cell, or on the cell the replayed "
        "demonstration was recorded on (actuation noise drawn anew per trial).",
    )
    workers: int = Field(
        max(1, min(4, os.cpu_count() or 1)), ge=1, description="Parallel simulation processes."
    )


@dataclass(frozen=True)
class Row:
    """One line of the table and what its trials need."""

    name: str
    kind: Literal["demonstrated", "epp"]
    disposition: str | None
    path: tuple[StateId, ...]
    replanning: bool
    planner: EventPathPlanner
    demonstration: str | None
    """The demonstration whose own segments a demonstrated row copies (None: planned)."""
    start_pose: tuple[float, float, float]
    recorded_seed: int
    """The seed of the cell the (first) replayed demonstration was recorded on."""
    dec: DecName = "feature"


@dataclass(frozen=True)
class _Job:
    spec: PlanarSpec
    automaton: Automaton
    skills: Skills
    rows: tuple[Row, ...]
    seed: int
    max_time_s: float
    skip_ahead: bool
    cells: str


_JOB: _Job | None = None
"""The experiment a forked worker runs trials of (set before the pool forks)."""


def cell_seed(seed: int, trial: int) -> int:
    """The randomised cell of trial ``trial``: the same in every row."""
    return int(np.random.SeedSequence([seed, trial]).generate_state(1)[0])


def build_rows(
    spec: PlanarSpec, logs: dict[str, PlanarLog], settings: SpindleTableSettings
) -> tuple[Automaton, Skills, list[Row]]:
    """The automaton, every demonstration's segments, and the rows of the table."""
    automaton = Automaton.from_spec(spec)
    skills = Skills.of(spec, logs, automaton)
    names = settings.dispositions or tuple(spec.dispositions) or ("balanced",)
    planners = {}
    for name in names:
        implicit = name == "balanced" and name not in spec.dispositions  # all weights 1
        weights = resolve_weights(spec.dispositions, None if implicit else name)
        planners[name] = LeastCostPlanner.for_spec(spec, weights)
    fallback = planners.get("balanced") or LeastCostPlanner.for_spec(spec, {})
    replanning = {"off": (False,), "on": (True,), "both": (False, True)}[settings.replanning]
    rows = []
    own = skills.replay
    for dec, replan in itertools.product(settings.dec, replanning):
        for name, schedule in own.items():
            path = (schedule[0].source, *(s.target for s in schedule))
            rows.append(
                Row(
                    name,
                    "demonstrated",
                    None,
                    path,
                    replan,
                    FixedPathPlanner(automaton, path, fallback),
                    name,
                    _start(logs[name]),
                    _recorded_seed(logs[name]),
                    dec,
                )
            )
        for name, planner in planners.items():
            path = planner.plan(*endpoints(spec, "the task")).states
            first = next(
                (n for n, s in own.items() if s and s[0].transition == path[:2]), next(iter(own))
            )
            rows.append(
                Row(
                    f"epp-{name}",
                    "epp",
                    name,
                    path,
                    replan,
                    planner,
                    None,
                    _start(logs[first]),
                    _recorded_seed(logs[first]),
                    dec,
                )
            )
    return automaton, skills, rows


def _recorded_seed(log: PlanarLog) -> int:
    seed = log.metadata.get("seed", 0)
    return seed if isinstance(seed, int) else 0


def _start(log: PlanarLog) -> tuple[float, float, float]:
    x, y, theta = (float(v) for v in log.pose[0])
    return x, y, theta


class Outcome(TypedDict):
    """One trial of a row: how it ended and what it visited."""

    row: int
    success: bool
    failed_at: str | None
    """The desired transition when the trial failed."""
    reason: str
    time_s: float
    visited: list[StateId]
    replans: int
    peak_force_n: float


def _trial(row_index: int, trial_index: int) -> Outcome:
    job = _JOB
    if job is None:
        raise RuntimeError("the experiment's job is set before trials run")
    row = job.rows[row_index]
    seed = cell_seed(job.seed, trial_index)
    recorded = job.cells == "recorded"
    trial = Trial(
        row.recorded_seed if recorded else seed,
        row.start_pose,
        row.path[0],
        row.path[-1],
        job.max_time_s,
        row.replanning,
        job.skip_ahead,
        seed if recorded else None,
        row.dec,
    )
    result, peak = execute(
        trial, job.spec, job.automaton, row.planner, job.skills, row.demonstration
    )
    desired = result.context.desired_event
    return Outcome(
        row=row_index,
        success=result.success,
        failed_at=None if result.success or desired is None else f"{desired[0]}->{desired[1]}",
        reason=result.reason,
        time_s=result.time_s,
        visited=list(result.path),
        replans=result.context.replans,
        peak_force_n=peak,
    )


def load(task_file: Path) -> tuple[PlanarSpec, dict[str, PlanarLog]]:
    """The task (its logs segmented) and its demonstration logs by name."""
    document = read_task_document(task_file)
    raw = document.spec
    if not any(demo.log is not None for demo in raw.demonstrations):
        raise UnknownNameError(f"{task_file}: no demonstration logs ('log:') to replay")
    resolved = resolve_logs(raw, task_file.parent, document.source)  # located log errors
    logs = {
        demo.name: PlanarLog.load(task_file.parent / demo.log)
        for demo in raw.demonstrations
        if demo.log is not None
    }
    return planar_spec(resolved, task_file), logs


def run_rows(
    spec: PlanarSpec,
    automaton: Automaton,
    skills: Skills,
    rows: list[Row],
    settings: SpindleTableSettings,
) -> list[Outcome]:
    """``settings.trials`` trials of every row, on ``settings.workers`` processes."""
    global _JOB
    _JOB = _Job(
        spec,
        automaton,
        skills,
        tuple(rows),
        settings.seed,
        settings.max_time_s,
        settings.skip_ahead,
        settings.cells,
    )
    jobs = [(r, k) for r in range(len(rows)) for k in range(settings.trials)]
    try:
        if settings.workers == 1:
            return [_trial(*job) for job in jobs]
        with ProcessPoolExecutor(settings.workers, mp_context=get_context("fork")) as pool:
            # fork: workers inherit the job; each trial builds its own cell
            return list(pool.map(_trial, *zip(*jobs, strict=True), chunksize=4))
    finally:
        _JOB = None


def summarise(row: Row, outcomes: list[Outcome]) -> dict[str, object]:
    """A row of the table from its trials' outcomes."""
    times = [o["time_s"] for o in outcomes if o["success"]]
    return {
        "name": row.name,
        "kind": row.kind,
        "disposition": row.disposition,
        "path": list(row.path),
        "dec": row.dec,
        "replanning": row.replanning,
        "successes": sum(o["success"] for o in outcomes),
        "trials": len(outcomes),
        "mean_time_s": round(float(np.mean(times)), 3) if times else None,
        "failures": dict(Counter(o["reason"] for o in outcomes if not o["success"])),
        "failed_at": dict(Counter(o["failed_at"] for o in outcomes if o["failed_at"])),
        "mean_replans": round(float(np.mean([o["replans"] for o in outcomes])), 2),
        "peak_force_n": round(max(o["peak_force_n"] for o in outcomes), 1),
        "executed_paths": [o["visited"] for o in outcomes],
    }


def run(settings: SpindleTableSettings) -> dict[str, object]:
    """The experiment's JSON object (DESIGN §5, experiment outputs)."""
    started = time.perf_counter()
    task_file = Path(settings.task_file) if settings.task_file else TASK_FILE
    spec, logs = load(task_file)
    automaton, skills, rows = build_rows(spec, logs, settings)
    outcomes = run_rows(spec, automaton, skills, rows, settings)
    table = [
        summarise(row, [o for o in outcomes if o["row"] == index]) for index, row in enumerate(rows)
    ]
    return {
        "experiment": "spindle-table",
        "seed": settings.seed,
        "settings": {
            **settings.model_dump(),
            "task_file": str(task_file),
            "physics_dt_s": spec.scene.physics_dt_s,
            "variation": spec.scene.variation.model_dump(),
            "force_limit_n": FORCE_LIMIT_FACTOR * spec.scene.robot.max_force_n,
            "force_filter_s": FORCE_FILTER_S,
            "tracking_gain_per_s": TRACKING_GAIN_PER_S,
            "tail_s": TAIL_S,
            "hold_s": HOLD_S,
            "off_plan_dwell_s": OFF_PLAN_DWELL_S,
            "cell_seeds": [cell_seed(settings.seed, k) for k in range(settings.trials)],
        },
        "rows": table,
        "wall_time_s": round(time.perf_counter() - started, 2),
    }


def run_plan(
    task_file: Path, disposition: str | None, dec: str, trials: int, seed: int, replan: bool
) -> dict[str, object]:
    """``hds run``: the EPP path of ``disposition`` executed ``trials`` times (randomised cells)."""

    name = dec_name(dec)
    spec, logs = load(task_file)
    settings = SpindleTableSettings(
        seed=seed,
        trials=trials,
        dec=(name,),
        replanning="on" if replan else "off",
        dispositions=(disposition or "balanced",),
    )
    automaton, skills, rows = build_rows(spec, logs, settings)
    epp = [row for row in rows if row.kind == "epp"]
    outcomes = run_rows(spec, automaton, skills, epp, settings)
    summary = summarise(epp[0], outcomes)
    return {"task": spec.name, "file": str(task_file), "seed": seed, **summary}
