"""A recorded trial: its channels as arrays and what describes them, one ``.npz`` + ``.json``
pair like a demonstration log (written atomically by :func:`hds.io.write_log`)."""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hds.errors import HdsError
from hds.io import read_log, write_log

FORMAT = "hds-trial-recording"


class RecordingError(HdsError, ValueError):
    """A trial recording is missing or malformed."""


@dataclass(frozen=True)
class TrialRecording:
    """Arrays by channel name (the trace: time, state, event, desired event, command; and the
    plant's sensor channels) and metadata (seed, cell parameters, outcome, what each array is)."""

    name: str
    """A file-name stem for the trial (``spindle-table`` row and trial, for example)."""
    arrays: Mapping[str, NDArray[Any]]
    metadata: Mapping[str, Any]

    def save(self, folder: str | os.PathLike[str]) -> Path:
        """Write ``FOLDER/NAME.npz`` and ``FOLDER/NAME.json``; the ``.npz`` path."""
        meta = {
            **self.metadata,
            "format": FORMAT,
            "version": 1,
            "arrays": {key: list(np.shape(values)) for key, values in self.arrays.items()},
        }
        return write_log(Path(folder) / self.name, self.arrays, meta)


def read_recording(
    path: str | os.PathLike[str], required: tuple[str, ...], *, text: tuple[str, ...] = ()
) -> TrialRecording:
    """A recording written by :meth:`TrialRecording.save` holding at least ``required`` (the
    arrays in ``text`` hold text, the others numbers)."""
    arrays, metadata = read_log(path, required, RecordingError, text=text)
    if metadata.get("format") != FORMAT:
        raise RecordingError(
            f"{path}: not a trial recording (its .json has no format {FORMAT!r}); record "
            "one with --record DIR on hds run or an experiment"
        )
    return TrialRecording(Path(path).stem, arrays, metadata)
