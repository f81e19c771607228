"""Where trials run: in this process, in local worker processes (joblib's loky: spawned, not
forked, so nothing is inherited and it works on every platform), or on a Dask cluster
(:mod:`hds.experiments.dask_cluster`).

Every executor yields ``(index, output)`` as trials finish, in any order; each worker gets
the job (pure data) and prepares what it needs from it once (see the plugins' trial functions).
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Mapping, Sequence
from typing import Any, Literal, Protocol

from hds.errors import HdsError
from hds.experiments.sweep import TrialFunction, TrialOutput

ExecutorName = Literal["local", "dask"]
"""The executors ``--executor`` names."""

Pending = Sequence[tuple[int, Mapping[str, Any]]]
"""The trials still to run: their index in the sweep and their spec."""


class WorkerLostError(HdsError, RuntimeError):
    """A worker process died (killed, out of memory) before its trial finished."""

    exit_code = 3


def default_workers() -> int:
    """Local worker processes by default: the cores, at most 4."""
    return max(1, min(4, os.cpu_count() or 1))


class Executor(Protocol):
    """Runs the pending trials of a sweep; yields each finished one."""

    description: str

    def run(
        self, function: TrialFunction, job: Mapping[str, Any], pending: Pending, record: bool
    ) -> Iterator[tuple[int, TrialOutput]]: ...


def call(
    function: TrialFunction,
    job: Mapping[str, Any],
    index: int,
    trial: Mapping[str, Any],
    record: bool,
) -> tuple[int, TrialOutput]:
    """One trial, tagged with its index in the sweep (what a worker runs)."""
    return index, function(job, trial, record)


class InProcess:
    """Trials one after the other in this process (``--workers 1``): no pickling, a debugger
    and a profiler see everything."""

    description = "this process"

    def run(
        self, function: TrialFunction, job: Mapping[str, Any], pending: Pending, record: bool
    ) -> Iterator[tuple[int, TrialOutput]]:
        for index, trial in pending:
            yield call(function, job, index, trial, record)


class LocalProcesses:
    """Up to ``workers`` local processes through :class:`joblib.Parallel` on the loky backend:
    no more than there are pending trials, and none for a single trial, which runs in this
    process (starting a worker costs more than a short trial, and it prepares the task again).
    ``description`` says what the last run used."""

    def __init__(self, workers: int) -> None:
        self.workers = workers
        self.description = f"{workers} local processes"

    def run(
        self, function: TrialFunction, job: Mapping[str, Any], pending: Pending, record: bool
    ) -> Iterator[tuple[int, TrialOutput]]:
        used = min(self.workers, len(pending))
        if used <= 1:
            self.description = InProcess.description
            yield from InProcess().run(function, job, pending, record)
            return
        self.description = f"{used} local processes"
        from joblib import Parallel, delayed
        from joblib.externals.loky.process_executor import TerminatedWorkerError

        parallel = Parallel(
            n_jobs=used, backend="loky", return_as="generator_unordered", batch_size=1
        )
        outputs = parallel(
            delayed(call)(function, job, index, trial, record) for index, trial in pending
        )
        try:
            yield from outputs
        except TerminatedWorkerError as problem:
            raise WorkerLostError(f"a worker process died: {first_line(problem)}") from None


def first_line(problem: BaseException) -> str:
    """The first line of an exception's message (its type when it has none)."""
    text = str(problem).strip() or type(problem).__name__
    return text.splitlines()[0]
