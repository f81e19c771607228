"""The discrete state automaton of a task: contact formations γ and the arcs between them.

States carry their contact formation and the dof ``A_i`` of the moving part; ``S_i`` is the number
of arcs leaving state ``i`` (paper 1, section 3). Arcs are kept as arrays of state indices (a
compressed sparse row adjacency), so an automaton of 10^6 arcs is built in a fraction of a second;
a :class:`networkx.DiGraph` view is built on first use of :attr:`Automaton.graph` (for drawing).
"""

from __future__ import annotations

import difflib
import itertools
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hds.contacts import ContactFormation
from hds.errors import UnknownNameError

if TYPE_CHECKING:
    import networkx as nx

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
        """``transitions`` as pairs of state ids (a repeated pair is one arc)."""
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
        self.ids: list[StateId] = list(self._states)
        """The state ids in declaration order: the index of a state is its position here."""
        self.index: dict[StateId, int] = {state_id: i for i, state_id in enumerate(self.ids)}
        self.dof: NDArray[np.int64] = np.fromiter(
            (state.dof for state in self._states.values()), np.int64, len(self.ids)
        )
        """``A_i`` of every state, by index."""
        pairs = transitions if isinstance(transitions, Sequence) else list(transitions)
        try:
            ends = np.fromiter(
                map(self.index.__getitem__, itertools.chain.from_iterable(pairs)),
                np.int64,
                2 * len(pairs),
            ).reshape(len(pairs), 2)
        except (KeyError, TypeError):
            for source, target in pairs:
                self.state(source)
                self.state(target)
            raise
        self._set_arcs(ends[:, 0], ends[:, 1])

    @classmethod
    def from_indices(
        cls, states: Sequence[State], sources: ArrayLike, targets: ArrayLike
    ) -> Automaton:
        """An automaton whose arcs are given as index arrays into ``states`` (the fast way to
        build a large one)."""
        automaton = cls(states, ())
        source_index = np.asarray(sources, dtype=np.int64)
        target_index = np.asarray(targets, dtype=np.int64)
        n = len(automaton.ids)
        if source_index.shape != target_index.shape or source_index.ndim != 1:
            raise ValueError("sources and targets must be 1-D arrays of the same length")
        if len(source_index) and (
            min(source_index.min(), target_index.min()) < 0
            or max(source_index.max(), target_index.max()) >= n
        ):
            raise ValueError(f"arc indices must lie in [0, {n})")
        automaton._set_arcs(source_index, target_index)
        return automaton

    def _set_arcs(self, sources: NDArray[np.int64], targets: NDArray[np.int64]) -> None:
        n = len(self.ids)
        keys, first = np.unique(sources * n + targets, return_index=True)
        keep = np.sort(first)  # one arc per pair, in the order first given
        self.arc_sources: NDArray[np.int64] = sources[keep]
        """Source index of every arc, in the order the arcs were declared."""
        self.arc_targets: NDArray[np.int64] = targets[keep]
        """Target index of every arc."""
        self._sorted_keys = keys  # source·n + target, ascending: rows of successors
        self._row_start = np.searchsorted(keys, np.arange(n + 1) * n).astype(np.int64)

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
        """Every arc as a pair of ids, in the order declared."""
        ids = self.ids
        return [
            (ids[s], ids[t])
            for s, t in zip(self.arc_sources.tolist(), self.arc_targets.tolist(), strict=True)
        ]

    @cached_property
    def graph(self) -> nx.DiGraph[StateId]:
        """The automaton as a networkx digraph (built on first use: networkx is imported
        only for it)."""
        import networkx as nx

        graph: nx.DiGraph[StateId] = nx.DiGraph()
        graph.add_nodes_from(self.ids)
        graph.add_edges_from(self.transitions)
        return graph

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
        try:
            key = self.index[source] * len(self.ids) + self.index[target]
        except (KeyError, TypeError):
            return False
        at = int(self._sorted_keys.searchsorted(key))
        return at < len(self._sorted_keys) and int(self._sorted_keys[at]) == key

    def has_arcs(self, sources: NDArray[np.int64], targets: NDArray[np.int64]) -> NDArray[np.bool_]:
        """Whether each ``sources[k] → targets[k]`` (state indices) is an arc."""
        keys = np.asarray(sources, dtype=np.int64) * len(self.ids) + targets
        if not len(self._sorted_keys):
            return np.zeros(keys.shape, dtype=bool)
        found = np.minimum(np.searchsorted(self._sorted_keys, keys), len(self._sorted_keys) - 1)
        matched: NDArray[np.bool_] = self._sorted_keys[found] == keys
        return matched

    def successors(self, state_id: StateId) -> list[StateId]:
        """The states one arc away from ``state_id`` (in index order)."""
        i = self.index[self.state(state_id).id]
        row = self._sorted_keys[self._row_start[i] : self._row_start[i + 1]] - i * len(self.ids)
        return [self.ids[j] for j in row.tolist()]

    @cached_property
    def out_degrees(self) -> NDArray[np.int64]:
        """``S_i`` of every state, by index."""
        return np.diff(self._row_start)

    def out_degree(self, state_id: StateId) -> int:
        """``S_i``: the number of arcs leaving state ``i``."""
        i = self.index[self.state(state_id).id]
        return int(self._row_start[i + 1] - self._row_start[i])
