"""The force/impedance QP controller and the force strategies, without a simulator: a 1-D spring
wall stands in for the contact."""

from __future__ import annotations

import dataclasses
import itertools
import math
from pathlib import Path

import numpy as np
import pytest

import hds
from hds.control.force import ForceController, ForceLimits, ForceReference
from hds.control.strategies import (
    CompliantInsertion,
    ContactState,
    ForceDEC,
    ForceSlide,
    GuardedMove,
    SpiralSearch,
)
from hds.errors import UsageError
from hds.testing import PointAmongWalls, WallContactDetector

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
DT = 0.008
STIFFNESS = 2.5e5
LIMITS = ForceLimits(np.full(3, 0.02), np.full(3, 0.5), 60.0)


def _controller(solver: str = "daqp") -> ForceController:
    return ForceController(
        3, DT, LIMITS, solver=solver, admittance_m_s_n=2e-4, stiffness_n_m=STIFFNESS
    )


def _press(controller: ForceController, steps: int, target_n: float = 8.0) -> list[float]:
    """A guarded move down onto a spring floor at z = 0 from 5 mm above; the applied forces."""
    strategy = GuardedMove(np.array([0.0, 0.0, -1.0]), 0.005, target_n)
    position = np.array([0.0, 0.0, 0.005])
    entry = ContactState(0.0, position.copy(), np.zeros(3))
    forces = []
    for k in range(steps):
        applied = np.array([0.0, 0.0, -STIFFNESS * max(0.0, -position[2])])
        state = ContactState(k * DT, position.copy(), applied)
        velocity = controller(strategy.reference(state, entry, None), applied, k * DT)
        assert np.all(np.isfinite(velocity))
        assert np.all(np.abs(velocity) <= LIMITS.velocity + 1e-9)
        position = position + velocity * DT
        forces.append(float(-applied[2]))
    return forces


@pytest.mark.parametrize("solver", ["daqp", "osqp"])
def test_a_guarded_move_settles_on_the_target_force(solver: str) -> None:
    controller = _controller(solver)
    forces = _press(controller, 600)
    assert max(forces) <= 1.5 * 8.0 + 0.5  # the force cap of the guarded move holds
    assert np.mean(forces[-100:]) == pytest.approx(8.0, abs=0.2)
    assert not controller.fallbacks


def _drag_into_a_side_wall(controller: ForceController, steps: int = 400) -> list[float]:
    """Press 8 N on a spring floor while the nominal motion drags the point at 4 mm/s into a
    spring wall at x = 1 mm (a tip caught on a rim); the magnitudes of the applied force."""
    reference_of = GuardedMove(np.array([0.0, 0.0, -1.0]), 0.005, 8.0)
    position = np.array([0.0, 0.0, -8.0 / STIFFNESS])
    forces = []
    for k in range(steps):
        applied = np.array(
            [STIFFNESS * max(0.0, position[0] - 0.001), 0.0, -STIFFNESS * max(0.0, -position[2])]
        )
        press = reference_of.reference(
            ContactState(k * DT, position, applied), ContactState(0, position, applied), None
        )
        drag = ForceReference(
            press.nominal_velocity + np.array([0.004, 0.0, 0.0]), *dataclasses.astuple(press)[1:]
        )
        position = position + controller(drag, applied, k * DT) * DT
        forces.append(float(np.linalg.norm(applied)))
    return forces


def test_the_magnitude_cap_bounds_loads_built_outside_the_normals() -> None:
    capped = ForceLimits(LIMITS.velocity, LIMITS.acceleration, 60.0, magnitude_n=60.0)
    controller = ForceController(3, DT, capped, admittance_m_s_n=2e-4, stiffness_n_m=STIFFNESS)
    assert max(_drag_into_a_side_wall(controller)) <= 60.0 + 0.5
    assert not controller.fallbacks  # the cap's row is relaxed to what the step can reach
    assert max(_drag_into_a_side_wall(_controller())) > 200.0  # only the normals were capped


def test_a_reference_can_lower_the_magnitude_cap_for_its_step() -> None:
    capped = ForceLimits(LIMITS.velocity, LIMITS.acceleration, 60.0, magnitude_n=60.0)
    controller = ForceController(3, DT, capped, stiffness_n_m=STIFFNESS)
    load = np.array([30.0, 0.0, 0.0])
    pushing = ForceReference(np.array([0.004, 0.0, 0.0]))
    assert controller(pushing, load)[0] > 0  # under the controller's 60 N: on into it
    controller.reset()
    lowered = dataclasses.replace(pushing, magnitude_limit_n=20.0)
    assert controller(lowered, load)[0] < 0  # over this step's 20 N: backed off
    assert not controller.fallbacks


def test_a_load_over_the_magnitude_cap_is_backed_off_as_fast_as_the_limits_allow() -> None:
    capped = ForceLimits(LIMITS.velocity, LIMITS.acceleration, 60.0, magnitude_n=60.0)
    controller = ForceController(3, DT, capped, stiffness_n_m=STIFFNESS)
    reference = ForceReference(np.array([0.02, 0.0, 0.0]))  # still pushing into the load
    command = controller(reference, np.array([90.0, 0.0, 0.0]))
    assert command == pytest.approx([-LIMITS.acceleration[0] * DT, 0.0, 0.0])
    assert not controller.fallbacks


def test_the_force_one_step_ahead_counts_the_contact_damping() -> None:
    """A guarded move onto a spring–damper floor: the force read holds c·v, so a controller
    that knows the damping keeps the move's 12 N cap; one that does not overshoots it."""

    def peak(damping_estimate: float) -> float:
        controller = ForceController(
            3,
            DT,
            LIMITS,
            admittance_m_s_n=2e-4,
            stiffness_n_m=STIFFNESS,
            damping_n_s_m=damping_estimate,
        )
        strategy = GuardedMove(np.array([0.0, 0.0, -1.0]), 0.02, 8.0)
        position, velocity = np.array([0.0, 0.0, 0.002]), np.zeros(3)
        entry = ContactState(0.0, position.copy(), np.zeros(3))
        forces = []
        for k in range(300):
            depth = max(0.0, -position[2])
            press = STIFFNESS * depth + 2000.0 * (-velocity[2] if depth > 0 else 0.0)
            applied = np.array([0.0, 0.0, -max(0.0, press)])
            state = ContactState(k * DT, position.copy(), applied)
            velocity = controller(strategy.reference(state, entry, None), applied, k * DT)
            position = position + velocity * DT
            forces.append(-applied[2])
        return max(forces)

    assert peak(2000.0) <= 12.0 + 0.5
    assert peak(0.0) > 12.0 + 3.0


def test_limits_hold_for_free_motion() -> None:
    controller = _controller()
    previous = np.zeros(3)
    for k in range(50):
        v = controller(ForceReference(np.array([1.0, -1.0, 0.0])), np.zeros(3), k * DT)
        assert np.all(np.abs(v - previous) <= LIMITS.acceleration * DT + 1e-9)
        previous = v
    assert v == pytest.approx([0.02, -0.02, 0.0])  # saturated at the velocity limit


def test_the_controller_in_other_units_limits_the_command_in_those_units() -> None:
    """Commands stated as ``scale * v`` (a turn as the speed of a point 30 mm out): the limits
    scale with them, so the command in the stage's units keeps the stage's limits."""
    scale = np.array([1.0, 1.0, 0.03])
    controller = _controller()
    scaled = controller.in_units(scale)
    assert scaled.limits.velocity == pytest.approx(LIMITS.velocity * scale)
    assert controller.limits.velocity == pytest.approx(LIMITS.velocity)  # the original kept
    wanted = np.array([1.0, -1.0, 1.0]) * scale * 1e3  # far past every limit
    for k in range(200):
        v = scaled(ForceReference(wanted), np.zeros(3), k * DT)
    assert v / scale == pytest.approx(np.sign(wanted) * LIMITS.velocity)


def test_solver_failure_falls_back_to_hold_then_back_off() -> None:
    controller = _controller()
    controller._solve = lambda data: np.full(3, np.nan)  # a solver that returns garbage
    reference = ForceReference(
        np.zeros(3), np.array([[0.0, 0.0, -1.0]]), np.array([8.0]), np.array([0.005])
    )
    commands = [controller(reference, np.zeros(3), k * DT) for k in range(15)]
    assert all(np.all(np.isfinite(c)) for c in commands)
    assert all(not c.any() for c in commands[: controller.hold_steps])  # hold still
    assert commands[-1] == pytest.approx([0.0, 0.0, 0.005])  # then back off upwards
    assert len(controller.fallbacks) == 15
    assert controller.fallbacks[0].reason == "the solver returned non-finite values"
    nan = controller(reference, np.array([np.nan, 0.0, 0.0]), 1.0)
    assert np.all(np.isfinite(nan)) and "non-finite input" in controller.fallbacks[-1].reason


def test_unknown_solver_lists_the_available_ones() -> None:
    with pytest.raises(UsageError, match="unknown QP solver 'gurobi'; available: daqp, osqp"):
        _controller("gurobi")


def test_strategies_give_their_references() -> None:
    state = ContactState(2.0, np.array([0.001, 0.0, 0.0]), np.zeros(3))
    entry = ContactState(0.0, np.zeros(3), np.zeros(3))
    spiral = SpiralSearch(np.array([0.0, 0.0, -1.0]), 8.0, 0.001, 0.004, 0.003)
    radii = [math.hypot(*spiral.point(t)) for t in np.linspace(0.0, 20.0, 200)]
    assert radii[0] == 0.0 and max(radii) == pytest.approx(0.003)
    assert all(b >= a - 1e-12 for a, b in itertools.pairwise(radii))
    reference = spiral.reference(state, entry, None)
    assert reference.normals.tolist() == [[0.0, 0.0, -1.0]]
    assert reference.nominal_velocity[2] == pytest.approx(-0.004)  # unloaded: descend
    insert = CompliantInsertion(
        np.array([0.0, 0.0, -1.0]), 10.0, 0.005, (np.array([1.0, 0.0, 0.0]), np.array([0, 1, 0]))
    ).reference(state, entry, None)
    assert insert.normals @ insert.normals.T == pytest.approx(np.eye(3))
    assert insert.target_force_n.tolist() == [10.0, 0.0, 0.0]
    slide = ForceSlide(np.array([1.0, 0.0, 1.0]), np.array([0.0, 0.0, -1.0]), 0.01, 2.0)
    assert slide.reference(state, entry, None).nominal_velocity == pytest.approx([0.01, 0, 0])


def test_the_force_dec_switches_strategy_on_events() -> None:
    spec = hds.read_task(EXAMPLES / "point_in_corner.yaml")
    automaton = hds.Automaton.from_spec(spec)
    limits = ForceLimits(np.full(2, 1.0), np.full(2, 50.0), 60.0)
    controller = ForceController(2, 0.01, limits, stiffness_n_m=1.0)
    strategies = {
        ("free", "left"): GuardedMove(np.array([-1.0, 0.0]), 0.5, 1.0),
        ("left", "corner"): ForceSlide(np.array([0.0, -1.0]), np.array([-1.0, 0.0]), 0.5, 1.0),
    }

    def to_state(observation) -> ContactState:  # type: ignore[no-untyped-def]
        return ContactState(
            observation.time_s, np.array([observation.x_m, observation.y_m]), np.zeros(2)
        )

    dec = ForceDEC(strategies, controller, to_state)
    planner = hds.FixedPathPlanner(automaton, ["free", "left", "corner"])
    system = hds.HybridSystem(automaton, hds.ProcessMonitor(WallContactDetector()), planner, dec)
    result = system.run(PointAmongWalls((0.5, 0.5)), "free", "corner", max_time_s=10.0)
    assert result.success and result.path == ["free", "left", "corner"]
    in_left = [
        r.command for r in result.context.trace if r.state == "left" and r.command is not None
    ]
    assert in_left and all(c[1] < 0 for c in in_left[5:])  # sliding down the left wall
    in_free = [r.command for r in result.context.trace if r.state == "free"]
    assert all(c[0] <= 0 for c in in_free)  # moving towards the left wall
