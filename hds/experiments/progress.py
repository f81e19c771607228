"""How far a long command is: trials done of total, successes so far, ETA, on stderr.

On a terminal a rich progress bar; otherwise (a CI log, a Slurm output file) a plain line at
every tenth of the trials. Never on stdout, so ``--json`` output stays one JSON document.
"""

from __future__ import annotations

import sys
import time
from types import TracebackType
from typing import Any, Self

from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    ProgressColumn,
    TaskID,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)


class _StderrProgress:
    """A rich bar on a terminal, plain lines at every tenth of ``total`` otherwise; ``done`` of
    ``total`` (``resumed`` of them before this run) in ``unit``."""

    def __init__(self, label: str, total: float, unit: str, shown: bool, done: float = 0) -> None:
        self.label = label
        self.total = total
        self.unit = unit
        self.done = self.resumed = done
        self.shown = shown and total > 0
        self._started = time.monotonic()
        self._console = Console(stderr=True)
        self._bar: Progress | None = None
        self._task = TaskID(0)
        self._next_line = 0.0
        self._printed = -1.0

    def _columns(self) -> list[ProgressColumn]:
        return [TextColumn(f"{{task.completed:.0f}}/{{task.total:.0f}} {self.unit}")]

    def _fields(self) -> dict[str, Any]:
        return {}

    def _words(self) -> str:
        return ""

    def __enter__(self) -> Self:
        if self.shown and self._console.is_terminal:
            self._bar = Progress(
                TextColumn("{task.description}"),
                BarColumn(),
                *self._columns(),
                TimeElapsedColumn(),
                TextColumn("ETA"),
                TimeRemainingColumn(),
                console=self._console,
            )
            self._bar.start()
            self._task = self._bar.add_task(
                self.label, total=self.total, completed=int(self.done), **self._fields()
            )
        elif self.shown:
            self._line()
        return self

    def _update(self, done: float) -> None:
        self.done = min(done, self.total)
        if self._bar is not None:
            self._bar.update(self._task, completed=self.done, **self._fields())
        elif self.shown and self.done >= self._next_line:
            self._line()

    def _line(self) -> None:
        ran = self.done - self.resumed
        elapsed = time.monotonic() - self._started
        left = self.total - self.done
        eta = f", ETA {_duration(elapsed / ran * left)}" if ran and left else ""
        sys.stderr.write(
            f"{self.label}: {self.done:.0f}/{self.total:.0f} {self.unit}{self._words()}, "
            f"{_duration(elapsed)} elapsed{eta}\n"
        )
        sys.stderr.flush()
        self._printed = self.done
        self._next_line = self.done + max(self.total / 10, 1e-9)

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        if self._bar is not None:
            self._bar.stop()
        elif self.shown and error is None and self.done != self._printed:
            self._line()  # the final state, when the last line showed an earlier one


class TrialProgress(_StderrProgress):
    """``with TrialProgress(label, total, done, successes, shown) as progress:
    progress.advance(success)``: trials done of total, successes so far, ETA."""

    def __init__(self, label: str, total: int, done: int, successes: int, shown: bool) -> None:
        super().__init__(label, total, "trials", shown, done)
        self.successes = successes

    def _columns(self) -> list[ProgressColumn]:
        return [MofNCompleteColumn(), TextColumn("trials · {task.fields[successes]} successes")]

    def _fields(self) -> dict[str, Any]:
        return {"successes": self.successes}

    def _words(self) -> str:
        resumed = f" ({self.resumed:.0f} resumed)" if self.resumed else ""
        return f"{resumed}, {self.successes} successes"

    def advance(self, success: bool) -> None:
        """One more trial finished."""
        self.successes += bool(success)
        self._update(self.done + 1)


class BudgetProgress(_StderrProgress):
    """A computation against a budget (``hds discover``'s simulated seconds): how much of it
    is spent."""

    def update(self, spent: float) -> None:
        """``spent`` of the budget is used now."""
        self._update(spent)


def _duration(seconds: float) -> str:
    minutes, rest = divmod(round(seconds), 60)
    return f"{minutes} min {rest:02d} s" if minutes else f"{rest} s"
