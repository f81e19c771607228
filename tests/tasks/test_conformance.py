"""hds.testing.check_task on the shipped plugins, and on a broken one."""

from __future__ import annotations

from pathlib import Path

import pytest
from pydantic import BaseModel

from hds.plugins import Experiment, TaskPlugin
from hds.testing import ConformanceError, check_task


@pytest.mark.parametrize("task", ["spindle", "peg_in_hole"])
def test_the_shipped_plugins_conform(task: str) -> None:
    report = check_task(task)
    report.raise_for_failures()
    names = [check.name for check in report.checks]
    assert "renders the scene" in names and any(n.startswith("demonstrates") for n in names)
    if task == "spindle":
        assert "task file validates" in names


class _NeedsAValue(BaseModel):
    value: int


def test_a_broken_plugin_gets_every_problem_listed(monkeypatch, tmp_path: Path) -> None:
    def render(path: Path) -> Path:
        path.write_text("not an image")
        return path

    broken = TaskPlugin(
        name="broken",
        summary=" ",
        experiments=(Experiment("x", "x", _NeedsAValue, lambda s: {}),),
        strategies=("only",),
        demonstrate=lambda strategy, folder, seed: folder / "missing.npz",
        render=render,
    )
    monkeypatch.setattr("hds.testing.conformance.load_task", lambda name: broken)
    report = check_task("broken")
    assert not report.ok
    failed = {check.name: check.message for check in report.failures}
    assert failed["describes itself"] == "empty summary"
    assert "which is not a file" in failed["demonstrates 'only'"]
    assert "which is not a PNG" in failed["renders the scene"]
    assert "ValidationError" in failed["experiment 'x' has default settings"]
    with pytest.raises(ConformanceError, match="failed 4 check"):
        report.raise_for_failures()
    monkeypatch.setattr(
        "hds.testing.conformance.load_task",
        lambda name: TaskPlugin(name="other", summary="s"),
    )
    assert "its entry point 'broken'" in check_task("broken").failures[0].message
