"""The generated planar task families of ``benchmarks/planar_families.py``: every family writes
valid task files of the declared count, deterministically per seed; one generated task goes
through discover → demonstrate → run with the default DEC in the fast suite, and one task of
every family on a seed no change was tuned on in the slow one
(``python -m pytest -m slow tests/tasks/test_planar_families.py``)."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

from hds.spec import parse_task

BENCHMARK = Path(__file__).resolve().parents[2] / "benchmarks" / "planar_families.py"
USER_DECS = Path(__file__).resolve().parents[1] / "data" / "user_decs" / "planar_decs.py"


def _families() -> ModuleType:
    """The benchmark script as a module (it imports its folder's ``bench_header``)."""
    if str(BENCHMARK.parent) not in sys.path:
        sys.path.insert(0, str(BENCHMARK.parent))
    spec = importlib.util.spec_from_file_location("planar_families", BENCHMARK)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclasses resolve their module
    spec.loader.exec_module(module)
    return module


families = _families()


def test_every_family_writes_valid_task_files_the_same_for_a_seed() -> None:
    tasks = families.generate(0)
    assert len(families.FAMILIES) >= 8 and len(tasks) == 5 * len(families.FAMILIES) >= 60
    for task in tasks:
        spec = parse_task(task.text(), f"{task.name}.yaml").spec
        assert spec.scene is not None and 2 <= len(spec.demonstrations) <= 3, task.name
        assert all(demo.waypoints for demo in spec.demonstrations)
    again = families.generate(0)
    assert [task.text() for task in again] == [task.text() for task in tasks]
    assert [task.text() for task in families.generate(1)] != [task.text() for task in tasks]


def test_task_files_people_wrote_are_taken_as_they_are_by_folder() -> None:
    folder = BENCHMARK.parent / "data" / "newcomer_files"
    paths = sorted(folder.glob("*/*.yaml"))
    tasks = families.written(paths)
    folders = {"developed-on", "held-out", "held-out-2", "held-out-3"}
    assert {task.family for task in tasks} == folders
    assert len(tasks) == len(paths) >= 38
    for task, path in zip(tasks, paths, strict=True):
        spec = parse_task(task.text(), path.name).spec
        assert task.name == path.stem and spec.scene is not None and spec.demonstrations
        assert not spec.states  # as written: discover fills in the automaton


def test_the_benchmark_takes_the_files_given_on_its_command_line(tmp_path: Path) -> None:
    folder = BENCHMARK.parent / "data" / "newcomer_files" / "held-out"
    files = sorted(folder.glob("*.yaml"))[:2]
    words = [sys.executable, str(BENCHMARK), "--files", *map(str, files), "--write", str(tmp_path)]
    ran = subprocess.run(words, capture_output=True, text=True, check=False)
    assert ran.returncode == 0, ran.stderr
    assert f"wrote 2 tasks to {tmp_path}" in ran.stdout
    written = sorted(tmp_path.glob("held-out/*.yaml"))
    assert [path.name for path in written] == [path.name for path in files]
    assert (
        parse_task(written[0].read_text()).spec.name == parse_task(files[0].read_text()).spec.name
    )


def test_the_tutorials_generated_task_is_the_generators() -> None:
    """The page on one's own DEC shows the first corner task of seed 1 as generated."""
    page = (BENCHMARK.parents[1] / "docs/pages/tutorials/your-own-dec.md").read_text()
    shown = page.split("<!-- file: corner-1-0.yaml -->\n```yaml\n")[1].split("```")[0]
    task = next(task for task in families.generate(1, 1) if task.family == "corner")
    assert task.name == "corner-1-0" and shown == task.text()


def test_a_generated_task_works_the_first_time_with_the_default_dec() -> None:
    """A block slid along a floor into a corner (seed 1, not developed on); a user's DEC (the
    replay, its commands typed) runs beside it and gives the shipped replay's trials."""
    task = next(task for task in families.generate(1, 1) if task.family == "corner")
    mine = f"{USER_DECS}:TypedReplay"
    result = families.execute(task, 1, ("contact", "replay", mine), 6, 120.0)
    assert "error" not in result, result
    assert families.succeeded(result["runs"]["contact"]), result["runs"]["contact"]
    for key in ("successes", "failures", "failed_trials"):
        assert result["runs"][mine][key] == result["runs"]["replay"][key], key
    assert "planar_decs.py:TypedReplay " in families.task_lines(result, ("replay", mine))[0]


def test_the_benchmark_names_a_dec_reference_it_cannot_load(tmp_path: Path) -> None:
    words = [sys.executable, str(BENCHMARK), "--decs", "contact,absent.py:Mine"]
    done = subprocess.run([*words, "--write", str(tmp_path)], capture_output=True, text=True)
    assert done.returncode == 2 and "--dec 'absent.py:Mine': absent.py: no such file" in (
        done.stderr
    )


@pytest.mark.slow
@pytest.mark.parametrize("family", sorted(families.FAMILIES))
def test_a_task_of_every_family_works_the_first_time(family: str) -> None:
    """The first task of each family on generator seed 2, with the default DEC (the
    benchmark's figures, 65 tasks a seed, are on the performance page)."""
    task = next(task for task in families.generate(2, 1) if task.family == family)
    result = families.execute(task, 2, ("contact",), 6, 120.0)
    assert "error" not in result, result
    assert families.succeeded(result["runs"]["contact"]), result["runs"]["contact"]
