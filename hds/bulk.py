"""Building large structures: millions of task-file values, states and arcs."""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Iterator


@contextlib.contextmanager
def paused_collection() -> Iterator[None]:
    """No cyclic garbage collection inside: for building millions of acyclic containers (a big
    task file's data and models, an automaton's states), where each full collection would scan
    all of them again (a third of the time for a 10^5-state file)."""
    collecting = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if collecting:
            gc.enable()
