"""Speed of the spindle cell: physics, ψ (the contact-formation detector) and exploration.

Prints, measured in one run on this machine:

- the simulation's real-time factor (simulated s / wall s) and physics steps per second, for the
  human's way in at 480 Hz with sensing every step;
- ψ's time per sample (geometry at the sensed pose, gated by the support forces), and the
  simulator ground truth's for comparison;
- the wall time and coverage of ``hds discover spindle`` for a given budget.

    python benchmarks/spindle_speed.py [--budget-s 300]
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import statistics
import time

from hds_tasks.spindle.discovery import discover
from hds_tasks.spindle.insertion import follow, reference_insertion
from hds_tasks.spindle.scene import SpindleSample, SpindleScene

from hds.planar import Pose2


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget-s", type=float, default=300.0)
    args = parser.parse_args()
    print(
        f"date: {datetime.date.today()}  machine: {platform.machine()}, {os.cpu_count()} "
        f"cores, python {platform.python_version()}"
    )
    scene = SpindleScene()
    try:
        plan = reference_insertion()
        scene.reset(Pose2(*plan[0].pose))
        samples: list[SpindleSample] = []
        started = time.perf_counter()
        follow(scene, plan, samples.append)
        wall = time.perf_counter() - started
        simulated = scene.sim.time_s
        detector, truth = [], []
        for sample in samples[::5]:
            t0 = time.perf_counter()
            scene.geometric_formation(sample)
            t1 = time.perf_counter()
            scene.ground_truth_formation(sample)
            truth.append(time.perf_counter() - t1)
            detector.append(t1 - t0)
    finally:
        scene.close()
    print(
        f"insertion: {simulated:.1f} s simulated in {wall:.2f} s wall: real-time factor "
        f"{simulated / wall:.1f}, {len(samples) / wall:,.0f} physics steps/s with sensing"
    )
    print(
        f"psi per sample: {statistics.median(detector) * 1e6:.0f} µs median "
        f"(ground truth from the contact list: {statistics.median(truth) * 1e6:.0f} µs)"
    )
    found = discover(args.budget_s, 0)
    print(
        f"discovery: {len(found.formations)} formations, {len(found.transitions)} transitions "
        f"in {found.simulated_s:.0f} s simulated, {found.wall_s:.1f} s wall"
    )


if __name__ == "__main__":
    main()
