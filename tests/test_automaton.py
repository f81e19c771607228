"""The automaton: lookups by id and by contact formation, out-degree S_i."""

from __future__ import annotations

from pathlib import Path

import pytest

from hds import Automaton, ContactFormation, State, UnknownNameError, read_task


def test_lookups_and_out_degree(spindle_file: Path) -> None:
    automaton = Automaton.from_spec(read_task(spindle_file))
    assert len(automaton) == 31
    assert automaton.state(8).dof == 2
    assert automaton.out_degree(8) == 6
    assert set(automaton.successors(21)) == {27, 29}
    assert automaton.by_formation(ContactFormation.of([("d", 5)])).id == 8
    assert automaton.by_formation(ContactFormation.of([("z", 1)])) is None
    assert automaton.has_transition(2, 5)
    assert not automaton.has_transition(1, 47)


def test_unknown_state_suggests_a_close_one() -> None:
    automaton = Automaton([State("free", ContactFormation.free(), 3)], [])
    with pytest.raises(UnknownNameError, match="unknown state 'fre'; did you mean free"):
        automaton.state("fre")


def test_repeated_formations_are_rejected() -> None:
    with pytest.raises(ValueError, match="repeats the formation"):
        Automaton([State(1, ContactFormation.free(), 3), State(2, ContactFormation.of([]), 3)], [])


def test_arcs_from_index_arrays_match_arcs_from_ids() -> None:
    states = [State(i, ContactFormation.of([("v", i)]), i % 3) for i in range(5)]
    by_ids = Automaton(states, [(0, 1), (1, 2), (0, 1), (3, 4), (4, 0)])
    by_index = Automaton.from_indices(states, [0, 1, 3, 4], [1, 2, 4, 0])
    for automaton in (by_ids, by_index):
        assert automaton.transitions == [(0, 1), (1, 2), (3, 4), (4, 0)]  # a repeat is one arc
        assert automaton.out_degrees.tolist() == [1, 1, 0, 1, 1]
        assert automaton.successors(4) == [0]
        assert automaton.has_transition(3, 4) and not automaton.has_transition(4, 3)
        assert not automaton.has_transition(9, 0)
    assert sorted(by_ids.graph.edges) == sorted(by_ids.transitions)
    with pytest.raises(ValueError, match=r"arc indices must lie in \[0, 5\)"):
        Automaton.from_indices(states, [0], [5])
    with pytest.raises(UnknownNameError, match="unknown state 7"):
        Automaton(states, [(0, 7)])
    empty = Automaton(states, [])
    assert not empty.has_transition(0, 1) and empty.successors(0) == []
