"""The process monitor: ψ, the event detector, then α, the state transition (paper 1, eq. 2).

``τ(k) = ψ(x(t))`` detects the k-th discrete event from the continuous state; ``γ(k) =
α(γ(k−1), τ(k))`` names the discrete state it leads to. Here an event is a change of the observed
contact formation, and :class:`ProcessMonitor` flags an event as *unexpected* when the transition
it makes is not the desired event τ_d(k+1) of the current plan.

Subclass :class:`EventDetector` and override :meth:`~EventDetector.detect` (for example for a new
force-torque sensor), or :class:`StateTransition` and override :meth:`~StateTransition.next_state`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Generic, TypeVar

from hds.automaton import State, StateId, Transition
from hds.contacts import ContactFormation
from hds.context import Event, RunContext
from hds.errors import MappingContractError

ObservationT = TypeVar("ObservationT")


class EventDetector(ABC, Generic[ObservationT]):
    """ψ: the contact formation observed in the continuous state, and events when it changes."""

    def __call__(self, observation: ObservationT, context: RunContext) -> Event | None:
        """τ(k), or None when the observed formation is unchanged (or undetermined)."""
        formation = self.detect(observation, context)
        if formation is not None and not isinstance(formation, ContactFormation):
            raise MappingContractError(
                f"{type(self).__name__}.detect() must return a ContactFormation or None, not "
                f"{type(formation).__name__} (did you forget ContactFormation.of(...)?)"
            )
        if formation is None or formation == context.formation:
            return None
        return Event(context.time_s, context.formation, formation)

    @abstractmethod
    def detect(self, observation: ObservationT, context: RunContext) -> ContactFormation | None:
        """The hook: the contact formation in ``observation``, or None if it cannot tell yet."""


class StateTransition(ABC):
    """α: the discrete state an event leads to from the previous state."""

    def __call__(self, previous: State, event: Event, context: RunContext) -> State | None:
        """γ(k), or None when the new formation is no state of the automaton."""
        state = self.next_state(previous, event, context)
        if state is None:
            return None
        if not isinstance(state, State):
            raise MappingContractError(
                f"{type(self).__name__}.next_state() must return a State or None, not "
                f"{type(state).__name__} (use context.automaton.state(id) to get one)"
            )
        if state.id not in context.automaton:
            raise MappingContractError(
                f"{type(self).__name__}.next_state() returned state {state.id!r}, which is not "
                "in the automaton"
            )
        return state

    @abstractmethod
    def next_state(self, previous: State, event: Event, context: RunContext) -> State | None:
        """The hook: the state the event leads to, or None for a formation the task lacks."""


class FormationLookup(StateTransition):
    """The default α: the automaton's state with the newly observed contact formation."""

    def next_state(self, previous: State, event: Event, context: RunContext) -> State | None:
        return context.automaton.by_formation(event.formation)


@dataclass(frozen=True)
class MonitorReport:
    """What the process monitor saw at one event."""

    event: Event
    previous: StateId
    state: StateId | None
    desired: Transition | None

    @property
    def known(self) -> bool:
        """Whether the new formation is a state of the automaton."""
        return self.state is not None

    @property
    def expected(self) -> bool:
        """Whether the observed transition completes the desired event τ_d(k+1): it reaches
        its target (from its source, or from a state entered on its way)."""
        return self.desired is not None and self.state == self.desired[1]


class ProcessMonitor(Generic[ObservationT]):
    """ψ then α: turns observations into discrete states and flags unexpected events."""

    def __init__(
        self, detector: EventDetector[ObservationT], transition: StateTransition | None = None
    ) -> None:
        self.detector = detector
        self.transition = transition or FormationLookup()

    def __call__(self, observation: ObservationT, context: RunContext) -> MonitorReport | None:
        """A report when an event happened, else None."""
        event = self.detector(observation, context)
        if event is None:
            return None
        previous = context.automaton.state(context.state)
        state = self.transition(previous, event, context)
        return MonitorReport(
            event, previous.id, None if state is None else state.id, context.desired_event
        )
