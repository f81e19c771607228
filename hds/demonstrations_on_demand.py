"""Demonstrations on demand (paper 2, §II.D: ask for more demonstrations only where needed):
after a refinement round, a plugin's own demonstrator records new demonstrations of exactly
the transitions the round names (``ask_to_demonstrate``).

A plugin that offers ``demonstrate(strategy, out_dir, seed)``, its ``strategies`` and
``segment(log, spec)`` can be asked: its strategies are tried on new cells (the strategies
whose demonstration in the task file already makes the transition first), each log is
segmented by ψ and α, and a log is kept when its path makes the transition asked for and
only transitions of the automaton; the others are deleted. The kept logs are learned with the
task file's own demonstrations in the next round (``RunRequest.demonstrations``); the task file
is never rewritten.
"""

from __future__ import annotations

import itertools
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from hds.automaton import Automaton, StateId, Transition
from hds.errors import HdsError
from hds.plugins import Demonstrate, Segment

ATTEMPTS_PER_TRANSITION = 10
"""How many demonstrations the demonstrator may record looking for one transition."""


@dataclass(frozen=True)
class AddedDemonstration:
    """A demonstration recorded on demand: its log and its segmented state path."""

    log: Path
    path: tuple[StateId, ...]
    strategy: str
    seed: int
    asked: Transition


class Demonstrator(Protocol):
    """``demonstrator(transitions, round_)``: record demonstrations of ``transitions``."""

    def __call__(
        self, transitions: Sequence[Transition], round_: int, /
    ) -> list[AddedDemonstration]: ...


@dataclass(frozen=True)
class PluginDemonstrator:
    """A plugin's demonstrator, writing its logs under ``folder/round-K/``."""

    demonstrate: Demonstrate
    segment: Segment
    strategies: Sequence[str]
    spec: Any
    automaton: Automaton
    folder: Path
    seed: int = 0
    attempts: int = ATTEMPTS_PER_TRANSITION

    def __call__(self, transitions: Sequence[Transition], round_: int) -> list[AddedDemonstration]:
        added = []
        for asked in transitions:
            found = self._find(asked, round_)
            if found is not None:
                added.append(found)
        return added

    def _strategies(self, asked: Transition) -> list[str]:
        """The strategies whose demonstration in the task file makes ``asked`` first."""
        making = {
            demo.name for demo in self.spec.demonstrations if asked in _steps(demo.path or [])
        }
        return sorted(self.strategies, key=lambda name: name not in making)

    def _find(self, asked: Transition, round_: int) -> AddedDemonstration | None:
        tried = itertools.islice(itertools.cycle(self._strategies(asked)), self.attempts)
        for attempt, strategy in enumerate(tried):
            codes = [zlib.crc32(str(state).encode()) for state in asked]
            entropy = [self.seed, round_, attempt, *codes]
            seed = int(np.random.SeedSequence(entropy).generate_state(1)[0] % 2**31)
            out = self.folder / f"round-{round_}" / f"{strategy}-{seed}"
            log = Path(self.demonstrate(strategy, out, seed))
            try:
                path, _, _ = self.segment(log, self.spec)
            except (HdsError, ValueError):
                path = []
            steps = _steps(path)
            if asked in steps and all(self.automaton.has_transition(*s) for s in steps):
                return AddedDemonstration(log, tuple(path), strategy, seed, asked)
            for suffix in (".npz", ".json"):
                log.with_suffix(suffix).unlink(missing_ok=True)
        return None


def _steps(path: Sequence[StateId]) -> list[Transition]:
    return list(itertools.pairwise(path))
