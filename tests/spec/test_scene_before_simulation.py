"""What a scene's demonstrations and goal can be checked for before anything is simulated
(issue 15, item 4): a first waypoint inside a fixed part, a demonstration starting away from the
scene's start, a goal pose inside a fixed part."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from hds.cli import app

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "block_in_corner.yaml"
FIRST_WAYPOINT = "      - {x_m: -0.06, y_m: 0.05}\n      - {x_m: -0.06, y_m: 0.012,"
GOAL = "    pose: {x_m: 0.02, y_m: 0.015, theta_deg: 0}"


def _validate(tmp_path: Path, old: str, new: str) -> tuple[int, str, int]:
    text = EXAMPLE.read_text()
    assert old in text
    changed = text.replace(old, new, 1)
    path = tmp_path / "task.yaml"
    path.write_text(changed)
    line = changed[: changed.index(new)].count("\n") + 1
    result = CliRunner().invoke(app, ["validate", str(path)])
    return result.exit_code, result.output, line


def test_a_demonstration_starting_away_from_the_start_is_warned_of(tmp_path: Path) -> None:
    away = "      - {x_m: -0.03, y_m: 0.05}\n      - {x_m: -0.06, y_m: 0.012,"
    code, output, line = _validate(tmp_path, FIRST_WAYPOINT, away)
    assert code == 0
    assert (
        f"task.yaml:{line}:9: warning: demonstrations[0].waypoints[0]: demonstration "
        "'down-then-slide' starts 30.0 mm from the scene's start" in output
    )
    turned = "      - {x_m: -0.06, y_m: 0.05, theta_deg: 40}\n      - {x_m: -0.06, y_m: 0.012,"
    code, output, _ = _validate(tmp_path, FIRST_WAYPOINT, turned)
    assert code == 0 and "warning:" not in output  # turning in free space is the stage's job


@pytest.mark.parametrize(
    ("old", "new", "column", "message", "hints"),
    [
        pytest.param(
            FIRST_WAYPOINT,
            "      - {x_m: -0.06, y_m: 0.005}\n      - {x_m: -0.06, y_m: 0.012,",
            9,
            "demonstrations[0].waypoints[0]: the first waypoint puts the moving part inside "
            "fixed part 'corner'",
            ("fling",),
            id="first-waypoint-inside-a-part",
        ),
        pytest.param(
            GOAL,
            "    pose: {x_m: 0.02, y_m: 0.01, theta_deg: 0}",
            11,
            "scene.goal.pose: the goal pose puts the moving part inside fixed part 'corner'",
            ("more than its 2 mm tolerance",),
            id="goal-pose-inside-a-part",
        ),
        pytest.param(
            GOAL,
            "    pose: {x_m: -0.05, y_m: 0.05, theta_deg: 0}",
            11,
            "scene.goal.pose: the goal pose touches no fixed part (the nearest is 35.0 mm away, "
            "beyond the goal's 2 mm tolerance)",
            (),
            id="goal-pose-touching-nothing",
        ),
    ],
)
def test_a_scene_that_cannot_work_is_a_located_error(
    tmp_path: Path, old: str, new: str, column: int, message: str, hints: tuple[str, ...]
) -> None:
    code, output, line = _validate(tmp_path, old, new)
    assert code == 2
    assert f"task.yaml:{line}:{column}: {message}" in output
    assert all(hint in output for hint in hints)


@pytest.mark.parametrize(
    "near",
    [
        "    pose: {x_m: 0.02, y_m: 0.0145, theta_deg: 0}",  # 0.5 mm in: within tolerance
        "    pose: {x_m: 0.02, y_m: 0.0165, theta_deg: 0}",  # 1.5 mm above: within tolerance
    ],
)
def test_a_goal_pose_within_its_tolerance_of_the_contact_validates(
    tmp_path: Path, near: str
) -> None:
    code, output, _ = _validate(tmp_path, GOAL, near)
    assert code == 0, output


def test_free_clearance_is_a_validated_scene_setting_that_may_be_null(tmp_path: Path) -> None:
    code, output, _ = _validate(tmp_path, "scene:\n", "scene:\n  free_clearance_m: null\n")
    assert code == 0, output
    code, output, line = _validate(tmp_path, "scene:\n", "scene:\n  free_clearance_m: -0.001\n")
    assert code == 2
    assert f"task.yaml:{line + 1}:" in output and "scene.free_clearance_m" in output, output
    assert "greater than 0" in output
