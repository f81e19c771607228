"""A broken demonstration log is a located input error (exit 2), never a traceback: the message
names the task file's line of the demonstration that reads the log, the log and what is wrong."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from hds_tasks.spindle.cell import TASK_FILE

LOG = "tilt-in-seed0"
"""The first demonstration of the shipped task file (so a broken one fails before the rest is
segmented)."""


def _task_copy(folder: Path) -> Path:
    task = folder / "spindle.yaml"
    shutil.copy(TASK_FILE, task)
    shutil.copytree(TASK_FILE.parent / "demos", folder / "demos")
    return task


def _rewrite(folder: Path, change: Callable[[dict[str, np.ndarray]], None]) -> None:
    npz = folder / "demos" / f"{LOG}.npz"
    with np.load(npz) as data:
        arrays = {key: data[key] for key in data.files}
    change(arrays)
    np.savez_compressed(npz, **arrays)


def _truncated(folder: Path) -> None:
    npz = folder / "demos" / f"{LOG}.npz"
    npz.write_bytes(npz.read_bytes()[:200])


def _empty(folder: Path) -> None:
    (folder / "demos" / f"{LOG}.npz").write_bytes(b"")


def _nan_pose(folder: Path) -> None:
    _rewrite(folder, lambda a: a["pose"].__setitem__((5, 0), np.nan))


def _complex_time(folder: Path) -> None:
    _rewrite(folder, lambda a: a.__setitem__("time_s", a["time_s"].astype(complex)))


def _two_dimensional_time(folder: Path) -> None:
    _rewrite(folder, lambda a: a.__setitem__("time_s", a["time_s"][:, None]))


def _scalar_time(folder: Path) -> None:
    _rewrite(folder, lambda a: a.__setitem__("time_s", np.array(1.0)))


def _metadata(text: str | bytes) -> Callable[[Path], None]:
    def change(folder: Path) -> None:
        meta = folder / "demos" / f"{LOG}.json"
        if isinstance(text, bytes):
            meta.write_bytes(text)
        else:
            meta.write_text(text)

    return change


def _fifo(folder: Path) -> None:
    import os

    npz = folder / "demos" / f"{LOG}.npz"
    npz.unlink()
    os.mkfifo(npz)  # reading it would wait for a writer forever


def _placement(folder: Path) -> None:
    meta = folder / "demos" / f"{LOG}.json"
    data = json.loads(meta.read_text())
    data["placement_m"] = "abc"
    meta.write_text(json.dumps(data))


def _damaged_member(folder: Path) -> None:
    """A byte flipped inside a compressed array: the archive opens, the member does not."""
    npz = folder / "demos" / f"{LOG}.npz"
    raw = bytearray(npz.read_bytes())
    raw[1022] ^= 0xFF
    npz.write_bytes(bytes(raw))


def _text_numbers(folder: Path) -> None:
    _rewrite(folder, lambda a: a.__setitem__("compression_m", np.array(["x"] * 364)))


def _short_truth(folder: Path) -> None:
    _rewrite(folder, lambda a: a.__setitem__("truth", a["truth"][:10]))


CASES = {
    "truncated npz": (_truncated, "not a readable .npz log"),
    "empty npz": (_empty, "not a readable .npz log"),
    "NaN sample": (_nan_pose, "NaN or infinite values (first at sample 5)"),
    "complex times": (_complex_time, "complex numbers"),
    "2-D times": (_two_dimensional_time, "expected one time per sample"),
    "scalar time": (_scalar_time, "expected one time per sample"),
    "metadata a list": (_metadata("[1, 2]"), "a JSON list, not an object"),
    "metadata not UTF-8": (_metadata(b'{"parts": "\xff\xfe"}'), "not UTF-8 text"),
    "metadata nested deeply": (_metadata("[" * 100_000 + "]" * 100_000), "nested too deeply"),
    "placement not a mapping": (_placement, "placement_m must map each fixed part"),
    "a pipe, not a file": (_fifo, "not a regular file"),
    "damaged compressed array": (_damaged_member, "not a readable .npz log"),
    "numbers written as text": (_text_numbers, "array 'compression_m' holds <U1 values"),
    "truth of the wrong length": (_short_truth, "truth is (10,), expected (364,)"),
}


@pytest.mark.parametrize("case", CASES)
def test_a_broken_log_is_a_located_input_error(tmp_path: Path, case: str) -> None:
    task = _task_copy(tmp_path)
    breaks, what = CASES[case]
    breaks(tmp_path)
    result = subprocess.run(
        [sys.executable, "-m", "hds", "db", str(task)],
        capture_output=True,
        text=True,
        check=False,
        timeout=120,
    )
    line = next(
        n for n, text in enumerate(task.read_text().splitlines(), 1) if f"log: demos/{LOG}" in text
    )
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr and result.stdout == ""
    assert f"{task}:{line}:" in result.stderr
    assert "demonstrations[0].log" in result.stderr and f"{LOG}." in result.stderr
    assert what in result.stderr
