"""Speed of the spindle cell: physics, ψ (the contact-formation detector) and exploration.

Prints, measured in one run on this machine:

- the simulation's real-time factor (simulated s / wall s) and physics steps per second, for the
  human's way in at 480 Hz with sensing every step;
- ψ's time per sample (geometry at the sensed pose, gated by the support forces), and the
  simulator ground truth's for comparison;
- the wall time and coverage of ``hds discover spindle`` for a given budget;
- one execution trial through ``HybridSystem`` (monitor online) per DEC: its real-time factor;
- with ``--experiment``: the whole ``spindle-table`` (20 trials per row, every row, replanning
  off and on) on randomised cells of seed 0 with the contact-driven DEC and the baselines
  feature, replay and force, and on recorded cells with the contact-driven and feature-frame
  DECs; then on seeds ``--seeds``, randomised and
  recorded cells, the default DEC's EPP row of the reliable disposition (every disposition of
  the shipped file plans the same path, and trial k of every row runs on the same cell); each
  written as JSON and PNG to ``--out`` (the docs' copy by default), with its wall time.

    python benchmarks/spindle_speed.py [--budget-s 300] [--experiment [--out DIR] [--seeds 1,2]]
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import statistics
import time
from pathlib import Path

from hds_tasks.planar.cell import PlanarSample
from hds_tasks.planar.decs import DECS, Trial, execute
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.spindle.cell import world
from hds_tasks.spindle.discovery import discover
from hds_tasks.spindle.experiment import TASK_FILE, SpindleTableSettings, build_rows, run
from hds_tasks.spindle.insertion import follow, reference_insertion
from hds_tasks.spindle.plots import plot, report

from hds.experiments import Runner, RunnerOptions
from hds.io import write_atomic
from hds.planar import Pose2
from hds.plugins import resolve_logs
from hds.spec.loader import read_task

DOCS_IMAGES = Path(__file__).parents[1] / "docs" / "pages" / "images" / "spindle"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget-s", type=float, default=300.0)
    parser.add_argument("--experiment", action="store_true", help="also run spindle-table")
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--out", type=Path, default=DOCS_IMAGES)
    parser.add_argument(
        "--seeds",
        type=lambda text: [int(s) for s in text.split(",") if s],
        default=[1, 2],
        help="further seeds of the randomised and recorded cells for the default DEC "
        "(comma-separated)",
    )
    args = parser.parse_args()
    print(
        f"date: {datetime.date.today()}  machine: {platform.machine()}, {os.cpu_count()} "
        f"cores, python {platform.python_version()}"
    )
    scene = world()
    try:
        plan = reference_insertion()
        scene.reset(Pose2(*plan[0].pose))
        samples: list[PlanarSample] = []
        started = time.perf_counter()
        follow(scene, plan, samples.append)
        wall = time.perf_counter() - started
        simulated = scene.sim.time_s
        detector, truth = [], []
        for sample in samples[::5]:
            t0 = time.perf_counter()
            scene.cell.formation(sample)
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
    _, found = discover(args.budget_s, 0)
    print(
        f"discovery: {len(found.formations)} formations, {len(found.transitions)} transitions "
        f"in {found.simulated_s:.0f} s simulated, {found.wall_s:.1f} s wall"
    )
    for dec in DECS:
        trial_speed(dec)
    if not args.experiment:
        return
    runner = Runner(RunnerOptions(workers=os.cpu_count() or 1, progress=False))
    for cells, decs in (("randomised", DECS), ("recorded", DECS[:2])):
        settings = SpindleTableSettings(trials=args.trials, cells=cells, dec=decs)
        _write(run(settings, runner), args.out / f"spindle-table-{cells}.png")
    for seed in args.seeds:  # the default DEC's EPP path: does it depend on seed 0's cells?
        for cells in ("randomised", "recorded"):
            settings = SpindleTableSettings(
                trials=args.trials,
                seed=seed,
                cells=cells,
                dec=("contact",),
                demonstrated=False,
                dispositions=("reliable",),
            )
            _write(run(settings, runner), args.out / f"spindle-table-{cells}-seed{seed}.png")


def _write(result: dict[str, object], png: Path) -> None:
    png.parent.mkdir(parents=True, exist_ok=True)
    plot(result, png)
    write_atomic(png.with_suffix(".json"), json.dumps(result, indent=1) + "\n")
    print(report(result))
    trials = sum(r["trials"] for r in result["rows"])  # type: ignore[attr-defined]
    print(f"{trials} trials in {result['wall_time_s']:.1f} s wall; wrote {png}")


def trial_speed(dec: str) -> None:
    """One execution of the tilt-in demonstration's path on its own recorded cell."""
    settings = SpindleTableSettings(trials=1, replanning="off", dispositions=(), dec=(dec,))
    raw = read_task(TASK_FILE)
    logs = {d.name: PlanarLog.load(TASK_FILE.parent / d.log) for d in raw.demonstrations if d.log}
    spec = resolve_logs(raw, TASK_FILE.parent)
    automaton, skills, rows = build_rows(spec, logs, settings)
    row = rows[0]
    trial = Trial(
        row.recorded_seed, row.start_pose, row.path[0], row.path[-1], 40.0, False, dec=row.dec
    )
    started = time.perf_counter()
    result, _ = execute(trial, spec, automaton, row.planner, skills, row.demonstration)
    wall = time.perf_counter() - started
    print(
        f"execution trial ({row.name}, monitor online, {dec} DEC): {result.reason} after "
        f"{result.time_s:.1f} s simulated in {wall:.2f} s wall: real-time factor "
        f"{result.time_s / wall:.1f}"
    )


if __name__ == "__main__":
    main()
