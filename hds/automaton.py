"""The discrete state automaton of a task: contact formations γ and the arcs between them.

States carry their contact formation and the dof ``A_i`` of the moving part; ``S_i`` is the number
of arcs leaving state ``i`` (paper 1, section 3). The automaton is a thin, typed view over a
:class:`networkx.DiGraph`, which stays available as :attr:`Automaton.graph`.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import Protocol

import networkx as nx

from hds.contacts import ContactFormation
from hds.errors import UnknownNameError

StateId = int | str
Transition = tuple[StateId, StateId]


class StateDeclaration(Protocol):
    """What :meth:`Automaton.from_spec` reads of a declared state (a ``hds.spec.StateSpec``)."""

    @property
    def id(self) -> StateId: ...

    @property
    def formation(self) -> ContactFormation: ...

    @property
    def dof(self) -> int: ...

    @property
    def label(self) -> str | None: ...


class AutomatonDeclaration(Protocol):
    """What :meth:`Automaton.from_spec` reads of a task file (a ``hds.spec.TaskSpec``; typed
    structurally so that the automaton does not import the task language built on it)."""

    @property
    def states(self) -> Sequence[StateDeclaration]: ...

    @property
    def transitions(self) -> Sequence[Transition]: ...


@dataclass(frozen=True)
class State:
    """A discrete state γ: its id, contact formation, dof ``A_i`` and optional label."""

    id: StateId
    formation: ContactFormation
    dof: int
    label: str | None = None

    def __str__(self) -> str:
        label = f" ({self.label})" if self.label else ""
        return f"{self.id}{label} {self.formation}"


class Automaton:
    """States and arcs, with lookups by id and by contact formation."""

    def __init__(self, states: Iterable[State], transitions: Iterable[Transition]) -> None:
        self._states: dict[StateId, State] = {}
        self._by_formation: dict[ContactFormation, State] = {}
        for state in states:
            if state.id in self._states:
                raise ValueError(f"duplicate state id {state.id!r}")
            if state.formation in self._by_formation:
                other = self._by_formation[state.formation].id
                raise ValueError(f"state {state.id!r} repeats the formation of state {other!r}")
            self._states[state.id] = state
            self._by_formation[state.formation] = state
        self.graph: nx.DiGraph[StateId] = nx.DiGraph()
        self.graph.add_nodes_from(self._states)
        for source, target in transitions:
            self.state(source)
            self.state(target)
            self.graph.add_edge(source, target)

    @classmethod
    def from_spec(cls, spec: AutomatonDeclaration) -> Automaton:
        """The automaton a validated task file declares."""
        states = (State(s.id, s.formation, s.dof, s.label) for s in spec.states)
        return cls(states, spec.transitions)

    def __contains__(self, state_id: object) -> bool:
        return state_id in self._states

    def __iter__(self) -> Iterator[State]:
        return iter(self._states.values())

    def __len__(self) -> int:
        return len(self._states)

    @property
    def transitions(self) -> list[Transition]:
        return list(self.graph.edges)

    def state(self, state_id: StateId) -> State:
        """The state with this id; an unknown id raises with a did-you-mean suggestion."""
        try:
            return self._states[state_id]
        except (KeyError, TypeError):
            names = [str(s) for s in self._states]
            close = difflib.get_close_matches(str(state_id), names, n=1)
            hint = f"; did you mean {close[0]}?" if close else ""
            raise UnknownNameError(f"unknown state {state_id!r}{hint}") from None

    def by_formation(self, formation: ContactFormation) -> State | None:
        """The state whose contact formation this is, or None if the automaton has none."""
        return self._by_formation.get(formation)

    def has_transition(self, source: StateId, target: StateId) -> bool:
        return bool(self.graph.has_edge(source, target))

    def successors(self, state_id: StateId) -> list[StateId]:
        return list(self.graph.successors(self.state(state_id).id))

    def out_degree(self, state_id: StateId) -> int:
        """``S_i``: the number of arcs leaving state ``i``."""
        return int(self.graph.out_degree(self.state(state_id).id))
