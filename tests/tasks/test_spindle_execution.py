"""Executing event paths on the spindle cell (paper 1, section 5): the online monitor, the replay
DEC, failure reasons, replanning, and the ``spindle-table`` experiment."""

from __future__ import annotations

import itertools
import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import hds_tasks.planar.execution as execution
import numpy as np
import pytest
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.replay import ReplaySegment
from hds_tasks.planar.segmentation import segment
from hds_tasks.spindle.experiment import TASK_FILE, SpindleTableSettings, build_rows, cell_seed
from typer.testing import CliRunner

from hds.cli import app
from hds.debounce import Debouncer
from hds.plugins import resolve_logs
from hds.runtime import UNEXPECTED_EVENT
from hds.spec import read_task


@pytest.fixture(scope="module")
def table():
    raw = read_task(TASK_FILE)
    spec = resolve_logs(raw, TASK_FILE.parent)
    logs = {d.name: PlanarLog.load(TASK_FILE.parent / d.log) for d in raw.demonstrations}
    settings = SpindleTableSettings(trials=1, dispositions=("reliable",), dec="replay")
    automaton, skills, rows = build_rows(spec, logs, settings)
    return spec, logs, automaton, skills, rows


def test_the_epp_rows_can_run_alone(table) -> None:
    spec, logs, *_ = table
    settings = SpindleTableSettings(demonstrated=False, dec="contact,feature")
    _, _, rows = build_rows(spec, logs, settings)
    assert {row.kind for row in rows} == {"epp"}
    assert len(rows) == len(spec.dispositions) * 2 * 2  # per DEC and replanning setting
    every = build_rows(spec, logs, SpindleTableSettings(dec="contact"))[2]
    assert {row.kind for row in every} == {"epp", "demonstrated"}


def _row(rows, name: str, replanning: bool = False):
    return next(r for r in rows if r.name == name and r.replanning == replanning)


GOAL = read_task(TASK_FILE).goal


def _own_cell(row, replan: bool, max_time_s: float = 40.0, **fields) -> execution.Trial:
    """Trial on the cell the row's demonstration was recorded on (the contact-driven DEC)."""
    return execution.Trial(
        row.recorded_seed,
        row.start_pose,
        row.path[0],
        GOAL,
        max_time_s,
        replan,
        **{"dec": "contact", **fields},
    )


def _execute(table, trial, row):  # type: ignore[no-untyped-def]
    spec, _, automaton, skills, _ = table
    return execution.execute(trial, spec, automaton, row.planner, skills, row.demonstration)


def test_the_online_monitor_confirms_the_logged_states_like_segmentation(table) -> None:
    spec, logs, _, skills, rows = table
    for name, log in logs.items():
        row = _row(rows, name)
        assert list(row.path) == segment(log, spec).path
        for kind in (skills.replay, skills.feature):
            assert [s.transition for s in kind[name]] == list(itertools.pairwise(row.path))


def test_debouncer_dwell_rule() -> None:
    debouncer = Debouncer(lambda item: 0.2 if item == "slow" else 0.0)
    items = ["a"] * 3 + ["slow"] * 3 + ["a"] * 3 + ["slow"] * 6
    visits = [debouncer.update(x, 0.05 * i, i) for i, x in enumerate(items)]
    confirmed = [(v.item, v.entry_index, v.confirmed_index) for v in visits if v]
    assert confirmed == [("a", 0, 2), ("slow", 9, 13)]  # the first "slow" was too short


def test_replay_segment_offsets_and_rate() -> None:
    segment = ReplaySegment(
        "demo",
        1,
        2,
        np.array([0.0, 1.0, 2.0]),
        np.array([[0.0, 0.0, 0.0], [0.1, 0.0, 0.2], [0.1, 0.1, 0.2]]),
        np.zeros(4),
        np.array([[[0.0, 0.0], [0.0, 0.0]], [[2.0, 0.0], [0.0, 0.0]], [[3.0, 1.0], [1.0, 0.0]]]),
    )
    offset, rate = segment.target_at(0.5)
    assert offset == pytest.approx([0.05, 0.0, 0.1]) and rate == pytest.approx([0.1, 0.0, 0.2])
    offset, rate = segment.target_at(5.0)
    assert offset == pytest.approx([0.1, 0.1, 0.2]) and not rate.any()
    assert segment.force_at(1.5) == pytest.approx([3.0, 0.5])  # summed over the parts
    assert segment.push_at(0.2, 1.0) == pytest.approx([2.0, 0.0])  # the nearest firm push


@pytest.mark.parametrize("dec", ["feature", "contact"])
def test_a_demonstration_copied_on_its_own_cell_reaches_the_goal(table, dec: str) -> None:
    rows = table[4]
    row = _row(rows, "tilt-in-seed0")
    result, peak = _execute(table, _own_cell(row, False, dec=dec), row)
    assert result.success and result.reason == "goal", result.path
    assert result.path[0] == row.path[0] and result.path[-1] == GOAL
    assert 0 < peak < execution.FORCE_LIMIT_FACTOR * 30.0
    commands = np.array([r.command for r in result.context.trace if r.command is not None])
    assert np.isfinite(commands).all() and commands.shape[1] == 3


def test_failure_reasons_and_the_replanning_switch(table, monkeypatch) -> None:
    rows = table[4]
    wasteful = _row(rows, "wasteful-loop-seed0")
    cell = cell_seed(0, 0)  # a randomised cell on which its 4·c1 → 12·c1 goes elsewhere
    strict, _ = _execute(table, replace(_own_cell(wasteful, False), seed=cell), wasteful)
    assert strict.reason == UNEXPECTED_EVENT and strict.context.replans == 0
    replanned, _ = _execute(table, replace(_own_cell(wasteful, True), seed=cell), wasteful)
    assert replanned.context.replans >= 1 and replanned.reason != UNEXPECTED_EVENT
    tilt = _row(rows, "tilt-in-seed0")
    short, _ = _execute(table, _own_cell(tilt, False, max_time_s=0.5), tilt)
    assert short.reason == "timeout" and short.time_s == pytest.approx(0.5, abs=0.01)
    monkeypatch.setattr(execution, "FORCE_LIMIT_FACTOR", 1.0 / 30.0)  # 1 N on a 30 N stage
    pressed, peak = _execute(table, _own_cell(tilt, False), tilt)
    assert pressed.reason == "force-limit" and peak > 1.0


def test_recorded_cells_keep_the_cell_and_draw_new_noise() -> None:
    from hds_tasks.spindle.cell import world

    cells = [world(0, randomise=True, noise_seed=n) for n in (None, 1, 2)]
    try:
        assert len({(c.friction, str(c.offsets_m())) for c in cells}) == 1
        draws = {float(c._noise.normal()) for c in cells}
        assert len(draws) == 3
    finally:
        for cell in cells:
            cell.close()


def test_epp_rows_are_planned_and_not_demonstrated(table) -> None:
    spec, _, _, _, rows = table
    demonstrated = {r.path for r in rows if r.kind == "demonstrated"}
    epp = [r for r in rows if r.kind == "epp"]
    assert [r.disposition for r in epp] == ["reliable", "reliable"]
    assert all(r.path not in demonstrated for r in epp)
    assert {r.replanning for r in rows} == {False, True}
    assert all(r.path[0] == spec.start and r.path[-1] == spec.goal for r in rows)


def test_spindle_table_from_the_cli(tmp_path: Path) -> None:
    plot = tmp_path / "table.png"
    result = CliRunner().invoke(
        app,
        [
            "experiment",
            "spindle-table",
            "--trials",
            "1",
            "--dispositions",
            "fast",
            "--replanning",
            "on",
            "--cells",
            "recorded",
            "--dec",
            "force",
            "--json",
            "--plot",
            str(plot),
        ],
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["experiment"] == "spindle-table" and data["seed"] == 0
    assert data["settings"]["trials"] == 1 and data["settings"]["cell_seeds"]
    keys = {
        "name",
        "kind",
        "disposition",
        "path",
        "dec",
        "replanning",
        "successes",
        "trials",
        "mean_time_s",
        "failures",
    }
    assert len(data["rows"]) == 6  # five demonstrations and one disposition
    for row in data["rows"]:
        assert keys <= set(row) and row["dec"] == "force" and row["replanning"] is True
        assert row["successes"] + sum(row["failures"].values()) == row["trials"] == 1
    assert data["settings"]["cells"] == "recorded"
    assert plot.stat().st_size > 10_000
    assert json.loads(plot.with_suffix(".json").read_text())["rows"] == data["rows"]


@pytest.mark.parametrize(
    ("option", "value", "message"),
    [
        ("--trials", "0", "greater than or equal to 1"),
        ("--dispositions", "nope", "unknown disposition 'nope'"),
        ("--replanning", "sometimes", "'off', 'on' or 'both'"),
        ("--task-file", "/no/such/task.yaml", "no such file"),
        ("--task-file", "examples/spindle_like.yaml", "no demonstration logs ('log:') to replay"),
    ],
)
def test_spindle_table_bad_settings(option: str, value: str, message: str) -> None:
    result = CliRunner().invoke(app, ["experiment", "spindle-table", option, value])
    assert result.exit_code == 2, result.output
    assert message in result.output and "Traceback" not in result.output


def _pressed_s(segment) -> float | None:
    """When the demonstrator first pressed with the force DEC's threshold or more."""
    from hds_tasks.planar.force_replay import PUSH_FORCE_N

    total = np.linalg.norm(segment.load_n, axis=1)
    strong = np.flatnonzero(total >= PUSH_FORCE_N)
    return None if strong.size == 0 else float(segment.time_s[strong[0]])


def test_the_force_dec_presses_as_the_demonstrator_did(table) -> None:
    from hds_tasks.planar.calibration import CellModel
    from hds_tasks.planar.cell import PlanarCell, PlanarSample
    from hds_tasks.planar.execution import every_and_own
    from hds_tasks.planar.force_replay import (
        PUSH_FORCE_N,
        ForceReplayController,
        planar_force_controller,
    )
    from hds_tasks.spindle.cell import world

    from hds.context import RunContext
    from hds.planar import Pose2

    spec, _, automaton, skills, rows = table
    segments, _ = every_and_own(skills.replay, None)
    cell = world()
    limits = cell.max_velocity
    cell.close()
    controller = ForceReplayController(
        segments,
        max_velocity=limits,
        controller=planar_force_controller(limits, spec.scene.physics_dt_s, 150.0, None),
        cell=CellModel.known(PlanarCell(spec.scene)),
    )
    plan = _row(rows, "epp-reliable").planner.plan(spec.start, spec.goal)
    source, target = next(
        (a, b)
        for a, b in itertools.pairwise(plan.states)
        if not automaton.state(a).formation.is_free
        and any(s.transition == (a, b) and _pressed_s(s) is not None for s in segments)
    )
    context = RunContext.starting(automaton, source, spec.goal)
    context.plan = _row(rows, "epp-reliable").planner.plan(source, spec.goal)
    candidate = next(s for s in segments if s.transition == (source, target))
    pose = Pose2(*(float(v) for v in candidate.entry[:3]))
    free = {"left": (0.0, 0.0), "right": (0.0, 0.0)}
    context.state_entry_observation = PlanarSample(0.0, pose, 0.0, free)
    segment = controller.segment(context)
    assert segment is not None and segment.transition == (source, target)
    context.time_s = float(_pressed_s(segment))  # type: ignore[arg-type]
    reference = controller.reference(context, PlanarSample(context.time_s, pose, 0.0, free))
    push = segment.push_at(context.time_s, PUSH_FORCE_N)
    assert push is not None
    rows = reference.normals[:, :2]  # the directions the state's contacts constrain
    assert rows @ rows.T == pytest.approx(np.eye(len(rows)))
    assert reference.normals[:, 2] == pytest.approx(0.0)  # the heading is tracked, not pushed
    assert rows @ push == pytest.approx(reference.target_force_n)  # the demonstrated push
    assert np.all(reference.target_force_n > 0)
    command = controller.command(context, PlanarSample(context.time_s, pose, 0.0, free))
    assert np.all(np.isfinite(command)) and not controller.controller.fallbacks


def test_hds_run_executes_the_planned_path() -> None:
    runner = CliRunner()
    result = runner.invoke(
        app, ["run", str(TASK_FILE), "-d", "reliable", "--trials", "1", "--json"]
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    plan = json.loads(
        runner.invoke(app, ["plan", str(TASK_FILE), "-d", "reliable", "--json"]).stdout
    )
    assert data["path"] == plan["path"] and data["kind"] == "epp" and data["trials"] == 1
    assert data["successes"] + sum(data["failures"].values()) == 1
    assert len(data["executed_paths"]) == 1 and data["executed_paths"][0][0] == plan["start"]
    assert data["dec"] == "contact"  # the default DEC
    for args, message in [
        (["run", "peg_in_hole", "--dec", "feature"], "unknown DEC 'feature' for peg_in_hole"),
        (
            ["run", "spindle", "--dec", "bogus"],
            "unknown DEC 'bogus': use contact, feature, replay, force",
        ),
        (["run", "examples/spindle_like.yaml"], "name the task plugin in 'task:'"),
        (["run", "spindle", "-d", "nope"], "unknown disposition 'nope'"),
        (["run", "spindle", "--gui"], "--gui needs a display and this session has none"),
        (["run", "spindle", "--gui", "--trials", "2"], "--gui shows one trial"),
        (["run", "spindle", "--executor", "dask"], "needs --scheduler ADDRESS"),
        (["run", "spindle", "--executor", "ray"], "unknown --executor 'ray'"),
        (["run", "spindle", "--scheduler", "tcp://h:8786"], "--scheduler is for --executor dask"),
        (["run", "spindle", "--out", "results.json"], "ends in .jsonl"),
        (["experiment", "spindle-table", "--out", "r.csv"], "ends in .jsonl"),
    ]:
        failed = runner.invoke(app, args, env={"DISPLAY": None, "WAYLAND_DISPLAY": None})
        assert failed.exit_code == 2 and message in failed.output, failed.output


def test_a_failed_run_says_where_in_its_text_output() -> None:
    result = CliRunner().invoke(app, ["run", "spindle", "--dec", "replay", "--quiet"])
    assert result.exit_code == 0, result.output
    assert "successes: 0/1" in result.output  # the paper's replay on a randomised cell
    assert "trial 0 failed: unexpected-event, in state 9·c1·t1, desired 1·c0->4·c0·t1" in (
        result.output
    )
    assert ", pose [" in result.output and ", formation {" in result.output
    assert "\n  what happened: " in result.output and "\n  what to change: " in result.output


def test_run_and_table_options_take_effect() -> None:
    runner = CliRunner()
    ran = runner.invoke(
        app,
        ["run", "spindle", "--dec", "force", "--replan", "--seed", "3", "--trials", "1", "--json"],
    )
    assert ran.exit_code == 0, ran.output
    data = json.loads(ran.stdout)
    assert (data["dec"], data["replanning"], data["seed"]) == ("force", True, 3)
    table = runner.invoke(
        app,
        [
            "experiment",
            "spindle-table",
            "--trials",
            "1",
            "--dispositions",
            "short",
            "--replanning",
            "off",
            "--dec",
            "replay",
            "--skip-ahead",
            "false",
            "--max-time-s",
            "0.5",
            "--workers",
            "1",
            "--json",
        ],
    )
    assert table.exit_code == 0, table.output
    result = json.loads(table.stdout)
    assert result["settings"]["skip_ahead"] is False and result["settings"]["max_time_s"] == 0.5
    assert all(row["failures"] == {"timeout": 1} for row in result["rows"])  # 0.5 s is too short


def _table_row(
    name: str,
    kind: str,
    disposition: str | None,
    successes: int,
    time_s: float | None,
    path: list[int] | None = None,
) -> dict[str, Any]:
    """A row of a spindle-table result, of the contact-driven DEC without replanning, whose 20
    trials executed ``path`` each."""
    row: dict[str, Any] = {
        "name": name,
        "kind": kind,
        "disposition": disposition,
        "dec": "contact",
        "replanning": False,
        "successes": successes,
        "trials": 20,
        "mean_time_s": time_s,
    }
    if path is not None:
        row |= {"path": path, "executed_paths": [path] * 20}
    return row


def test_the_summary_reads_the_claims_off_the_rows() -> None:
    from hds_tasks.spindle.plots import summary_table

    row = _table_row

    result = {
        "rows": [
            row("a", "demonstrated", None, 10, 6.0),
            row("b", "demonstrated", None, 0, None),
            row("epp-reliable", "epp", "reliable", 18, 6.5),
            row("epp-fast", "epp", "fast", 20, 5.5),
        ]
    }
    line = summary_table({"run": result}).splitlines()[2]
    assert line == (
        "| run | contact | off | 18–20/20 | 95 % | 25 % | 18/20 vs 10/20 (a) | EPP fast (5.50 s) |"
    )
    result["rows"].append(row("epp-short", "epp", "short", 20, 5.5))  # the same path as fast
    assert summary_table({"run": result}).splitlines()[2].endswith("| EPP fast/short (5.50 s) |")


def test_the_table_by_disposition_says_which_disposition_the_robot_showed() -> None:
    from hds_tasks.spindle.plots import disposition_table

    row = _table_row

    weights = {"balanced": {}, "fast": {"time": 10.0}, "reliable": {"reliability": 10.0}}
    weights |= {"short": {"length": 10.0}}
    rows = [
        row("a", "demonstrated", None, 12, 8.0, [1, 2, 3, 9]),
        row("epp-fast", "epp", "fast", 15, 5.9, [1, 2, 9]),
        row("epp-reliable", "epp", "reliable", 20, 7.0, [1, 4, 5, 6, 9]),
        row("epp-short", "epp", "short", 19, 6.5, [1, 7, 9]),
    ]
    table = disposition_table({"rows": rows}, weights).splitlines()
    shown = {line.split(" | ")[0].removeprefix("| "): line.split(" | ")[5] for line in table[2:]}
    assert shown == {
        "EPP fast · no replanning": "yes",  # quickest, and 26 % quicker than row a
        "EPP reliable · no replanning": "yes",
        "EPP short · no replanning": "yes",  # ties the fast path's two transitions
    }
    assert "| time 10 | 15/20 | 5.90 | 2.0 |" in table[2]
    rows[1]["mean_time_s"] = 6.1  # only 24 % quicker than the best demonstrated row
    rows[3]["path"], rows[3]["executed_paths"] = [1, 2, 9], [[1, 2, 9]] * 20  # the fast path
    table = disposition_table({"rows": rows}, weights).splitlines()
    assert table[2].split(" | ")[5] == "no: the path of short too"
    assert table[4].split(" | ")[5] == "no: the path of fast too"
    rows[2]["successes"] = 18  # no longer the most reliable row
    assert disposition_table({"rows": rows}, weights).splitlines()[3].split(" | ")[5] == "no"
    rows[3]["path"], rows[3]["executed_paths"] = [1, 7, 9], [[1, 7, 9]] * 20
    assert disposition_table({"rows": rows}, weights).splitlines()[2].split(" | ")[5] == "no"
