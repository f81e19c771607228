"""HybridSystem: the loop, its trace, and recovery from an unexpected event by replanning."""

from __future__ import annotations

from pathlib import Path

import pytest

import hds
from hds.runtime import NO_PATH, TIMEOUT, UNEXPECTED_EVENT, UNKNOWN_FORMATION
from hds.testing import ConstantVelocity, PointAmongWalls, WallContactDetector

TASK = Path(__file__).resolve().parent.parent / "examples" / "point_in_corner.yaml"


def _system(policies: dict, **weights: float) -> tuple[hds.HybridSystem, hds.TaskSpec]:
    spec = hds.read_task(TASK)
    planner = hds.LeastCostPlanner.for_spec(
        spec, hds.resolve_weights(spec.dispositions, None, weights)
    )
    system = hds.HybridSystem(
        planner.automaton,
        hds.ProcessMonitor(WallContactDetector()),
        planner,
        hds.PolicyTable(policies),
    )
    return system, spec


DRIFTING = {
    ("free", "left"): ConstantVelocity(-1.0, -0.3),
    ("free", "bottom"): ConstantVelocity(0.0, -1.0),
    ("left", "corner"): ConstantVelocity(-0.1, -1.0),
    ("bottom", "corner"): ConstantVelocity(-1.0, -0.1),
}


def test_recovers_from_an_unexpected_event_by_replanning() -> None:
    system, spec = _system(DRIFTING)
    result = system.run(PointAmongWalls((0.5, 0.1)), spec.start, spec.goal, max_time_s=5.0)
    assert result.success and result.reason == "goal"
    assert result.path == ["free", "bottom", "corner"]
    assert result.context.replans == 1
    events = [r for r in result.context.trace if r.event is not None]
    assert [(r.state, r.desired) for r in events] == [
        ("bottom", ("bottom", "corner")),
        ("corner", None),
    ]
    first = result.context.trace[0]
    assert (first.state, first.desired, first.command) == ("free", ("free", "left"), (-1.0, -0.3))
    times = [r.time_s for r in result.context.trace]
    assert times == sorted(times)
    assert result.time_s == pytest.approx(0.5)


def test_without_replanning_the_unexpected_event_ends_the_run() -> None:
    system, spec = _system(DRIFTING)
    result = system.run(
        PointAmongWalls((0.5, 0.1)), spec.start, spec.goal, max_time_s=5.0, replan=False
    )
    assert not result.success and result.reason == UNEXPECTED_EVENT
    assert result.path == ["free", "bottom"]


def test_expected_path_needs_no_replanning() -> None:
    system, spec = _system(DRIFTING)
    result = system.run(PointAmongWalls((0.5, 0.9)), spec.start, spec.goal, max_time_s=5.0)
    assert result.success and result.path == ["free", "left", "corner"]
    assert result.context.replans == 0


def test_timeout_and_unknown_formation() -> None:
    stalled = {**DRIFTING, ("free", "left"): ConstantVelocity(0.0, 0.0)}
    system, spec = _system(stalled)
    result = system.run(PointAmongWalls((0.5, 0.5)), spec.start, spec.goal, max_time_s=0.2)
    assert result.reason == TIMEOUT and result.time_s == pytest.approx(0.2)
    to_top_right = {**DRIFTING, ("free", "left"): ConstantVelocity(1.0, 1.0)}
    system, spec = _system(to_top_right)
    result = system.run(PointAmongWalls((0.5, 0.5)), spec.start, spec.goal, max_time_s=5.0)
    assert result.reason == UNKNOWN_FORMATION  # the top-right corner is no state of the task


def test_no_path_after_an_unexpected_event() -> None:
    to_right = {**DRIFTING, ("free", "left"): ConstantVelocity(1.0, 0.0)}
    system, spec = _system(to_right)
    result = system.run(PointAmongWalls((0.5, 0.5)), spec.start, spec.goal, max_time_s=5.0)
    assert result.reason == NO_PATH and result.path == ["free", "right"]


def test_plant_fault_ends_the_run() -> None:
    class Overloaded(PointAmongWalls):
        def fault(self) -> str | None:
            return "force-limit" if self.time_s > 0.1 else None

    system, spec = _system(DRIFTING)
    result = system.run(Overloaded((0.5, 0.5)), spec.start, spec.goal, max_time_s=5.0)
    assert result.reason == "force-limit" and not result.success


def test_controller_contract_is_checked() -> None:
    class Lazy(hds.DiscreteEventController):
        command_type = tuple

        def command(self, context, observation):
            return None

    spec = hds.read_task(TASK)
    planner = hds.LeastCostPlanner.for_spec(spec, hds.resolve_weights(spec.dispositions))
    system = hds.HybridSystem(
        planner.automaton, hds.ProcessMonitor(WallContactDetector()), planner, Lazy()
    )
    with pytest.raises(hds.MappingContractError, match=r"Lazy.command\(\) must return a tuple"):
        system.run(PointAmongWalls((0.5, 0.5)), spec.start, spec.goal, max_time_s=1.0)


SKIPPING = {
    ("free", "left"): ConstantVelocity(0.0, -1.0),  # meant for the left wall, meets the bottom
    ("bottom", "corner"): ConstantVelocity(-1.0, -0.1),
}
DETOUR = ["free", "left", "free", "bottom", "corner"]


def _fixed_path_system(policies: dict) -> hds.HybridSystem:
    automaton = hds.Automaton.from_spec(hds.read_task(TASK))
    planner = hds.FixedPathPlanner(automaton, DETOUR)
    return hds.HybridSystem(
        automaton, hds.ProcessMonitor(WallContactDetector()), planner, hds.PolicyTable(policies)
    )


def test_skip_ahead_advances_the_plan_to_a_later_state() -> None:
    system = _fixed_path_system(SKIPPING)
    plant = PointAmongWalls((0.5, 0.1))
    result = system.run(plant, "free", "corner", max_time_s=5.0, replan=False, skip_ahead=True)
    assert result.success and result.path == ["free", "bottom", "corner"]
    assert result.context.skipped == 2 and result.context.replans == 0
    strict = system.run(PointAmongWalls((0.5, 0.1)), "free", "corner", max_time_s=5.0, replan=False)
    assert strict.reason == UNEXPECTED_EVENT and strict.context.skipped == 0


class _Doubtful(hds.PolicyTable):
    """A controller that admits no skip-ahead (the plant is outside every entry region)."""

    def admits(self, state, observation, context) -> bool:  # type: ignore[no-untyped-def]
        self.asked = (state, observation, context.state)
        return False


def test_skip_ahead_needs_the_controller_to_admit_the_state() -> None:
    automaton = hds.Automaton.from_spec(hds.read_task(TASK))
    controller = _Doubtful(SKIPPING)
    system = hds.HybridSystem(
        automaton,
        hds.ProcessMonitor(WallContactDetector()),
        hds.FixedPathPlanner(automaton, DETOUR),
        controller,
    )
    result = system.run(
        PointAmongWalls((0.5, 0.1)), "free", "corner", max_time_s=5.0, replan=False, skip_ahead=True
    )
    assert result.reason == UNEXPECTED_EVENT and result.context.skipped == 0
    assert controller.asked[0] == "bottom" and controller.asked[2] == "bottom"


def test_fixed_path_planner_and_its_fallback() -> None:
    spec = hds.read_task(TASK)
    automaton = hds.Automaton.from_spec(spec)
    fallback = hds.LeastCostPlanner.for_spec(spec, {})
    planner = hds.FixedPathPlanner(automaton, DETOUR, fallback)
    assert list(planner.plan("free", "corner").states) == DETOUR
    assert list(planner.plan("bottom", "corner").states) == ["bottom", "corner"]
    with pytest.raises(hds.NoPathError):
        hds.FixedPathPlanner(automaton, DETOUR).plan("bottom", "corner")
    with pytest.raises(hds.UnknownNameError):
        hds.FixedPathPlanner(automaton, ["free", "nowhere"])


class _Impatient(hds.PolicyTable):
    def failure(self, context: hds.RunContext) -> str | None:
        return "gave-up" if context.time_s - context.state_entry_time_s > 0.05 else None


def test_the_controller_can_give_up() -> None:
    spec = hds.read_task(TASK)
    planner = hds.LeastCostPlanner.for_spec(spec, {})
    system = hds.HybridSystem(
        planner.automaton,
        hds.ProcessMonitor(WallContactDetector()),
        planner,
        _Impatient(DRIFTING),
    )
    result = system.run(PointAmongWalls((0.5, 0.5)), spec.start, spec.goal, max_time_s=5.0)
    assert not result.success and result.reason == "gave-up"
    assert result.time_s == pytest.approx(0.06, abs=0.02)


class _Partway(hds.PolicyTable):
    """A controller that takes every event as on the way of the desired one."""

    def on_the_way(self, state, observation, context) -> bool:  # type: ignore[no-untyped-def]
        return True


@pytest.mark.parametrize(("controller", "reason"), [(_Partway, "goal"), (hds.PolicyTable, None)])
def test_an_event_on_the_way_keeps_the_desired_event(controller: type, reason: str | None) -> None:
    spec = hds.read_task(TASK)
    transitions = [*spec.transitions, ("free", "corner")]  # a corner demonstrated at once
    automaton = hds.Automaton.from_spec(spec.model_copy(update={"transitions": transitions}))
    system = hds.HybridSystem(
        automaton,
        hds.ProcessMonitor(WallContactDetector()),
        hds.FixedPathPlanner(automaton, ["free", "corner"]),
        controller({("free", "corner"): ConstantVelocity(-1.0, -0.3)}),
    )
    result = system.run(PointAmongWalls((0.5, 0.1)), "free", "corner", max_time_s=5.0, replan=False)
    if reason is None:  # the bottom wall met first is an unexpected event
        assert result.reason == UNEXPECTED_EVENT and result.path == ["free", "bottom"]
        return
    assert result.success and result.path == ["free", "bottom", "corner"]
    assert result.context.replans == 0 and result.context.skipped == 0
    desired = [r.desired for r in result.context.trace if r.state == "bottom"]
    assert desired and set(desired) == {("free", "corner")}
    [attempt] = result.context.attempts
    assert (attempt.transition, attempt.outcome, attempt.reached) == (
        ("free", "corner"),
        "completed",
        "corner",
    )
    assert attempt.time_s == pytest.approx(result.time_s, abs=0.02)
