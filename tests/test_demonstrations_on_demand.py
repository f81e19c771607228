"""Demonstrations on demand: a plugin's demonstrator records exactly the transitions a
refinement round asks for, keeps the logs that make them, and the next round learns them."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

import hds
from hds.cli import app
from hds.demonstrations_on_demand import PluginDemonstrator

TASK = Path(__file__).resolve().parent.parent / "examples" / "point_in_corner.yaml"
POOR_CORNER = Path(__file__).resolve().parent / "data" / "refine" / "poor_corner.yaml"
POCKET = POOR_CORNER.with_name("wall_then_pocket.yaml")
ROUTES = {"along-left": ["free", "left", "corner"], "along-bottom": ["free", "bottom", "corner"]}


def _fake_hooks(tmp_path: Path) -> tuple[list[str], object, object]:
    recorded: list[str] = []

    def demonstrate(strategy: str, out_dir: Path | None, seed: int) -> Path:
        assert out_dir is not None and out_dir.is_relative_to(tmp_path)
        out_dir.mkdir(parents=True)
        log = out_dir / f"{strategy}.npz"
        log.write_bytes(b"log")
        log.with_suffix(".json").write_text("{}")
        recorded.append(strategy)
        return log

    def segment(log: Path, spec: object) -> tuple[list[str], list[float], dict[str, object]]:
        # "wander" makes free → top, then top → corner, which the automaton does not declare
        route = ROUTES.get(log.stem, ["free", "top", "corner"])
        return route, [1.0] * (len(route) - 1), {}

    return recorded, demonstrate, segment


def test_the_demonstrator_keeps_the_logs_that_make_the_transition_asked(tmp_path: Path) -> None:
    spec = hds.read_task(TASK)
    automaton = hds.Automaton.from_spec(spec)
    recorded, demonstrate, segment = _fake_hooks(tmp_path)
    demonstrator = PluginDemonstrator(
        demonstrate,  # type: ignore[arg-type]
        segment,  # type: ignore[arg-type]
        ("wander", "along-left", "along-bottom"),
        spec,
        automaton,
        tmp_path / "corner.demonstrations",
    )
    [added] = demonstrator([("bottom", "corner")], 0)
    assert added.strategy == "along-bottom" and added.path == ("free", "bottom", "corner")
    assert added.log.exists() and added.log.is_relative_to(tmp_path / "corner.demonstrations")
    # the file's own demonstration of bottom → corner is tried first: nothing else recorded
    assert recorded == ["along-bottom"]
    assert demonstrator([("free", "top")], 1) == []  # no log makes only declared ones
    assert not list((tmp_path / "corner.demonstrations" / "round-1").rglob("*.npz"))


def test_hds_refine_demonstrate_auto_records_and_learns_the_asked_transition(
    tmp_path: Path,
) -> None:
    task = tmp_path / "wall_then_pocket.yaml"
    shutil.copy(POCKET, task)
    assert CliRunner().invoke(app, ["demonstrate", str(task), "--all"]).exit_code == 0
    # the paper's replay DEC, which times out on the landing on the face (the contact-driven
    # DEC completes this route every time: nothing to ask for)
    words = ["refine", str(task), "--rounds", "2", "--trials", "6", "--demonstrate", "auto"]
    result = CliRunner().invoke(app, [*words, "--dec", "replay", "--workers", "2", "--json"])
    assert result.exit_code == 0, result.output
    first, second = json.loads(result.stdout)["rounds"]
    slide = ["1·elsewhere", 2, 3, 5]  # along the face and over the pocket's edge
    assert first["path"] == slide and first["demonstrations_added"] == 1
    [added] = first["demonstrated"]
    assert added["transition"] == "1·elsewhere->2"
    assert added["strategy"] == "slide-then-drop"  # the file's own demonstration of it
    log = Path(added["log"])
    assert log.is_relative_to(tmp_path / "wall_then_pocket.demonstrations")
    segmented = CliRunner().invoke(app, ["segment", str(task), str(log), "--json"])
    assert segmented.exit_code == 0
    learned = json.loads(segmented.stdout)["path"]
    assert learned[:2] == ["1·elsewhere", 2] and learned[-1] == 5  # the asked transition on
    assert second["demonstrations_added"] == 0  # the last round asks, nothing is run after it
    assert second["demonstrations"] == first["demonstrations"] + 1  # round 1 learned it
    from hds_tasks.planar.run import load

    spec, logs = load(task, (log,))
    assert len(logs) == 4 and spec.demonstrations[-1].path == learned  # with the file's


@pytest.mark.parametrize(
    ("words", "message"),
    [
        (["refine", "peg_in_hole", "--demonstrate", "auto"], "--demonstrate: for refining a plan"),
        (["refine", str(POOR_CORNER), "--demonstrate", "always"], "use none or auto"),
    ],
)
def test_bad_demonstrate_options_are_named(words: list[str], message: str) -> None:
    result = CliRunner().invoke(app, words)
    assert result.exit_code == 2 and message in result.output, result.output


def test_a_plugin_without_a_demonstrator_is_refused_with_what_it_lacks(tmp_path: Path) -> None:
    from hds.cli import _demonstrator
    from hds.errors import UsageError
    from hds.executions import ExecutionRecord
    from hds.plugins import TaskPlugin
    from hds.spec import read_task_document

    document = read_task_document(TASK)
    record = ExecutionRecord(tmp_path / "corner.executions.jsonl")
    automaton = hds.Automaton.from_spec(document.spec)
    bare = TaskPlugin(name="bare", summary="no demonstrator")
    assert _demonstrator("none", bare, document, automaton, record, 0) is None
    with pytest.raises(UsageError, match="task 'bare' has no demonstrator"):
        _demonstrator("auto", bare, document, automaton, record, 0)
