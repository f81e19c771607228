"""The controllers: section of the task language: strategies, their parameters, cross-checks."""

from __future__ import annotations

import pytest

from hds.control.strategies import GuardedMove, SpiralSearch, strategy_from_spec
from hds.errors import TaskSpecError
from hds.spec import json_schema, parse_task

HEAD = """\
hds: 1
name: press
states:
  - {id: free, contacts: [], dof: 3}
  - {id: touch, contacts: [[tip, top]], dof: 2}
  - {id: in, contacts: [[tip, bore]], dof: 1}
transitions: [[free, touch], [touch, in]]
start: free
goal: in
controllers:
"""
GUARDED = """\
  - transition: [free, touch]
    strategy: guarded-move
    direction: [0, 0, -1]
    speed_m_s: 0.005
    contact_force_n: 8
    timeout_s: 10
"""
SPIRAL = """\
  - transition: [touch, in]
    strategy: spiral-search
    axis: [0, 0, -1]
    force_n: 8
    pitch_m: 0.0008
    speed_m_s: 0.004
    max_radius_m: 0.006
    anchor: goal
"""


def _errors(text: str) -> list[str]:
    with pytest.raises(TaskSpecError) as caught:
        parse_task(text, "press.yaml")
    return [str(d) for d in caught.value.diagnostics]


def test_a_valid_section_becomes_strategies() -> None:
    spec = parse_task(HEAD + GUARDED + SPIRAL, "press.yaml").spec
    strategies = [strategy_from_spec(c) for c in spec.controllers]
    assert isinstance(strategies[0], GuardedMove) and strategies[0].timeout_s == 10
    assert isinstance(strategies[1], SpiralSearch) and strategies[1].anchor == "goal"
    assert list(strategies[0].direction) == [0, 0, -1]
    assert spec.controllers[1].transition == ("touch", "in")


def test_unknown_strategy_and_fields_are_named_with_the_fix() -> None:
    errors = _errors(HEAD + GUARDED.replace("guarded-move", "guarded-mov"))
    assert errors == [
        "press.yaml:11:5: controllers[0]: unknown strategy 'guarded-mov' (known: guarded-move, "
        "force-slide, compliant-insertion, spiral-search); did you mean 'guarded-move'?"
    ]
    errors = _errors(HEAD + GUARDED.replace("timeout_s: 10", "timeout: 10"))
    assert "press.yaml:16:5: controllers[0].timeout: unknown field 'timeout'" in errors[0]
    assert "did you mean 'timeout_s'?" in errors[0]
    assert "contact_force_n" in errors[0]  # the valid fields of this strategy


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("[0, 0, -1]", "[0, 0, 0]"), "controllers[0].direction: a direction must not be the zero"),
        (("speed_m_s: 0.005", "speed_m_s: -1"), "controllers[0].speed_m_s: must be greater than 0"),
        (("[free, touch]", "[free, in]"), "free -> in is not a transition of the automaton"),
        (("[free, touch]", "[free, nowhere]"), "'nowhere' is not a declared state"),
        (("    strategy: guarded-move\n", ""), "required field 'strategy' is missing"),
    ],
)
def test_bad_entries(change: tuple[str, str], message: str) -> None:
    errors = _errors(HEAD + GUARDED.replace(*change))
    assert any(message in e for e in errors), errors
    assert all(e.startswith("press.yaml:") for e in errors)


def test_one_strategy_per_transition_and_consistent_dimensions() -> None:
    errors = _errors(HEAD + GUARDED + GUARDED)
    assert any("already has a strategy at controllers[0]" in e for e in errors), errors
    slide = """\
  - transition: [touch, in]
    strategy: force-slide
    direction: [1, 0]
    normal: [0, 0, -1]
    speed_m_s: 0.01
    normal_force_n: 2
"""
    errors = _errors(HEAD + slide)
    assert any("same number of components (direction has 2, normal has 3)" in e for e in errors)


def test_the_schema_describes_controllers() -> None:
    schema = json_schema()
    assert "controllers" in schema["properties"]
    text = str(schema)
    for strategy in ("guarded-move", "force-slide", "compliant-insertion", "spiral-search"):
        assert strategy in text
