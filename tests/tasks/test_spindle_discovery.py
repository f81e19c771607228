"""Automaton discovery on the spindle cell, and the shipped discovered task file."""

from __future__ import annotations

from pathlib import Path

import hds_tasks.spindle as spindle_package
from hds_tasks.planar.discovery import explore
from hds_tasks.spindle.cell import seated
from hds_tasks.spindle.discovery import _sweep, discover, task_without_automaton
from typer.testing import CliRunner

from hds.cli import app
from hds.spec import read_task_document

SHIPPED = Path(spindle_package.__file__).with_name("spindle.yaml")
SEATED = seated()


def test_a_short_exploration_finds_the_insertion_and_is_deterministic() -> None:
    spec, found = discover(budget_s=25.0, seed=0)
    assert SEATED in found.dof and found.formations[0].is_free
    assert len(found.formations) >= 10
    assert found.dof[found.formations[0]] == 3
    assert found.dof[SEATED] == 1  # both end faces flush on the recess bottoms: slides in y
    for source, target in found.transitions:
        assert source in found.dof and target in found.dof and source != target
    counts = [n for _, n in found.coverage_table()]
    assert counts == sorted(counts) and counts[-1] == len(found.formations)
    again = explore(task_without_automaton(), 25.0, 0, sweep=_sweep)
    assert again.formations == found.formations and again.transitions == found.transitions
    assert spec.state(spec.goal).label == "goal" and spec.state(spec.goal).formation == SEATED
    assert spec.scene is not None and spec.task == "spindle"


def test_the_shipped_automaton_was_discovered_and_has_40_formations() -> None:
    document = read_task_document(SHIPPED)
    assert len(document.spec.states) >= 40
    assert document.spec.state(document.spec.goal).formation == SEATED
    assert SHIPPED.read_text().startswith("# Written by: hds discover spindle")


def test_cli_discover_writes_a_valid_task_file(tmp_path: Path) -> None:
    result = CliRunner().invoke(
        app, ["discover", "spindle", "-o", str(tmp_path / "s.yaml"), "--budget-s", "15"]
    )
    assert result.exit_code == 0, result.output
    assert "formations" in result.output and "coverage" in result.output
    assert read_task_document(tmp_path / "s.yaml").spec.name == "spindle"
    bad = CliRunner().invoke(app, ["discover", "spindle", "-o", "x.yaml", "--budget-s", "0"])
    assert bad.exit_code == 2 and "--budget-s must be positive" in bad.output


def test_an_exploration_that_misses_the_goal_exits_1(tmp_path: Path) -> None:
    result = CliRunner().invoke(
        app,
        ["discover", "spindle", "-o", str(tmp_path / "s.yaml"), "--budget-s", "5", "--seed", "3"],
    )
    assert result.exit_code == 1
    assert "did not reach the goal formation" in result.output
    assert not (tmp_path / "s.yaml").exists()


def test_discover_can_include_demonstration_logs(tmp_path: Path) -> None:
    import shutil

    shutil.copytree(SHIPPED.parent / "demos", tmp_path / "demos")
    result = CliRunner().invoke(
        app,
        [
            "discover",
            "spindle",
            "-o",
            str(tmp_path / "s.yaml"),
            "--budget-s",
            "5",
            "--include",
            str(tmp_path / "demos" / "tilt-in-seed0.npz"),
        ],
    )
    assert result.exit_code == 0, result.output
    spec = read_task_document(tmp_path / "s.yaml").spec
    assert spec.task == "spindle" and spec.demonstrations[0].log == "demos/tilt-in-seed0.npz"
    assert set(spec.dispositions) == {"balanced", "fast", "reliable", "short", "familiar"}
    plan = CliRunner().invoke(app, ["plan", str(tmp_path / "s.yaml"), "--json"])
    assert plan.exit_code == 0, plan.output


def test_render_draws_the_cells(tmp_path: Path) -> None:
    for task in ("spindle", "peg_in_hole"):
        result = CliRunner().invoke(app, ["render", task, "-o", str(tmp_path / f"{task}.png")])
        assert result.exit_code == 0, result.output
        assert (tmp_path / f"{task}.png").read_bytes()[:4] == b"\x89PNG"
