"""Planar task files written from the docs alone by a newcomer, of shapes no test or example
had, that the default DEC once failed: each must reach at least 5 of 6 trials (a shape that
fails is kept here as a strict expected failure that says what is missing, so that its fix
shows as a pass). Slow (about a minute each):
``python -m pytest -m slow tests/tasks/test_planar_newcomers.py``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hds.cli import app

NEWCOMERS = Path(__file__).resolve().parents[2] / "benchmarks/data/newcomer_files/developed-on"


def _successes(name: str, folder: Path, seed: int) -> int:
    """The file taken through discover → demonstrate → run (reliable, 6 trials, default DEC)."""
    source = folder / name
    source.write_text((NEWCOMERS / name).read_text())
    task = folder / "discovered.yaml"
    runner = CliRunner()
    for step in (["discover", str(source), "-o", str(task)], ["demonstrate", str(task), "--all"]):
        result = runner.invoke(app, step)
        assert result.exit_code == 0, result.output
    words = ["run", str(task), "-d", "reliable", "--trials", "6", "--seed", str(seed), "--json"]
    ran = runner.invoke(app, words)
    assert ran.exit_code == 0, ran.output
    return int(json.loads(ran.stdout)["successes"])


@pytest.mark.slow
@pytest.mark.parametrize(
    "name",
    [
        pytest.param("two_pins.yaml", id="stepped-part-on-two-pins-of-different-height"),
        pytest.param("tee_between_blocks.yaml", id="tee-slid-off-a-block-into-the-gap-beside-it"),
        pytest.param("wall_then_pocket.yaml", id="block-slid-along-a-face-over-a-pocket-s-edge"),
        pytest.param(
            "gap_then_seat.yaml",
            marks=pytest.mark.xfail(
                strict=True,
                raises=AssertionError,
                reason="both demonstrations stall on the floor 1.5 mm short of the seat (a "
                "waypoint held 3 mm below a floor is followed along it only to within μ × 3 "
                "mm), so discover does not reach the goal; it says so and by how much to move "
                "the waypoint",
            ),
            id="block-through-a-gap-along-the-floor-into-a-seat",
        ),
    ],
)
def test_a_newcomers_task_works_the_first_time(name: str, tmp_path: Path) -> None:
    assert _successes(name, tmp_path, 0) >= 5
