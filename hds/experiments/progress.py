"""How far a long command is: trials done of total, successes so far, ETA, on stderr.

On a terminal a rich progress bar; otherwise (a CI log, a Slurm output file) a plain line at
every tenth of the trials. Never on stdout, so ``--json`` output stays one JSON document.
"""

from __future__ import annotations

import sys
import time
from types import TracebackType

from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TaskID,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)


class TrialProgress:
    """``with TrialProgress(label, total, done, successes, shown) as progress:
    progress.advance(success)``."""

    def __init__(self, label: str, total: int, done: int, successes: int, shown: bool) -> None:
        self.label = label
        self.total = total
        self.done = done
        self.successes = successes
        self.resumed = done
        self.shown = shown and total > 0
        self._started = time.monotonic()
        self._console = Console(stderr=True)
        self._bar: Progress | None = None
        self._task = TaskID(0)
        self._next_line = 0

    def __enter__(self) -> TrialProgress:
        if self.shown and self._console.is_terminal:
            self._bar = Progress(
                TextColumn("{task.description}"),
                BarColumn(),
                MofNCompleteColumn(),
                TextColumn("trials · {task.fields[successes]} successes"),
                TimeElapsedColumn(),
                TextColumn("ETA"),
                TimeRemainingColumn(),
                console=self._console,
                transient=False,
            )
            self._bar.start()
            self._task = self._bar.add_task(
                self.label, total=self.total, completed=self.done, successes=self.successes
            )
        elif self.shown:
            self._line()
        return self

    def advance(self, success: bool) -> None:
        """One more trial finished."""
        self.done += 1
        self.successes += bool(success)
        if self._bar is not None:
            self._bar.update(self._task, completed=self.done, successes=self.successes)
        elif self.shown and (self.done >= self._next_line or self.done == self.total):
            self._line()

    def _line(self) -> None:
        ran = self.done - self.resumed
        elapsed = time.monotonic() - self._started
        left = self.total - self.done
        eta = f", ETA {_duration(elapsed / ran * left)}" if ran and left else ""
        resumed = f" ({self.resumed} resumed)" if self.resumed else ""
        sys.stderr.write(
            f"{self.label}: {self.done}/{self.total} trials{resumed}, {self.successes} "
            f"successes, {_duration(elapsed)} elapsed{eta}\n"
        )
        sys.stderr.flush()
        self._next_line = self.done + max(1, self.total // 10)

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        if self._bar is not None:
            self._bar.stop()


class BudgetProgress:
    """A long computation against a budget (``hds discover``'s simulated seconds): how much is
    spent, on stderr, like :class:`TrialProgress`."""

    def __init__(self, label: str, budget: float, unit: str, shown: bool) -> None:
        self.label = label
        self.budget = budget
        self.unit = unit
        self.shown = shown and budget > 0
        self._console = Console(stderr=True)
        self._bar: Progress | None = None
        self._task = TaskID(0)
        self._next_line = 0.0
        self._started = time.monotonic()

    def __enter__(self) -> BudgetProgress:
        if self.shown and self._console.is_terminal:
            self._bar = Progress(
                TextColumn("{task.description}"),
                BarColumn(),
                TextColumn(f"{{task.completed:.0f}}/{{task.total:.0f}} {self.unit}"),
                TimeElapsedColumn(),
                TextColumn("ETA"),
                TimeRemainingColumn(),
                console=self._console,
            )
            self._bar.start()
            self._task = self._bar.add_task(self.label, total=self.budget)
        return self

    def update(self, spent: float) -> None:
        """``spent`` of the budget is used now."""
        spent = min(spent, self.budget)
        if self._bar is not None:
            self._bar.update(self._task, completed=spent)
        elif self.shown and spent >= self._next_line:
            elapsed = time.monotonic() - self._started
            eta = f", ETA {_duration(elapsed / spent * (self.budget - spent))}" if spent else ""
            sys.stderr.write(
                f"{self.label}: {spent:.0f}/{self.budget:.0f} {self.unit}, "
                f"{_duration(elapsed)} elapsed{eta}\n"
            )
            sys.stderr.flush()
            self._next_line = spent + self.budget / 10

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        if self._bar is not None:
            self._bar.stop()


def _duration(seconds: float) -> str:
    minutes, rest = divmod(round(seconds), 60)
    return f"{minutes} min {rest:02d} s" if minutes else f"{rest} s"
