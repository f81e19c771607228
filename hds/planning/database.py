"""The demonstration database (paper 1, section 3): N, T, R, L per demonstrated transition.

For every transition τ_ij demonstrated at least once:

- ``N_ij``: how often i → j occurs over all demonstrations (repeats within one path count);
- ``T_ij``: the mean demonstrated duration, seconds;
- ``R_ij = A_i·S_i``: dof of the source state times the arcs leaving it in the automaton;
- ``L_ij = 1``.

The columns are NumPy arrays aligned with :attr:`DemonstrationDatabase.transitions`, so cost
terms and the planner work on all transitions at once; :meth:`record` gives one row. With the
robot's executions (:meth:`DemonstrationDatabase.with_executions`) it also holds, per
transition, the robot's completions ``s_ij``, failures ``f_ij``, the summed duration of its
completions, and the unexpected states its failures landed in (the observed i → k).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Protocol

import numpy as np
from numpy.typing import NDArray

from hds.automaton import Automaton, AutomatonDeclaration, StateId, Transition
from hds.errors import UnknownNameError

if TYPE_CHECKING:
    from hds.executions import TransitionOutcomes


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


@dataclass(frozen=True)
class IndexedTransitions:
    """Transitions given as index arrays into a list of state ids (an automaton's
    :attr:`~hds.automaton.Automaton.ids`): how a large database is built without a Python
    object per transition."""

    states: Sequence[StateId]
    source_index: NDArray[np.int64]
    target_index: NDArray[np.int64]


class DemonstrationDatabase:
    """Demonstrated transitions versus their performance measures, as aligned columns."""

    def __init__(
        self,
        transitions: Sequence[Transition] | IndexedTransitions,
        count: NDArray[np.int64],
        mean_duration_s: NDArray[np.float64],
        source_dof: NDArray[np.int64],
        source_out_degree: NDArray[np.int64],
        executed_successes: NDArray[np.int64] | None = None,
        executed_failures: NDArray[np.int64] | None = None,
        executed_time_s: NDArray[np.float64] | None = None,
        landed: Mapping[Transition, Mapping[StateId, int]] | None = None,
    ) -> None:
        """The columns of the paper's measures, and (optional, zeros by default) how often the
        robot completed and failed each transition when it attempted it, how long its
        completions took in all (s), and where its failures landed (its execution record,
        :mod:`hds.executions`). ``transitions`` as pairs of ids or as index arrays."""
        indexed = (
            transitions
            if isinstance(transitions, IndexedTransitions)
            else _index_pairs(list(transitions))
        )
        self.states, self.source_index, self.target_index = _compact(indexed)
        """The states of the demonstrated transitions (in order of first appearance, or of
        ``transitions.states``) and each transition's source and target index into them."""
        self.state_index: dict[StateId, int] = {s: i for i, s in enumerate(self.states)}
        self.count = np.asarray(count, dtype=np.int64)
        self.mean_duration_s = np.asarray(mean_duration_s, dtype=np.float64)
        self.source_dof = np.asarray(source_dof, dtype=np.int64)
        self.source_out_degree = np.asarray(source_out_degree, dtype=np.int64)
        zeros = np.zeros(len(self.source_index), dtype=np.int64)
        self.executed_successes = np.asarray(
            zeros if executed_successes is None else executed_successes, dtype=np.int64
        )
        self.executed_failures = np.asarray(
            zeros if executed_failures is None else executed_failures, dtype=np.int64
        )
        self.executed_time_s = np.asarray(
            zeros if executed_time_s is None else executed_time_s, dtype=np.float64
        )
        self.landed: dict[Transition, dict[StateId, int]] = {
            transition: dict(states) for transition, states in (landed or {}).items()
        }
        """The unexpected states k each transition's failed attempts reached, counted."""
        columns = (
            self.count,
            self.mean_duration_s,
            self.source_dof,
            self.source_out_degree,
            self.executed_successes,
            self.executed_failures,
            self.executed_time_s,
        )
        if any(len(column) != len(self.source_index) for column in columns):
            raise ValueError("every database column needs one entry per transition")

    @cached_property
    def transitions(self) -> list[Transition]:
        """The demonstrated transitions, in the order they were first demonstrated."""
        states = self.states
        return [
            (states[s], states[t])
            for s, t in zip(self.source_index.tolist(), self.target_index.tolist(), strict=True)
        ]

    @classmethod
    def from_demonstrations(
        cls, automaton: Automaton, demonstrations: Iterable[Demonstration]
    ) -> DemonstrationDatabase:
        """Count and time every demonstrated step; each must be an arc of ``automaton``."""
        sources, targets, times = [], [], []
        for path, durations in demonstrations:
            if len(durations) != len(path) - 1:
                raise ValueError(f"{len(durations)} durations for a path of {len(path)} states")
            try:
                steps = np.fromiter(map(automaton.index.__getitem__, path), np.int64, len(path))
            except (KeyError, TypeError):
                unknown = next(s for s in path if s not in automaton)
                raise UnknownNameError(
                    f"demonstrated state {unknown!r} is not a state of the automaton"
                ) from None
            sources.append(steps[:-1])
            targets.append(steps[1:])
            times.append(np.asarray(durations, dtype=np.float64))
        source = np.concatenate(sources) if sources else np.zeros(0, np.int64)
        target = np.concatenate(targets) if targets else np.zeros(0, np.int64)
        duration = np.concatenate(times) if times else np.zeros(0)
        arcs = automaton.has_arcs(source, target)
        if not arcs.all():
            bad = int(np.argmin(arcs))
            ids = automaton.ids
            raise UnknownNameError(
                f"demonstrated step {ids[source[bad]]} -> {ids[target[bad]]} is not a "
                "transition of the automaton"
            )
        keys = source * len(automaton) + target
        _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
        order = np.argsort(first)  # rows in the order transitions were first demonstrated
        rank = np.empty_like(order)
        rank[order] = np.arange(len(order))
        row = rank[inverse.reshape(-1)]
        counts = np.bincount(row, minlength=len(order))
        totals = np.bincount(row, weights=duration, minlength=len(order))
        row_source, row_target = source[first[order]], target[first[order]]
        return cls(
            IndexedTransitions(automaton.ids, row_source, row_target),
            counts,
            totals / np.maximum(counts, 1),
            automaton.dof[row_source],
            automaton.out_degrees[row_source],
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
        self, outcomes: Mapping[Transition, TransitionOutcomes]
    ) -> DemonstrationDatabase:
        """This database with the robot's outcomes of each transition it attempted (attempts of
        transitions never demonstrated are not planned with, and left out)."""
        rows = self.edge_index
        successes = np.zeros(len(self.transitions), dtype=np.int64)
        failures = np.zeros(len(self.transitions), dtype=np.int64)
        times = np.zeros(len(self.transitions), dtype=np.float64)
        landed: dict[Transition, Mapping[StateId, int]] = {}
        for transition, outcome in outcomes.items():
            row = rows.get(transition)
            if row is not None:
                successes[row] += outcome.completed
                failures[row] += outcome.failed
                times[row] += outcome.completed_time_s
                if outcome.landed:
                    landed[transition] = outcome.landed
        return DemonstrationDatabase(
            IndexedTransitions(self.states, self.source_index, self.target_index),
            self.count,
            self.mean_duration_s,
            self.source_dof,
            self.source_out_degree,
            successes,
            failures,
            times,
            landed,
        )

    def __len__(self) -> int:
        return len(self.source_index)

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

    @cached_property
    def _row_keys(self) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        keys = self.source_index * len(self.states) + self.target_index
        order = np.argsort(keys)
        return keys[order], order

    def row(self, source_index: int, target_index: int) -> int:
        """The row of the transition between two state indices (into :attr:`states`)."""
        keys, order = self._row_keys
        at = int(np.searchsorted(keys, source_index * len(self.states) + target_index))
        return int(order[at])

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
        return (self._record(row) for row in range(len(self)))


def _index_pairs(transitions: list[Transition]) -> IndexedTransitions:
    states: dict[StateId, int] = {}
    for transition in transitions:
        for state in transition:
            states.setdefault(state, len(states))
    ends = np.array([[states[s], states[t]] for s, t in transitions], dtype=np.int64)
    ends = ends.reshape(len(transitions), 2)
    return IndexedTransitions(list(states), ends[:, 0], ends[:, 1])


def _compact(
    indexed: IndexedTransitions,
) -> tuple[list[StateId], NDArray[np.int64], NDArray[np.int64]]:
    """Only the states the transitions use, in the order of ``indexed.states``, re-indexed."""
    source = np.asarray(indexed.source_index, dtype=np.int64)
    target = np.asarray(indexed.target_index, dtype=np.int64)
    if source.shape != target.shape or source.ndim != 1:
        raise ValueError("source and target indices must be 1-D arrays of the same length")
    mask = np.zeros(len(indexed.states), dtype=bool)
    mask[source] = True
    mask[target] = True
    used = np.flatnonzero(mask)
    local = np.cumsum(mask) - 1
    states = [indexed.states[i] for i in used.tolist()]
    return states, local[source], local[target]
