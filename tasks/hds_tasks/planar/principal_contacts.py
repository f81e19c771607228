"""Contacts as the features they hold, for ψ. ψ reads vertex–edge pairs, and one physical
contact may be named by different pairs as a part moves by less than it changes:

- a **face on a face** is named by whichever end vertices of the two faces lie on the other's
  edge, so a face slid along a face changes its pairs while the contact stays: a pin's face
  sliding past the end of a wall is ``{5-B, 5-C}`` (both pin corners on the wall's edge 5),
  then ``{5-B, e-s2}`` (one pin corner on it, the wall's end corner e on the pin's face s2);
- a **corner on a corner** is named by any of the pairs of either vertex on the other's two
  edges: a drawer's nose corner D on a housing's mouth corner i is ``{9-D, i-s4}``,
  ``{9-D, i-s3, i-s4}`` or ``{8-D, 9-D, i-s3, i-s4}`` by fractions of a millimetre.

:func:`principal_contacts` names a formation by its contacts, as principal contacts are named
(a face on a face, a vertex on a vertex, a vertex on an edge): every two edges that two or more
pairs put flush (an end vertex of either on the other, the vertices not all at one place)
become ``{edge, edge}``; then every two vertices at one place that any remaining pair joins (a
vertex on an edge ending at the other) become ``{vertex, vertex}``; the other pairs stay as they
are. Two such pairs that hold put their edges flush: each vertex lies on its own edge and on
the other's, so both lie on both lines. Two vertices are at one place when ψ reads one of them
on both edges of the other's corner in the formation it reads at that moment, so a formation
it did not read there (the state a run is in, a plan's next state) is named as its pairs would
be at that place.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Mapping
from typing import NamedTuple

ContactPair = frozenset[str]


class Features(NamedTuple):
    """A scene's features by label: every edge's end vertices, every vertex's edges."""

    ends: Mapping[str, tuple[str, str]]
    edges_at: Mapping[str, tuple[str, ...]]


def features_of(ends: Mapping[str, tuple[str, str]]) -> Features:
    """The :class:`Features` of a scene whose edges end at ``ends``."""
    edges_at: dict[str, list[str]] = {}
    for edge, edge_ends in ends.items():
        for vertex in edge_ends:
            edges_at.setdefault(vertex, []).append(edge)
    return Features(ends, {vertex: tuple(edges) for vertex, edges in edges_at.items()})


def principal_contacts(
    pairs: Iterable[ContactPair],
    features: Features,
    together: Callable[[str, str], bool],
) -> frozenset[ContactPair]:
    """The contacts ``pairs`` hold, faces on faces as ``{edge, edge}`` and corners on corners
    as ``{vertex, vertex}``; ``features`` the scene's features by label, ``together(a, b)``
    whether vertices ``a`` and ``b`` are at one place."""
    pairs = frozenset(pairs)
    ends, edges_at = features
    split = {pair: _vertex_edge(pair, ends) for pair in pairs}
    faces: dict[ContactPair, list[tuple[str, ContactPair]]] = {}
    corners: dict[ContactPair, list[ContactPair]] = {}
    for pair, found in split.items():
        if found is None:
            continue
        vertex, edge = found
        for face in edges_at.get(vertex, ()):
            faces.setdefault(frozenset({face, edge}), []).append((vertex, pair))
        for corner in ends[edge]:
            corners.setdefault(frozenset({vertex, corner}), []).append(pair)
    held: set[ContactPair] = set()
    covered: set[ContactPair] = set()
    for key, supports in faces.items():
        if any(not together(a, b) for (a, _), (b, _) in itertools.combinations(supports, 2)):
            held.add(key)
            covered.update(pair for _, pair in supports)
    for key, joining in corners.items():
        rest = [pair for pair in joining if pair not in covered]
        if rest and together(*sorted(key)):
            held.add(key)
            covered.update(rest)
    return frozenset(held) | (pairs - covered)


def _vertex_edge(pair: ContactPair, ends: Mapping[str, tuple[str, str]]) -> tuple[str, str] | None:
    edge = next((label for label in pair if label in ends), None)
    if edge is None or len(pair) != 2:
        return None
    (vertex,) = pair - {edge}
    return vertex, edge
