"""Speed of tasks declared in YAML alone (the generic planar plugin), on the bundled examples.

Prints, measured in one run on this machine, for each example task:

- its collision pieces (boxes and convex meshes after the polygons' convex decomposition);
- the first waypoint demonstration's real-time factor and physics steps per second with sensing,
  and the ratio to the block-in-corner task's (box-only: the baseline of the run);
- ψ's time per sample (geometry at the sensed pose, gated by the force sensors);
- ``hds discover``'s simulated seconds per wall second for ``--budget-s``;
- with ``--execute``, the whole pipeline as a user runs it — discover (``--budget-s``),
  record the demonstrations, then ``--trials`` executions of the balanced plan on randomised
  cells with each DEC, replanning off and on — and the successes;
- with ``--shapes``, the same pipeline on the six new shapes of issue 15's acceptance
  (``tests/data/shapes/``: an L slid 100 mm into a notch, a wedge between slanted posts, a T-peg
  in a T-slot, a hexagon in a V of inclined stops, a bar pivoted into a slot, a plate slid under
  an overhang), with the reliable plan and the force DEC, replanning off, 120 s of discovery,
  on the cells of each seed of ``--seeds`` (default 0).

    python benchmarks/planar_speed.py [--budget-s 60] [--execute [--trials 6]] [--shapes]
        [--seeds 0 1 2 3 4]
"""

from __future__ import annotations

import argparse
import datetime
import itertools
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np
from hds_tasks.planar.cell import PlanarSample
from hds_tasks.planar.discovery import explore
from hds_tasks.planar.waypoints import follow, segments
from hds_tasks.planar.world import PlanarWorld

from hds.planar import Pose2
from hds.planar.decompose import as_rectangle, convex_pieces
from hds.spec.loader import read_task

EXAMPLES = Path(__file__).parents[1] / "examples"
TASKS = ("block_in_corner.yaml", "peg_in_slot.yaml")
SHAPES = sorted((Path(__file__).parents[1] / "tests" / "data" / "shapes").glob("*.yaml"))


def pieces(vertices: list[tuple[float, float]]) -> tuple[int, int]:
    found = convex_pieces(np.asarray(vertices))
    boxes = sum(as_rectangle(piece) is not None for piece in found)
    return boxes, len(found) - boxes


def measure(name: str, budget_s: float) -> float:
    spec = read_task(EXAMPLES / name)
    scene = spec.scene
    if scene is None:
        raise SystemExit(f"{name} declares no scene")
    counts = [pieces(part.vertices) for part in scene.fixed] + [pieces(scene.moving.vertices)]
    boxes, meshes = (sum(c[0] for c in counts), sum(c[1] for c in counts))
    demo = spec.demonstrations[0]
    world = PlanarWorld(scene)
    try:
        world.reset(Pose2(*demo.waypoints[0].as_tuple()))  # type: ignore[index]
        samples: list[PlanarSample] = []
        started = time.perf_counter()
        follow(world, segments(scene, demo.waypoints), samples.append)  # type: ignore[arg-type]
        wall = time.perf_counter() - started
        simulated = world.sim.time_s
        psi = []
        for sample in samples[::5]:
            t0 = time.perf_counter()
            world.cell.formation(sample)
            psi.append(time.perf_counter() - t0)
    finally:
        world.close()
    rate = len(samples) / wall
    found = explore(spec, budget_s, 0)
    print(
        f"{spec.name}: {boxes} boxes + {meshes} convex meshes; demonstration {demo.name!r}: "
        f"{simulated:.1f} s simulated in {wall:.2f} s wall (real-time factor "
        f"{simulated / wall:.0f}), {rate:,.0f} steps/s with sensing; psi "
        f"{statistics.median(psi) * 1e6:.0f} µs per sample; discovery {found.simulated_s:.0f} s "
        f"simulated in {found.wall_s:.1f} s wall ({found.simulated_s / found.wall_s:.0f}× real "
        f"time), {len(found.formations)} formations"
    )
    return rate


def execute(
    name: str,
    budget_s: float,
    trials: int,
    *,
    files: Path = EXAMPLES,
    decs: tuple[str, ...] | None = None,
    replanning: tuple[bool, ...] = (False, True),
    disposition: str | None = None,
    seeds: tuple[int, ...] = (0,),
) -> None:
    """Discover, demonstrate and run one task file of ``files`` in a temporary folder; print
    the successes of every DEC of ``decs`` (default: all), with and without replanning, on the
    randomised cells of every seed of ``seeds``."""
    import shutil
    import tempfile

    from hds_tasks.planar.decs import DECS
    from hds_tasks.planar.discovery import discovered_spec
    from hds_tasks.planar.run import run_plan
    from hds_tasks.planar.waypoints import record

    from hds.experiments import Runner, RunnerOptions
    from hds.plugins import RunRequest
    from hds.spec.writer import write_task

    with tempfile.TemporaryDirectory() as folder:
        source = Path(folder) / name
        shutil.copy(files / name, source)
        spec = read_task(source)
        task = Path(folder) / "discovered.yaml"
        write_task(discovered_spec(spec, explore(spec, budget_s, 0), budget_s), task)
        spec = read_task(task)
        for demo in spec.demonstrations:
            record(spec, demo).save((task.parent / str(demo.recording(spec.name))).with_suffix(""))
        for dec, replan, seed in itertools.product(decs or DECS, replanning, seeds):
            request = RunRequest(task, disposition, dec, trials, seed, replan)
            result = run_plan(request, Runner(RunnerOptions(progress=False)))
            print(
                f"{spec.name}: {dec} DEC, replanning {'on' if replan else 'off'}, seed {seed}: "
                f"{result['successes']}/{result['trials']} (path "
                f"{'-'.join(map(str, result['path']))}; failures {result['failures']})"
            )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget-s", type=float, default=60.0)
    parser.add_argument("--execute", action="store_true", help="also run the whole pipeline")
    parser.add_argument("--trials", type=int, default=6)
    parser.add_argument("--shapes", action="store_true", help="the six test shapes")
    parser.add_argument(
        "--shape-decs",
        type=lambda text: tuple(text.split(",")),
        default=("contact", "force"),
        help="DECs of --shapes (comma-separated; default contact,force)",
    )
    parser.add_argument("--seeds", type=int, nargs="+", default=[0], help="cells of --shapes")
    args = parser.parse_args()
    print(
        f"date: {datetime.date.today()}  machine: {platform.machine()}, {os.cpu_count()} "
        f"cores, python {platform.python_version()}"
    )
    rates = {name: measure(name, args.budget_s) for name in TASKS}
    baseline = rates[TASKS[0]]
    for name, rate in rates.items():
        print(f"steps/s relative to {TASKS[0]} (boxes only): {name}: {rate / baseline:.2f}")
    for name in TASKS if args.execute else ():
        execute(name, args.budget_s, args.trials)
    for path in SHAPES if args.shapes else ():
        execute(
            path.name,
            120.0,
            args.trials,
            files=path.parent,
            decs=args.shape_decs,
            replanning=(False,),
            disposition="reliable",
            seeds=tuple(args.seeds),
        )


if __name__ == "__main__":
    main()
