"""Pictures of the automaton: DOT text for Graphviz users and PNG/SVG/PDF through matplotlib.

States are laid out in layers by their event distance from the start state, left to right, so a
planned path reads from left to right; it is drawn thick and red. Demonstrated transitions are
solid, the automaton's other arcs thin and dashed.
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import networkx as nx

from hds.automaton import Automaton, StateId, Transition
from hds.figures import write_figure
from hds.io import write_atomic

PATH_COLOUR = "#d62728"
DEMONSTRATED_COLOUR = "#4d4d4d"
OTHER_COLOUR = "#b0b0b0"
STATE_COLOUR = "#e8eef7"
RASTER_DPI = 150


def _escaped(text: object) -> str:
    """Text for inside a DOT string: backslashes, quotes and line breaks escaped, so that an id
    or a label can never end the string (no injected statements)."""
    return str(text).replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")


def _quote(text: object) -> str:
    return f'"{_escaped(text)}"'


def to_dot(
    automaton: Automaton,
    *,
    path: Sequence[StateId] = (),
    demonstrated: Collection[Transition] = (),
    title: str | None = None,
) -> str:
    """The automaton as a Graphviz digraph, the path highlighted."""
    on_path = set(itertools.pairwise(path))
    demonstrated = set(demonstrated)
    lines = ["digraph automaton {", "  rankdir=LR;", "  node [shape=ellipse, fontsize=10];"]
    if title:
        lines.append(f"  label={_quote(title)}; labelloc=t;")
    for state in automaton:
        label = f"{_escaped(state.id)}\\n{_escaped(state.formation)}"
        style = f', style=filled, fillcolor="{STATE_COLOUR}"'
        if state.id in path:
            style = f', style="filled,bold", fillcolor="{STATE_COLOUR}", color="{PATH_COLOUR}"'
        lines.append(f'  {_quote(state.id)} [label="{label}"{style}];')
    for source, target in automaton.transitions:
        if (source, target) in on_path:
            attrs = f'color="{PATH_COLOUR}", penwidth=2.5'
        elif (source, target) in demonstrated:
            attrs = f'color="{DEMONSTRATED_COLOUR}"'
        else:
            attrs = f'color="{OTHER_COLOUR}", style=dashed'
        lines.append(f"  {_quote(source)} -> {_quote(target)} [{attrs}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def layered_layout(automaton: Automaton, start: StateId) -> dict[StateId, tuple[float, float]]:
    """Positions: x = event distance from ``start``, y ordered to limit crossings."""
    return _layered(automaton.graph, start)


def _layered(graph: nx.DiGraph[Any], start: object) -> dict[Any, tuple[float, float]]:
    """:func:`layered_layout` of any directed graph (nodes ``start`` does not reach last)."""
    layers = [list(layer) for layer in nx.bfs_layers(graph, [start])]
    reached = {node for layer in layers for node in layer}
    rest = [node for node in graph.nodes if node not in reached]
    if rest:
        layers.append(rest)
    position: dict[Any, tuple[float, float]] = {}
    for x, layer in enumerate(layers):

        def barycentre(node: object) -> float:
            ys = [position[p][1] for p in graph.predecessors(node) if p in position]
            return sum(ys) / len(ys) if ys else 0.0

        ordered = sorted(layer, key=barycentre) if x else layer
        height = len(ordered) - 1
        for rank, node in enumerate(ordered):
            position[node] = (float(x), rank - height / 2)
    return position


@dataclass(frozen=True)
class AutomatonView:
    """What :func:`draw` draws: a graph, its start node, the path and the demonstrated arcs;
    the automaton itself or its refined states folded (:meth:`of`)."""

    graph: nx.DiGraph[Any]
    start: Any
    path: tuple[Any, ...]
    demonstrated: frozenset[tuple[Any, Any]]

    @classmethod
    def of(
        cls,
        automaton: Automaton,
        start: StateId,
        path: Sequence[StateId] = (),
        demonstrated: Collection[Transition] = (),
        *,
        folded: bool = False,
    ) -> AutomatonView:
        """Every state a node and every transition an arc; ``folded``: one node per contact
        formation, its refined states folded in (labelled by what their ids share and how many
        they are), an arc where a transition joins two formations, the path and the
        demonstrated transitions mapped onto them (a transition inside one formation, a band
        changing, is not drawn)."""
        if not folded:
            return cls(automaton.graph, start, tuple(path), frozenset(demonstrated))
        members: dict[object, list[StateId]] = {}
        for state in automaton:
            members.setdefault(state.formation.unrefined, []).append(state.id)
        label: dict[StateId, str] = {}
        for ids in members.values():
            name = _shared_name(ids, taken=set(label.values()))
            for state_id in ids:
                label[state_id] = name
        graph: nx.DiGraph[str] = nx.DiGraph()
        graph.add_nodes_from(dict.fromkeys(label.values()))
        graph.add_edges_from(
            (label[a], label[b]) for a, b in automaton.graph.edges if label[a] != label[b]
        )
        folded_path = tuple(name for name, _ in itertools.groupby(label[s] for s in path))
        shown = frozenset((label[a], label[b]) for a, b in demonstrated if label[a] != label[b])
        return cls(graph, label[start], folded_path, shown)


def _shared_name(ids: Sequence[StateId], taken: Collection[str]) -> str:
    """A formation's node label: its states' id up to the first ``·`` (a refined state's
    formation part) when they share it and no other formation has it, else its first state's
    id; with ``×n`` for n states."""
    heads = {str(state_id).split("·")[0] for state_id in ids}
    suffix = "" if len(ids) == 1 else f" ×{len(ids)}"
    if len(heads) == 1 and (name := f"{heads.pop()}{suffix}") not in taken:
        return name
    return f"{ids[0]}{suffix}"  # state ids are unique


def draw(
    automaton: Automaton,
    out: str | os.PathLike[str],
    *,
    start: StateId,
    path: Sequence[StateId] = (),
    demonstrated: Collection[Transition] = (),
    title: str | None = None,
    folded: bool = False,
) -> Path:
    """Draw the automaton to ``out`` (``.png``, ``.svg``, ``.pdf`` or ``.dot``), atomically;
    ``folded``: its refined states folded into their formations
    (:meth:`AutomatonView.of`), the picture of a big refined automaton that fits a page
    (DOT is always drawn whole)."""
    target = Path(out)
    if target.suffix.lower() == ".dot":
        return write_atomic(
            target, to_dot(automaton, path=path, demonstrated=demonstrated, title=title)
        )
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    view = AutomatonView.of(automaton, start, path, demonstrated, folded=folded)
    graph = view.graph
    position = _layered(graph, view.start)
    columns = 1 + max(x for x, _ in position.values())
    rows = 1 + max(sum(1 for p in position.values() if p[0] == x) for x in range(int(columns)))
    figure, axes = plt.subplots(figsize=(max(6.0, 1.3 * columns), max(3.0, 0.55 * rows)))
    on_path = list(itertools.pairwise(view.path))
    planned = set(on_path)
    others = [e for e in graph.edges if e not in view.demonstrated and e not in planned]
    shown = [e for e in graph.edges if e in view.demonstrated and e not in planned]
    for edges, colour, width, style in (
        (others, OTHER_COLOUR, 0.6, "dashed"),
        (shown, DEMONSTRATED_COLOUR, 1.0, "solid"),
        (on_path, PATH_COLOUR, 2.8, "solid"),
    ):
        nx.draw_networkx_edges(
            graph,
            position,
            edgelist=edges,
            edge_color=colour,
            style=style,
            width=width,
            ax=axes,
            arrows=True,
            arrowsize=9,
            node_size=900,
            connectionstyle="arc3,rad=0.08",
        )
    for state in graph.nodes:
        highlighted = state in view.path
        box = {
            "boxstyle": "round,pad=0.35",
            "fc": STATE_COLOUR,
            "ec": PATH_COLOUR if highlighted else DEMONSTRATED_COLOUR,
            "lw": 2.0 if highlighted else 0.8,
        }
        nx.draw_networkx_labels(
            graph, position, labels={state: str(state)}, ax=axes, font_size=8, bbox=box
        )
    axes.set_title(title or "")
    axes.axis("off")
    figure.tight_layout()
    return write_figure(figure, target, RASTER_DPI)
