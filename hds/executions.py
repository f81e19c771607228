"""The robot's own executions, per attempted transition: what the planner ξ learns from φ.

The loop (:class:`~hds.runtime.HybridSystem`) notes every desired event i → j it attempted in
``RunContext.attempts`` (:class:`~hds.context.Attempt`): *completed* (it reached j),
*elsewhere* (an unexpected state k), *skipped* (a later state of the plan: counted neither
way), or the run's failure reason (``timeout``, a fault) when it ended during the attempt. An
:class:`ExecutionRecord` keeps attempts beside the task file, append-only, one JSON line each,
and :func:`attempt_outcomes` sums them per transition (:class:`TransitionOutcomes`) for
:meth:`~hds.planning.database.DemonstrationDatabase.with_executions`: the ``executed``,
``executed_time`` and ``executed_reliability`` cost terms, and where failures landed.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from hds.automaton import Automaton, StateId, Transition
from hds.context import COMPLETED, Attempt
from hds.errors import Diagnostic, TaskSpecError
from hds.io import output_error

FORMAT = "hds-executions"


@dataclass(frozen=True)
class Entry:
    """One line of an execution record: an attempt, and the trial it came from."""

    attempt: Attempt
    dec: str
    seed: int
    cell: int | None = None
    round: int | None = None


class ExecutionRecord:
    """``TASK.executions.jsonl`` beside the task file: every attempt the robot made, appended
    (one synced write per batch), never rewriting the task file."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)

    @classmethod
    def beside(cls, task_file: str | os.PathLike[str]) -> ExecutionRecord:
        """The record of ``task_file`` (``corner.yaml`` → ``corner.executions.jsonl``)."""
        task = Path(task_file)
        return cls(task.with_name(f"{task.stem}.executions.jsonl"))

    def append(self, entries: Iterable[Entry]) -> int:
        """Add entries at the end (created on first use); how many."""
        lines = [
            json.dumps(
                {
                    "format": FORMAT,
                    **asdict(entry.attempt),
                    "dec": entry.dec,
                    "seed": entry.seed,
                    "cell": entry.cell,
                    "round": entry.round,
                },
                separators=(",", ":"),
            )
            for entry in entries
        ]
        if not lines:
            return 0
        try:
            descriptor = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o666)
        except OSError as problem:
            raise output_error(self.path, problem) from None
        try:
            os.write(descriptor, ("\n".join(lines) + "\n").encode())
            os.fsync(descriptor)
        finally:
            os.close(descriptor)
        return len(lines)

    def read(self, automaton: Automaton) -> list[Entry]:
        """Every entry (none when there is no record yet), each checked against ``automaton``:
        a line that is not an entry, or names a state or transition the automaton lacks, is a
        located error (``FILE:LINE``); a torn last line (a write cut short) is ignored."""
        try:
            text = self.path.read_bytes().decode("utf-8", errors="replace")
        except FileNotFoundError:
            return []
        except OSError as problem:
            raise output_error(self.path, problem) from None
        lines = text.split("\n")
        if lines and lines[-1] == "":
            lines.pop()
        elif lines:
            lines.pop()  # torn: no newline yet
        entries, problems = [], []
        for number, line in enumerate(lines, start=1):
            entry, message = _entry(line, automaton)
            if message:
                problems.append(Diagnostic(str(self.path), number, 1, "", message))
            elif entry is not None:
                entries.append(entry)
        if problems:
            raise TaskSpecError(problems[:20])
        return entries


def _entry(line: str, automaton: Automaton) -> tuple[Entry | None, str]:
    try:
        data: Any = json.loads(line)
    except json.JSONDecodeError:
        data = None
    keys = ("source", "target", "outcome", "time_s", "dec", "seed")
    if (
        not isinstance(data, dict)
        or data.get("format") != FORMAT
        or any(k not in data for k in keys)
    ):
        return None, (
            "not an execution entry written by hds (it needs format, source, target, outcome, "
            "time_s, dec, seed); remove the line or the record"
        )
    source, target, reached = data["source"], data["target"], data.get("reached")
    if not automaton.has_transition(source, target):
        return None, (
            f"attempted transition {source} -> {target} is not in the task's automaton (the "
            "record is from another version of the task file?); move the record aside"
        )
    if reached is not None and reached not in automaton:
        return None, f"reached state {reached!r} is not in the task's automaton"
    if not isinstance(data["time_s"], int | float) or not isinstance(data["seed"], int):
        return None, "time_s must be a number and seed an integer"
    attempt = Attempt(source, target, str(data["outcome"]), reached, float(data["time_s"]))
    return Entry(attempt, str(data["dec"]), data["seed"], data.get("cell"), data.get("round")), ""


@dataclass(frozen=True)
class TransitionOutcomes:
    """What the robot did when it attempted one transition i → j (skipped attempts count
    neither way)."""

    completed: int = 0
    failed: int = 0
    completed_time_s: float = 0.0
    """The summed duration of the completions (s)."""
    landed: Mapping[StateId, int] = field(default_factory=dict)
    """The unexpected states k it reached instead (the observed i → k), with how often."""

    @property
    def counts(self) -> tuple[int, int]:
        """``(completed, failed)``."""
        return self.completed, self.failed

    def with_attempt(self, attempt: Attempt) -> TransitionOutcomes:
        """These outcomes and one more attempt."""
        if attempt.outcome == COMPLETED:
            return TransitionOutcomes(
                self.completed + 1,
                self.failed,
                self.completed_time_s + attempt.time_s,
                self.landed,
            )
        if not attempt.failed:
            return self
        landed = dict(self.landed)
        if attempt.reached is not None:
            landed[attempt.reached] = landed.get(attempt.reached, 0) + 1
        return TransitionOutcomes(self.completed, self.failed + 1, self.completed_time_s, landed)


def attempt_outcomes(entries: Iterable[Entry]) -> dict[Transition, TransitionOutcomes]:
    """The robot's outcomes per attempted transition."""
    outcomes: dict[Transition, TransitionOutcomes] = {}
    for entry in entries:
        transition = entry.attempt.transition
        outcomes[transition] = outcomes.get(transition, TransitionOutcomes()).with_attempt(
            entry.attempt
        )
    return outcomes
