"""What an experiment is to the runner: shared job, trial specs, trial function (pure data in,
pure data out)."""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from hds.experiments.recording import TrialRecording


def canonical_json(value: object) -> str:
    """``value`` as JSON with sorted keys and no spaces: equal data, equal text (its identity).
    Raises :class:`TypeError` for what is not pure JSON data (an array, a path object, NaN)."""
    try:
        return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False)
    except (TypeError, ValueError) as problem:
        raise TypeError(f"a sweep holds pure JSON data only: {problem}") from None


def digest(paths: Iterable[str | os.PathLike[str]]) -> str:
    """SHA-256 of the files' bytes, in the order given: a job names its inputs by content, so
    a result store never resumes trials of an edited task file or log."""
    hasher = hashlib.sha256()
    for path in paths:
        hasher.update(Path(path).read_bytes())
        hasher.update(b"\0")
    return hasher.hexdigest()


@dataclass(frozen=True)
class TrialOutput:
    """A trial's result (JSON data; ``success`` a bool, by convention) and, when the runner asked
    for it, its recording."""

    result: dict[str, Any]
    recording: TrialRecording | None = None


class TrialFunction(Protocol):
    """``function(job, trial, record)``: run one trial; a module-level function (workers import
    it by name), deterministic in ``job`` and ``trial``. ``record`` asks for the recording."""

    def __call__(
        self, job: Mapping[str, Any], trial: Mapping[str, Any], record: bool, /
    ) -> TrialOutput: ...


@dataclass(frozen=True)
class Sweep:
    """An experiment as the runner sees it."""

    name: str
    """The experiment (part of every trial's key)."""
    job: Mapping[str, Any]
    """Pure data every trial shares; a worker prepares what it needs from it once."""
    trials: Sequence[Mapping[str, Any]]
    """One pure-data spec per trial."""
    function: TrialFunction
    label: str = ""
    """What the progress bar calls the sweep (default: ``name``); not part of the keys."""
    keys: tuple[str, ...] = field(init=False)
    """Each trial's identity: a digest of the experiment, the job and the trial spec."""

    def __post_init__(self) -> None:
        shared = canonical_json({"experiment": self.name, "job": self.job})
        keys = tuple(
            hashlib.sha256(f"{shared}\0{canonical_json(trial)}".encode()).hexdigest()[:20]
            for trial in self.trials
        )
        if len(set(keys)) != len(keys):
            raise ValueError(f"sweep {self.name!r}: two trials have the same spec")
        object.__setattr__(self, "keys", keys)
