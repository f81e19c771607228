"""The least-cost planner ξ: the paper's selections, brute-force optimality, replanning lookups."""

from __future__ import annotations

import itertools
from pathlib import Path

import networkx as nx
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hds import (
    Automaton,
    ContactFormation,
    DemonstrationDatabase,
    LeastCostPlanner,
    NoPathError,
    State,
    read_task,
    resolve_weights,
)
from hds.errors import MappingContractError, UnknownNameError, UsageError
from hds.planning import EventPath, EventPathPlanner, parse_weight_options
from hds.planning.costs import CostTerm, cost_term_names, unregister_cost_term

PAPER_FIGURE_6 = {
    "balanced": (2, 5, 6, 7, 8, 54, 47, 1),
    "fast": (2, 5, 6, 7, 8, 54, 47, 1),
    "short": (2, 21, 27, 8, 54, 47, 1),
    "familiar": (2, 21, 27, 8, 54, 47, 1),
    "reliable": (2, 21, 29, 28, 9, 65, 60, 55, 54, 47, 1),
}


@pytest.mark.parametrize(("disposition", "expected"), PAPER_FIGURE_6.items())
def test_dispositions_select_the_papers_paths(
    spindle_file: Path, disposition: str, expected: tuple[int, ...]
) -> None:
    spec = read_task(spindle_file)
    planner = LeastCostPlanner.for_spec(spec, resolve_weights(spec.dispositions, disposition))
    path = planner.plan(spec.start, spec.goal)
    assert path.states == expected
    assert path.states not in {tuple(demo.path) for demo in spec.demonstrations}
    assert path.cost == pytest.approx(sum(step.cost for step in path.steps))


def test_cost_breakdown_follows_equation_1(spindle_file: Path) -> None:
    spec = read_task(spindle_file)
    weights = resolve_weights(spec.dispositions, "fast")
    step = LeastCostPlanner.for_spec(spec, weights).plan(2, 1).steps[0]
    # 2 -> 5: N = 2 of N_max = 3, T = (1.1 + 1.0) / 2, A_2 = 3, S_2 = 5
    assert step.terms == pytest.approx(
        {"count": 2.0, "time": 1.05, "reliability": 16.0, "length": 1.0}
    )
    assert step.cost == pytest.approx(2.0 + 10 * 1.05 + 16.0 + 1.0)


def test_next_event_is_a_table_lookup_from_every_state(spindle_file: Path) -> None:
    spec = read_task(spindle_file)
    planner = LeastCostPlanner.for_spec(spec, resolve_weights(spec.dispositions, "reliable"))
    for state in planner.database.states:
        if state == spec.goal:
            assert planner.next_event(state, spec.goal) is None
            continue
        path = planner.plan(state, spec.goal)
        assert planner.next_event(state, spec.goal) == path.next_event
        assert planner.cost_to_go(state, spec.goal) == pytest.approx(path.cost)
    assert len(planner._tables) == 1  # one search served every query


def test_unreachable_goal_raises_no_path(spindle_file: Path) -> None:
    spec = read_task(spindle_file)
    planner = LeastCostPlanner.for_spec(spec, resolve_weights(spec.dispositions))
    with pytest.raises(NoPathError, match="cannot be reached from 1"):
        planner.plan(1, 2)
    with pytest.raises(NoPathError):
        planner.next_event(3, 1)  # 3 was never demonstrated
    assert planner.plan(1, 1).states == (1,)


def test_weights_resolution_and_errors() -> None:
    dispositions = {"fast": {"time": 10.0}}
    assert resolve_weights(dispositions, "fast", {"count": 0.5}) == {
        "count": 0.5,
        "time": 10.0,
        "reliability": 1.0,
        "length": 1.0,
    }
    with pytest.raises(UnknownNameError, match="did you mean 'fast'"):
        resolve_weights(dispositions, "fsat")
    with pytest.raises(UnknownNameError, match="did you mean 'time'"):
        resolve_weights(dispositions, None, {"tim": 1.0})
    for weight in (-1.0, 1e308, float("nan")):
        with pytest.raises(UsageError, match="a number from 0 to 1e"):
            resolve_weights(dispositions, None, {"time": weight})
    assert parse_weight_options(["time=10", "count = 2"]) == {"time": 10.0, "count": 2.0}
    for bad in ("time", "=3", "time=fast"):
        with pytest.raises(UsageError):
            parse_weight_options([bad])


def test_a_user_cost_term_plugs_in_by_subclassing(spindle_file: Path) -> None:
    class Constraint(CostTerm, name="constraint"):
        """Prefer leaving well-constrained states: Cc_ij = A_i."""

        def cost(self, record, database) -> float:
            return float(record.source_dof)

    try:
        assert "constraint" in cost_term_names()
        spec = read_task(spindle_file)
        weights = resolve_weights(spec.dispositions, None, {"constraint": 100.0})
        path = LeastCostPlanner.for_spec(spec, weights).plan(2, 1)
        assert path.steps[0].terms["constraint"] == 3.0
        database = DemonstrationDatabase.from_spec(spec)
        graph = nx.DiGraph()
        for record in database.records():  # equation 1 by hand, plus 100 * A_i
            cost = (database.max_count - record.count + 1) + record.mean_duration_s
            cost += record.reliability + 1 + 1 + 100 * record.source_dof
            graph.add_edge(record.source, record.target, weight=cost)
        assert path.cost == pytest.approx(nx.dijkstra_path_length(graph, 2, 1))
    finally:
        unregister_cost_term("constraint")
    assert "constraint" not in cost_term_names()


def test_a_bad_cost_term_is_reported() -> None:
    class Broken(CostTerm, name="broken"):
        def cost(self, record, database) -> float:
            return -1.0

    try:
        automaton = Automaton(
            [State(1, ContactFormation.free(), 1), State(2, ContactFormation.of([("a", 1)]), 0)],
            [(1, 2)],
        )
        database = DemonstrationDatabase.from_demonstrations(automaton, [([1, 2], [1.0])])
        with pytest.raises(MappingContractError, match="'broken' must give one finite cost"):
            LeastCostPlanner(automaton, database, {"broken": 1.0})
    finally:
        unregister_cost_term("broken")


def test_planner_contract_is_checked() -> None:
    automaton = Automaton(
        [State(1, ContactFormation.free(), 1), State(2, ContactFormation.of([("a", 1)]), 0)],
        [(1, 2)],
    )

    class Teleport(EventPathPlanner):
        def search(self, start, goal):
            return EventPath((start, 3, goal))

    class Sloppy(EventPathPlanner):
        def search(self, start, goal):
            return [start, goal]

    with pytest.raises(MappingContractError, match="not a transition"):
        Teleport(automaton).plan(1, 2)
    with pytest.raises(MappingContractError, match="must return an EventPath or None, not list"):
        Sloppy(automaton).plan(1, 2)


@st.composite
def random_tasks(draw: st.DrawFn) -> tuple[Automaton, DemonstrationDatabase, dict[str, float]]:
    n = draw(st.integers(2, 7))
    arcs = draw(
        st.sets(
            st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)).filter(
                lambda arc: arc[0] != arc[1]
            ),
            max_size=n * (n - 1),
        )
    )
    states = [State(i, ContactFormation.of([("v", i)]), draw(st.integers(0, 3))) for i in range(n)]
    automaton = Automaton(states, arcs)
    demonstrations = []
    for _ in range(draw(st.integers(0, 5))):
        path = [draw(st.integers(0, n - 1))]
        for _ in range(draw(st.integers(0, 6))):
            successors = sorted(automaton.successors(path[-1]))
            if not successors:
                break
            path.append(draw(st.sampled_from(successors)))
        if len(path) > 1:
            durations = [draw(st.floats(0.01, 20.0)) for _ in path[1:]]
            demonstrations.append((path, durations))
    database = DemonstrationDatabase.from_demonstrations(automaton, demonstrations)
    weight = st.floats(0.0, 10.0)
    weights = {term: draw(weight) for term in ("count", "time", "reliability", "length")}
    return automaton, database, weights


@settings(max_examples=300, deadline=None)
@given(random_tasks(), st.data())
def test_planner_equals_brute_force_optimum(task, data) -> None:
    automaton, database, weights = task
    planner = LeastCostPlanner(automaton, database, weights)
    costs = planner.transition_costs()
    graph = nx.DiGraph(list(costs))
    start = data.draw(st.integers(0, len(automaton) - 1))
    goal = data.draw(st.integers(0, len(automaton) - 1))
    if start == goal:
        assert planner.plan(start, goal).cost == 0.0
        return
    candidates = (
        list(nx.all_simple_paths(graph, start, goal)) if start in graph and goal in graph else []
    )
    if not candidates:
        with pytest.raises(NoPathError):
            planner.plan(start, goal)
        return
    best = min(sum(costs[arc] for arc in itertools.pairwise(path)) for path in candidates)
    path = planner.plan(start, goal)
    assert path.cost == pytest.approx(best, rel=1e-9, abs=1e-9)
    assert sum(costs[arc] for arc in path.events) == pytest.approx(best, rel=1e-9, abs=1e-9)
    assert planner.next_event(start, goal) == path.next_event
