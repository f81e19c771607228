"""``spindle-table``: paper 1's Table 1 in simulation — demonstrated and planned paths executed
by the robot, each ``trials`` times, with the DECs of ``dec`` side by side: the contact-driven
DEC (the default), the feature-frame DEC it replaced, the paper's entry-relative replay and the
force DEC (the baselines).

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

import functools
import itertools
import json
import time
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator

from hds.automaton import Automaton, StateId, Transition
from hds.errors import UnknownNameError
from hds.executions import TransitionOutcomes
from hds.experiments import Runner, Sweep, TrialOutput, canonical_json
from hds.planning import EventPathPlanner, FixedPathPlanner, LeastCostPlanner, resolve_weights
from hds.plugins import CommaSeparated, RunRequest, resolve_logs, with_demonstration_logs
from hds.spec.loader import read_task_document
from hds.user_mappings import file_label
from hds_tasks.planar.decs import dec_choice
from hds_tasks.planar.execution import (
    FORCE_FILTER_S,
    FORCE_LIMIT_FACTOR,
    Skills,
    Trial,
    run_trial,
)
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.monitor import OFF_PLAN_DWELL_S
from hds_tasks.planar.monitors import monitor_choice
from hds_tasks.planar.replay import HOLD_S, TAIL_S, TRACKING_GAIN_PER_S
from hds_tasks.planar.run import execution_outcomes, executions_job, inputs_digest, load_for
from hds_tasks.planar.spec import PlanarSpec, endpoints, planar_spec
from hds_tasks.planar.trial_record import outcome, recording_of
from hds_tasks.spindle.cell import TASK_FILE


class SpindleTableSettings(BaseModel):
    """Knobs of the experiment (``hds experiment spindle-table --NAME VALUE``)."""

    model_config = ConfigDict(extra="forbid")

    seed: int = Field(
        0, description="Seed of the randomised cells (trial k: same cell in every row)."
    )
    trials: int = Field(20, ge=1, description="Executions per row.")
    dec: Annotated[tuple[str, ...], CommaSeparated] = Field(
        ("contact",),
        min_length=1,
        description="Controllers, comma-separated, side by side: contact (the contact-driven "
        "DEC, the default), feature (the feature-frame DEC it replaced), replay (paper 1's "
        "entry-relative replay, the baseline), force (the replay with the push "
        "force-controlled), or a class of one's own, module:Class or path/to/file.py:Class.",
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
    demonstrated: bool = Field(
        True, description="Rows of the demonstrated paths beside the EPP rows (false: EPP alone)."
    )
    task_file: str | None = Field(None, description="Task file (default: the shipped one).")
    max_time_s: float = Field(40.0, gt=0, description="Simulated time limit of a trial.")
    cells: Literal["randomised", "recorded"] = Field(
        "randomised",
        description="Trial k on a new randomised cell, or on the cell the replayed "
        "demonstration was recorded on (actuation noise drawn anew per trial).",
    )

    monitor: str | None = Field(
        None,
        description="ψ (or ψ and α) of one's own for every row, module:Class or "
        "path/to/file.py:Class (default: the plugin's monitor).",
    )

    @field_validator("dec")
    @classmethod
    def _known_decs(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        """Every DEC one of the plugin's or a user's class that loads (a file's path made
        absolute, for workers in another folder)."""
        return tuple(dec_choice(name) for name in value)

    @field_validator("monitor")
    @classmethod
    def _known_monitor(cls, value: str | None) -> str | None:
        return monitor_choice(value)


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
    dec: str = "contact"

    @property
    def identity(self) -> dict[str, Any]:
        """The row as pure data: what a trial spec names it by."""
        return {
            "kind": self.kind,
            "name": self.demonstration if self.kind == "demonstrated" else self.disposition,
            "dec": self.dec,
            "replanning": self.replanning,
        }


def cell_seed(seed: int, trial: int) -> int:
    """The randomised cell of trial ``trial``: the same in every row."""
    return int(np.random.SeedSequence([seed, trial]).generate_state(1)[0])


@dataclass
class Table:
    """What every row of the table shares: the task, its logs, automaton and segments, and the
    planners by disposition (built on first use)."""

    spec: PlanarSpec
    logs: dict[str, PlanarLog]
    automaton: Automaton
    skills: Skills
    weights: dict[str, float] = field(default_factory=dict)
    """Weights over every disposition's (``-w executed=30``)."""
    executions: dict[Transition, TransitionOutcomes] | None = None
    """The robot's outcomes per attempted transition, planned with."""
    _planners: dict[str, LeastCostPlanner] = field(default_factory=dict)

    @classmethod
    def of(
        cls,
        spec: PlanarSpec,
        logs: dict[str, PlanarLog],
        weights: dict[str, float] | None = None,
        executions: dict[Transition, TransitionOutcomes] | None = None,
    ) -> Table:
        automaton = Automaton.from_spec(spec)
        skills = Skills.of(spec, logs, automaton)
        return cls(spec, logs, automaton, skills, dict(weights or {}), executions)

    def planner(self, name: str) -> LeastCostPlanner:
        """The least-cost planner of disposition ``name`` (``balanced``: every weight 1 unless
        the file declares it)."""
        if name not in self._planners:
            implicit = name == "balanced" and name not in self.spec.dispositions
            weights = resolve_weights(
                self.spec.dispositions, None if implicit else name, self.weights
            )
            self._planners[name] = LeastCostPlanner.for_spec(self.spec, weights, self.executions)
        return self._planners[name]

    def row(
        self, kind: Literal["demonstrated", "epp"], name: str, dec: str, replanning: bool
    ) -> Row:
        """The row of demonstration ``name`` (kind ``demonstrated``) or of the EPP path of
        disposition ``name`` (kind ``epp``)."""
        own = self.skills.replay
        if kind == "demonstrated":
            schedule = own[name]
            path = (schedule[0].source, *(s.target for s in schedule))
            # after an unexpected event a demonstrated row replans with ``balanced``
            fallback = self.planner("balanced")
            planner: EventPathPlanner = FixedPathPlanner(self.automaton, path, fallback)
            log = self.logs[name]
            return Row(
                name,
                kind,
                None,
                path,
                replanning,
                planner,
                name,
                _start(log),
                _recorded_seed(log),
                dec,
            )
        epp = self.planner(name)
        path = epp.plan(*endpoints(self.spec, "the task")).states
        first = next(
            (n for n, s in own.items() if s and s[0].transition == path[:2]), next(iter(own))
        )
        log = self.logs[first]
        return Row(
            f"epp-{name}",
            kind,
            name,
            path,
            replanning,
            epp,
            None,
            _start(log),
            _recorded_seed(log),
            dec,
        )

    def rows(self, settings: SpindleTableSettings) -> list[Row]:
        """The rows of ``settings``: per DEC and replanning, every demonstration (unless
        ``settings.demonstrated`` is false), then every disposition's EPP path."""
        names = settings.dispositions or tuple(self.spec.dispositions) or ("balanced",)
        replanning = {"off": (False,), "on": (True,), "both": (False, True)}[settings.replanning]
        rows = []
        for dec, replan in itertools.product(settings.dec, replanning):
            if settings.demonstrated:
                rows += [self.row("demonstrated", n, dec, replan) for n in self.skills.replay]
            rows += [self.row("epp", n, dec, replan) for n in names]
        return rows


def build_rows(
    spec: PlanarSpec, logs: dict[str, PlanarLog], settings: SpindleTableSettings
) -> tuple[Automaton, Skills, list[Row]]:
    """The automaton, every demonstration's segments, and the rows of the table."""
    table = Table.of(spec, logs)
    return table.automaton, table.skills, table.rows(settings)


def _recorded_seed(log: PlanarLog) -> int:
    seed = log.metadata.get("seed", 0)
    return seed if isinstance(seed, int) else 0


def _start(log: PlanarLog) -> tuple[float, float, float]:
    x, y, theta = (float(v) for v in log.pose[0])
    return x, y, theta


def job_of(
    task_file: Path, logs: Mapping[str, PlanarLog], settings: SpindleTableSettings
) -> dict[str, Any]:
    """What every trial shares, as pure data (the task by path and content)."""
    return {
        "task_file": str(task_file),
        "inputs": inputs_digest(task_file, logs),
        "seed": settings.seed,
        "max_time_s": settings.max_time_s,
        "skip_ahead": settings.skip_ahead,
        "cells": settings.cells,
        **({} if settings.monitor is None else {"monitor": settings.monitor}),
    }


@functools.cache
def _prepare(job_text: str) -> Table:
    """The table of a job, built once per worker process."""
    job = json.loads(job_text)
    _, spec, logs = load_for(job, load)
    automaton = Automaton.from_spec(spec)
    return Table.of(spec, logs, job.get("weights"), execution_outcomes(job, automaton))


def trial_of(job: Mapping[str, Any], spec: Mapping[str, Any]) -> tuple[Table, Row, Trial]:
    """Trial ``spec["trial"]`` of the row ``spec`` names, the row and the job's table."""
    table = _prepare(canonical_json(job))
    row = table.row(spec["kind"], spec["name"], dec_choice(spec["dec"]), bool(spec["replanning"]))
    seed = cell_seed(int(job["seed"]), int(spec["trial"]))
    recorded = job["cells"] == "recorded"
    return (
        table,
        row,
        Trial(
            row.recorded_seed if recorded else seed,
            row.start_pose,
            row.path[0],
            row.path[-1],
            float(job["max_time_s"]),
            row.replanning,
            bool(job["skip_ahead"]),
            seed if recorded else None,
            row.dec,
            monitor=monitor_choice(job.get("monitor")),
        ),
    )


def trial(job: Mapping[str, Any], spec: Mapping[str, Any], record: bool) -> TrialOutput:
    """Trial ``spec["trial"]`` of the row ``spec`` names (the runner's trial function)."""
    table, row, run = trial_of(job, spec)
    k = int(spec["trial"])
    done = run_trial(
        run,
        table.spec,
        table.automaton,
        row.planner,
        table.skills,
        row.demonstration,
        record=record,
    )
    result = {
        "row": row.name,
        **row.identity,
        "trial": k,
        "cell_seed": run.seed,
        **outcome(done),
        "attempts": [asdict(a) for a in done.result.context.attempts],
    }
    recording = None
    if record:
        replanning = "replan" if row.replanning else "strict"
        recording = recording_of(
            done,
            f"{row.name}-{file_label(row.dec)}-{replanning}-trial-{k:04d}",
            {
                "task_file": job["task_file"],
                "trial": k,
                "cell_seed": run.seed,
                "job": dict(job),
                "row": row.identity,
                "planned": list(row.path),
            },
        )
    return TrialOutput(result, recording)


def sweep(
    task_file: Path,
    logs: Mapping[str, PlanarLog],
    rows: list[Row],
    settings: SpindleTableSettings,
    label: str = "",
    planning: Mapping[str, Any] | None = None,
) -> Sweep:
    """``settings.trials`` trials of every row as a sweep (the same trial keys whether the
    table or ``hds run`` runs them: one result file serves both)."""
    return Sweep(
        "spindle-table",
        {**job_of(task_file, logs, settings), **(planning or {})},
        [{**row.identity, "trial": k} for row in rows for k in range(settings.trials)],
        trial,
        label,
    )


def load(task_file: Path, added: Sequence[Path] = ()) -> tuple[PlanarSpec, dict[str, PlanarLog]]:
    """The task (its logs segmented) and its demonstration logs by name, with the ``added``
    demonstration logs (recorded on demand) after the file's own."""
    document = read_task_document(task_file)
    raw = with_demonstration_logs(document.spec, added)
    if not any(demo.log is not None for demo in raw.demonstrations):
        raise UnknownNameError(f"{task_file}: no demonstration logs ('log:') to replay")
    resolved = resolve_logs(raw, task_file.parent, document.source)  # located log errors
    logs = {
        demo.name: PlanarLog.load(task_file.parent / demo.log)
        for demo in raw.demonstrations
        if demo.log is not None
    }
    return planar_spec(resolved, task_file), logs


def summarise(row: Row, outcomes: list[dict[str, Any]]) -> dict[str, object]:
    """A row of the table from its trials' outcomes."""
    times = [o["time_s"] for o in outcomes if o["success"]]
    failed_at = [o["failure"]["desired"] for o in outcomes if o["failure"]]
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
        "failed_at": dict(Counter(desired for desired in failed_at if desired)),
        "failed_trials": [{"trial": o["trial"], **o["failure"]} for o in outcomes if o["failure"]],
        "mean_replans": round(float(np.mean([o["replans"] for o in outcomes])), 2),
        "peak_force_n": round(max(o["peak_force_n"] for o in outcomes), 1),
        "executed_paths": [o["visited"] for o in outcomes],
    }


def run(settings: SpindleTableSettings, runner: Runner) -> dict[str, object]:
    """The experiment's JSON object (DESIGN §5, experiment outputs)."""
    started = time.perf_counter()
    task_file = (Path(settings.task_file) if settings.task_file else TASK_FILE).resolve()
    spec, logs = load(task_file)
    rows = Table.of(spec, logs).rows(settings)
    trials = sweep(task_file, logs, rows, settings)
    outcomes = runner.run(trials)
    per_row = len(outcomes) // max(len(rows), 1)
    table = [
        summarise(row, outcomes[index * per_row : (index + 1) * per_row])
        for index, row in enumerate(rows)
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
        "executor": runner.executor.description,
        "resumed_trials": runner.resumed,
        "wall_time_s": round(time.perf_counter() - started, 2),
    }


def run_plan(request: RunRequest, runner: Runner) -> dict[str, object]:
    """``hds run``: the EPP path of the request's disposition executed ``trials`` times
    (randomised cells)."""
    task_file = Path(request.task_file).resolve()
    spec, logs = load(task_file, request.demonstrations)
    settings = SpindleTableSettings(
        seed=request.seed,
        trials=request.trials,
        dec=(dec_choice(request.dec or "contact"),),
        replanning="on" if request.replan else "off",
        dispositions=(request.disposition or "balanced",),
        monitor=monitor_choice(request.monitor),  # its errors as usage errors, first
    )
    planning = executions_job(request)
    automaton = Automaton.from_spec(spec)
    table = Table.of(spec, logs, planning["weights"], execution_outcomes(planning, automaton))
    dec = dec_choice(request.dec or "contact")
    row = table.row("epp", request.disposition or "balanced", dec, request.replan)
    outcomes = runner.run(sweep(task_file, logs, [row], settings, "run", planning))
    return {
        "task": spec.name,
        "file": str(task_file),
        "seed": request.seed,
        "weights": dict(request.weights),
        "demonstrations": len(spec.demonstrations),
        **summarise(row, outcomes),
        "trial_attempts": [
            {"trial": o["trial"], "cell_seed": o["cell_seed"], "attempts": o["attempts"]}
            for o in outcomes
        ],
    }
