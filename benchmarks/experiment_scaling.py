"""Scaling of the experiment runner (``hds.experiments``) on spindle trials.

Prints, measured in one run on this machine:

- the runner's own cost per trial, on 2,000 trials that do nothing: in this process, with the
  result file (one synced JSON line per trial), and on 2 local worker processes (the round trip
  of a trial through joblib's loky); as a share of a spindle trial's wall time (goal ≤ 5 %);
- on the same 40 spindle-table trials (every row of the feature-frame DEC, replanning off,
  ``--trials`` per row): the trial function called directly in a loop against the runner in
  this process (pairs in ABBA order), trials/s on 1 and 2 local worker processes and on a
  2-worker Dask ``LocalCluster`` (each worker prepares the task once: part of its time), and
  whether every executor gave the direct calls' results (same seeds ⇒ same outcomes);
- the resume cost: rerunning with the complete result file (every trial skipped).

    python benchmarks/experiment_scaling.py [--trials 4] [--repeats 2]
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import statistics
import tempfile
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from hds_tasks.spindle.experiment import TASK_FILE, SpindleTableSettings, Table, load, sweep

from hds.experiments import Runner, RunnerOptions, Sweep, TrialOutput
from hds.experiments.dask_cluster import DaskCluster
from hds.experiments.executors import LocalProcesses

QUIET = RunnerOptions(workers=1, progress=False)


def nothing(job: Mapping[str, Any], trial: Mapping[str, Any], record: bool) -> TrialOutput:
    """A trial that does nothing: what is left is the runner's own cost."""
    return TrialOutput({"k": trial["k"], "success": True})


def per_trial_us(sweep_: Sweep, runner: Runner) -> float:
    started = time.perf_counter()
    runner.run(sweep_)
    return (time.perf_counter() - started) / len(sweep_.trials) * 1e6


def runner_cost(trial_s: float) -> None:
    """The runner's cost per trial on trials that do nothing, against a spindle trial."""
    empty = Sweep("nothing", {}, [{"k": k} for k in range(2000)], nothing)
    started = time.perf_counter()
    for trial in empty.trials:
        empty.function(empty.job, trial, False)
    direct = (time.perf_counter() - started) / len(empty.trials) * 1e6
    inside = per_trial_us(empty, Runner(QUIET))
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "results.jsonl"
        stored = per_trial_us(empty, Runner(RunnerOptions(workers=1, out=out, progress=False)))
    local = per_trial_us(empty, Runner(QUIET, LocalProcesses(2)))
    for label, cost in (
        ("in this process", inside - direct),
        ("in this process, --out", stored - direct),
        ("2 local processes (round trip)", local - direct),
    ):
        share = cost * 1e-6 / trial_s * 100
        print(f"runner cost per trial, {label:<31} {cost:9.1f} µs  ({share:.3f} % of a trial)")


def timed(label: str, sweep_: Sweep, runner: Runner, reference: list[dict[str, Any]]) -> float:
    started = time.perf_counter()
    results = runner.run(sweep_)
    wall = time.perf_counter() - started
    same = "same results" if results == reference else "RESULTS DIFFER"
    print(f"{label:<36} {wall:6.1f} s  {len(results) / wall:5.2f} trials/s  {same}", flush=True)
    return wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=4, help="Trials per row (10 rows).")
    parser.add_argument("--repeats", type=int, default=2, help="Direct / in-process pairs.")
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
    ratios, directs = [], []
    reference: list[dict[str, Any]] = []
    for pair in range(args.repeats):  # ABBA order: a drift of the process's speed cancels
        walls = {}
        for kind in ("direct", "runner") if pair % 2 == 0 else ("runner", "direct"):
            if kind == "direct":
                started = time.perf_counter()
                reference = [trials.function(trials.job, t, False).result for t in trials.trials]
                walls[kind] = time.perf_counter() - started
                print(f"{'direct calls (the baseline)':<36} {walls[kind]:6.1f} s", flush=True)
            else:
                walls[kind] = timed("runner, in this process", trials, Runner(QUIET), reference)
        directs.append(walls["direct"])
        ratios.append(walls["runner"] / walls["direct"] - 1)
    print(
        "runner in this process against direct calls, per pair (ABBA): "
        + ", ".join(f"{100 * r:+.1f} %" for r in ratios)
    )
    runner_cost(statistics.mean(directs) / count)
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "results.jsonl"
        one = timed(
            "1 local worker process (loky)",
            trials,
            Runner(RunnerOptions(out=out, progress=False), LocalProcesses(1)),
            reference,
        )
        started = time.perf_counter()
        resumed = Runner(RunnerOptions(workers=1, out=out, progress=False))
        assert resumed.run(trials) == reference and resumed.resumed == count
        resume = time.perf_counter() - started
        print(f"resume with every trial in the file: {resume * 1e3:.1f} ms ({count} skipped)")
    two = timed(
        "2 local worker processes (loky)", trials, Runner(QUIET, LocalProcesses(2)), reference
    )
    from distributed import LocalCluster

    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        dask = timed(
            "Dask LocalCluster, 2 workers",
            trials,
            Runner(QUIET, DaskCluster(cluster.scheduler_address)),
            reference,
        )
    print(
        f"speed-up over 1 worker process: 2 local {one / two:.2f}×, "
        f"Dask 2 workers {one / dask:.2f}×"
    )


if __name__ == "__main__":
    main()
