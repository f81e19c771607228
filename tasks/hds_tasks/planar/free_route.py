"""Free motion around the parts: a route for the moving part from where it is to where a course
begins, through the free space as the robot believes it.

All free motion is one state of the automaton, so a plan may take a free step the demonstrator
took somewhere else (a block lifted off a floor into a seat, after it came down a gap between
two blocks): the course then begins far from the robot, and the straight way there may run
through a part. The route goes around: the parts as the robot believes them are grown by the
moving part's outline (each fixed part's convex pieces, :func:`~hds.planar.decompose.
convex_pieces`, minus the moving part's, at the headings the part passes through, their
Minkowski sums) and by a margin, and the shortest way through what is left is found on the
visibility graph of the grown parts' corners (networkx). The part translates along it; its
heading turns as the course asks, which the outlines at both headings cover.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

import networkx as nx
import numpy as np
import shapely
import shapely.ops

from hds.planar import Pose2
from hds.planar.decompose import convex_pieces
from hds_tasks.planar.cell import Array, PlanarCell

CORNER_STANDOFF = 1.05
"""The route's corners lie this many margins from the parts (a corner exactly on the grown
outline would count as touching it)."""


def _moving_pieces(cell: PlanarCell, headings: Sequence[float]) -> list[Array]:
    """The moving part's convex pieces (and its compliant part's, at rest), turned to each of
    ``headings``, about the part's origin."""
    shapes = [cell.body] if cell.compliant is None else [cell.body, cell.compliant]
    pieces = [piece for shape in shapes for piece in convex_pieces(shape.vertices)]
    turned = []
    for heading in headings:
        rotation = Pose2(0.0, 0.0, heading).rotation()
        turned += [piece @ rotation.T for piece in pieces]
    return turned


def grown_parts(cell: PlanarCell, headings: Sequence[float], margin_m: float) -> shapely.Geometry:
    """Where the moving part's origin may not go: every fixed part as placed in ``cell``, grown
    by the moving part's outline at each of ``headings`` and by ``margin_m``."""
    moving = _moving_pieces(cell, headings)
    hulls: list[shapely.Geometry] = []
    for part in cell.fixed:
        for fixed in convex_pieces(part.world_vertices()):
            for piece in moving:
                sums = (fixed[:, None, :] - piece[None, :, :]).reshape(-1, 2)
                hulls.append(shapely.MultiPoint(sums).convex_hull)
    grown: shapely.Geometry = shapely.buffer(shapely.union_all(hulls), margin_m, join_style="mitre")
    return grown


def _outside(blocked: shapely.Geometry, point: Array, standoff_m: float) -> Array:
    """``point``, or where it is inside ``blocked``, the nearest point outside it (``standoff_m``
    beyond its outline)."""
    here = shapely.Point(*point)
    if not shapely.contains(blocked, here):
        return point
    nearest = shapely.ops.nearest_points(shapely.boundary(blocked), here)[0]
    edge = np.asarray(shapely.get_coordinates(nearest)[0], dtype=np.float64)
    away = edge - point
    pushed: Array = edge + standoff_m * away / max(float(np.linalg.norm(away)), 1e-12)
    return pushed


def free_route(cell: PlanarCell, start: Pose2, goal: Pose2, margin_m: float) -> list[Array] | None:
    """The points (world x, y) the moving part's origin passes on the shortest way from
    ``start`` to ``goal`` that keeps ``margin_m`` from the parts as placed in ``cell``, its
    outline at both poses' headings and halfway; ``[goal]`` when the straight way is clear,
    None when no way is. An end closer to the parts than that (the robot has just left a
    contact; the course begins in a seat narrower than the part and two margins) is left and
    reached along the shortest way out."""
    headings = [start.theta_rad, goal.theta_rad]
    headings.insert(1, start.theta_rad + 0.5 * math.remainder(headings[1] - headings[0], math.tau))
    blocked = grown_parts(cell, headings, margin_m)
    shapely.prepare(blocked)
    standoff = (CORNER_STANDOFF - 1.0) * margin_m
    first, last = np.array([start.x_m, start.y_m]), np.array([goal.x_m, goal.y_m])
    ends = [_outside(blocked, first, standoff), _outside(blocked, last, standoff)]
    leave = [ends[0]] if ends[0] is not first else []
    arrive = [ends[1]] + ([last] if ends[1] is not last else [])
    if not shapely.intersects(blocked, shapely.LineString(ends)):
        return leave + arrive
    outline = shapely.buffer(blocked, standoff, join_style="mitre")
    corners = [np.array(point) for point in shapely.get_coordinates(shapely.boundary(outline))]
    nodes = ends + corners
    pairs = list(itertools.combinations(range(len(nodes)), 2))
    lines = shapely.linestrings([[nodes[a], nodes[b]] for a, b in pairs])
    clear = np.logical_not(shapely.intersects(blocked, lines)).tolist()
    graph: nx.Graph[int] = nx.Graph()
    for (a, b), free in zip(pairs, clear, strict=True):
        if free:
            graph.add_edge(a, b, weight=float(np.linalg.norm(nodes[a] - nodes[b])))
    try:
        path = nx.shortest_path(graph, 0, 1, weight="weight")
    except (nx.NetworkXNoPath, nx.NodeNotFound):
        return None
    return leave + [nodes[index] for index in path[1:-1]] + arrive
