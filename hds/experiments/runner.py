"""The one experiment runner: a :class:`~hds.experiments.sweep.Sweep` through an executor, its
finished trials streamed to a result file, shown on a progress bar, recorded on request."""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hds.errors import UsageError
from hds.experiments.executors import (
    Executor,
    ExecutorName,
    InProcess,
    LocalProcesses,
    WorkerLostError,
    default_workers,
)
from hds.experiments.progress import TrialProgress
from hds.experiments.store import ResultStore
from hds.experiments.sweep import Sweep


def executor_for(name: ExecutorName, workers: int, scheduler: str | None) -> Executor:
    """The executor ``--executor NAME`` names."""
    if name == "dask":
        from hds.experiments.dask_cluster import DaskCluster

        return DaskCluster(scheduler)
    if scheduler is not None:
        raise UsageError("--scheduler is for --executor dask")
    return InProcess() if workers == 1 else LocalProcesses(workers)


@dataclass(frozen=True)
class RunnerOptions:
    """How to run a sweep; none of it changes a trial's result (so none of it is in its key)."""

    workers: int = field(default_factory=default_workers)
    """Local processes (1: in this process)."""
    executor: ExecutorName = "local"
    scheduler: str | None = None
    """The Dask scheduler's address, with ``executor="dask"``."""
    out: Path | None = None
    """The JSON-lines result file: finished trials are appended; existing ones are resumed."""
    record: Path | None = None
    """A folder for one recording per trial run (``NAME.npz`` + ``NAME.json``)."""
    progress: bool = True
    """A progress bar (or progress lines) on stderr."""


class Runner:
    """Runs sweeps with one set of :class:`RunnerOptions`."""

    def __init__(self, options: RunnerOptions | None = None, executor: Executor | None = None):
        self.options = options or RunnerOptions()
        self.executor = executor or executor_for(
            self.options.executor, self.options.workers, self.options.scheduler
        )
        self.resumed = 0
        """Trials of the last sweep taken from the result file instead of run."""

    def run(self, sweep: Sweep) -> list[dict[str, Any]]:
        """Every trial's result, in the order of ``sweep.trials``; trials already in the result
        file are not run again. An interrupt or a lost worker keeps every finished trial in the
        file (the message says so) and re-raises."""
        store = None if self.options.out is None else ResultStore(self.options.out)
        done = {} if store is None else store.load()
        results = {index: done[key] for index, key in enumerate(sweep.keys) if key in done}
        self.resumed = len(results)
        pending = [(i, t) for i, t in enumerate(sweep.trials) if i not in results]
        if self.options.record is not None:
            self.options.record.mkdir(parents=True, exist_ok=True)
        successes = sum(bool(r.get("success")) for r in results.values())
        progress = TrialProgress(
            sweep.label or sweep.name,
            len(sweep.trials),
            len(results),
            successes,
            self.options.progress,
        )
        try:
            with progress:
                for index, output in self.executor.run(
                    sweep.function, sweep.job, pending, self.options.record is not None
                ):
                    results[index] = output.result
                    if store is not None:
                        store.append(
                            sweep.name, sweep.keys[index], sweep.trials[index], output.result
                        )
                    if self.options.record is not None and output.recording is not None:
                        output.recording.save(self.options.record)
                    progress.advance(bool(output.result.get("success")))
        except (KeyboardInterrupt, WorkerLostError) as stop:
            kept = (
                f"the {len(results)} finished trials are in {store.path}: rerun the same "
                "command to resume"
                if store is not None
                else "give --out FILE.jsonl to keep finished trials and resume"
            )
            if isinstance(stop, WorkerLostError):
                raise WorkerLostError(f"{stop}; {kept}") from None
            sys.stderr.write(f"interrupted; {kept}\n")
            raise
        finally:
            if store is not None:
                store.close()
        return [results[index] for index in range(len(sweep.trials))]
