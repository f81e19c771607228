"""Every malformed file in tests/data/malformed gives exit 2, its line and a clear message."""

from __future__ import annotations

import json
import re
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hds.cli import app

MALFORMED = Path(__file__).resolve().parent.parent / "data" / "malformed"

# (file, line, field, part of the message)
CASES = [
    (
        "unknown_field.yaml",
        5,
        "states[1].lable",
        "unknown field 'lable' (valid fields: id, label, contacts, dof, bands); "
        "did you mean 'label'?",
    ),
    ("duplicate_id.yaml", 6, "states[2].id", "duplicate state id 5 (first declared at states[1])"),
    ("duplicate_formation.yaml", 7, "states[3].contacts", "is already state 1 (states[2])"),
    (
        "undeclared_transition.yaml",
        10,
        "transitions[2][1]",
        "99 is not a declared state (declared: 2, 5, 1)",
    ),
    ("undeclared_start.yaml", 10, "start", "3 is not a declared state"),
    ("undeclared_path_state.yaml", 13, "demonstrations[0].path[1]", "6 is not a declared state"),
    (
        "step_not_an_arc.yaml",
        13,
        "demonstrations[0].path[1]",
        "the demonstrated step 2 -> 1 is not a transition of the automaton; add [2, 1]",
    ),
    (
        "durations_length.yaml",
        13,
        "demonstrations[0].durations",
        "1 duration for a path of 3 states; give one per transition (2)",
    ),
    (
        "duration_not_positive.yaml",
        13,
        "demonstrations[0].durations[1]",
        "must be greater than 0, got -1.1",
    ),
    (
        "unknown_cost_term.yaml",
        15,
        "dispositions.fast.tme",
        "unknown cost term 'tme' (known: count, time, reliability, length, executed, "
        "executed_time, executed_reliability); did you mean 'time'?",
    ),
    ("negative_weight.yaml", 15, "dispositions.fast.time", "greater than or equal to 0, got -10"),
    ("yaml11_boolean_id.yaml", 4, "states[0].id", "quote it as 'on'"),
    ("yaml11_boolean_name.yaml", 2, "name", "YAML 1.1 reads the bare word no as a boolean"),
    ("language_version.yaml", 1, "hds", "unsupported language version 2"),
    ("missing_dof.yaml", 5, "states[1].dof", "required field 'dof' is missing"),
    ("dof_not_integer.yaml", 5, "states[1].dof", "must be a valid integer, got 2.5"),
    (
        "control_character.yaml",
        2,
        "",
        "character #x0007 is not allowed in YAML (a control character); remove it",
    ),
    ("value_too_long.yaml", 3, "states", "expected a list, got 'xxxxxxxx"),
    (
        "scene_missing_start.yaml",
        4,
        "scene.start",
        "required field 'start' is missing; add it (for example 'start: {pose: {x_m: 0.0, "
        "y_m: 0.05}}')",
    ),
    (
        "name_escapes_folder.yaml",
        11,
        "demonstrations[0].name",
        "'../../../x' cannot name a file, and this name becomes one (demos/TASK/NAME.npz)",
    ),
    (
        "dof_too_large.yaml",
        5,
        "states[1].dof",
        "must be less than or equal to 6, got 9223372036854775808",
    ),
    (
        "duration_too_long.yaml",
        13,
        "demonstrations[0].durations[0]",
        "must be less than or equal to 1000000, got 1e+308",
    ),
    (
        "weight_too_large.yaml",
        15,
        "dispositions.fast.time",
        "must be less than or equal to 1000000, got 1e+308",
    ),
    (
        "scene_vertex_far.yaml",
        6,
        "scene.fixed[0].vertices[0][0]",
        "must be greater than or equal to -100, got -1e+30",
    ),
    (
        "contact_pair_of_three.yaml",
        5,
        "states[1].contacts[0]",
        "a contact pair names exactly two features",
    ),
    ("self_loop.yaml", 10, "transitions[2]", "[5, 5] is a self-loop"),
    ("goal_unreachable.yaml", 11, "goal", "goal 1 cannot be reached from start 2"),
    ("duplicate_key.yaml", 11, "start", "duplicate key 'start' (first at line 10)"),
    ("ids_read_alike.yaml", 5, "states[1].id", "state id '2' reads the same as state 2"),
    (
        "python_tag.yaml",
        12,
        "description",
        "YAML tag '!!python/object/apply:os.system' is not allowed",
    ),
    ("syntax_error.yaml", 5, "", "YAML syntax error"),
    ("alias_bomb.yaml", None, "", "an alias bomb?"),
    ("not_a_mapping.yaml", 1, "", "a task file is a mapping"),
    ("transition_as_mapping.yaml", 9, "transitions[1]", "a transition is a pair [from, to]"),
    (
        "contacts_not_nested.yaml",
        5,
        "states[1].contacts[0]",
        "a contact pair names exactly two features, like [a, 7]; got 'a'",
    ),
    (
        "duration_infinite.yaml",
        13,
        "demonstrations[0].durations[0]",
        "must be a finite number, got inf",
    ),
    (
        "path_too_short.yaml",
        13,
        "demonstrations[0].path",
        "a demonstrated path needs at least two states",
    ),
    ("disposition_not_mapping.yaml", 15, "dispositions.fast", "expected a mapping, got 10"),
    (
        "unknown_top_level_field.yaml",
        12,
        "demonstration",
        "unknown field 'demonstration' (valid fields: hds, name, description, task, scene, "
        "refine, states, transitions, start, goal, demonstrations, dispositions, controllers); "
        "did you "
        "mean 'demonstrations'?",
    ),
    ("empty.yaml", 1, "", "the file is empty"),
    ("no_states.yaml", 3, "states", "a task needs at least one state (or a 'scene:' section"),
    (
        "scene_self_intersecting.yaml",
        6,
        "scene.fixed[0].vertices",
        "the polygon is not simple: edge 1 (a–b) and edge 3 (c–d) cross or touch at (0.05, 0.05)",
    ),
    (
        "scene_starts_inside.yaml",
        10,
        "scene.start.pose",
        "the moving part starts inside fixed part 'floor' (overlap 200.0 mm² at x = 0 m, "
        "y = 0.01 m, θ = 0°); move the start clear of it",
    ),
    (
        "scene_unknown_goal_feature.yaml",
        12,
        "scene.goal.contacts[1][0]",
        "'Bb' is not a feature of the scene (features: a, b, c, d, 1, 2, 3, 4, A, B, C, D …)",
    ),
    (
        "scene_unknown_state_feature.yaml",
        15,
        "states[1].contacts[1][0]",
        "'Z' is not a feature of the scene",
    ),
    (
        "scene_duplicate_label.yaml",
        9,
        "scene.moving.vertex_labels[2]",
        "feature label 'c' is already used (scene.fixed[0].vertex_labels[2])",
    ),
    (
        "waypoints_without_scene.yaml",
        12,
        "demonstrations[0].waypoints",
        "waypoint demonstrations run on a simulated scene: add a 'scene:' section",
    ),
    (
        "refine_unknown_channel.yaml",
        10,
        "refine[0].channel",
        "unknown channel 'compresion' (known: compression, theta, region); did you mean "
        "'compression'?",
    ),
    (
        "refine_unsorted_bands.yaml",
        10,
        "refine[0]",
        "'bands_deg' must increase strictly, got [20.0, 10.0]; sort them (for example "
        "[10.0, 20.0])",
    ),
    (
        "refine_wrong_field.yaml",
        10,
        "refine[0]",
        "'bands_m' belongs to channel 'compression'; channel 'theta' takes 'bands_deg'",
    ),
    (
        "refine_unknown_band.yaml",
        7,
        "states[1].bands[0]",
        "'C1' is not a band of channel 'compression' (bands: c0, c1); did you mean 'c1'?",
    ),
    (
        "refine_compression_without_joint.yaml",
        14,
        "refine[0].channel",
        "channel 'compression' needs a compliant joint (scene.moving.compliant)",
    ),
]


def _validate(runner: CliRunner, name: str) -> tuple[int, str]:
    result = runner.invoke(app, ["validate", str(MALFORMED / name)])
    assert not isinstance(result.exception, Exception) or isinstance(
        result.exception, SystemExit
    ), result.exception
    return result.exit_code, result.output


@pytest.mark.parametrize(("name", "line", "field", "message"), CASES, ids=[c[0] for c in CASES])
def test_malformed_file_is_reported_with_line_and_message(
    runner: CliRunner, name: str, line: int | None, field: str, message: str
) -> None:
    code, output = _validate(runner, name)
    assert code == 2
    assert "Traceback" not in output
    path = str(MALFORMED / name)
    prefix = re.escape(path) + (rf":{line}:\d+: " if line else r":\d+:\d+: ")
    if field:
        prefix += re.escape(field) + ": "
    assert re.search(prefix + r".*" + re.escape(message), output), output


def test_every_malformed_file_has_a_case() -> None:
    assert {path.name for path in MALFORMED.glob("*.yaml")} == {case[0] for case in CASES} | {
        "several_problems.yaml",
        "scene_error_no_cascade.yaml",
    }


def test_all_problems_are_reported_at_once(runner: CliRunner) -> None:
    code, output = _validate(runner, "several_problems.yaml")
    assert code == 2
    lines = [line for line in output.splitlines() if "several_problems.yaml:" in line]
    assert [line.split(":")[1] for line in lines] == ["4", "5", "13", "15"]
    assert "4 errors" in output


def test_yaml_tag_is_never_executed(runner: CliRunner) -> None:
    marker = Path("/tmp/hds-yaml-tag-executed")
    marker.unlink(missing_ok=True)
    code, _ = _validate(runner, "python_tag.yaml")
    assert code == 2
    assert not marker.exists()


def test_alias_bomb_fails_fast(runner: CliRunner) -> None:
    started = time.perf_counter()
    code, _ = _validate(runner, "alias_bomb.yaml")
    assert code == 2
    assert time.perf_counter() - started < 5.0  # 9^9 values if expanded


def test_missing_file_is_a_clear_error(runner: CliRunner, tmp_path: Path) -> None:
    result = runner.invoke(app, ["validate", str(tmp_path / "nope.yaml")])
    assert result.exit_code == 2
    assert f"{tmp_path / 'nope.yaml'}: no such file" in result.output


@pytest.mark.parametrize("kind", ["device", "pipe"])
def test_a_pipe_or_a_device_is_refused_at_once(
    runner: CliRunner, tmp_path: Path, kind: str
) -> None:
    """Reading ``/dev/zero`` or a FIFO would never end: refused before any read."""
    import os

    if kind == "device":
        path = Path("/dev/zero")
    else:
        path = tmp_path / "task.yaml"
        os.mkfifo(path)
    result = runner.invoke(app, ["validate", str(path)])
    assert result.exit_code == 2
    assert f"{path}: not a regular file (a pipe or a device)" in result.output


def test_a_long_offending_value_is_cut(runner: CliRunner) -> None:
    """A 5 kB value is quoted in ~80 characters, not echoed whole."""
    code, output = _validate(runner, "value_too_long.yaml")
    assert code == 2 and "…" in output
    assert max(len(line) for line in output.splitlines()) < 200


def test_an_invalid_scene_is_one_error_not_one_per_demonstration(runner: CliRunner) -> None:
    """Waypoint demonstrations are not told to 'add a scene' when the scene is there but wrong."""
    code, output = _validate(runner, "scene_error_no_cascade.yaml")
    assert code == 2 and "1 error" in output and "add a 'scene:'" not in output


def test_validate_reads_a_task_file_once(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from hds.spec import loader

    states = "".join(f"  - {{id: {i}, contacts: [[v{i}, e]], dof: 1}}\n" for i in range(300))
    arcs = "".join(f"  - [{i}, {(i + k) % 300}]\n" for i in range(300) for k in (1, 2, 5))
    path = tmp_path / "ring.yaml"
    path.write_text(
        "hds: 1\nname: ring\nstates:\n" + states + "transitions:\n" + arcs + "start: 0\n"
        "goal: 7\ndemonstrations:\n  - {name: d, path: [0, 1, 2, 7], durations: [1, 1, 1]}\n"
    )
    reads: list[str] = []
    original = loader.read_yaml
    monkeypatch.setattr(
        loader, "read_yaml", lambda text, file: reads.append(file) or original(text, file)
    )
    result = CliRunner().invoke(app, ["validate", str(path)])
    assert result.exit_code == 0, result.output
    assert "300 states, 900 transitions" in result.output
    assert reads == [str(path)]


def test_a_missing_part_or_demonstration_name_gets_its_own_example(tmp_path: Path) -> None:
    path = tmp_path / "t.yaml"
    path.write_text(
        "hds: 1\nname: t\nscene:\n  fixed:\n    - vertices: [[0, 0], [0.1, 0], [0.1, 0.01], "
        "[0, 0.01]]\n  moving: {vertices: [[-0.01, 0], [0.01, 0], [0.01, 0.02], [-0.01, 0.02]]}\n"
        "  start: {pose: {x_m: 0.0, y_m: 0.05}}\n  goal: {pose: {x_m: 0.0, y_m: 0.02}}\n"
        "demonstrations:\n  - {waypoints: [{x_m: 0, y_m: 0.05}, {x_m: 0, y_m: 0.02}]}\n"
    )
    result = CliRunner().invoke(app, ["validate", str(path)])
    assert result.exit_code == 2
    assert (
        "scene.fixed[0].name: required field 'name' is missing; add it (for example "
        "'name: left-support')" in result.output
    )
    assert (
        "demonstrations[0].name: required field 'name' is missing; add it (for example "
        "'name: first-try')" in result.output
    )
    assert "my-task" not in result.output


def test_a_file_of_more_than_the_old_value_budget_reads(tmp_path: Path) -> None:
    """A 2,000-state file of 60,000 transitions (about 250,000 values) was refused as "an alias
    bomb?" when every file was limited to 200,000 values; it holds no alias at all."""
    states = "".join(f"  - {{id: {i}, contacts: [[v{i}, e]], dof: 1}}\n" for i in range(2000))
    arcs = "".join(f"  - [{i}, {(i + k) % 2000}]\n" for i in range(2000) for k in range(1, 31))
    path = tmp_path / "big.yaml"
    path.write_text(
        "hds: 1\nname: big\nstates:\n" + states + "transitions:\n" + arcs + "start: 0\n"
        "goal: 60\ndemonstrations:\n  - {name: d, path: [0, 30, 60], durations: [1, 2]}\n"
    )
    result = CliRunner().invoke(app, ["plan", str(path), "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["path"] == [0, 30, 60]
