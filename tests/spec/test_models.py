"""The task language models, from Python, and the JSON Schema."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from pydantic import ValidationError

import hds
from hds.contacts import ContactFormation
from hds.spec import TaskSpec, json_schema, parse_task, read_task_document


def _task(**changes: object) -> dict[str, object]:
    task: dict[str, object] = {
        "hds": 1,
        "name": "toy",
        "states": [
            {"id": 2, "contacts": [], "dof": 3},
            {"id": "mid", "contacts": [["a", 7]], "dof": 2},
            {"id": 1, "contacts": [["a", 7], ["b", 3]], "dof": 0},
        ],
        "transitions": [[2, "mid"], ["mid", 1]],
        "start": 2,
        "goal": 1,
    }
    task.update(changes)
    return task


def test_ids_may_be_integers_or_strings() -> None:
    spec = TaskSpec.model_validate(_task())
    assert [s.id for s in spec.states] == [2, "mid", 1]
    assert spec.transitions == [(2, "mid"), ("mid", 1)]


def test_contact_formations_are_unordered_sets_of_unordered_pairs() -> None:
    spec = TaskSpec.model_validate(_task())
    assert spec.state(1).formation == ContactFormation.of([(3, "b"), ("7", "a")])
    assert str(spec.state(1).formation) == "{3-b, 7-a}"


def test_cross_reference_errors_carry_exact_locations() -> None:
    with pytest.raises(ValidationError) as caught:
        TaskSpec.model_validate(_task(transitions=[[2, "mid"], ["mid", 9]], start="nope"))
    locs = {error["loc"] for error in caught.value.errors()}
    assert locs == {("transitions", 1, 1), ("start",)}


def test_string_and_integer_ids_are_told_apart_with_a_hint() -> None:
    with pytest.raises(ValidationError, match=r"did you mean 2 \(an integer\)"):
        TaskSpec.model_validate(_task(start="2"))


def test_a_pair_cannot_repeat_or_touch_itself() -> None:
    states = [{"id": 1, "contacts": [["a", 7], [7, "a"], ["b", "b"]], "dof": 0}]
    with pytest.raises(ValidationError) as caught:
        TaskSpec.model_validate(_task(states=states, transitions=[], start=1, goal=1))
    messages = [error["msg"] for error in caught.value.errors()]
    assert any("listed twice" in m for m in messages)
    assert any("cannot touch itself" in m for m in messages)


def test_dead_ends_and_unreachable_states_are_warnings(tmp_path: Path) -> None:
    text = (
        "hds: 1\nname: t\nstates:\n  - {id: 1, dof: 1}\n  - {id: 2, contacts: [[a, 1]], dof: 0}\n"
        "  - {id: 3, contacts: [[a, 2]], dof: 0}\ntransitions: [[1, 2]]\nstart: 1\ngoal: 2\n"
    )
    document = parse_task(text, "t.yaml")
    assert document.warnings == ()  # about the automaton's shape, not the input
    assert document.spec.dead_ends() == [3]
    assert [str(w) for w in document.shape_warnings] == [
        "t.yaml:6:10: warning: states[2].id: state 3 is a dead end: no transition leaves it and "
        "it is not the goal",
        "t.yaml:6:10: warning: states[2].id: state 3 cannot be reached from start 1",
    ]


def test_json_schema_describes_the_language(tmp_path: Path) -> None:
    schema = json_schema()
    json.dumps(schema)  # serialisable
    assert schema["additionalProperties"] is False
    assert set(schema["required"]) == {"hds", "name"}
    assert schema["anyOf"] == [{"required": ["states", "start", "goal"]}, {"required": ["scene"]}]
    state = schema["$defs"]["StateSpec"]
    assert state["properties"]["id"] == {
        "anyOf": [{"type": "integer"}, {"type": "string", "minLength": 1}],
        "description": "Unique id of the state, an integer or a string.",
        "title": "Id",
    }


def test_spindle_example_loads(spindle_file: Path) -> None:
    document = read_task_document(spindle_file)
    assert document.warnings == ()
    assert len(document.spec.states) == 31
    assert hds.read_task(spindle_file) == document.spec
