"""The demonstration database (paper 1, section 3): N, T, R, L per demonstrated transition.

For every transition τ_ij demonstrated at least once:

- ``N_ij``: how often i → j occurs over all demonstrations (repeats within one path count);
- ``T_ij``: the mean demonstrated duration, seconds;
- ``R_ij = A_i·S_i``: dof of the source state times the arcs leaving it in the automaton;
- ``L_ij = 1``.

The columns are NumPy arrays aligned with :attr:`DemonstrationDatabase.transitions`, so cost
terms and the planner work on all transitions at once; :meth:`record` gives one row.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from hds.automaton import Automaton, AutomatonDeclaration, StateId, Transition
from hds.errors import UnknownNameError


class DemonstrationDeclaration(Protocol):
    """What the database reads of a declared demonstration (a ``hds.spec.DemonstrationSpec``)."""

    @property
    def name(self) -> str: ...

    @property
    def path(self) -> Sequence[StateId] | None: ...

    @property
    def durations(self) -> Sequence[float] | None: ...


class TaskDeclaration(AutomatonDeclaration, Protocol):
    """What :meth:`DemonstrationDatabase.from_spec` reads of a task file (a
    ``hds.spec.TaskSpec``, typed structurally: the planner does not import the task language)."""

    @property
    def demonstrations(self) -> Sequence[DemonstrationDeclaration]: ...


Demonstration = tuple[Sequence[StateId], Sequence[float]]
"""A demonstrated state path and its per-transition durations in seconds."""


@dataclass(frozen=True)
class TransitionRecord:
    """One row of the database: how transition ``source → target`` was demonstrated."""

    source: StateId
    target: StateId
    count: int
    mean_duration_s: float
    source_dof: int
    source_out_degree: int

    @property
    def reliability(self) -> int:
        """``R_ij = A_i·S_i`` (the cost term adds one)."""
        return self.source_dof * self.source_out_degree

    @property
    def length(self) -> int:
        """``L_ij = 1``."""
        return 1


class DemonstrationDatabase:
    """Demonstrated transitions versus their performance measures, as aligned columns."""

    def __init__(
        self,
        transitions: Sequence[Transition],
        count: NDArray[np.int64],
        mean_duration_s: NDArray[np.float64],
        source_dof: NDArray[np.int64],
        source_out_degree: NDArray[np.int64],
        executed_successes: NDArray[np.int64] | None = None,
        executed_failures: NDArray[np.int64] | None = None,
    ) -> None:
        """The columns of the paper's measures, and (optional, zeros by default) how often the
        robot completed and failed each transition when it attempted it (its execution
        record, :mod:`hds.executions`)."""
        self.transitions: list[Transition] = list(transitions)
        self.count = np.asarray(count, dtype=np.int64)
        self.mean_duration_s = np.asarray(mean_duration_s, dtype=np.float64)
        self.source_dof = np.asarray(source_dof, dtype=np.int64)
        self.source_out_degree = np.asarray(source_out_degree, dtype=np.int64)
        zeros = np.zeros(len(self.transitions), dtype=np.int64)
        self.executed_successes = np.asarray(
            zeros if executed_successes is None else executed_successes, dtype=np.int64
        )
        self.executed_failures = np.asarray(
            zeros if executed_failures is None else executed_failures, dtype=np.int64
        )
        columns = (
            self.count,
            self.mean_duration_s,
            self.source_dof,
            self.source_out_degree,
            self.executed_successes,
            self.executed_failures,
        )
        if any(len(column) != len(self.transitions) for column in columns):
            raise ValueError("every database column needs one entry per transition")
        self.states: list[StateId] = []
        self.state_index: dict[StateId, int] = {}
        for transition in self.transitions:
            for state in transition:
                if state not in self.state_index:
                    self.state_index[state] = len(self.states)
                    self.states.append(state)
        index = self.state_index
        self.source_index = np.fromiter(
            (index[s] for s, _ in self.transitions), np.int64, len(self.transitions)
        )
        self.target_index = np.fromiter(
            (index[t] for _, t in self.transitions), np.int64, len(self.transitions)
        )

    @classmethod
    def from_demonstrations(
        cls, automaton: Automaton, demonstrations: Iterable[Demonstration]
    ) -> DemonstrationDatabase:
        """Count and time every demonstrated step; each must be an arc of ``automaton``."""
        counts: dict[Transition, int] = {}
        totals: dict[Transition, float] = {}
        for path, durations in demonstrations:
            if len(durations) != len(path) - 1:
                raise ValueError(f"{len(durations)} durations for a path of {len(path)} states")
            for source, target, duration in zip(path, path[1:], durations, strict=False):
                if not automaton.has_transition(source, target):
                    raise UnknownNameError(
                        f"demonstrated step {source} -> {target} is not a transition of the "
                        "automaton"
                    )
                counts[source, target] = counts.get((source, target), 0) + 1
                totals[source, target] = totals.get((source, target), 0.0) + float(duration)
        transitions = list(counts)
        return cls(
            transitions,
            np.array([counts[t] for t in transitions], dtype=np.int64),
            np.array([totals[t] / counts[t] for t in transitions], dtype=np.float64),
            np.array([automaton.state(s).dof for s, _ in transitions], dtype=np.int64),
            np.array([automaton.out_degree(s) for s, _ in transitions], dtype=np.int64),
        )

    @classmethod
    def from_spec(
        cls, spec: TaskDeclaration, automaton: Automaton | None = None
    ) -> DemonstrationDatabase:
        """The database of a task file's demonstrations."""
        automaton = automaton or Automaton.from_spec(spec)
        demonstrated: list[Demonstration] = []
        unsegmented = []
        for demo in spec.demonstrations:
            if demo.path is None or demo.durations is None:
                unsegmented.append(demo.name)
            else:
                demonstrated.append((demo.path, demo.durations))
        if unsegmented:
            raise ValueError(
                f"demonstrations {unsegmented} are logs: segment them first "
                "(hds.plugins.resolve_logs)"
            )
        return cls.from_demonstrations(automaton, demonstrated)

    def with_executions(
        self, outcomes: Mapping[Transition, tuple[int, int]]
    ) -> DemonstrationDatabase:
        """This database with the robot's ``(completed, failed)`` attempts of each transition
        (attempts of transitions never demonstrated are not planned with, and left out)."""
        rows = self.edge_index
        successes = np.zeros(len(self.transitions), dtype=np.int64)
        failures = np.zeros(len(self.transitions), dtype=np.int64)
        for transition, (completed, failed) in outcomes.items():
            row = rows.get(transition)
            if row is not None:
                successes[row] += completed
                failures[row] += failed
        return DemonstrationDatabase(
            self.transitions,
            self.count,
            self.mean_duration_s,
            self.source_dof,
            self.source_out_degree,
            successes,
            failures,
        )

    def __len__(self) -> int:
        return len(self.transitions)

    def __contains__(self, transition: object) -> bool:
        return transition in self.edge_index

    @property
    def max_count(self) -> int:
        """``N_max``: the count of the most demonstrated transition (0 when empty)."""
        return int(self.count.max()) if len(self.count) else 0

    @property
    def reliability(self) -> NDArray[np.int64]:
        """``R_ij = A_i·S_i`` for every transition."""
        return self.source_dof * self.source_out_degree

    @cached_property
    def edge_index(self) -> dict[Transition, int]:
        """Row of each transition."""
        return {transition: row for row, transition in enumerate(self.transitions)}

    def record(self, source: StateId, target: StateId) -> TransitionRecord:
        """The row of ``source → target``; raises if it was never demonstrated."""
        try:
            row = self.edge_index[source, target]
        except KeyError:
            raise UnknownNameError(
                f"transition {source} -> {target} was never demonstrated"
            ) from None
        return self._record(row)

    def _record(self, row: int) -> TransitionRecord:
        source, target = self.transitions[row]
        return TransitionRecord(
            source,
            target,
            int(self.count[row]),
            float(self.mean_duration_s[row]),
            int(self.source_dof[row]),
            int(self.source_out_degree[row]),
        )

    def records(self) -> Iterator[TransitionRecord]:
        """Every row, in the order transitions were first demonstrated."""
        return (self._record(row) for row in range(len(self.transitions)))
