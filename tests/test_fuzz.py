"""Property-based fuzzing of the exit-code contract (issue 14): mutated shipped task files and
demonstration logs make hds exit 0, 1 or 2, with a located message for 2, never a traceback or
a library's warning, never a flood of output, never a file outside the temporary folder.

The default suite runs a small, derandomised budget; ``-m slow`` runs a large random one (the
figures are in docs/pages/performance.md).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import zipfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner, Result

from hds.cli import app

ROOT = Path(__file__).resolve().parent.parent
TASK_FILES = [
    ROOT / "examples" / "spindle_like.yaml",
    ROOT / "examples" / "block_in_corner.yaml",
    ROOT / "examples" / "point_in_corner.yaml",
    ROOT / "examples" / "peg_in_slot.yaml",
    ROOT / "tasks" / "hds_tasks" / "peg_in_hole" / "peg.yaml",
    ROOT / "tests" / "data" / "valid" / "toy.yaml",
]
SPINDLE = ROOT / "tasks" / "hds_tasks" / "spindle"
LOGGED_DEMONSTRATION = "tilt-in-seed0"

EDGE_VALUES = [
    "",
    "-1",
    "0",
    "-0",
    "1e308",
    "-1.0e+308",
    "1.0e+30",
    "9223372036854775808",
    "9223372036854775807",
    ".nan",
    ".inf",
    "-.inf",
    "null",
    "~",
    "true",
    "no",
    "[]",
    "{}",
    "[1, [2, [3]]]",
    "'x'",
    '"\\u0000"',
    "&a 1",
    "*a",
    "*undefined",
    "!!python/object:os.system",
    "!custom 1",
    "0x1F",
    "0o17",
    "1_000",
    "2026-12-16",
    "abc",
    "../../../escape",
    "/tmp/absolute",
    "<<",
    "'" + "w" * 300 + "'",
]
INSERTED = list("\t\x00\x07\x1b:-[]{}'\"#&*!|>%@` \n\u00e9\ufeff\u2028")
_TOKEN = re.compile(r"[A-Za-z0-9_.+\-]+")
_LOCATED = re.compile(r"^(?P<file>[^\n:]+)(:\d+(:\d+)?)?: ", re.MULTILINE)
MAX_OUTPUT = 64_000


def _mutations() -> st.SearchStrategy[Callable[[str, st.DataObject], str]]:
    def replace_token(text: str, data: st.DataObject) -> str:
        tokens = list(_TOKEN.finditer(text))
        if not tokens:
            return text
        token = data.draw(st.sampled_from(tokens))
        value = data.draw(st.sampled_from(EDGE_VALUES))
        return text[: token.start()] + value + text[token.end() :]

    def line_edit(text: str, data: st.DataObject) -> str:
        lines = text.split("\n")
        i = data.draw(st.integers(0, len(lines) - 1))
        j = data.draw(st.integers(0, len(lines) - 1))
        kind = data.draw(st.sampled_from(["delete", "duplicate", "swap", "indent", "dedent"]))
        if kind == "delete":
            del lines[i]
        elif kind == "duplicate":
            lines.insert(j, lines[i])
        elif kind == "swap":
            lines[i], lines[j] = lines[j], lines[i]
        elif kind == "indent":
            lines[i] = "  " + lines[i]
        else:
            lines[i] = lines[i].lstrip()
        return "\n".join(lines)

    def insert_character(text: str, data: st.DataObject) -> str:
        at = data.draw(st.integers(0, len(text)))
        return text[:at] + data.draw(st.sampled_from(INSERTED)) + text[at:]

    def truncate(text: str, data: st.DataObject) -> str:
        return text[: data.draw(st.integers(0, len(text)))]

    return st.sampled_from([replace_token, line_edit, insert_character, truncate])


def _mutated(text: str, data: st.DataObject) -> str:
    for mutation in data.draw(st.lists(_mutations(), min_size=1, max_size=3)):
        text = mutation(text, data)
    return text


def _snapshot(folder: Path) -> dict[str, int]:
    return {str(p): p.stat().st_mtime_ns for p in folder.rglob("*") if p.is_file()}


def _check(result: Result, files: list[Path]) -> None:
    """The exit-code contract for one command's result."""
    output = result.output
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"uncaught {result.exception!r}:\n{output}") from result.exception
    assert result.exit_code in (0, 1, 2), f"exit {result.exit_code}:\n{output}"
    assert "Traceback" not in output, output
    assert "Warning:" not in output, f"a library warning leaked:\n{output}"  # shapely's, say
    assert len(output) < MAX_OUTPUT, f"{len(output)} characters of output"
    if result.exit_code == 2:
        named = {m.group("file") for m in _LOCATED.finditer(output)}
        known = {str(f) for f in files} | {f.name for f in files}
        assert named & known or any(str(f) in output for f in files), (
            f"exit 2 without a message naming {sorted(known)}:\n{output}"
        )


def _run_task_case(text: str, folder: Path) -> None:
    task = folder / "task.yaml"
    task.write_text(text, encoding="utf-8", errors="surrogatepass")
    before = _snapshot(ROOT / "examples")
    around = set(os.listdir(folder.parent))
    runner = CliRunner()
    for command in (
        ["validate", str(task)],
        ["plan", str(task)],
        ["db", str(task)],
        ["draw", str(task), "-o", str(folder / "out.dot")],
    ):
        _check(runner.invoke(app, command), [task])
    assert _snapshot(ROOT / "examples") == before, "a shipped file was changed"
    assert set(os.listdir(folder.parent)) == around, "a file was written beside the folder"


def _fuzz_task_files(data: st.DataObject, tmp_path_factory: pytest.TempPathFactory) -> None:
    source = data.draw(st.sampled_from(TASK_FILES), label="task file")
    text = _mutated(source.read_text(encoding="utf-8"), data)
    folder = tmp_path_factory.mktemp("fuzz")
    _run_task_case(text, folder)
    shutil.rmtree(folder)


def _mutate_log(log: Path, data: st.DataObject) -> None:
    kind = data.draw(st.sampled_from(["bytes", "truncate", "array", "metadata"]))
    metadata = log.with_suffix(".json")
    if kind == "metadata":
        metadata.write_text(_mutated(metadata.read_text(), data))
        return
    raw = bytearray(log.read_bytes())
    if kind == "truncate":
        log.write_bytes(bytes(raw[: data.draw(st.integers(0, len(raw)))]))
        return
    if kind == "bytes":
        for _ in range(data.draw(st.integers(1, 8))):
            raw[data.draw(st.integers(0, len(raw) - 1))] = data.draw(st.integers(0, 255))
        log.write_bytes(bytes(raw))
        return
    with np.load(log, allow_pickle=False) as archive:
        arrays = {name: archive[name] for name in archive.files}
    name = data.draw(st.sampled_from(sorted(arrays)))
    change = data.draw(st.sampled_from(["nan", "inf", "reshape", "empty", "complex", "text"]))
    values = arrays[name]
    if change in ("nan", "inf") and values.dtype.kind == "f" and values.size:
        values = values.copy()
        values.flat[data.draw(st.integers(0, values.size - 1))] = (
            np.nan if change == "nan" else np.inf
        )
    elif change == "reshape":
        values = values.reshape(-1)
    elif change == "empty":
        values = values[:0]
    elif change == "complex" and values.dtype.kind in "biuf":
        values = values.astype(np.complex128)
    elif change == "text":
        values = np.array(["x"] * max(1, values.size))
    arrays[name] = values
    with zipfile.ZipFile(log, "w") as archive:
        for key, array in arrays.items():
            with archive.open(f"{key}.npy", "w") as member:
                np.lib.format.write_array(member, np.asanyarray(array), allow_pickle=False)


def _fuzz_logs(data: st.DataObject, tmp_path_factory: pytest.TempPathFactory) -> None:
    folder = tmp_path_factory.mktemp("fuzzlog")
    (folder / "demos").mkdir()
    for suffix in (".npz", ".json"):
        shutil.copy(SPINDLE / "demos" / f"{LOGGED_DEMONSTRATION}{suffix}", folder / "demos")
    spec = (SPINDLE / "spindle.yaml").read_text()
    head, _, _ = spec.partition("\ndemonstrations:\n")
    task = folder / "spindle.yaml"
    task.write_text(
        head + "\ndemonstrations:\n"
        f"  - {{name: {LOGGED_DEMONSTRATION}, log: demos/{LOGGED_DEMONSTRATION}.npz}}\n"
    )
    log = folder / "demos" / f"{LOGGED_DEMONSTRATION}.npz"
    _mutate_log(log, data)
    around = set(os.listdir(folder.parent))
    result = CliRunner().invoke(app, ["validate", str(task)])
    _check(result, [task, log, log.with_suffix(".json"), Path("demos") / log.name])
    assert set(os.listdir(folder.parent)) == around, "a file was written beside the folder"
    shutil.rmtree(folder)


_QUICK = settings(
    max_examples=40,
    derandomize=True,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
_LONG = settings(
    max_examples=2000,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)


@_QUICK
@given(data=st.data())
def test_mutated_task_files_keep_the_exit_code_contract(
    data: st.DataObject, tmp_path_factory: pytest.TempPathFactory
) -> None:
    _fuzz_task_files(data, tmp_path_factory)


@settings(_QUICK, max_examples=6)
@given(data=st.data())
def test_mutated_logs_keep_the_exit_code_contract(
    data: st.DataObject, tmp_path_factory: pytest.TempPathFactory
) -> None:
    _fuzz_logs(data, tmp_path_factory)


@pytest.mark.slow
@_LONG
@given(data=st.data())
def test_many_mutated_task_files(
    data: st.DataObject, tmp_path_factory: pytest.TempPathFactory
) -> None:
    _fuzz_task_files(data, tmp_path_factory)


@pytest.mark.slow
@settings(_LONG, max_examples=300)
@given(data=st.data())
def test_many_mutated_logs(data: st.DataObject, tmp_path_factory: pytest.TempPathFactory) -> None:
    _fuzz_logs(data, tmp_path_factory)


def test_the_shipped_files_pass_unmutated(tmp_path: Path) -> None:
    for source in TASK_FILES:
        _run_task_case(source.read_text(encoding="utf-8"), tmp_path)
    assert json.loads((SPINDLE / "demos" / f"{LOGGED_DEMONSTRATION}.json").read_text())
