"""How the event path planner ξ scales: next-event tables versus per-query Dijkstra.

For random automata of 10^3 … 10^6 demonstrated transitions (mean out-degree 10) this prints:

- setup: building the :class:`Automaton` and the :class:`DemonstrationDatabase` from the states
  and index arrays (what ``Automaton.from_indices`` and ``IndexedTransitions`` are for; the
  list of :class:`State` objects is made before the clock starts, like the baselines' arrays);
- prepare: building the planner (cost terms, weighted edge costs, reversed sparse graph) plus the
  next-event table for one goal (one Dijkstra search on the reversed graph);
- end to end: setup + prepare, against the same job done two other ways on the same arrays and
  edge costs, in the same run: networkx (build the reversed DiGraph, one single-source Dijkstra
  from the goal) and raw SciPy csgraph (build the sparse matrix, one Dijkstra);
- query: one replanning lookup ``planner.next_event(state, goal)``, averaged over many states;
- path: one whole plan ``planner.plan(state, goal)`` (lookup walk plus the contract checks);
- baseline: ``networkx.dijkstra_path`` from the state to the goal per query, on the same graph
  and weights, measured in the same run; and the ratio baseline / query.

Goals (issue 2): 10^6 transitions prepared in under 1 s, a query under 20 µs, and at least
1000x faster per event than the per-query baseline. Goal (issue 14): setup + prepare ≤ 1 s at
10^6 transitions, ≥ 10x faster end to end than networkx.

    python benchmarks/plan_scaling.py [--sizes 1000 10000 100000 1000000] [--seed 7]
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass

import networkx as nx
import numpy as np
import scipy
import scipy.sparse as sp
from bench_header import machine_line
from numpy.typing import NDArray
from scipy.sparse.csgraph import dijkstra

from hds import Automaton, ContactFormation, DemonstrationDatabase, LeastCostPlanner, State
from hds.planning import resolve_weights
from hds.planning.database import IndexedTransitions

MEAN_OUT_DEGREE = 10
LOOKUP_QUERIES = 100_000


@dataclass(frozen=True)
class RandomTask:
    """A random automaton whose every arc was demonstrated 1–5 times: its states (made before
    the clock starts, as a user's are) and arrays of arcs and demonstration measures."""

    states: list[State]
    sources: NDArray[np.int64]
    targets: NDArray[np.int64]
    count: NDArray[np.int64]
    mean_duration_s: NDArray[np.float64]


def random_task(transitions: int, rng: np.random.Generator) -> RandomTask:
    n = max(2, transitions // MEAN_OUT_DEGREE)
    sources = rng.integers(0, n, size=transitions * 2)
    targets = rng.integers(0, n, size=transitions * 2)
    keep = sources != targets
    pairs = np.unique(np.stack([sources[keep], targets[keep]], axis=1), axis=0)
    pairs = pairs[rng.permutation(len(pairs))[:transitions]]
    dof = rng.integers(0, 4, size=n)
    states = [State(i, ContactFormation.of([("v", i)]), int(dof[i])) for i in range(n)]
    return RandomTask(
        states,
        pairs[:, 0].astype(np.int64),
        pairs[:, 1].astype(np.int64),
        rng.integers(1, 6, size=len(pairs)),
        rng.uniform(0.2, 5.0, size=len(pairs)),
    )


def build(task: RandomTask) -> tuple[Automaton, DemonstrationDatabase]:
    """The automaton and its database, from the states and the arrays."""
    automaton = Automaton.from_indices(task.states, task.sources, task.targets)
    database = DemonstrationDatabase(
        IndexedTransitions(automaton.ids, task.sources, task.targets),
        task.count,
        task.mean_duration_s,
        automaton.dof[task.sources],
        automaton.out_degrees[task.sources],
    )
    return automaton, database


def end_to_end_baselines(
    task: RandomTask, edge_cost: NDArray[np.float64], goal: int
) -> tuple[float, float, NDArray[np.float64]]:
    """Seconds for networkx and for raw csgraph from the arrays and costs to every state's
    cost to go; and csgraph's costs, to check ours against."""
    started = time.perf_counter()
    reversed_graph = nx.DiGraph()
    reversed_graph.add_nodes_from(range(len(task.states)))
    reversed_graph.add_weighted_edges_from(
        zip(task.targets.tolist(), task.sources.tolist(), edge_cost.tolist(), strict=True)
    )
    nx.single_source_dijkstra(reversed_graph, goal)
    networkx_s = time.perf_counter() - started
    started = time.perf_counter()
    matrix = sp.csr_array((edge_cost, (task.targets, task.sources)), shape=(len(task.states),) * 2)
    costs = dijkstra(matrix, directed=True, indices=goal)
    csgraph_s = time.perf_counter() - started
    return networkx_s, csgraph_s, costs


def measure(transitions: int, seed: int, baseline_queries: int) -> dict[str, float]:
    rng = np.random.default_rng(seed)
    task = random_task(transitions, rng)
    started = time.perf_counter()
    automaton, database = build(task)
    setup_s = time.perf_counter() - started
    weights = resolve_weights({}, None, {"time": 10.0})
    goal = 0

    started = time.perf_counter()
    planner = LeastCostPlanner(automaton, database, weights)
    planner.table(goal)
    prepare_s = time.perf_counter() - started
    networkx_s, csgraph_s, costs = end_to_end_baselines(task, planner.edge_cost, goal)
    by_automaton_index = costs[np.asarray(database.states, dtype=np.int64)]
    if not np.allclose(planner.table(goal).cost_to_go, by_automaton_index):
        raise SystemExit("planner and csgraph disagree on the costs to go")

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
        "networkx_s": networkx_s,
        "csgraph_s": csgraph_s,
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
    print(machine_line())
    print(
        f"numpy {np.__version__}, scipy {scipy.__version__}, "
        f"networkx {nx.__version__}; seed {args.seed}; weights time=10, others 1"
    )
    header = (
        f"{'transitions':>12} {'states':>8} {'setup s':>8} {'prepare s':>10} {'end-to-end s':>13}"
        f" {'networkx s':>11} {'nx/ours':>8} {'csgraph s':>10} {'ours/csg':>9} "
        f"{'query µs':>9} {'path µs':>8} {'baseline ms':>12} {'baseline/query':>15}"
    )
    print(header)
    for size in args.sizes:
        row = measure(size, args.seed, args.baseline_queries)
        ours = row["setup_s"] + row["prepare_s"]
        print(
            f"{row['transitions']:>12,} {row['states']:>8,} {row['setup_s']:>8.3f} "
            f"{row['prepare_s']:>10.3f} {ours:>13.3f} {row['networkx_s']:>11.3f} "
            f"{row['networkx_s'] / ours:>7.1f}x {row['csgraph_s']:>10.3f} "
            f"{ours / row['csgraph_s']:>8.1f}x {row['query_us']:>9.2f} {row['path_us']:>8.1f} "
            f"{row['baseline_ms']:>12.2f} {row['ratio']:>14,.0f}x"
        )


if __name__ == "__main__":
    main()
