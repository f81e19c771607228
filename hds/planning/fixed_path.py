"""ξ for repeating a demonstration: the demonstrated path itself, and another planner from any
other state (the usual scheme of copying demonstrated paths, paper 1 section 5)."""

from __future__ import annotations

from collections.abc import Sequence

from hds.automaton import Automaton, StateId
from hds.planning.planner import EventPath, EventPathPlanner, PlannedTransition


class FixedPathPlanner(EventPathPlanner):
    """ξ returning ``path`` when asked from its first to its last state; every other request
    (replanning after an unexpected event) goes to ``fallback``, or has no answer without one."""

    def __init__(
        self,
        automaton: Automaton,
        path: Sequence[StateId],
        fallback: EventPathPlanner | None = None,
    ) -> None:
        super().__init__(automaton)
        self.path = tuple(automaton.state(state).id for state in path)
        self.fallback = fallback

    def search(self, start: StateId, goal: StateId) -> EventPath | None:
        if (start, goal) == (self.path[0], self.path[-1]):
            steps = tuple(
                PlannedTransition(a, b, 0.0) for a, b in zip(self.path, self.path[1:], strict=False)
            )
            return EventPath(self.path, steps)
        return None if self.fallback is None else self.fallback.plan(start, goal)
