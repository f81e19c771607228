"""The hybrid dynamic system loop (paper 1, Figure 2): sense, monitor, (re)plan, command, step.

:class:`HybridSystem` runs a :class:`Plant` with the four mappings: the process monitor (ψ, α)
turns each observation into a discrete state, the planner ξ gives the desired event path σ(k),
and the controller φ the command u(t). When an unexpected event happens the system replans from
the state actually reached (or, with replanning switched off, ends the run with the reason). All
run state lives in an explicit :class:`~hds.context.RunContext` (its own module, which the
mappings and this loop both import), so any mapping can be tested by building a context by hand.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Generic, TypeVar

from hds.automaton import Automaton, StateId, Transition
from hds.context import (
    COMPLETED,
    ELSEWHERE,
    SKIPPED,
    Attempt,
    Event,
    RunContext,
    TraceRecord,
)
from hds.control import DiscreteEventController
from hds.errors import NoPathError
from hds.monitor import ProcessMonitor
from hds.planning.planner import EventPath, EventPathPlanner

ObservationT = TypeVar("ObservationT")
CommandT = TypeVar("CommandT")

GOAL = "goal"
UNEXPECTED_EVENT = "unexpected-event"
UNKNOWN_FORMATION = "unknown-formation"
NO_PATH = "no-path"
TIMEOUT = "timeout"


class Plant(ABC, Generic[ObservationT, CommandT]):
    """The continuous system: robot, parts and sensors, simulated or real."""

    @abstractmethod
    def sense(self) -> ObservationT:
        """The current observation x(t) (sensor channels, not the simulator's private state)."""

    @abstractmethod
    def command(self, command: CommandT) -> None:
        """Apply u(t) until the next step."""

    @abstractmethod
    def step(self) -> float:
        """Advance one control period; return the plant time in seconds."""

    def fault(self) -> str | None:
        """A failure the plant itself detected (for example ``"force-limit"``), else None."""
        return None


@dataclass(frozen=True)
class RunResult:
    """How a run ended: ``reason`` is ``"goal"`` on success, else the failure."""

    success: bool
    reason: str
    time_s: float
    context: RunContext

    @property
    def path(self) -> list[StateId]:
        """The states visited, in order."""
        return list(self.context.visited)


class HybridSystem(Generic[ObservationT, CommandT]):
    """The HDS loop over a plant with ψ/α (monitor), ξ (planner) and φ (controller)."""

    def __init__(
        self,
        automaton: Automaton,
        monitor: ProcessMonitor[ObservationT],
        planner: EventPathPlanner,
        controller: DiscreteEventController[ObservationT, CommandT],
    ) -> None:
        self.automaton = automaton
        self.monitor = monitor
        self.planner = planner
        self.controller = controller

    def run(
        self,
        plant: Plant[ObservationT, CommandT],
        start: StateId,
        goal: StateId,
        *,
        max_time_s: float,
        replan: bool = True,
        skip_ahead: bool = False,
    ) -> RunResult:
        """Drive ``plant`` from ``start`` to ``goal``; never raises for a failed execution.

        With ``skip_ahead`` an event into a later state of the plan is progress along it, not
        an unexpected event (the desired events in between were too brief for the monitor to
        see), when the controller :meth:`admits` the plant there: the plan advances to that
        state. Otherwise only the desired event τ_d(k+1) is, and an event the controller takes
        as :meth:`on_the_way` of it: the plan stays, its attempt goes on from the new state.
        """
        context = RunContext.starting(self.automaton, start, goal)
        observation = plant.sense()
        context.state_entry_observation = observation
        try:
            context.plan = self.planner.plan(start, goal)
        except NoPathError:
            return RunResult(False, NO_PATH, context.time_s, context)
        while True:
            event, outcome = self._monitor(context, observation, replan, skip_ahead)
            if outcome is not None:
                context.trace.append(
                    TraceRecord(context.time_s, context.state, event, context.desired_event, None)
                )
                return RunResult(outcome == GOAL, outcome, context.time_s, context)
            fault = plant.fault() or self.controller.failure(context)
            if fault is None and context.time_s >= max_time_s:
                fault = TIMEOUT
            if fault is not None:
                context.attempted(fault, None)
                return RunResult(False, fault, context.time_s, context)
            command = self.controller(context, observation)
            context.trace.append(
                TraceRecord(context.time_s, context.state, event, context.desired_event, command)
            )
            plant.command(command)
            context.time_s = plant.step()
            observation = plant.sense()

    def _monitor(
        self, context: RunContext, observation: ObservationT, replan: bool, skip_ahead: bool
    ) -> tuple[Event | None, str | None]:
        """Update the context from one observation; the outcome when the run ends here."""
        if context.state == context.goal:
            return None, GOAL
        report = self.monitor(observation, context)
        if report is None:
            return None, None
        if report.state is None:
            context.attempted(ELSEWHERE, None)
            context.formation = report.event.formation
            return report.event, UNKNOWN_FORMATION
        left = _Left(
            context.state, context.desired_event, context.attempt_start_s, context.on_the_way
        )
        context.enter(report.state, observation)
        if report.state == context.goal:
            _record(context, left, COMPLETED if report.expected else SKIPPED, report.state)
            context.plan = EventPath((report.state,))
            return report.event, GOAL
        ahead = _steps_ahead(context.plan, report.state) if skip_ahead else None
        if ahead is not None and not self.controller.admits(report.state, observation, context):
            ahead = None
        if (
            not report.expected
            and ahead is None
            and context.plan is not None
            and self.controller.on_the_way(report.state, observation, context)
        ):
            context.goes_on(left.attempt_start_s)
            return report.event, None
        outcome = COMPLETED if report.expected else SKIPPED if ahead is not None else ELSEWHERE
        _record(context, left, outcome, report.state)
        if context.plan is not None and (report.expected or ahead is not None):
            steps = 1 if report.expected or ahead is None else ahead
            context.plan = _advance(context.plan, steps)
            context.skipped += steps - 1
            return report.event, None
        if not replan:
            return report.event, UNEXPECTED_EVENT
        try:
            context.plan = self.planner.plan(report.state, context.goal)
        except NoPathError:
            return report.event, NO_PATH
        context.replans += 1
        return report.event, None


@dataclass(frozen=True)
class _Left:
    """The state an event left: its desired event, when that event's attempt began, and
    whether the state was entered on the attempt's way."""

    state: StateId
    desired: Transition | None
    attempt_start_s: float
    on_the_way: bool


def _record(context: RunContext, left: _Left, outcome: str, reached: StateId) -> None:
    """The attempt of the desired event of the state ``left`` that the event into ``reached``
    ended."""
    desired = left.desired
    if desired is not None and (desired[0] == left.state or left.on_the_way):
        context.attempts.append(
            Attempt(*desired, outcome, reached, context.time_s - left.attempt_start_s)
        )


def _steps_ahead(plan: EventPath | None, state: StateId | None) -> int | None:
    """How many desired events on from the current state ``state`` first occurs in ``plan``
    beyond the next one, or None."""
    if plan is None or state is None:
        return None
    for index, planned in enumerate(plan.states[2:], start=2):
        if planned == state:
            return index
    return None


def _advance(plan: EventPath, steps: int) -> EventPath:
    """``plan`` with its first ``steps`` desired events done."""
    done = sum(step.cost for step in plan.steps[:steps])
    return EventPath(plan.states[steps:], plan.steps[steps:], plan.cost - done)
