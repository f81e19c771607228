"""Writing files atomically: a reader sees the old file or the new one, never half of one."""

from __future__ import annotations

import errno
import os
import tempfile
from collections.abc import Callable, Collection, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


def write_atomic(path: str | os.PathLike[str], data: bytes | str) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename.

    A path that cannot be written (a folder, a folder under a regular file, no permission, a
    name too long) raises :class:`~hds.errors.OutputError` naming it and the reason; the
    temporary file is removed on every way out, an interrupt included.
    """
    target = Path(path)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    if target.is_dir():
        raise output_error(target, IsADirectoryError(errno.EISDIR, "is a folder"))
    temporary: str | None = None
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        descriptor, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.")
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)  # mkstemp makes 0600; the file follows the umask
        with os.fdopen(descriptor, "wb") as handle:
            handle.write(payload)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temporary, target)
    except OSError as problem:
        if temporary is not None:
            Path(temporary).unlink(missing_ok=True)
        raise output_error(target, problem) from None
    except BaseException:
        if temporary is not None:
            Path(temporary).unlink(missing_ok=True)
        raise
    return target


def output_error(target: Path, problem: OSError) -> Exception:
    """The :class:`~hds.errors.OutputError` for an output ``target`` that ``problem`` stopped."""
    from hds.errors import OutputError

    return OutputError(f"{target}: cannot write the output: {_reason(problem)}")


def _reason(problem: OSError) -> str:
    """What an operating-system error means for an output path, in words."""
    reasons = {
        errno.ENAMETOOLONG: "the file name is too long",
        errno.ENOTDIR: "a part of the path is a regular file, not a folder",
        errno.EEXIST: "a part of the path is a regular file, not a folder",
        errno.EACCES: "no permission to write in that folder",
        errno.EPERM: "no permission to write in that folder",
        errno.EROFS: "the file system is read-only",
        errno.ENOSPC: "no space left on the device",
        errno.EISDIR: "it is a folder; give a file name",
    }
    return reasons.get(problem.errno or 0, problem.strerror or str(problem))


def write_log(
    base: str | os.PathLike[str], arrays: Mapping[str, ArrayLike], metadata: Mapping[str, object]
) -> Path:
    """A recorded log as ``BASE.npz`` (compressed arrays) and ``BASE.json`` (metadata), each
    written atomically; returns the ``.npz`` path."""
    import io
    import json

    import numpy as np

    path = Path(base)
    buffer = io.BytesIO()
    np.savez_compressed(buffer, allow_pickle=False, **arrays)
    npz = write_atomic(path.with_suffix(".npz"), buffer.getvalue())
    write_atomic(path.with_suffix(".json"), json.dumps(dict(metadata), indent=2) + "\n")
    return npz


def read_log(
    path: str | os.PathLike[str],
    required: Collection[str],
    error: Callable[[str], Exception],
    *,
    text: Collection[str] = (),
) -> tuple[dict[str, Any], dict[str, Any]]:
    """The arrays of a ``.npz`` log and the metadata of the ``.json`` beside it (``source``
    added); every problem is raised as ``error(message)`` naming the file: an unreadable or
    truncated archive, a missing array, a required array (other than those named in ``text``)
    that does not hold numbers, a complex or non-finite number (a NaN would silently change
    what the log says), metadata that is not a JSON object in UTF-8."""
    import json

    import numpy as np

    npz = Path(path)
    if npz.exists() and not npz.is_file():
        raise error(f"{npz}: not a regular file (a log is a .npz file)")
    try:
        with np.load(npz, allow_pickle=False) as data:
            missing = set(required) - set(data.files)
            arrays = {key: np.asarray(data[key]) for key in data.files}
    except FileNotFoundError:
        raise error(f"{npz}: no such file") from None
    except Exception as problem:
        # whatever a damaged archive makes zipfile, zlib or numpy's header parser raise
        # (BadZipFile, zlib.error, EOFError, TokenError, SyntaxError, ValueError, …): the file
        # is not a readable log
        reason = str(problem) or type(problem).__name__
        raise error(f"{npz}: not a readable .npz log ({reason})") from None
    if missing:
        raise error(
            f"{npz}: missing arrays {sorted(missing)}; this log holds {', '.join(sorted(required))}"
        )
    for key in sorted(set(required) - set(text)):
        if arrays[key].dtype.kind not in "biufc":  # complex: said just below
            raise error(
                f"{npz}: array {key!r} holds {arrays[key].dtype} values; a log's {key!r} holds "
                "numbers"
            )
    for key, values in arrays.items():
        if values.dtype.kind == "c":
            raise error(f"{npz}: array {key!r} holds complex numbers; a log holds real ones")
        if values.dtype.kind == "f" and not np.all(np.isfinite(values)):
            bad = int(np.argwhere(~np.isfinite(values))[0][0]) if values.ndim else 0
            raise error(
                f"{npz}: array {key!r} holds NaN or infinite values (first at sample {bad}); "
                "record the log again"
            )
    metadata: dict[str, Any] = {}
    meta_path = npz.with_suffix(".json")
    if meta_path.exists():
        try:
            loaded = json.loads(meta_path.read_text(encoding="utf-8"))
        except json.JSONDecodeError as problem:
            raise error(
                f"{meta_path}:{problem.lineno}:{problem.colno}: invalid JSON: {problem.msg}"
            ) from None
        except UnicodeDecodeError:
            raise error(f"{meta_path}: not UTF-8 text") from None
        except RecursionError:
            raise error(f"{meta_path}: nested too deeply to be a log's metadata") from None
        if not isinstance(loaded, dict):
            raise error(
                f"{meta_path}: the metadata is a JSON {type(loaded).__name__}, not an object "
                "of named fields"
            )
        metadata = loaded
    metadata["source"] = str(npz)
    return arrays, metadata
