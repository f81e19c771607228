"""ξ's sensitivity to one weight (paper 1, Figure 6): the bands of a swept weight cover its
range without gap, each boundary is where the choice really changes, and on the hand-written
spindle the paper's selections come out as each weight is stressed."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hds.cli import app
from hds.errors import UsageError
from hds.planning import LeastCostPlanner, resolve_weights
from hds.planning.sweep import parse_range, path_letters, sample_weights, sweep_weight
from hds.spec import read_task

SPINDLE_LIKE = Path(__file__).resolve().parents[2] / "examples" / "spindle_like.yaml"
QUICK = (2, 5, 6, 7, 8, 54, 47, 1)
SHORT = (2, 21, 27, 8, 54, 47, 1)
RELIABLE = (2, 21, 29, 28, 9, 65, 60, 55, 54, 47, 1)


@pytest.fixture(scope="module")
def planner() -> LeastCostPlanner:
    return LeastCostPlanner.for_spec(read_task(SPINDLE_LIKE), resolve_weights({}))


def _sweep(planner: LeastCostPlanner, term: str, steps: int = 41):  # type: ignore[no-untyped-def]
    return sweep_weight(planner.automaton, planner.database, planner.weights, term, 2, 1,
                        (0.1, 100.0), steps)  # fmt: skip


def test_stressing_each_weight_selects_the_papers_paths(planner: LeastCostPlanner) -> None:
    assert _sweep(planner, "time").bands[-1].path == QUICK
    assert _sweep(planner, "count").bands[-1].path == SHORT
    assert _sweep(planner, "length").bands[-1].path == SHORT
    assert _sweep(planner, "reliability").bands[-1].path == RELIABLE
    assert len(path_letters([_sweep(planner, t) for t in planner.weights])) == 3


def test_bands_tile_the_range_and_change_where_the_choice_changes(
    planner: LeastCostPlanner,
) -> None:
    for term in planner.weights:
        sweep = _sweep(planner, term)
        assert sweep.bands[0].low == pytest.approx(0.1) and sweep.bands[-1].high == 100.0
        for before, after in zip(sweep.bands, sweep.bands[1:], strict=False):
            assert before.high == after.low and before.path != after.path
            for value, path in (
                (before.high * 0.995, before.path),
                (after.low * 1.005, after.path),
            ):
                weights = {**planner.weights, term: value}
                chosen = LeastCostPlanner(planner.automaton, planner.database, weights)
                assert tuple(chosen.plan(2, 1).states) == path, (term, value)
    coarse, fine = _sweep(planner, "reliability", 5), _sweep(planner, "reliability", 81)
    assert [b.path for b in coarse.bands] == [b.path for b in fine.bands]  # boundaries bisected
    assert [b.high for b in coarse.bands] == pytest.approx([b.high for b in fine.bands], rel=2e-3)


def test_ranges_and_samples() -> None:
    assert parse_range("0.1:100") == (0.1, 100.0) and parse_range("0:5") == (0.0, 5.0)
    for bad in ("5:1", "1", "a:b", "-1:3", "0:1e9"):
        with pytest.raises(UsageError, match="give LOW:HIGH"):
            parse_range(bad)
    assert sample_weights(1, 100, 3) == pytest.approx([1, 10, 100])
    assert sample_weights(0, 10, 3) == [0, 5, 10]


def test_the_command_prints_draws_and_refuses_what_it_cannot_sweep(tmp_path: Path) -> None:
    runner = CliRunner()
    done = runner.invoke(app, ["plan", str(SPINDLE_LIKE), "--sweep", "time", "--json"])
    assert done.exit_code == 0, done.output
    result = json.loads(done.stdout)
    assert result["paths"]["A"] == list(QUICK) or result["paths"]["B"] == list(QUICK)
    assert [band["path"] for band in result["sweeps"]["time"]] == ["A", "B"]
    figure = tmp_path / "sweep.png"
    done = runner.invoke(app, ["plan", str(SPINDLE_LIKE), "--sweep", "all", "-o", str(figure)])
    assert done.exit_code == 0 and figure.stat().st_size > 10_000
    assert "reliability: A 0.1–1.55, B 1.55–3.01, C 3.01–100" in done.output
    vector = tmp_path / "sweep.svg"
    done = runner.invoke(app, ["plan", str(SPINDLE_LIKE), "--sweep", "count", "-o", str(vector)])
    assert done.exit_code == 0 and vector.read_text().startswith("<?xml")
    for words, message in [
        (["--sweep", "speed"], "--sweep speed: not a term of these weights"),
        (["-o", str(tmp_path / "x.png")], "give --sweep TERM"),
        (["--sweep", "time", "-o", str(tmp_path / "x.gif")], "choose a .png, .svg or .pdf"),
        (["--sweep", "time", "--range", "3:1"], "--range '3:1': give LOW:HIGH"),
    ]:
        failed = runner.invoke(app, ["plan", str(SPINDLE_LIKE), *words])
        assert failed.exit_code == 2 and message in failed.output, failed.output
