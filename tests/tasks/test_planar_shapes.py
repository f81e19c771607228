"""Six planar tasks of new shapes, written for these tests (not the examples), each taken
through discover → demonstrate → plan → ``run --trials 6`` with the default (contact-driven)
DEC and with the force DEC, nothing set beyond the scene, must succeed in at least 5 of 6
randomised cells, on two seeds' cells (the force DEC on the bar pivoted into a slot is a
strict expected failure, with what it measures). Slow (about 45 s a shape):
``python -m pytest -m slow tests/tasks/test_planar_shapes.py``;
``benchmarks/planar_speed.py --shapes --seeds 0 5`` prints the same figures."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hds.cli import app

SEEDS = (0, 5)
"""The cells of seed 0, and of seed 5, which no change to the planar plugin was tuned on."""
SHAPES = sorted((Path(__file__).resolve().parents[1] / "data" / "shapes").glob("*.yaml"))


FORCE_DEC_PIVOT = pytest.mark.xfail(
    strict=True,
    raises=AssertionError,
    reason="the force DEC gets 0/6 on the bar pivoted into a slot on seeds 0 and 5 (unexpected "
    "events as the bar pivots; measured on 2026-12-25 at this commit and at a4d7690): the "
    "force DEC is a baseline, the default DEC passes",
)
CASES = [
    pytest.param(
        shape,
        dec,
        id=f"{shape.stem}-{dec}",
        marks=FORCE_DEC_PIVOT if (shape.stem, dec) == ("bar_pivoted_into_slot", "force") else (),
    )
    for shape in SHAPES
    for dec in ("contact", "force")
]


@pytest.mark.slow
@pytest.mark.parametrize(("shape", "dec"), CASES)
def test_a_new_shape_succeeds_with_the_default_and_the_force_dec(
    shape: Path, dec: str, tmp_path: Path
) -> None:
    source = tmp_path / shape.name
    source.write_text(shape.read_text())
    task = tmp_path / "discovered.yaml"
    runner = CliRunner()
    steps = [
        ["discover", str(source), "-o", str(task), "--budget-s", "120"],
        ["demonstrate", str(task), "--all"],
        ["plan", str(task), "-d", "reliable"],
    ]
    for step in steps:
        result = runner.invoke(app, step)
        assert result.exit_code == 0, result.output
    for seed in SEEDS:
        run = ["run", str(task), "-d", "reliable", "--dec", dec, "--trials", "6"]
        ran = runner.invoke(app, [*run, "--seed", str(seed), "--json"])
        assert ran.exit_code == 0, ran.output
        data = json.loads(ran.stdout)
        assert data["successes"] >= 5, data
