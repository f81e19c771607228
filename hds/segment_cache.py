"""The segmentation of recorded demonstrations (ψ and α on a log), and what a plugin prepares
from them (:func:`prepared`), cached on disk by content.

A log's segmentation — its state path and durations — depends on the log's bytes (and the
metadata file beside it), on the task as declared (its automaton, scene and refinement) and on
the code that segments. The cache names an entry by a SHA-256 over all three, so a changed log,
task file or installed version of hds or of the plugin computes it again; a second command on
the same files reads it back instead of running ψ over every sample.

A plugin's prepared skills (the segments its controllers follow, built from every log) are kept
the same way, pickled, by a digest of what the plugin says they depend on and of the code, and
once per process in memory.

The cache lives in ``$HDS_CACHE_DIR`` (default ``$XDG_CACHE_HOME/hds``, else ``~/.cache/hds``);
``HDS_CACHE_DIR=off`` turns it off. An entry that cannot be read is computed again, one that
cannot be written is skipped: the cache never changes a result, only how fast it comes.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import json
import os
import pickle
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TypeVar, cast

from hds.errors import OutputError
from hds.io import write_atomic

CACHE_ENV = "HDS_CACHE_DIR"
FORMAT = "hds-segments-1"
PREPARED_FORMAT = "hds-prepared-1"

Segmented = tuple[list[Any], list[float]]
T = TypeVar("T")
_in_process: dict[str, Any] = {}


def cache_folder(kind: str = "segments") -> Path | None:
    """Where entries of ``kind`` (segmentations, prepared skills) are kept (None: caching is
    off)."""
    configured = os.environ.get(CACHE_ENV)
    if configured is not None:
        return None if configured.strip().lower() == "off" else Path(configured) / kind
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "hds" / kind


@functools.cache
def code_digest(package: str) -> str:
    """SHA-256 of the Python sources of hds and of ``package`` (the plugin's top package): an
    edited or upgraded segmentation never reads an older entry."""
    hasher = hashlib.sha256()
    for name in sorted({"hds", package}):
        found = importlib.util.find_spec(name)
        for root in (found.submodule_search_locations or []) if found else []:
            for source in sorted(Path(root).rglob("*.py")):
                hasher.update(str(source.relative_to(root)).encode())
                hasher.update(source.read_bytes())
    return hasher.hexdigest()


def entry_key(log: Path, task_json: str, package: str) -> str:
    """The entry of ``log`` segmented for the task ``task_json`` by ``package``'s code (a log
    that is a folder, a ROS 2 bag, by every file in it)."""
    hasher = hashlib.sha256(FORMAT.encode())
    hasher.update(code_digest(package).encode())
    hasher.update(task_json.encode())
    files = sorted(log.rglob("*")) if log.is_dir() else [log, log.with_suffix(".json")]
    for path in files:
        hasher.update(b"\0")
        if path.is_file():
            hasher.update(path.name.encode())
            hasher.update(path.read_bytes())
    return hasher.hexdigest()


def cached_segmentation(
    segment: Callable[..., tuple[Any, Any, Any]],
    log: Path,
    spec: Any,
    package: str,
    demonstration: Any = None,
) -> Segmented:
    """``segment(log, spec)``'s path and durations, from the cache when an entry of the same
    log, task and code is there (written there otherwise); a bag's ``demonstration`` (its topic
    map says which of the bag's channels are its own) is passed on and keys the entry too."""
    folder = cache_folder()
    entry = None
    if folder is not None:
        task_json = spec.model_dump_json()
        if demonstration is not None:
            task_json += demonstration.model_dump_json()
        entry = folder / f"{entry_key(log, task_json, package)}.json"

    def computed() -> Segmented:
        if demonstration is None:
            path, durations, _ = segment(log, spec)
        else:
            path, durations, _ = segment(log, spec, demonstration=demonstration)
        return list(path), list(durations)

    def read(data: bytes) -> Segmented:
        loaded = json.loads(data)
        return list(loaded["path"]), [float(d) for d in loaded["durations"]]

    def written(result: Segmented) -> bytes:
        return json.dumps({"path": result[0], "durations": result[1]}).encode()

    return _kept(entry, read, computed, written)


def prepared(depends_on: Sequence[bytes | str], package: str, compute: Callable[[], T]) -> T:
    """``compute()``, computed once per process and kept on disk: the entry is named by a
    SHA-256 over ``depends_on`` (everything the result is computed from, such as the task's
    JSON and the bytes of its logs) and the code of hds and of ``package``, so a changed log,
    scene or plugin computes it again. A torn or unreadable entry is computed again, one that
    cannot be written is skipped."""
    hasher = hashlib.sha256(PREPARED_FORMAT.encode())
    hasher.update(code_digest(package).encode())
    for part in depends_on:
        hasher.update(b"\0")
        hasher.update(part.encode() if isinstance(part, str) else part)
    key = hasher.hexdigest()
    if key not in _in_process:
        folder = cache_folder("prepared")
        entry = None if folder is None else folder / f"{key}.pickle"
        _in_process[key] = _kept(entry, pickle.loads, compute, _pickled)  # the user's own cache
    return cast(T, _in_process[key])


def _pickled(result: object) -> bytes:
    return pickle.dumps(result, protocol=pickle.HIGHEST_PROTOCOL)


_UNREADABLE = (
    OSError,
    ValueError,
    KeyError,
    TypeError,
    EOFError,
    AttributeError,
    ImportError,
    pickle.UnpicklingError,
)
"""What reading a missing, torn or outdated entry raises."""


def _kept(
    entry: Path | None,
    read: Callable[[bytes], T],
    compute: Callable[[], T],
    write: Callable[[T], bytes],
) -> T:
    """The result kept in ``entry`` (None: caching is off), or ``compute()``'s, written there;
    an entry that cannot be read is computed again, one that cannot be written is skipped."""
    if entry is not None:
        try:
            return read(entry.read_bytes())
        except _UNREADABLE:
            pass  # no entry yet, or a torn one: compute it
    result = compute()
    if entry is not None:
        try:
            entry.parent.mkdir(parents=True, exist_ok=True)
            write_atomic(entry, write(result))
        except (OSError, OutputError):
            pass  # a read-only cache: the result is computed all the same
    return result
