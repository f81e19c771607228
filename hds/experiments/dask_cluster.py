"""Trials as tasks of a Dask distributed cluster (``--executor dask --scheduler ADDRESS``):
one machine's ``LocalCluster`` or many machines' ``dask worker`` processes, the same results."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from hds.errors import UsageError
from hds.experiments.executors import Pending, WorkerLostError, call, first_line
from hds.experiments.sweep import TrialFunction, TrialOutput


class DaskCluster:
    """The trials as tasks of a Dask distributed scheduler at ``address`` (``tcp://host:8786``)
    or of a ``distributed.Client`` given directly; the job is scattered once to every worker."""

    def __init__(self, address: str | None = None, client: object | None = None) -> None:
        if address is None and client is None:
            raise UsageError(
                "--executor dask needs --scheduler ADDRESS (for example tcp://host:8786, "
                "printed by 'dask scheduler')"
            )
        self.address = address
        self.client = client
        self.description = f"Dask scheduler {address}" if address else "a Dask client"

    def run(
        self, function: TrialFunction, job: Mapping[str, Any], pending: Pending, record: bool
    ) -> Iterator[tuple[int, TrialOutput]]:
        try:
            from distributed import Client, as_completed
            from distributed.client import FutureCancelledError
            from distributed.scheduler import KilledWorker
        except ImportError:
            raise UsageError(
                "--executor dask needs Dask distributed: pip install 'hds[dask]'"
            ) from None
        client = self.client
        own = client is None
        if own:
            try:
                client = Client(self.address, timeout="10s")
            except (OSError, TimeoutError) as problem:
                raise UsageError(
                    f"cannot reach the Dask scheduler at {self.address}: {first_line(problem)}; "
                    "start one with 'dask scheduler' and workers with 'dask worker ADDRESS'"
                ) from None
        if not isinstance(client, Client):
            raise TypeError("DaskCluster(client=...) takes a distributed.Client")
        futures = []
        try:
            [shared] = client.scatter([dict(job)], broadcast=True)
            futures = [
                client.submit(call, function, shared, index, trial, record, pure=False)
                for index, trial in pending
            ]
            for future in as_completed(futures):
                try:
                    yield future.result()
                except (KilledWorker, FutureCancelledError) as problem:
                    raise WorkerLostError(
                        f"Dask lost a trial's worker: {first_line(problem)}"
                    ) from None
        finally:
            client.cancel(futures)
            if own:
                client.close()
