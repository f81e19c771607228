"""The disposition-weighted least-cost planner ξ over demonstrated transitions (DESIGN §4).

Edge costs ``C_ij = Σ_t W_t·C_t,ij`` come from the cost terms; only demonstrated transitions are
edges. For each goal one Dijkstra search on the reversed graph (SciPy's compiled
:func:`scipy.sparse.csgraph.dijkstra`) yields, for every state, its cost-to-go and its best next
event: the :class:`NextEventTable`. Replanning after an event is then a lookup, and a whole path a
walk along the table.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.sparse.csgraph import dijkstra

from hds.automaton import Automaton, StateId, Transition
from hds.bulk import paused_collection
from hds.errors import MappingContractError, NoPathError
from hds.planning.costs import cost_term
from hds.planning.database import DemonstrationDatabase
from hds.planning.planner import EventPath, EventPathPlanner, PlannedTransition
from hds.planning.weights import Weights

if TYPE_CHECKING:
    from hds.executions import TransitionOutcomes
    from hds.spec.models import TaskSpec

_NO_PREDECESSOR = -9999


@dataclass(frozen=True)
class NextEventTable:
    """For every state index: the best next state index towards one goal, and the cost to go."""

    goal: int
    next_state: NDArray[np.int32]
    cost_to_go: NDArray[np.float64]

    def reaches_goal(self, state: int) -> bool:
        return bool(np.isfinite(self.cost_to_go[state]))


class LeastCostPlanner(EventPathPlanner):
    """ξ as the least-cost path for fixed weights, one next-event table per goal."""

    def __init__(
        self, automaton: Automaton, database: DemonstrationDatabase, weights: Weights
    ) -> None:
        super().__init__(automaton)
        self.database = database
        self.weights = dict(weights)
        self.term_names = [term for term in self.weights]
        columns = []
        for name in self.term_names:
            values = np.asarray(cost_term(name).costs(database), dtype=np.float64)
            if (
                values.shape != (len(database),)
                or not np.all(np.isfinite(values))
                or np.any(values < 0)
            ):
                raise MappingContractError(
                    f"cost term {name!r} must give one finite cost >= 0 per demonstrated transition"
                )
            columns.append(values)
        self.term_costs = np.stack(columns, axis=1) if columns else np.zeros((len(database), 0))
        weight_vector = np.array([self.weights[name] for name in self.term_names])
        self.edge_cost = self.term_costs @ weight_vector
        n = len(database.states)
        # reversed graph: entry [j, i] is the cost of i -> j, so a search from the goal
        # finds every state's cost to go and its successor on the best path
        self._reversed = sp.csr_array(
            (self.edge_cost, (database.target_index, database.source_index)), shape=(n, n)
        )
        self._tables: dict[StateId, NextEventTable] = {}
        self.demonstration_ends: dict[str, StateId] = {}
        """Where each demonstration of the task file ended (:meth:`for_spec`): what a missing
        path's error names."""
        self.recorded = False
        """Whether some of them are recordings (logs, waypoints), which ``hds segment`` reads."""

    @classmethod
    def for_spec(
        cls,
        spec: TaskSpec,
        weights: Weights,
        executions: Mapping[Transition, TransitionOutcomes] | None = None,
    ) -> LeastCostPlanner:
        """The planner for a validated task file; with ``executions`` (the robot's outcomes
        per attempted transition, :func:`hds.executions.attempt_outcomes`) its database holds
        them too."""
        with paused_collection():  # 10^5 states: no use scanning them while they are built
            automaton = Automaton.from_spec(spec)
        database = DemonstrationDatabase.from_spec(spec, automaton)
        if executions:
            database = database.with_executions(executions)
        planner = cls(automaton, database, weights)
        planner.demonstration_ends = {d.name: d.path[-1] for d in spec.demonstrations if d.path}
        planner.recorded = any(d.log or d.waypoints for d in spec.demonstrations)
        return planner

    def plan(self, start: StateId, goal: StateId) -> EventPath:
        """σ from ``start`` to ``goal``; a :class:`~hds.errors.NoPathError` without one names
        where the demonstrations ended."""
        try:
            return super().plan(start, goal)
        except NoPathError as error:
            if not self.demonstration_ends:
                raise
            raise NoPathError(f"{error}; {self._ends_text(start, goal)}") from None

    def _ends_text(self, start: StateId, goal: StateId) -> str:
        ends = ", ".join(f"{name} in {end!r}" for name, end in self.demonstration_ends.items())
        if goal not in self.demonstration_ends.values():
            where = " ('hds segment' on its log shows where it ends)" if self.recorded else ""
            return (
                f"the demonstrations end {ends}, none in {goal!r}: record one that ends "
                f"there{where}"
            )
        return (
            f"the demonstrations end {ends}; none of their transitions leads from {start!r} "
            "towards the goal"
        )

    def table(self, goal: StateId) -> NextEventTable:
        """The next-event table towards ``goal``, computed on first use and kept."""
        table = self._tables.get(goal)
        if table is None:
            table = self._build_table(goal)
            self._tables[goal] = table
        return table

    def _build_table(self, goal: StateId) -> NextEventTable:
        n = len(self.database.states)
        goal_index = self.database.state_index.get(goal)
        if goal_index is None:  # the goal was never demonstrated: nothing reaches it
            return NextEventTable(-1, np.full(n, _NO_PREDECESSOR, np.int32), np.full(n, np.inf))
        cost_to_go, next_state = dijkstra(
            self._reversed, directed=True, indices=[goal_index], return_predecessors=True
        )
        return NextEventTable(goal_index, next_state[0], cost_to_go[0])

    def next_event(self, state: StateId, goal: StateId) -> Transition | None:
        """τ_d(k+1) from ``state`` towards ``goal`` by table lookup; None at the goal.

        Raises :class:`~hds.errors.NoPathError` when the goal cannot be reached from ``state``.
        """
        if state == goal:
            return None
        table = self._tables.get(goal) or self.table(goal)
        index = self.database.state_index.get(state)
        if index is None or not table.reaches_goal(index):
            return self.plan(state, goal).next_event  # raises NoPathError with the message
        return state, self.database.states[table.next_state[index]]

    def cost_to_go(self, state: StateId, goal: StateId) -> float:
        """The least cost from ``state`` to ``goal`` (inf when unreachable)."""
        if state == goal:
            return 0.0
        index = self.database.state_index.get(state)
        return float("inf") if index is None else float(self.table(goal).cost_to_go[index])

    def search(self, start: StateId, goal: StateId) -> EventPath | None:
        if start == goal:
            return EventPath((start,))
        table = self.table(goal)
        index = self.database.state_index.get(start)
        if index is None or not table.reaches_goal(index):
            return None
        states = self.database.states
        path: list[StateId] = [start]
        steps: list[PlannedTransition] = []
        while index != table.goal:
            following = int(table.next_state[index])
            row = self.database.row(index, following)
            terms = dict(zip(self.term_names, self.term_costs[row].tolist(), strict=True))
            steps.append(
                PlannedTransition(
                    states[index], states[following], float(self.edge_cost[row]), terms
                )
            )
            path.append(states[following])
            index = following
        return EventPath(tuple(path), tuple(steps), float(sum(s.cost for s in steps)))

    def transition_costs(self) -> Mapping[Transition, float]:
        """``C_ij`` of every demonstrated transition."""
        return dict(zip(self.database.transitions, self.edge_cost.tolist(), strict=True))
