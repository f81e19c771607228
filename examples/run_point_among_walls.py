"""Run the hybrid dynamic system loop on a point among walls, with an unexpected event.

The plan goes free -> left -> corner, but the demonstrated push towards the left wall also drifts
down, so the point meets the bottom wall first: an unexpected event. The system replans from the
state actually reached and finishes along the bottom wall.

Run it from anywhere: ``python examples/run_point_among_walls.py``.
"""

from pathlib import Path

import hds
from hds.testing import ConstantVelocity, PointAmongWalls, WallContactDetector

TASK_FILE = Path(__file__).with_name("point_in_corner.yaml")


def main() -> hds.RunResult:
    spec = hds.read_task(TASK_FILE)
    planner = hds.LeastCostPlanner.for_spec(spec, hds.resolve_weights(spec.dispositions))
    controller = hds.PolicyTable(
        {
            ("free", "left"): ConstantVelocity(-1.0, -0.3),  # drifts down: meets the bottom first
            ("free", "bottom"): ConstantVelocity(0.0, -1.0),
            ("left", "corner"): ConstantVelocity(-0.1, -1.0),
            ("bottom", "corner"): ConstantVelocity(-1.0, -0.1),
        }
    )
    system = hds.HybridSystem(
        planner.automaton, hds.ProcessMonitor(WallContactDetector()), planner, controller
    )
    result = system.run(PointAmongWalls((0.5, 0.1)), spec.start, spec.goal, max_time_s=5.0)
    print(f"planned: {' -> '.join(map(str, planner.plan(spec.start, spec.goal).states))}")
    print(f"visited: {' -> '.join(map(str, result.path))}")
    print(
        f"outcome: {result.reason} after {result.time_s:.2f} s, {result.context.replans} replan(s)"
    )
    return result


if __name__ == "__main__":
    main()
