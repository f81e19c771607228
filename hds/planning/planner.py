"""ξ, the event path planner: ``σ(k) = ξ(γ(k), γ_g)`` (paper 1, section 2).

σ(k) is the sequence of desired events τ_d(k+1) … τ_d(n) taking the task from the current state to
the goal. Subclass :class:`EventPathPlanner` and override :meth:`~EventPathPlanner.search`; the
public :meth:`~EventPathPlanner.plan` checks the ids it is given and that what the hook returns is
a path of the automaton from the start to the goal.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass, field

from hds.automaton import Automaton, StateId, Transition
from hds.errors import MappingContractError, NoPathError


@dataclass(frozen=True)
class PlannedTransition:
    """One desired event τ_d of a plan, its cost and the unweighted cost terms behind it."""

    source: StateId
    target: StateId
    cost: float
    terms: Mapping[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class EventPath:
    """σ: the state path from the current state to the goal, with its cost breakdown."""

    states: tuple[StateId, ...]
    steps: tuple[PlannedTransition, ...] = ()
    cost: float = 0.0

    @property
    def events(self) -> list[Transition]:
        """The desired events τ_d(k+1) … τ_d(n) as transitions."""
        return list(zip(self.states, self.states[1:], strict=False))

    @property
    def next_event(self) -> Transition | None:
        """τ_d(k+1), or None when the path is already at the goal."""
        return (self.states[0], self.states[1]) if len(self.states) > 1 else None


class EventPathPlanner(ABC):
    """ξ: maps the current state and the goal to a desired event path."""

    def __init__(self, automaton: Automaton) -> None:
        self.automaton = automaton

    def plan(self, start: StateId, goal: StateId) -> EventPath:
        """σ from ``start`` to ``goal``; :class:`NoPathError` when there is none."""
        self.automaton.state(start)
        self.automaton.state(goal)
        path = self.search(start, goal)
        if path is None:
            raise NoPathError(
                f"goal {goal!r} cannot be reached from {start!r} over demonstrated transitions"
            )
        return self._check(path, start, goal)

    def next_event(self, state: StateId, goal: StateId) -> Transition | None:
        """τ_d(k+1) from ``state``: what replanning after an event needs."""
        return self.plan(state, goal).next_event

    @abstractmethod
    def search(self, start: StateId, goal: StateId) -> EventPath | None:
        """The hook: a path from ``start`` to ``goal``, or None if the goal is unreachable."""

    def _check(self, path: object, start: StateId, goal: StateId) -> EventPath:
        name = type(self).__name__
        if not isinstance(path, EventPath):
            raise MappingContractError(
                f"{name}.search() must return an EventPath or None, not {type(path).__name__}"
            )
        if not path.states or path.states[0] != start or path.states[-1] != goal:
            raise MappingContractError(
                f"{name}.search() returned a path {list(path.states)} that does not run from "
                f"{start!r} to {goal!r}"
            )
        for source, target in path.events:
            if not self.automaton.has_transition(source, target):
                raise MappingContractError(
                    f"{name}.search() returned {source} -> {target}, which is not a transition "
                    "of the automaton"
                )
        return path
