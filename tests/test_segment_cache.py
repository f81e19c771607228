"""The segmentation of demonstration logs is cached on disk by content: a second command on the
same files reads it back, a changed log, task file or torn entry computes it again, and the
cache never changes a result."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import pytest

from hds.plugins import load_task, resolve_logs
from hds.spec import read_task

SPINDLE = Path(__file__).resolve().parents[1] / "tasks" / "hds_tasks" / "spindle"


@pytest.fixture
def spindle(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> tuple[Path, list[Path]]:
    """A copy of the spindle's task file and logs, an empty cache, and a log of every call to
    the plugin's segmentation."""
    folder = tmp_path / "spindle"
    folder.mkdir()
    shutil.copy(SPINDLE / "spindle.yaml", folder)
    shutil.copytree(SPINDLE / "demos", folder / "demos")
    monkeypatch.setenv("HDS_CACHE_DIR", str(tmp_path / "cache"))
    plugin = load_task("spindle")
    calls: list[Path] = []
    segment = plugin.segment
    assert segment is not None

    def counted(log: Path, spec: object) -> object:
        calls.append(log)
        return segment(log, spec)

    counted.__module__ = segment.__module__  # the plugin's code, as the cache keys it
    counting = dataclasses.replace(plugin, segment=counted)
    monkeypatch.setattr("hds.plugins.load_task", lambda name: counting)
    return folder / "spindle.yaml", calls


def _resolved(task: Path) -> object:
    return resolve_logs(read_task(task), task.parent)


def test_a_second_read_segments_nothing_and_gives_the_same_task(spindle) -> None:
    task, calls = spindle
    first = _resolved(task)
    computed = len(calls)
    assert computed == 5
    assert _resolved(task) == first and len(calls) == computed  # all five read back


def test_a_changed_log_or_task_is_segmented_again(spindle) -> None:
    task, calls = spindle
    first = _resolved(task)
    log = task.parent / "demos" / "tilt-in-seed0.npz"
    sidecar = log.with_suffix(".json")
    sidecar.write_text(sidecar.read_text() + "\n")  # the log's metadata file changed
    assert _resolved(task) == first
    assert calls[5:] == [log]
    text = task.read_text()
    task.write_text(text.replace("Spindle insertion (paper 1)", "Spindle insertion", 1))
    _resolved(task)
    assert len(calls) == 5 + 1 + 5  # the task changed: every log again


def test_a_torn_entry_is_computed_again_and_off_writes_nothing(
    spindle, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    task, calls = spindle
    first = _resolved(task)
    entries = sorted((tmp_path / "cache" / "segments").glob("*.json"))
    assert len(entries) == 5
    entries[0].write_text('{"path": [1, 2')  # torn by a crash
    assert _resolved(task) == first and len(calls) == 6
    monkeypatch.setenv("HDS_CACHE_DIR", "off")
    shutil.rmtree(tmp_path / "cache")
    assert _resolved(task) == first and len(calls) == 11
    assert not (tmp_path / "cache").exists()


def test_an_unwritable_cache_still_gives_the_result(
    spindle, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    task, calls = spindle
    blocked = tmp_path / "blocked"
    blocked.write_text("a file where the cache folder would be")
    monkeypatch.setenv("HDS_CACHE_DIR", str(blocked))
    assert _resolved(task) == _resolved(task) and len(calls) == 10
