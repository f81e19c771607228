"""Scripted spindle demonstrations, their segmentation, and task files that reference logs."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import hds_tasks.spindle as spindle_package
import numpy as np
import pytest
from hds_tasks.planar.logs import PlanarLog, PlanarLogError
from hds_tasks.planar.segmentation import debounce, parse_formation, segment
from hds_tasks.spindle.demonstrator import STRATEGIES, demonstrate
from typer.testing import CliRunner

from hds.cli import app
from hds.errors import UnknownNameError
from hds.spec import read_task

TASK = Path(spindle_package.__file__).with_name("spindle.yaml")
DEMOS = TASK.parent / "demos"


@pytest.fixture(scope="module")
def spec():
    return read_task(TASK)


def _log(spec, strategy: str) -> PlanarLog:
    """The shipped log of a strategy (the file names the recording's seed)."""
    demo = next(d for d in spec.demonstrations if d.name.startswith(f"{strategy}-seed"))
    return PlanarLog.load(TASK.parent / str(demo.log))


def test_five_strategies_each_reach_the_goal_on_the_refined_states(spec) -> None:
    assert len(STRATEGIES) >= 5 and [r.channel for r in spec.refine] == ["compression", "theta"]
    for name in STRATEGIES:
        result = segment(_log(spec, name), spec)
        assert result.path[0] == spec.start and result.path[-1] == spec.goal, name
        assert len(result.durations) == len(result.path) - 1
        assert all(d > 0 for d in result.durations)
        # against the simulator's contacts: 0.79–0.97 on the shipped logs (compliant contacts,
        # force readings averaged over 1/48 s; the near-contacts of the recess read as touching)
        assert result.consistent_agreement > 0.75
        # the plunger is compressed on the way in: the path passes through c1 states
        assert any(spec.state(s).bands[:1] == ["c1"] for s in result.path), name
        assert result.truth_path[0] == spec.start and result.truth_path[-1] == spec.goal


def test_the_wasteful_loop_revisits_a_formation(spec) -> None:
    path = segment(_log(spec, "wasteful-loop"), spec).path
    formations = [spec.state(s).formation.unrefined for s in path]
    assert len(formations) > len(set(formations))  # (the second visit in another tilt band)


def test_demonstrations_vary_with_the_seed_and_repeat() -> None:
    first, again, other = (
        demonstrate("tilt-in", 5),
        demonstrate("tilt-in", 5),
        demonstrate("tilt-in", 6),
    )
    np.testing.assert_array_equal(first.pose, again.pose)
    assert first.pose.shape != other.pose.shape or not np.array_equal(first.pose, other.pose)
    assert first.metadata["friction"] != other.metadata["friction"]


def test_logs_round_trip_and_bad_logs_are_clear(tmp_path: Path) -> None:
    log = PlanarLog.load(DEMOS / "steep-seed2.npz")
    copy = PlanarLog.load(log.save(tmp_path / "copy"))
    np.testing.assert_array_equal(copy.pose, log.pose)
    assert json.loads((tmp_path / "copy.json").read_text())["strategy"] == "steep"
    np.savez(
        tmp_path / "bad.npz",
        time_s=np.arange(3.0),
        pose=np.zeros((3, 2)),
        compression_m=np.zeros(3),
        forces_n=np.zeros((3, 2, 2)),
    )
    with pytest.raises(PlanarLogError, match="does not name the fixed parts"):
        PlanarLog.load(tmp_path / "bad.npz")
    (tmp_path / "bad.json").write_text('{"parts": ["left", "right"]}')
    with pytest.raises(PlanarLogError, match=r"pose is \(3, 2\), expected \(3, 3\)"):
        PlanarLog.load(tmp_path / "bad.npz")
    with pytest.raises(PlanarLogError, match="no such file"):
        PlanarLog.load(tmp_path / "missing.npz")
    with pytest.raises(UnknownNameError, match="did you mean 'steep'"):
        demonstrate("stepe")


def test_debounce_and_blips() -> None:
    items = ["a"] * 4 + ["free"] * 3 + ["a"] * 3 + ["b", None, "b", "b"] + ["c"] * 2
    times = [0.05 * i for i in range(len(items))]
    visits = debounce(items, times, lambda item: item == "free")
    # free lasted 0.15 s (a blip: dropped), c only 2 samples (not debounced), None skipped
    assert [v[0] for v in visits] == ["a", "b"]
    assert str(parse_formation("{14-B, 2-P}")) == "{14-B, 2-P}"
    assert parse_formation("{}").is_free


def test_a_task_file_can_reference_logs(tmp_path: Path) -> None:
    runner = CliRunner()
    shutil.copy(TASK, tmp_path / "spindle.yaml")
    shutil.copytree(DEMOS, tmp_path / "demos")
    result = runner.invoke(
        app, ["plan", str(tmp_path / "spindle.yaml"), "-d", "reliable", "--json"]
    )
    assert result.exit_code == 0, result.output
    plan = json.loads(result.stdout)
    assert plan["path"][0] == read_task(TASK).start and plan["path"][-1] == read_task(TASK).goal
    demonstrated = {
        tuple(segment(PlanarLog.load(p), read_task(TASK)).path) for p in sorted(DEMOS.glob("*.npz"))
    }
    assert tuple(plan["path"]) not in demonstrated  # composed from pieces of demonstrations
    # the spindle is an instance of the planar plugin: without 'task:' its scene still runs
    text = (tmp_path / "spindle.yaml").read_text().replace("task: spindle\n", "")
    (tmp_path / "no-task.yaml").write_text(text)
    same = runner.invoke(app, ["plan", str(tmp_path / "no-task.yaml"), "-d", "reliable", "--json"])
    assert same.exit_code == 0, same.output
    assert json.loads(same.stdout)["path"] == plan["path"]


def test_cli_segment_and_demonstrate(tmp_path: Path) -> None:
    runner = CliRunner()
    result = runner.invoke(app, ["demonstrate", "spindle", "-s", "shallow", "-o", str(tmp_path)])
    assert result.exit_code == 0, result.output
    result = runner.invoke(
        app, ["segment", "spindle", str(tmp_path / "shallow-seed0.npz"), "--json"]
    )
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["path"][0] == read_task(TASK).start
    assert len(report["durations"]) == len(report["path"]) - 1
    assert 0.0 <= report["path similarity to ground truth"] <= 1.0
