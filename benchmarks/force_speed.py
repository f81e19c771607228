"""Speed of the force DEC's QP: per-step solve time from Python, and its share of a trial.

Prints, measured in one run on this machine:

- for each QP solver that ships with CasADi here: the median and 99th percentile of one
  control step of :class:`hds.control.force.ForceController` (building the step's data in NumPy
  and solving the QP) pressing on a spring–damper floor with the peg's limits (the force cap
  along the normal and on the whole force's magnitude), on 3 DoF (the peg tip) and 6 DoF,
  against the 1 kHz (1 ms) and 500 Hz (2 ms) budgets — the goal is a median under 0.2 ms;
- the controller's share of the wall time of one simulated peg-in-hole insertion with the force
  DEC (a 2 mm error in the believed hole position).

    python benchmarks/force_speed.py [--steps 3000]
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import statistics
import time

import casadi
import numpy as np
from hds_tasks.peg_in_hole.force import insert
from hds_tasks.peg_in_hole.scene import ORIGINAL_HOLE_XY_M, PLATE_TOP_Z_M, TOOL_DOWN_XYZW, PegScene

from hds.control.force import SOLVERS, ForceController, ForceLimits
from hds.control.strategies import ContactState, GuardedMove

DT_S = 0.008
STIFFNESS_N_M = 2.5e5
DAMPING_N_S_M = 400.0


def step_times(solver: str, dof: int, steps: int) -> list[float]:
    """Per-step wall times pressing onto a spring floor (contact, force regulation, limits)."""
    limits = ForceLimits(np.full(dof, 0.02), np.full(dof, 0.5), 60.0, magnitude_n=60.0)
    controller = ForceController(
        dof,
        DT_S,
        limits,
        solver=solver,
        admittance_m_s_n=1e-4,
        stiffness_n_m=STIFFNESS_N_M,
        damping_n_s_m=DAMPING_N_S_M,
    )
    direction = np.zeros(dof)
    direction[2] = -1.0
    strategy = GuardedMove(direction, 0.005, 8.0)
    position = np.zeros(dof)
    position[2] = 0.002
    entry = ContactState(0.0, position.copy(), np.zeros(dof))
    velocity = np.zeros(dof)
    times = []
    for k in range(steps):
        applied = np.zeros(dof)
        depth = max(0.0, -position[2])
        rate = -velocity[2] if depth > 0 else 0.0
        applied[2] = -max(0.0, STIFFNESS_N_M * depth + DAMPING_N_S_M * rate)
        state = ContactState(k * DT_S, position.copy(), applied)
        started = time.perf_counter()
        velocity = controller(strategy.reference(state, entry, None), applied, k * DT_S)
        times.append(time.perf_counter() - started)
        position = position + velocity * DT_S
    if controller.fallbacks:
        print(f"  note: {len(controller.fallbacks)} fallbacks with {solver}")
    return times[100:]  # without the first calls (allocation, first factorisation)


def trial_share() -> None:
    scene = PegScene()
    hole = np.array(ORIGINAL_HOLE_XY_M)
    scene.place_hole(hole + np.array([0.0015, -0.0015]))
    scene.start_at(scene.ik([*hole, PLATE_TOP_Z_M + 0.01]))
    spent = [0.0]
    original = ForceController.__call__

    def timed(self, *args, **kwargs):  # type: ignore[no-untyped-def]
        started = time.perf_counter()
        try:
            return original(self, *args, **kwargs)
        finally:
            spent[0] += time.perf_counter() - started

    ForceController.__call__ = timed  # type: ignore[method-assign]
    try:
        started = time.perf_counter()
        result, _ = insert(scene, hole, np.array(TOOL_DOWN_XYZW), max_time_s=30.0)
        wall = time.perf_counter() - started
    finally:
        ForceController.__call__ = original  # type: ignore[method-assign]
        scene.close()
    print(
        f"peg insertion with the force DEC (2 mm error): {result.reason} after "
        f"{result.time_s:.2f} s simulated in {wall:.2f} s wall (real-time factor "
        f"{result.time_s / wall:.1f}); the controller took {spent[0]:.3f} s = "
        f"{100 * spent[0] / wall:.1f} % of the wall time"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=3000)
    args = parser.parse_args()
    print(
        f"date: {datetime.date.today()}  machine: {platform.machine()}, {os.cpu_count()} "
        f"cores, python {platform.python_version()}, casadi {casadi.__version__}"
    )
    print("solver  dof  median (ms)  p99 (ms)  within 1 ms (1 kHz)  within 2 ms (500 Hz)")
    for solver in SOLVERS:
        if not casadi.has_conic(solver):
            continue
        for dof in (3, 6):
            times = step_times(solver, dof, args.steps)
            median = statistics.median(times)
            p99 = float(np.percentile(times, 99))
            within_1 = 100 * np.mean(np.array(times) < 1e-3)
            within_2 = 100 * np.mean(np.array(times) < 2e-3)
            print(
                f"{solver:<7} {dof:>3}  {median * 1e3:>11.3f}  {p99 * 1e3:>8.3f}  "
                f"{within_1:>18.1f} %  {within_2:>19.1f} %"
            )
    trial_share()


if __name__ == "__main__":
    main()
