"""The segmentation of demonstration logs is cached on disk by content: a second command on the
same files reads it back, a changed log, task file or torn entry computes it again, and the
cache never changes a result."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import numpy as np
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


def test_prepared_skills_are_computed_once_and_again_for_changed_content(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from hds import segment_cache

    monkeypatch.setenv("HDS_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(segment_cache, "_in_process", {})
    calls: list[str] = []

    def compute(value: str) -> dict[str, object]:
        calls.append(value)
        return {"skills": value, "array": [1.5, 2.5]}

    first = segment_cache.prepared(["task", b"log"], "hds", lambda: compute("a"))
    again = segment_cache.prepared(["task", b"log"], "hds", lambda: compute("b"))
    assert first == again == {"skills": "a", "array": [1.5, 2.5]} and calls == ["a"]
    segment_cache._in_process.clear()  # another process: read back from the disk
    assert segment_cache.prepared(["task", b"log"], "hds", lambda: compute("c")) == first
    assert calls == ["a"]
    changed = segment_cache.prepared(["task", b"log2"], "hds", lambda: compute("d"))
    assert changed["skills"] == "d" and calls == ["a", "d"]
    [entry, _] = sorted(
        (tmp_path / "cache" / "prepared").iterdir(), key=lambda p: p.stat().st_mtime
    )
    entry.write_bytes(entry.read_bytes()[:10])  # torn: computed again
    segment_cache._in_process.clear()
    assert segment_cache.prepared(["task", b"log"], "hds", lambda: compute("e"))["skills"] == "e"
    monkeypatch.setenv("HDS_CACHE_DIR", "off")
    segment_cache._in_process.clear()
    assert segment_cache.prepared(["x"], "hds", lambda: compute("f"))["skills"] == "f"
    assert len(list((tmp_path / "cache" / "prepared").iterdir())) == 2


def test_a_second_preparation_of_the_spindle_reads_its_skills_back(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from hds_tasks.planar import execution
    from hds_tasks.spindle.experiment import load

    from hds import segment_cache
    from hds.automaton import Automaton

    monkeypatch.setenv("HDS_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(segment_cache, "_in_process", {})
    spec, logs = load(SPINDLE / "spindle.yaml")
    automaton = Automaton.from_spec(spec)
    computed = execution.Skills.of(spec, logs, automaton)
    segment_cache._in_process.clear()
    monkeypatch.setattr(execution.Skills, "_segmented", None)  # computing again would fail
    read = execution.Skills.of(spec, logs, automaton)
    assert read is not computed
    np.testing.assert_equal(dataclasses.asdict(read), dataclasses.asdict(computed))
