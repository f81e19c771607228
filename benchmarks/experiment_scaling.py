"""Scaling of the experiment runner on spindle trials (``hds.experiments``).

Prints, measured in one run on this machine, on the same 40 spindle-table trials (every row of
the feature-frame DEC, replanning off, ``--trials`` per row):

- the trial function called directly in a loop (the baseline), and the runner with every trial in
  this process: the runner's overhead per trial (goal ≤ 5 %);
- trials/s on 1 and 2 local worker processes (joblib's loky) and on a 2-worker Dask
  ``LocalCluster`` (each worker prepares the task once: that is part of its time), and whether
  every executor gave the direct calls' results;
- the resume cost: rerunning with the complete result file (every trial skipped).

Every run's results are compared with the direct calls' (same seeds ⇒ same outcomes).

    python benchmarks/experiment_scaling.py [--trials 4]
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import tempfile
import time
from pathlib import Path
from typing import Any

from hds_tasks.spindle.experiment import TASK_FILE, SpindleTableSettings, Table, load, sweep

from hds.experiments import Runner, RunnerOptions, Sweep
from hds.experiments.dask_cluster import DaskCluster
from hds.experiments.executors import LocalProcesses


def timed(label: str, sweep_: Sweep, runner: Runner, reference: list[dict[str, Any]]) -> float:
    started = time.perf_counter()
    results = runner.run(sweep_)
    wall = time.perf_counter() - started
    same = "same results" if results == reference else "RESULTS DIFFER"
    print(f"{label:<34} {wall:7.1f} s   {len(results) / wall:5.2f} trials/s   {same}", flush=True)
    return wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=4, help="Trials per row (10 rows).")
    args = parser.parse_args()
    print(
        f"{datetime.date.today()} · {platform.processor() or platform.machine()} · "
        f"{os.cpu_count()} cores · Python {platform.python_version()}"
    )
    settings = SpindleTableSettings(trials=args.trials, replanning="off")
    task_file = TASK_FILE.resolve()
    spec, logs = load(task_file)
    rows = Table.of(spec, logs).rows(settings)
    trials = sweep(task_file, logs, rows, settings)
    count = len(trials.trials)
    print(f"{count} spindle trials ({len(rows)} rows × {args.trials}), feature-frame DEC")
    trials.function(trials.job, trials.trials[0], False)  # prepare this process's table once
    started = time.perf_counter()
    reference = [trials.function(trials.job, t, False).result for t in trials.trials]
    direct = time.perf_counter() - started
    print(f"{'direct calls (baseline)':<34} {direct:7.1f} s   {count / direct:5.2f} trials/s")
    quiet = {"progress": False}
    in_process = timed(
        "runner, in this process", trials, Runner(RunnerOptions(workers=1, **quiet)), reference
    )
    print(
        f"runner overhead per trial: {(in_process - direct) / count * 1e3:+.1f} ms "
        f"({(in_process / direct - 1) * 100:+.1f} %)"
    )
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "results.jsonl"
        one = timed(
            "1 local worker process (loky)",
            trials,
            Runner(RunnerOptions(out=out, **quiet), LocalProcesses(1)),
            reference,
        )
        started = time.perf_counter()
        resumed = Runner(RunnerOptions(workers=1, out=out, **quiet))
        assert resumed.run(trials) == reference and resumed.resumed == count
        resume = time.perf_counter() - started
        print(f"resume with every trial in the file: {resume * 1e3:.0f} ms ({count} skipped)")
    two = timed(
        "2 local processes (loky)", trials, Runner(RunnerOptions(workers=2, **quiet)), reference
    )
    from distributed import LocalCluster

    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        dask = timed(
            "Dask LocalCluster, 2 workers",
            trials,
            Runner(RunnerOptions(**quiet), DaskCluster(cluster.scheduler_address)),
            reference,
        )
    print(f"speed-up over 1 process: 2 local {one / two:.2f}×, Dask 2 workers {one / dask:.2f}×")


if __name__ == "__main__":
    main()
