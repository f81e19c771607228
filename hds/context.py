"""The run state of the hybrid dynamic system: what the four mappings read and the loop writes.

:class:`Event` is τ(k), what the event detector ψ reports; :class:`RunContext` is everything a
run knows at one instant (the discrete state γ(k), the plan σ from ξ, when and how the state was
entered); :class:`TraceRecord` is one control step of the record. The process monitor
(:mod:`hds.monitor`), the controllers (:mod:`hds.control`) and the loop (:mod:`hds.runtime`)
all import this module and none of them imports another's, so the layers read bottom-up.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from hds.automaton import Automaton, StateId, Transition
from hds.contacts import ContactFormation
from hds.planning.planner import EventPath


@dataclass(frozen=True)
class Event:
    """τ(k): the observed contact formation changed to ``formation`` at ``time_s``."""

    time_s: float
    previous: ContactFormation
    formation: ContactFormation


COMPLETED = "completed"
"""An attempt that reached the desired state."""
ELSEWHERE = "elsewhere"
"""An attempt that reached another state (an unexpected event)."""
SKIPPED = "skipped"
"""An attempt passed over: the event reached a later state of the plan (progress)."""


@dataclass(frozen=True)
class Attempt:
    """The robot attempted ``source → target`` (the desired event) for ``time_s``; ``outcome``
    is ``completed``, ``elsewhere`` (``reached`` instead), ``skipped`` or the run's failure
    reason (``timeout``, a plant fault) when the run ended during it."""

    source: StateId
    target: StateId
    outcome: str
    reached: StateId | None
    time_s: float

    @property
    def transition(self) -> Transition:
        return self.source, self.target

    @property
    def failed(self) -> bool:
        """Neither completed nor skipped ahead."""
        return self.outcome not in (COMPLETED, SKIPPED)


@dataclass(frozen=True)
class TraceRecord:
    """One control step: time, discrete state, event seen (if any), desired event, command."""

    time_s: float
    state: StateId
    event: Event | None
    desired: Transition | None
    command: object


@dataclass
class RunContext:
    """Everything a run knows at one instant; the mappings read it, the loop writes it."""

    automaton: Automaton
    goal: StateId
    state: StateId
    formation: ContactFormation
    time_s: float = 0.0
    plan: EventPath | None = None
    state_entry_time_s: float = 0.0
    state_entry_observation: object = None
    visited: list[StateId] = field(default_factory=list)
    trace: list[TraceRecord] = field(default_factory=list)
    replans: int = 0
    skipped: int = 0
    """Desired events passed over when an event reached a later state of the plan."""
    attempts: list[Attempt] = field(default_factory=list)
    """Every desired event attempted and how it ended (what an execution record keeps)."""
    on_the_way: bool = False
    """The state was entered on the way of the desired event (a part of its contact changes
    came first): the plan still starts at the state its attempt began in."""
    attempt_start_s: float = 0.0
    """When the attempt of the desired event began: the state's entry, or on the way, the
    entry of the state the plan starts at."""
    course_error_m: float | None = None
    """How far the plant is from the demonstrated course φ follows (in φ's metric, m), or None
    when φ follows none; φ writes it, ψ may read it (a graze near the course is no event)."""

    @classmethod
    def starting(cls, automaton: Automaton, start: StateId, goal: StateId) -> RunContext:
        """A context in ``start`` at time 0, before any observation."""
        state = automaton.state(start)
        return cls(
            automaton, automaton.state(goal).id, state.id, state.formation, visited=[state.id]
        )

    @property
    def desired_event(self) -> Transition | None:
        """τ_d(k+1), or None at the goal or without a plan."""
        return None if self.plan is None else self.plan.next_event

    def attempted(self, outcome: str, reached: StateId | None) -> None:
        """The desired event, attempted since the state was entered, ended now with
        ``outcome`` (a run that ends in the state: a fault, a timeout, an unknown formation)."""
        desired = self.desired_event
        if desired is not None and (desired[0] == self.state or self.on_the_way):
            self.attempts.append(
                Attempt(*desired, outcome, reached, self.time_s - self.attempt_start_s)
            )

    def enter(self, state: StateId, observation: object) -> None:
        """Record entry into ``state`` now, with the observation at entry (the desired event's
        attempt begins here unless :meth:`goes_on` says it began earlier)."""
        self.state = state
        self.formation = self.automaton.state(state).formation
        self.state_entry_time_s = self.time_s
        self.state_entry_observation = observation
        self.visited.append(state)
        self.on_the_way, self.attempt_start_s = False, self.time_s

    def goes_on(self, attempt_start_s: float) -> None:
        """The state just entered is on the desired event's way: its attempt, begun at
        ``attempt_start_s``, goes on from here."""
        self.on_the_way, self.attempt_start_s = True, attempt_start_s
