"""Debouncing a sampled sequence of discrete observations (contact formations, states): the
rule an event detector ψ applies online and a segmentation applies to a recorded log, one sample
at a time, so that both confirm the same visits at the same samples."""

from __future__ import annotations

from collections.abc import Callable, Hashable
from typing import Any, NamedTuple

DEBOUNCE_SAMPLES = 3


class Visit(NamedTuple):
    """A debounced visit: the item, when its run of samples began (time and sample index), and
    the sample at which it was confirmed (what an online monitor sees as the event)."""

    item: Any
    entry_s: float
    entry_index: int
    confirmed_index: int


class Debouncer:
    """An item counts once seen in ``samples`` consecutive samples (``None``, an unknown item,
    is skipped without breaking the run) and, if ``dwell_s(item)`` says so, for that long."""

    def __init__(
        self, dwell_s: Callable[[Any], float] = lambda _: 0.0, samples: int = DEBOUNCE_SAMPLES
    ) -> None:
        self.dwell_s = dwell_s
        self.samples = samples
        self.candidate: Any = None
        self.run = 0
        self.first = (0.0, 0)
        self.current: Any = None

    def update(self, item: Hashable | None, time_s: float, index: int) -> Visit | None:
        """The visit that ``item`` (sample ``index`` at ``time_s``) confirms, if any."""
        if item is None:
            return None
        if item == self.candidate:
            self.run += 1
        else:
            self.candidate, self.run, self.first = item, 1, (time_s, index)
        if self.run < self.samples or item == self.current:
            return None
        if self.current is not None and time_s - self.first[0] < self.dwell_s(item):
            return None
        self.current = item
        return Visit(item, *self.first, index)
