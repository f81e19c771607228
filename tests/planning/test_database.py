"""The demonstration database: N, T, R, L per demonstrated transition (paper 1, section 3)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hds import Automaton, ContactFormation, DemonstrationDatabase, State, read_task
from hds.errors import UnknownNameError
from hds.planning.database import IndexedTransitions


def _chain() -> Automaton:
    states = [State(i, ContactFormation.of([("a", i)]), dof) for i, dof in ((1, 0), (2, 3), (3, 2))]
    return Automaton(states, [(2, 3), (3, 2), (3, 1), (2, 1)])


def test_counts_include_repeats_within_one_demonstration() -> None:
    database = DemonstrationDatabase.from_demonstrations(
        _chain(), [([2, 3, 2, 3, 1], [1.0, 2.0, 3.0, 5.0]), ([2, 3, 1], [2.0, 4.0])]
    )
    record = database.record(2, 3)
    assert record.count == 3
    assert record.mean_duration_s == pytest.approx((1.0 + 3.0 + 2.0) / 3)
    assert database.max_count == 3
    assert database.record(3, 1).mean_duration_s == pytest.approx(4.5)


def test_reliability_is_dof_times_out_degree() -> None:
    database = DemonstrationDatabase.from_demonstrations(_chain(), [([2, 3, 1], [1.0, 1.0])])
    assert database.record(2, 3).reliability == 3 * 2
    assert database.record(3, 1).reliability == 2 * 2
    assert database.record(3, 1).length == 1
    assert (2, 1) not in database


def test_spindle_example_database(spindle_file: Path) -> None:
    database = DemonstrationDatabase.from_spec(read_task(spindle_file))
    assert database.max_count == 3
    assert database.record(2, 21).count == 3
    assert database.record(54, 47).count == 3
    assert database.record(8, 38).count == 2
    assert database.record(27, 33).count == 1
    assert database.record(2, 5).mean_duration_s == pytest.approx((1.1 + 1.0) / 2)
    assert database.record(8, 54).reliability == 2 * 6


def test_steps_must_be_arcs_and_undemonstrated_rows_are_errors() -> None:
    with pytest.raises(UnknownNameError, match="1 -> 2 is not a transition"):
        DemonstrationDatabase.from_demonstrations(_chain(), [([1, 2], [1.0])])
    database = DemonstrationDatabase.from_demonstrations(_chain(), [([2, 1], [1.0])])
    with pytest.raises(UnknownNameError, match="never demonstrated"):
        database.record(2, 3)


def test_index_arrays_and_id_pairs_build_the_same_database() -> None:
    automaton = _chain()
    demonstrated = DemonstrationDatabase.from_demonstrations(
        automaton, [([2, 3, 2, 3, 1], [1.0, 2.0, 3.0, 5.0])]
    )
    assert demonstrated.transitions == [(2, 3), (3, 2), (3, 1)]  # first demonstrated first
    columns = (
        demonstrated.count,
        demonstrated.mean_duration_s,
        demonstrated.source_dof,
        demonstrated.source_out_degree,
    )
    by_pairs = DemonstrationDatabase(demonstrated.transitions, *columns)
    index = automaton.index
    by_index = DemonstrationDatabase(
        IndexedTransitions(
            automaton.ids,
            np.array([index[s] for s, _ in demonstrated.transitions]),
            np.array([index[t] for _, t in demonstrated.transitions]),
        ),
        *columns,
    )
    for database in (by_pairs, by_index):
        assert database.transitions == demonstrated.transitions
        assert set(database.states) == {2, 3, 1}
        assert database.record(2, 3) == demonstrated.record(2, 3)
        i, j = database.state_index[3], database.state_index[1]
        assert database.transitions[database.row(i, j)] == (3, 1)
    with pytest.raises(UnknownNameError, match="demonstrated state 9 is not a state"):
        DemonstrationDatabase.from_demonstrations(automaton, [([2, 9], [1.0])])
