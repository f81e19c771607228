"""Finished trials as JSON lines, appended as they finish: an interrupted sweep loses none of
them, and rerunning with the same file skips them (resume)."""

from __future__ import annotations

import errno
import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from hds.errors import HdsError
from hds.io import output_error

FORMAT = "hds-results"


class ResultStoreError(HdsError, ValueError):
    """A result file that is not one hds wrote (or was edited): names the file and line."""


class ResultStore:
    """``PATH``: one JSON object per line, ``{"format", "experiment", "key", "trial",
    "result"}``. Each line is written with one ``write`` on an append-only descriptor and synced,
    so a kill leaves at most a torn last line, which :meth:`load` drops."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        if self.path.suffix != ".jsonl":
            raise ResultStoreError(f"{self.path}: a result file ends in .jsonl")
        self._descriptor: int | None = None

    def load(self) -> dict[str, dict[str, Any]]:
        """Every finished trial's result by key (none when the file does not exist yet); a torn
        last line (a write the kill cut short) is cut off the file."""
        if self.path.is_dir():
            raise output_error(self.path, IsADirectoryError(errno.EISDIR, "is a folder"))
        try:
            data = self.path.read_bytes()
        except FileNotFoundError:
            return {}
        except OSError as problem:
            raise output_error(self.path, problem) from None
        complete = data[: data.rfind(b"\n") + 1]
        if len(complete) != len(data):
            self._truncate(len(complete))
        finished: dict[str, dict[str, Any]] = {}
        for number, line in enumerate(complete.splitlines(), start=1):
            try:
                record = json.loads(line)
            except (json.JSONDecodeError, UnicodeDecodeError):
                record = None
            if not (
                isinstance(record, dict)
                and record.get("format") == FORMAT
                and isinstance(record.get("key"), str)
                and isinstance(record.get("result"), dict)
            ):
                raise ResultStoreError(
                    f"{self.path}:{number}: not a trial result written by hds; give another "
                    "--out file (or remove this one to start over)"
                )
            finished[record["key"]] = record["result"]
        return finished

    def _truncate(self, size: int) -> None:
        try:
            os.truncate(self.path, size)
        except OSError as problem:
            raise output_error(self.path, problem) from None

    def append(
        self, experiment: str, key: str, trial: Mapping[str, Any], result: Mapping[str, Any]
    ) -> None:
        """Add one finished trial (durably: synced before returning)."""
        line = json.dumps(
            {
                "format": FORMAT,
                "experiment": experiment,
                "key": key,
                "trial": trial,
                "result": result,
            },
            separators=(",", ":"),
        )
        if self._descriptor is None:
            try:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                self._descriptor = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o666)
            except OSError as problem:
                raise output_error(self.path, problem) from None
        os.write(self._descriptor, (line + "\n").encode())
        os.fsync(self._descriptor)

    def close(self) -> None:
        if self._descriptor is not None:
            os.close(self._descriptor)
            self._descriptor = None
