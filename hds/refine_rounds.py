"""The fourth step of programming by demonstration (paper 2, §II.D), refinement: the robot's
own executions improve the plan. Each round plans with the demonstrations *and* the execution
record (the ``executed`` cost term of ξ), runs the plan through a plugin's ``run`` hook,
appends every attempted transition to the record, and reports what changed; the transitions
of the plan the robot fails most and knows least of are the ones to demonstrate again, and a
plugin's demonstrator (:mod:`hds.demonstrations_on_demand`) can record them for the next round.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import networkx as nx
import numpy as np

from hds.automaton import Automaton, Transition
from hds.context import Attempt
from hds.demonstrations_on_demand import Demonstrator
from hds.executions import Entry, ExecutionRecord, TransitionOutcomes, attempt_outcomes
from hds.experiments import Runner
from hds.planning.costs import completion_posterior, executed_cost
from hds.plugins import Run, RunRequest

EXECUTED_WEIGHT = 30.0
"""The weight of the ``executed`` term when the request names none. The term is a log ratio
of completion probabilities (``ln 2 = 0.69`` for a transition the robot completes half as
often as its demonstrations promised), while one more transition on a path costs about 10–40
in the paper's terms under the shipped dispositions: at 30, halving a transition's success
outweighs a detour of one transition. Measured on block-in-corner with a poor demonstration
(35 % success): weight 10 kept it for three rounds, 30 left it after one."""


def round_seed(seed: int, round_: int) -> int:
    """The cells of round ``round_``: new cells every round, the same for the same seed."""
    return int(np.random.SeedSequence([seed, 7919, round_]).generate_state(1)[0] % 2**31)


def entries_of(result: Mapping[str, Any], dec: str, round_: int | None) -> list[Entry]:
    """The execution-record entries of a run hook's result (its ``trial_attempts``)."""
    return [
        Entry(Attempt(**attempt), dec, int(result.get("seed", 0)), int(trial["cell_seed"]), round_)
        for trial in result.get("trial_attempts", [])
        for attempt in trial["attempts"]
    ]


def _path_transitions(path: Sequence[Any]) -> list[Transition]:
    return list(itertools.pairwise(path))


def refine(
    run: Run,
    request: RunRequest,
    runner: Runner,
    automaton: Automaton,
    demonstrated: Mapping[Transition, int],
    rounds: int,
    demonstrator: Demonstrator | None = None,
) -> list[dict[str, Any]]:
    """``rounds`` rounds of plan → execute ``request.trials`` trials → record → replan, with the
    execution record ``request.executions`` (created beside the task file when None); one
    report per round: the path, successes, mean time, the attempts added, the transitions of
    the path whose record changed, and the transitions to demonstrate again. With a
    ``demonstrator`` those are demonstrated after the round and learned from the next round
    on (``demonstrations_added``, ``demonstrated``)."""
    record = ExecutionRecord(request.executions or ExecutionRecord.beside(request.task_file).path)
    entries = record.read(automaton)  # one of another automaton: a located error before any trial
    weights = {"executed": EXECUTED_WEIGHT, **request.weights}
    demonstrated = dict(demonstrated)
    reports = []
    for round_ in range(rounds):
        before = attempt_outcomes(entries)
        seed = round_seed(request.seed, round_)
        planned = replace(request, seed=seed, weights=weights, executions=record.path)
        result = run(planned, runner)
        new = entries_of(result, str(result.get("dec", request.dec)), round_)
        appended = record.append(new)
        entries += new
        after = attempt_outcomes(entries)
        path = list(result["path"])
        changed = []
        for i, j in _path_transitions(path):
            if after.get((i, j)) != before.get((i, j)):
                outcome = after[i, j]
                completed, failed = outcome.counts
                cost = executed_cost(demonstrated.get((i, j), 0), completed, failed)
                changed.append(
                    {
                        "transition": f"{i}->{j}",
                        "completed": completed,
                        "failed": failed,
                        "executed_cost": round(float(cost), 3),
                        "landed": {str(k): n for k, n in outcome.landed.items()},
                    }
                )
        asks = demonstrations_to_ask(path, after, demonstrated)
        added = []
        if demonstrator is not None and asks and round_ < rounds - 1:
            added = demonstrator([(a["source"], a["target"]) for a in asks], round_)
            for demo in added:
                for step in _path_transitions(demo.path):
                    demonstrated[step] = demonstrated.get(step, 0) + 1
            request = replace(
                request, demonstrations=(*request.demonstrations, *(d.log for d in added))
            )
        reports.append(
            {
                "round": round_,
                "dec": result.get("dec", request.dec),
                "seed": seed,
                "path": path,
                "demonstrations": result.get("demonstrations"),
                "successes": int(result["successes"]),
                "trials": int(result["trials"]),
                "mean_time_s": result.get("mean_time_s"),
                "failures": result.get("failures", {}),
                "attempts_added": appended,
                "changed": changed,
                "ask_to_demonstrate": asks,
                "stranded": stranded_landings(path, after, demonstrated),
                "demonstrations_added": len(added),
                "demonstrated": [
                    {
                        "transition": f"{d.asked[0]}->{d.asked[1]}",
                        "strategy": d.strategy,
                        "seed": d.seed,
                        "log": str(d.log),
                        "path": list(d.path),
                    }
                    for d in added
                ],
            }
        )
    return reports


def stranded_landings(
    path: Sequence[Any],
    outcomes: Mapping[Transition, TransitionOutcomes],
    demonstrated: Mapping[Transition, int],
) -> list[dict[str, Any]]:
    """The states the robot's failures on ``path`` landed in (the observed i → k) from which no
    demonstrated transitions lead to the path's goal: replanning from there has nothing to plan
    with, so a demonstration from that state is what would let it go on. Most landings first."""
    if not path:
        return []
    graph = nx.DiGraph(list(demonstrated))
    goal = path[-1]
    landed: dict[Any, tuple[int, list[str]]] = {}
    for i, j in _path_transitions(path):
        for state, count in outcomes.get((i, j), TransitionOutcomes()).landed.items():
            total, sources = landed.get(state, (0, []))
            landed[state] = (total + count, [*sources, f"{i}->{j}"])
    reaches = nx.ancestors(graph, goal) if goal in graph else set()
    stranded = [
        {"state": state, "landed": total, "from": sources}
        for state, (total, sources) in landed.items()
        if state != goal and state not in reaches
    ]
    return sorted(stranded, key=lambda item: -int(item["landed"]))


def demonstrations_to_ask(
    path: Sequence[Any],
    counts: Mapping[Transition, TransitionOutcomes],
    demonstrated: Mapping[Transition, int],
    limit: int = 2,
) -> list[dict[str, Any]]:
    """The transitions of ``path`` the robot fails: the lowest posterior success first, the
    thinnest evidence (demonstrations + attempts) breaking ties; ``limit`` at most, and only
    those it failed at least once."""
    scored: list[tuple[float, int, str, Transition, int, int, int]] = []
    for i, j in _path_transitions(path):
        completed, failed = counts.get((i, j), TransitionOutcomes()).counts
        if not failed:
            continue
        demos = demonstrated.get((i, j), 0)
        success = float(completion_posterior(demos, completed, failed))
        evidence = demos + completed + failed
        scored.append((success, evidence, f"{i}->{j}", (i, j), completed, failed, demos))
    scored.sort(key=lambda row: row[:3])
    return [
        {
            "transition": name,
            "source": transition[0],
            "target": transition[1],
            "robot_completed": completed,
            "robot_failed": failed,
            "demonstrations": demos,
            "posterior_success": round(success, 3),
        }
        for success, _, name, transition, completed, failed, demos in scored[:limit]
    ]


def plot_rounds(result: Mapping[str, Any], path: Path) -> Path:
    """Success per round (bars) and mean time of the successes (line), as a PNG."""

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hds.figures import write_png

    reports = result["rounds"]
    rounds = [r["round"] for r in reports]
    rates = [100 * r["successes"] / r["trials"] for r in reports]
    figure, axes = plt.subplots(figsize=(6, 4))
    axes.bar(rounds, rates, color="#4a7fc1")
    for x, rate, r in zip(rounds, rates, reports, strict=True):
        axes.text(x, rate + 2, f"{r['successes']}/{r['trials']}", ha="center")
    axes.set_xticks(rounds)
    axes.set_xlabel("round")
    axes.set_ylabel("success (%)")
    axes.set_ylim(0, 112)
    times = [r["mean_time_s"] for r in reports]
    if any(t is not None for t in times):
        twin = axes.twinx()
        twin.plot(rounds, [np.nan if t is None else t for t in times], "o-", color="#e8913a")
        twin.set_ylim(0, 1.25 * max(t for t in times if t is not None))
        twin.set_ylabel("mean time of successes (s)", color="#e8913a")
    weights = ", ".join(f"{k}={v:g}" for k, v in result.get("weights", {}).items())
    axes.set_title(
        f"{result['task']}: refinement, {result['dec']} DEC, disposition "
        f"{result['disposition']}\n({weights} over it)",
        fontsize=10,
    )
    figure.tight_layout()
    return write_png(figure, path, 110)
