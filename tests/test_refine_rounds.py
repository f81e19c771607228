"""Refinement (PbD's fourth step): attempts noted by the loop, the execution record, the
``executed`` cost term's Beta posterior, and rounds that leave a transition the robot fails."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from typer.testing import CliRunner

import hds
from hds.cli import app
from hds.context import Attempt
from hds.errors import TaskSpecError
from hds.executions import Entry, ExecutionRecord, TransitionOutcomes, attempt_outcomes
from hds.experiments import Runner, RunnerOptions
from hds.planning import DemonstrationDatabase, LeastCostPlanner, resolve_weights
from hds.planning.costs import (
    ExecutedReliabilityTerm,
    ExecutedTerm,
    ExecutedTimeTerm,
    ReliabilityTerm,
    TimeTerm,
    executed_cost,
)
from hds.plugins import RunRequest
from hds.refine_rounds import demonstrations_to_ask, refine, stranded_landings
from hds.runtime import TIMEOUT
from hds.testing import corner_refinement

TASK = Path(__file__).resolve().parent.parent / "examples" / "point_in_corner.yaml"


def test_the_executed_term_is_the_beta_posterior_of_completing_the_transition() -> None:
    spec = hds.read_task(TASK)
    database = DemonstrationDatabase.from_spec(spec)
    row = database.edge_index["left", "corner"]
    assert database.count[row] == 2
    learned = database.with_executions(
        {("left", "corner"): TransitionOutcomes(3, 4), ("top", "free"): TransitionOutcomes(1, 1)}
    )
    costs = ExecutedTerm().costs(learned)
    prior, posterior = 3 / 4, (2 + 1 + 3) / (2 + 1 + 3 + 1 + 4)  # Beta(3, 1) → Beta(6, 5)
    assert costs[row] == pytest.approx(math.log(prior / posterior))
    assert costs[row] == pytest.approx(executed_cost(2, 3, 4))
    untouched = database.edge_index["free", "bottom"]
    assert costs[untouched] == 0.0  # no attempts: neutral, whatever the demonstrations
    better = database.with_executions({("left", "corner"): TransitionOutcomes(9, 0)})
    assert ExecutedTerm().costs(better)[row] == 0.0  # as good as promised costs nothing
    assert ("top", "free") not in learned  # never demonstrated: not planned with
    assert "executed" not in resolve_weights(spec.dispositions)  # the paper's planner by default


def test_the_execution_aware_time_and_reliability_terms() -> None:
    """T' is the mean over the demonstrator's and the robot's completions; R' is the paper's R
    scaled by the completion probability lost; both are the paper's until the robot tries."""
    spec = hds.read_task(TASK)
    database = DemonstrationDatabase.from_spec(spec)
    row = database.edge_index["left", "corner"]
    n, t = int(database.count[row]), float(database.mean_duration_s[row])
    r = float(database.reliability[row] + 1)
    assert ExecutedTimeTerm().costs(database) == pytest.approx(TimeTerm().costs(database))
    paper_r = ReliabilityTerm().costs(database)
    assert ExecutedReliabilityTerm().costs(database) == pytest.approx(paper_r)
    slow = database.with_executions({("left", "corner"): TransitionOutcomes(3, 1, 3 * 9.0)})
    assert ExecutedTimeTerm().costs(slow)[row] == pytest.approx((n * t + 27.0) / (n + 3))
    prior, posterior = (n + 1) / (n + 2), (n + 1 + 3) / (n + 1 + 3 + 1 + 1)
    assert ExecutedReliabilityTerm().costs(slow)[row] == pytest.approx(r * prior / posterior)
    assert ExecutedReliabilityTerm().cost(database.record("left", "corner"), slow) == (
        pytest.approx(r * prior / posterior)
    )
    assert {"executed_time", "executed_reliability"}.isdisjoint(resolve_weights(spec.dispositions))


def test_where_failures_land_is_recorded_per_transition(tmp_path: Path) -> None:
    spec = hds.read_task(TASK)
    record = ExecutionRecord(tmp_path / "corner.executions.jsonl")
    record.append(
        [
            Entry(Attempt("left", "corner", "elsewhere", "bottom", 1.0), "toy", 0, 1),
            Entry(Attempt("left", "corner", "elsewhere", "bottom", 1.5), "toy", 0, 2),
            Entry(Attempt("left", "corner", TIMEOUT, None, 3.0), "toy", 0, 3),
            Entry(Attempt("left", "corner", "completed", None, 2.0), "toy", 0, 4),
        ]
    )
    outcomes = attempt_outcomes(record.read(hds.Automaton.from_spec(spec)))
    assert outcomes[("left", "corner")] == TransitionOutcomes(1, 3, 2.0, {"bottom": 2})
    database = DemonstrationDatabase.from_spec(spec).with_executions(outcomes)
    assert database.landed == {("left", "corner"): {"bottom": 2}}


def _failures(record: ExecutionRecord, count: int) -> None:
    record.append(
        Entry(Attempt("left", "corner", TIMEOUT, None, 3.0), "toy", 0, k) for k in range(count)
    )


def test_the_planner_leaves_a_transition_the_robot_keeps_failing(tmp_path: Path) -> None:
    spec = hds.read_task(TASK)
    record = ExecutionRecord(tmp_path / "corner.executions.jsonl")
    _failures(record, 6)
    counts = attempt_outcomes(record.read(hds.Automaton.from_spec(spec)))
    assert {t: o.counts for t, o in counts.items()} == {("left", "corner"): (0, 6)}
    paper = LeastCostPlanner.for_spec(spec, resolve_weights(spec.dispositions), counts)
    assert paper.plan("free", "corner").states == ("free", "left", "corner")
    weights = resolve_weights(spec.dispositions, None, {"executed": 10})
    learned = LeastCostPlanner.for_spec(spec, weights, counts)
    assert learned.plan("free", "corner").states == ("free", "bottom", "corner")
    asks = demonstrations_to_ask(["free", "left", "corner"], counts, {("left", "corner"): 2})
    assert [a["transition"] for a in asks] == ["left->corner"]


def test_a_record_that_does_not_match_the_automaton_is_refused_where_it_is_wrong(
    tmp_path: Path,
) -> None:
    automaton = hds.Automaton.from_spec(hds.read_task(TASK))
    record = ExecutionRecord(tmp_path / "x.executions.jsonl")
    _failures(record, 1)
    with record.path.open("a") as handle:
        handle.write(
            json.dumps(
                {
                    "format": "hds-executions",
                    "source": "free",
                    "target": "corner",
                    "outcome": "completed",
                    "time_s": 1,
                    "dec": "d",
                    "seed": 0,
                }
            )
            + "\n{not json}\n"
        )
        handle.write('{"format": "hds-exec')  # a torn last line: ignored
    with pytest.raises(TaskSpecError) as raised:
        record.read(automaton)
    text = str(raised.value)
    assert f"{record.path}:2:1: attempted transition free -> corner is not in" in text
    assert f"{record.path}:3:1: not an execution entry" in text


def test_validate_checks_the_execution_record_beside_the_task_file(tmp_path: Path) -> None:
    task = tmp_path / "corner.yaml"
    task.write_text(TASK.read_text())
    record = ExecutionRecord.beside(task)
    _failures(record, 2)
    result = CliRunner().invoke(app, ["validate", str(task)])
    assert result.exit_code == 0 and "(2 attempts recorded)" in result.output
    with record.path.open("a") as handle:
        handle.write('{"format": "hds-executions", "source": "left", "target": "top"}\n')
    result = CliRunner().invoke(app, ["validate", str(task)])
    assert result.exit_code == 2 and f"{record.path}:3:1: not an execution entry" in result.output


def test_the_loop_notes_every_attempt_and_how_it_ended() -> None:
    from hds.testing import ConstantVelocity, PointAmongWalls, WallContactDetector

    spec = hds.read_task(TASK)
    planner = LeastCostPlanner.for_spec(spec, resolve_weights(spec.dispositions))
    drifting = {
        ("free", "left"): ConstantVelocity(-1.0, -0.3),  # meets the bottom wall first
        ("free", "bottom"): ConstantVelocity(0.0, -1.0),
        ("left", "corner"): ConstantVelocity(0.0, 0.0),
        ("bottom", "corner"): ConstantVelocity(-1.0, -0.1),
    }
    system = hds.HybridSystem(
        planner.automaton,
        hds.ProcessMonitor(WallContactDetector()),
        planner,
        hds.PolicyTable(drifting),
    )
    result = system.run(PointAmongWalls((0.5, 0.1)), "free", "corner", max_time_s=5.0)
    outcomes = [(a.source, a.target, a.outcome, a.reached) for a in result.context.attempts]
    assert outcomes == [
        ("free", "left", "elsewhere", "bottom"),
        ("bottom", "corner", "completed", "corner"),
    ]
    assert result.context.attempts[0].time_s == pytest.approx(
        0.1 / 0.3, abs=0.01
    )  # 0.1 m at 0.3 m/s
    stuck = system.run(PointAmongWalls((0.5, 0.9)), "free", "corner", max_time_s=2.0)
    assert [(a.outcome, a.reached) for a in stuck.context.attempts] == [
        ("completed", "left"),
        (TIMEOUT, None),
    ]


def test_refinement_finds_the_other_route_within_two_rounds(tmp_path: Path) -> None:
    spec = hds.read_task(TASK)
    automaton = hds.Automaton.from_spec(spec)
    database = DemonstrationDatabase.from_spec(spec, automaton)
    demonstrated = dict(zip(database.transitions, database.count.tolist(), strict=True))
    request = RunRequest(TASK, trials=6, executions=tmp_path / "corner.executions.jsonl")
    runner = Runner(RunnerOptions(workers=1, progress=False))
    rounds = refine(corner_refinement.run, request, runner, automaton, demonstrated, 2)
    assert [r["path"] for r in rounds] == [
        ["free", "left", "corner"],  # the most demonstrated route: always fails here
        ["free", "bottom", "corner"],
    ]
    assert [r["successes"] for r in rounds] == [0, 6]
    assert rounds[0]["attempts_added"] == 12 and rounds[0]["changed"][1] == {
        "transition": "left->corner",
        "completed": 0,
        "failed": 6,
        "executed_cost": round(float(executed_cost(2, 0, 6)), 3),
        "landed": {},  # timeouts: they landed nowhere else
    }
    assert rounds[0]["ask_to_demonstrate"][0]["transition"] == "left->corner"
    assert rounds[0]["seed"] != rounds[1]["seed"]  # new cells every round


def test_plan_and_draw_with_an_execution_record(tmp_path: Path) -> None:
    record = ExecutionRecord(tmp_path / "corner.executions.jsonl")
    _failures(record, 6)
    runner = CliRunner()
    plain = json.loads(runner.invoke(app, ["plan", str(TASK), "--json"]).stdout)
    words = ["--executions", str(record.path), "-w", "executed=10"]
    learned = json.loads(runner.invoke(app, ["plan", str(TASK), "--json", *words]).stdout)
    assert plain["path"] == ["free", "left", "corner"]
    assert learned["path"] == ["free", "bottom", "corner"]
    drawn = runner.invoke(app, ["draw", str(TASK), "-o", str(tmp_path / "p.dot"), *words])
    assert drawn.exit_code == 0, drawn.output
    dot = (tmp_path / "p.dot").read_text()
    runner.invoke(app, ["draw", str(TASK), "-o", str(tmp_path / "q.dot")])
    assert dot != (tmp_path / "q.dot").read_text()  # the highlighted path moved
    missing = runner.invoke(app, ["plan", str(TASK), "--executions", str(tmp_path / "no.jsonl")])
    assert missing.exit_code == 2 and "no such execution record" in missing.output


def test_hds_refine_from_the_cli(tmp_path: Path) -> None:
    record = tmp_path / "spindle.executions.jsonl"
    words = ["refine", "spindle", "--rounds", "1", "--trials", "1", "--executions", str(record)]
    plot = tmp_path / "rounds.png"
    result = CliRunner().invoke(
        app, [*words, "-d", "reliable", "--json", "--workers", "1", "--plot", str(plot)]
    )
    assert result.exit_code == 0, result.output
    assert plot.read_bytes()[:4] == b"\x89PNG"
    assert json.loads(plot.with_suffix(".json").read_text())["rounds"][0]["trials"] == 1
    data = json.loads(result.stdout)
    [first] = data["rounds"]
    assert {"round", "path", "successes", "trials", "mean_time_s", "demonstrations_added"} <= set(
        first
    )
    assert first["trials"] == 1 and first["attempts_added"] == len(record.read_text().splitlines())
    record.write_text('{"format": "hds-executions"}\n')
    bad = CliRunner().invoke(app, words)
    assert bad.exit_code == 2 and f"{record}:1:1: not an execution entry" in bad.output


def test_hds_db_shows_what_the_robot_did(tmp_path: Path) -> None:
    record = ExecutionRecord(tmp_path / "corner.executions.jsonl")
    record.append(
        [
            Entry(Attempt("left", "corner", "elsewhere", "bottom", 1.0), "toy", 0, 1),
            Entry(Attempt("left", "corner", "completed", None, 2.0), "toy", 0, 2),
        ]
    )
    words = ["db", str(TASK), "--executions", str(record.path), "-w", "executed_time=1"]
    result = CliRunner().invoke(app, [*words, "--json"])
    assert result.exit_code == 0, result.output
    rows = {(r["from"], r["to"]): r for r in json.loads(result.stdout)["transitions"]}
    left = rows["left", "corner"]
    assert (left["s"], left["f"], left["landed"]) == (1, 1, {"bottom": 1})
    assert left["terms"]["executed_time"] == pytest.approx((2 * left["T"] + 2.0) / 3)
    table = CliRunner().invoke(app, words)
    assert table.exit_code == 0 and "bottom×1" in table.stdout, table.output
    missing = CliRunner().invoke(app, ["db", str(TASK), "--executions", str(tmp_path / "no")])
    assert missing.exit_code == 2 and "no such execution record" in missing.output


POCKET = Path(__file__).resolve().parent / "data" / "refine" / "wall_then_pocket.yaml"
SLIDE_OVER_THE_EDGE = ["1·elsewhere", 2, 3, 5]


def test_a_slide_over_the_pocket_edge_is_completed_and_refinement_keeps_it(
    tmp_path: Path,
) -> None:
    """A newcomer's block pushed along a plate's face until it drops into a pocket: the reliable
    plan follows the slide over the pocket's edge (``slide-then-drop``), whose contacts are
    broken before the pocket's are made, so the part is free for a moment on the way. The
    contact-driven DEC takes that free moment as on the way of the event (it lies between the
    two formations) and completes the route every time, and refinement keeps it. (Taken as an
    unexpected event, the route failed half its trials or more and refinement left it.)"""
    import shutil

    task = tmp_path / "wall_then_pocket.yaml"
    shutil.copy(POCKET, task)
    recorded = CliRunner().invoke(app, ["demonstrate", str(task), "--all"])
    assert recorded.exit_code == 0, recorded.output
    words = ["refine", str(task), "--rounds", "2", "--trials", "10", "--workers", "2", "--json"]
    result = CliRunner().invoke(app, words)
    assert result.exit_code == 0, result.output
    rounds = json.loads(result.stdout)["rounds"]
    assert [r["path"] for r in rounds] == [SLIDE_OVER_THE_EDGE] * 2
    assert [r["successes"] for r in rounds] == [10, 10]


def test_landings_no_demonstration_leaves_are_named_for_a_demonstration() -> None:
    outcomes = {
        ("free", "left"): TransitionOutcomes(0, 3, 0.0, {"top": 2, "bottom": 1}),
        ("left", "corner"): TransitionOutcomes(1, 1, 2.0, {"top": 1}),
    }
    demonstrated = {("free", "left"): 2, ("left", "corner"): 2, ("bottom", "corner"): 1}
    stranded = stranded_landings(["free", "left", "corner"], outcomes, demonstrated)
    # bottom → corner was demonstrated, so a landing there can be replanned from; top cannot
    assert stranded == [{"state": "top", "landed": 3, "from": ["free->left", "left->corner"]}]
    assert stranded_landings([], outcomes, demonstrated) == []
