"""Six planar tasks of new shapes, written for these tests (not the examples), each taken
through discover → demonstrate → plan → ``run --trials 6`` with the default (contact-driven)
DEC and with the force DEC, nothing set beyond the scene, must succeed in at least 5 of 6
randomised cells, on two seeds' cells. Slow (about 45 s a shape):
``python -m pytest -m slow tests/tasks/test_planar_shapes.py``;
``benchmarks/planar_speed.py --shapes --seeds 0 5`` prints the same figures."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hds.cli import app

SEEDS = (0, 5)
"""The cells of seed 0, and of seed 5, which no change to the planar plugin was tuned on."""
SHAPES = sorted((Path(__file__).resolve().parents[1] / "data" / "shapes").glob("*.yaml"))


@pytest.mark.slow
@pytest.mark.parametrize("shape", SHAPES, ids=lambda path: path.stem)
def test_a_new_shape_succeeds_with_the_default_and_the_force_dec(
    shape: Path, tmp_path: Path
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
    for seed, dec in itertools.product(SEEDS, ("contact", "force")):
        run = ["run", str(task), "-d", "reliable", "--dec", dec, "--trials", "6"]
        ran = runner.invoke(app, [*run, "--seed", str(seed), "--json"])
        assert ran.exit_code == 0, ran.output
        data = json.loads(ran.stdout)
        assert data["successes"] >= 5, data
