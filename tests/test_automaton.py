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
