"""How the event path planner ξ scales: next-event tables versus per-query Dijkstra.

For random automata of 10^3 … 10^6 demonstrated transitions (mean out-degree 10) this prints:

- prepare: building the planner (cost terms, weighted edge costs, reversed sparse graph) plus the
  next-event table for one goal (one Dijkstra search on the reversed graph);
- query: one replanning lookup ``planner.next_event(state, goal)``, averaged over many states;
- path: one whole plan ``planner.plan(state, goal)`` (lookup walk plus the contract checks);
- baseline: ``networkx.dijkstra_path`` from the state to the goal per query, on the same graph
  and weights, measured in the same run; and the ratio baseline / query.

Goals (issue 2): 10^6 transitions prepared in under 1 s, a query under 20 µs, and at least
1000x faster per event than the per-query baseline.

    python benchmarks/plan_scaling.py [--sizes 1000 10000 100000 1000000] [--seed 7]
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import time

import networkx as nx
import numpy as np
import scipy

from hds import Automaton, ContactFormation, DemonstrationDatabase, LeastCostPlanner, State
from hds.planning import resolve_weights

MEAN_OUT_DEGREE = 10
LOOKUP_QUERIES = 100_000


def random_task(
    transitions: int, rng: np.random.Generator
) -> tuple[Automaton, DemonstrationDatabase]:
    """A random automaton whose every arc was demonstrated 1–5 times."""
    n = max(2, transitions // MEAN_OUT_DEGREE)
    sources = rng.integers(0, n, size=transitions * 2)
    targets = rng.integers(0, n, size=transitions * 2)
    keep = sources != targets
    pairs = np.unique(np.stack([sources[keep], targets[keep]], axis=1), axis=0)
    pairs = pairs[rng.permutation(len(pairs))[:transitions]]
    arcs = [(int(s), int(t)) for s, t in pairs]
    dof = rng.integers(0, 4, size=n)
    states = [State(i, ContactFormation.of([("v", i)]), int(dof[i])) for i in range(n)]
    automaton = Automaton(states, arcs)
    out_degree = np.bincount(pairs[:, 0], minlength=n)
    database = DemonstrationDatabase(
        arcs,
        rng.integers(1, 6, size=len(arcs)),
        rng.uniform(0.2, 5.0, size=len(arcs)),
        dof[pairs[:, 0]],
        out_degree[pairs[:, 0]],
    )
    return automaton, database


def measure(transitions: int, seed: int, baseline_queries: int) -> dict[str, float]:
    rng = np.random.default_rng(seed)
    started = time.perf_counter()
    automaton, database = random_task(transitions, rng)
    setup_s = time.perf_counter() - started
    weights = resolve_weights({}, None, {"time": 10.0})
    goal = 0

    started = time.perf_counter()
    planner = LeastCostPlanner(automaton, database, weights)
    planner.table(goal)
    prepare_s = time.perf_counter() - started

    states = [
        s
        for s in rng.choice(len(database.states), size=LOOKUP_QUERIES)
        if np.isfinite(planner.table(goal).cost_to_go[s])
    ]
    states = [database.states[i] for i in states if database.states[i] != goal]
    started = time.perf_counter()
    for state in states:
        planner.next_event(state, goal)
    query_s = (time.perf_counter() - started) / len(states)

    few = states[: min(len(states), 2000)]
    started = time.perf_counter()
    for state in few:
        planner.plan(state, goal)
    path_s = (time.perf_counter() - started) / len(few)

    graph = nx.DiGraph()
    graph.add_weighted_edges_from(
        (s, t, c)
        for (s, t), c in zip(database.transitions, planner.edge_cost.tolist(), strict=True)
    )
    probe = states[:baseline_queries]
    started = time.perf_counter()
    for state in probe:
        expected = nx.dijkstra_path(graph, state, goal, weight="weight")
    baseline_s = (time.perf_counter() - started) / len(probe)
    ours = planner.plan(probe[-1], goal)
    cost = nx.path_weight(graph, expected, weight="weight")
    if abs(ours.cost - cost) > 1e-6 * max(1.0, cost):
        raise SystemExit(f"planner and baseline disagree: {ours.cost} vs {cost}")
    return {
        "transitions": len(database),
        "states": len(automaton),
        "setup_s": setup_s,
        "prepare_s": prepare_s,
        "query_us": query_s * 1e6,
        "path_us": path_s * 1e6,
        "baseline_ms": baseline_s * 1e3,
        "ratio": baseline_s / query_s,
        "baseline_queries": len(probe),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1_000, 10_000, 100_000, 1_000_000])
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--baseline-queries", type=int, default=10)
    args = parser.parse_args()
    print(
        f"date: {datetime.date.today()}  machine: {platform.machine()}, {os.cpu_count()} "
        f"cores, {platform.system()} {platform.release()}"
    )
    print(
        f"python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
        f"networkx {nx.__version__}; seed {args.seed}; weights time=10, others 1"
    )
    header = (
        f"{'transitions':>12} {'states':>8} {'setup s':>8} {'prepare s':>10} "
        f"{'query µs':>9} {'path µs':>8} {'baseline ms':>12} {'baseline/query':>15}"
    )
    print(header)
    for size in args.sizes:
        row = measure(size, args.seed, args.baseline_queries)
        print(
            f"{row['transitions']:>12,} {row['states']:>8,} {row['setup_s']:>8.2f} "
            f"{row['prepare_s']:>10.3f} {row['query_us']:>9.2f} {row['path_us']:>8.1f} "
            f"{row['baseline_ms']:>12.2f} {row['ratio']:>14,.0f}x"
        )


if __name__ == "__main__":
    main()
