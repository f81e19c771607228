"""ψ, α and the process monitor, tested with hand-built run contexts."""

from __future__ import annotations

import pytest

from hds import (
    Automaton,
    ContactFormation,
    EventDetector,
    EventPath,
    ProcessMonitor,
    RunContext,
    State,
    StateTransition,
)
from hds.errors import MappingContractError

FREE = ContactFormation.free()
TOUCH = ContactFormation.of([("a", 1)])
OTHER = ContactFormation.of([("b", 2)])


def _context() -> RunContext:
    automaton = Automaton(
        [State("free", FREE, 2), State("touch", TOUCH, 1), State("other", OTHER, 1)],
        [("free", "touch"), ("free", "other"), ("other", "touch")],
    )
    context = RunContext.starting(automaton, "free", "touch")
    context.plan = EventPath(("free", "touch"))
    return context


class ReadsFormation(EventDetector[ContactFormation | None]):
    def detect(self, observation, context):
        return observation


def test_events_are_changes_of_formation() -> None:
    context = _context()
    detector = ReadsFormation()
    assert detector(FREE, context) is None
    assert detector(None, context) is None  # undetermined: no event
    event = detector(TOUCH, context)
    assert event is not None and (event.previous, event.formation) == (FREE, TOUCH)


def test_monitor_flags_expected_and_unexpected_events() -> None:
    monitor = ProcessMonitor(ReadsFormation())
    context = _context()
    expected = monitor(TOUCH, context)
    assert expected is not None and expected.expected and expected.state == "touch"
    unexpected = monitor(OTHER, context)
    assert unexpected is not None and not unexpected.expected
    assert (unexpected.previous, unexpected.state, unexpected.desired) == (
        "free",
        "other",
        ("free", "touch"),
    )
    unknown = monitor(ContactFormation.of([("z", 9)]), context)
    assert unknown is not None and not unknown.known


def test_detector_contract_names_the_mistake() -> None:
    class Sloppy(EventDetector[object]):
        def detect(self, observation, context):
            return [("a", 1)]

    with pytest.raises(
        MappingContractError,
        match=r"Sloppy.detect\(\) must return a "
        r"ContactFormation or None, not list \(did you forget",
    ):
        Sloppy()(None, _context())


def test_state_transition_contract_is_checked() -> None:
    class ReturnsId(StateTransition):
        def next_state(self, previous, event, context):
            return "touch"

    class Invents(StateTransition):
        def next_state(self, previous, event, context):
            return State("ghost", OTHER, 0)

    context = _context()
    event = ReadsFormation()(TOUCH, context)
    with pytest.raises(MappingContractError, match="must return a State or None, not str"):
        ReturnsId()(context.automaton.state("free"), event, context)
    with pytest.raises(MappingContractError, match="'ghost', which is not in the automaton"):
        Invents()(context.automaton.state("free"), event, context)
