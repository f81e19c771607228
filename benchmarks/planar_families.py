"""Generality of the planar pipeline: tasks generated from parametrised families, each taken
through discover → demonstrate → plan → run.

Thirteen families of planar assembly tasks (a peg into a chamfered hole, a block into a
corner, a peg into a slot between two independently placed blocks, a dovetail key slid to its
end stop, a bar pivoted into a slot, a polygon seated in a V of inclined stops, a plate slid
under an overhang, a tab carried down an inclined slot, a key slid along a keyway floor, a
stepped pin slid into a pocket at the foot of a riser, a block slid down a wall onto a separate
floor part, a triangle seated on the rim of a V-groove and a cap lowered over a post) draw
their sizes (10–80 mm), clearances, angles, positions and which demonstrations they give from
a numpy Generator (``numpy.random.default_rng([seed, family, k])``). Each task is what a user
writes by hand from the docs: a scene, a pose or contact goal, and 2–3 waypoint
demonstrations written from the geometry (a handful of waypoints, 0.01–0.03 m/s near
contacts, 2–6 N where they press, the waypoint 2–4 mm beyond the contact it presses into) —
never tuned on trial results.

For every task, in its own temporary folder (tasks in a pool of ``--workers`` processes, each
task's trials in its worker): explore ``--budget-s`` simulated seconds and write the
discovered automaton, record the demonstrations, then run the reliable plan ``--trials`` times
on the randomised cells of the seed with each DEC of ``--decs`` (default: those of contact and
feature the plugin has), replanning off. A task succeeds with at least 5 of 6 trials. Prints
one line per task as it finishes (successes per DEC, where failed trials failed), then per
family the tasks and those that succeeded per DEC, the overall percentage and the wall time.

    python benchmarks/planar_families.py [--seeds 0 1 2 3] [--per-family 5] [--families a,b]
        [--decs contact,feature] [--trials 6] [--budget-s 120] [--workers 2] [--write DIR]
        [--json OUT]

``--write DIR`` only writes the tasks, as ``DIR/FAMILY/NAME.yaml``, for inspection.
``--files FILE ...`` takes task files a person wrote instead of generated tasks (each file's
folder its family), through the same steps on every seed of ``--seeds``:
``benchmarks/data/newcomer_files/`` holds files written from the docs alone, as a newcomer
would.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import tempfile
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from bench_header import machine_line

from hds.user_mappings import display_name

Point = tuple[float, float]
Document = dict[str, Any]

SUCCESS = 5 / 6
"""A task succeeds with at least this fraction of its trials."""


# --- drafts: a task's geometry before it is written


@dataclass(frozen=True)
class Pose:
    """A pose of the moving part: its body origin (m) and heading (°)."""

    x: float
    y: float
    theta_deg: float = 0.0

    def mirrored(self) -> Pose:
        return Pose(-self.x, self.y, -self.theta_deg)

    def fields(self) -> dict[str, float]:
        found = {"x_m": _m(self.x), "y_m": _m(self.y)}
        return found | ({"theta_deg": round(self.theta_deg, 2)} if self.theta_deg else {})


@dataclass(frozen=True)
class Waypoint:
    """A waypoint of a demonstration: the pose, and the segment's speed and push (None: the
    stage's)."""

    pose: Pose
    speed_m_s: float | None = None
    force_n: int | None = None

    def fields(self) -> dict[str, float]:
        found: dict[str, float] = self.pose.fields()
        if self.speed_m_s is not None:
            found["speed_m_s"] = self.speed_m_s
        if self.force_n is not None:
            found["force_n"] = self.force_n
        return found


@dataclass(frozen=True)
class Touch:
    """A goal contact: the moving part's vertex at ``moving`` (body frame) on the fixed edge
    through ``fixed`` (world), or with ``fixed_vertex`` the fixed vertex at ``fixed`` on the
    moving edge through ``moving``."""

    moving: Point
    fixed: Point
    fixed_vertex: bool = False

    def mirrored(self) -> Touch:
        return Touch(_flip(self.moving), _flip(self.fixed), self.fixed_vertex)


@dataclass(frozen=True)
class Draft:
    """A task as a family builds it: fixed parts (world frame), the moving part (body frame),
    start, goal (a pose, or contacts) and demonstrations."""

    name: str
    description: str
    fixed: list[tuple[str, list[Point]]]
    moving_name: str
    moving: list[Point]
    start: Pose
    demonstrations: list[tuple[str, list[Waypoint]]]
    goal_pose: Pose | None = None
    goal_contacts: list[Touch] = field(default_factory=list)

    def mirrored(self) -> Draft:
        """The same task seen in a mirror (x → −x), every outline still counter-clockwise."""
        return replace(
            self,
            fixed=[(name, _flip_outline(vertices)) for name, vertices in self.fixed],
            moving=_flip_outline(self.moving),
            start=self.start.mirrored(),
            demonstrations=[
                (name, [replace(w, pose=w.pose.mirrored()) for w in waypoints])
                for name, waypoints in self.demonstrations
            ],
            goal_pose=None if self.goal_pose is None else self.goal_pose.mirrored(),
            goal_contacts=[touch.mirrored() for touch in self.goal_contacts],
        )

    def mirrored_if(self, mirror: bool) -> Draft:
        return self.mirrored() if mirror else self

    def document(self) -> Document:
        """The task file's document (``hds: 1``, name, description, scene, demonstrations)."""
        goal: dict[str, Any]
        if self.goal_pose is not None:
            goal = {"pose": self.goal_pose.fields()}
        else:
            goal = {"contacts": [self._labels(touch) for touch in self.goal_contacts]}
        return {
            "hds": 1,
            "name": self.name,
            "description": self.description,
            "scene": {
                "fixed": [
                    {"name": name, "vertices": [[_m(x), _m(y)] for x, y in vertices]}
                    for name, vertices in self.fixed
                ],
                "moving": {
                    "name": self.moving_name,
                    "vertices": [[_m(x), _m(y)] for x, y in self.moving],
                },
                "start": {"pose": self.start.fields()},
                "goal": goal,
            },
            "demonstrations": [
                {"name": name, "waypoints": [w.fields() for w in waypoints]}
                for name, waypoints in self.demonstrations
            ],
        }

    def _labels(self, touch: Touch) -> list[str]:
        """The feature labels of a goal contact, generated as hds generates them."""
        from hds.planar.geometry import letters

        fixed_vertices = [v for _, vertices in self.fixed for v in vertices]
        if touch.fixed_vertex:
            vertex = letters(len(fixed_vertices))[_index_of(touch.fixed, fixed_vertices)]
            return [vertex, f"s{_edge_through(touch.moving, _edges(self.moving)) + 1}"]
        fixed_edges = [edge for _, vertices in self.fixed for edge in _edges(vertices)]
        vertex = letters(len(self.moving))[_index_of(touch.moving, self.moving)].upper()
        return [vertex, str(_edge_through(touch.fixed, fixed_edges) + 1)]


def _m(value: float) -> float:
    """Metres as written: to 0.01 mm."""
    return round(float(value), 5) + 0.0


def _flip(point: Point) -> Point:
    return (-point[0], point[1])


def _flip_outline(vertices: Sequence[Point]) -> list[Point]:
    flipped = [_flip(v) for v in vertices]
    return [flipped[0], *flipped[:0:-1]]


def _index_of(point: Point, points: Sequence[Point]) -> int:
    found = [k for k, p in enumerate(points) if math.dist(p, point) < 1e-9]
    if len(found) != 1:
        raise ValueError(f"{point} is not one vertex of {points}")
    return found[0]


def _edge_through(point: Point, edges: Sequence[tuple[Point, Point]]) -> int:
    """The one edge whose interior holds ``point``."""
    found = []
    for k, (p, q) in enumerate(edges):
        length = math.dist(p, q)
        along = ((point[0] - p[0]) * (q[0] - p[0]) + (point[1] - p[1]) * (q[1] - p[1])) / length
        across = ((point[0] - p[0]) * (q[1] - p[1]) - (point[1] - p[1]) * (q[0] - p[0])) / length
        if abs(across) < 1e-9 and 1e-9 < along < length - 1e-9:
            found.append(k)
    if len(found) != 1:
        raise ValueError(f"{point} is not inside one edge")
    return found[0]


# --- geometry


def rect(x0: float, y0: float, x1: float, y1: float) -> list[Point]:
    """A rectangle, counter-clockwise from its lower-left corner."""
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def placed(vertices: Sequence[Point], pose: Pose) -> list[Point]:
    """Body-frame vertices at ``pose`` in the world."""
    c, s = math.cos(math.radians(pose.theta_deg)), math.sin(math.radians(pose.theta_deg))
    return [(pose.x + c * x - s * y, pose.y + s * x + c * y) for x, y in vertices]


def rotated(point: Point, theta_deg: float) -> Point:
    return placed([point], Pose(0.0, 0.0, theta_deg))[0]


def _edges(vertices: Sequence[Point]) -> list[tuple[Point, Point]]:
    return [(vertices[k], vertices[(k + 1) % len(vertices)]) for k in range(len(vertices))]


def _height_at(edge: tuple[Point, Point], x: float) -> float | None:
    (x0, y0), (x1, y1) = edge
    if x0 == x1 or not min(x0, x1) <= x <= max(x0, x1):
        return None
    return y0 + (y1 - y0) * (x - x0) / (x1 - x0)


def landing_height(
    moving: Sequence[Point], x: float, theta_deg: float, fixed: Sequence[Sequence[Point]]
) -> float:
    """The height of the body origin at which the moving part, lowered straight down from
    above at ``x`` and heading ``theta_deg``, first touches a fixed part."""
    body = placed(moving, Pose(x, 0.0, theta_deg))
    needed = [-math.inf]
    for part in fixed:
        for edge in _edges(part):
            needed += [h - vy for vx, vy in body if (h := _height_at(edge, vx)) is not None]
        for edge in _edges(body):
            needed += [fy - h for fx, fy in part if (h := _height_at(edge, fx)) is not None]
    return max(needed)


def _turns_at_least(outline: Sequence[Point], least_deg: float) -> bool:
    """Whether every corner of a counter-clockwise outline turns left by ``least_deg`` or
    more (no vertex nearly in line with its neighbours)."""
    edges = _edges(outline)
    for (p, q), (_, r) in itertools.pairwise([*edges, edges[0]]):
        before = math.atan2(q[1] - p[1], q[0] - p[0])
        after = math.atan2(r[1] - q[1], r[0] - q[0])
        if math.degrees(math.remainder(after - before, math.tau)) < least_deg:
            return False
    return True


def convex_hull(points: Sequence[Point]) -> list[Point]:
    """The convex hull, counter-clockwise (Andrew's monotone chain)."""
    ordered = sorted(set(points))

    def half(sequence: Iterable[Point]) -> list[Point]:
        chain: list[Point] = []
        for p in sequence:
            while len(chain) >= 2:
                (ax, ay), (bx, by) = chain[-2], chain[-1]
                if (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax) > 1e-12:
                    break
                chain.pop()
            chain.append(p)
        return chain

    lower, upper = half(ordered), half(reversed(ordered))
    return lower[:-1] + upper[:-1]


# --- how a person writes the demonstrations


@dataclass(frozen=True)
class Style:
    """One demonstrator's habits, drawn per task."""

    approach_m_s: float
    """Moving onto a contact (0.02–0.03 m/s)."""
    slide_m_s: float
    """Sliding along a contact or pressing into a seat (0.01–0.02 m/s)."""
    force_n: int
    """The push where it presses (2–6 N)."""
    press_m: float
    """How far beyond the contact a pressing waypoint is (2–4 mm)."""

    def first(self, x: float, y: float, theta_deg: float = 0.0) -> Waypoint:
        """Where a demonstration starts."""
        return Waypoint(Pose(x, y, theta_deg))

    def free(self, x: float, y: float, theta_deg: float = 0.0) -> Waypoint:
        """A waypoint reached in free motion (0.03 m/s)."""
        return Waypoint(Pose(x, y, theta_deg), 0.03)

    def onto(self, x: float, y: float, theta_deg: float = 0.0) -> Waypoint:
        """A waypoint beyond a contact, approached at the approach speed, pressing."""
        return Waypoint(Pose(x, y, theta_deg), self.approach_m_s, self.force_n)

    def along(self, x: float, y: float, theta_deg: float = 0.0) -> Waypoint:
        """A waypoint reached sliding along contacts (or pressing into the seat), slowly."""
        return Waypoint(Pose(x, y, theta_deg), self.slide_m_s, self.force_n)

    def gently(self, x: float, y: float, theta_deg: float = 0.0) -> Waypoint:
        """The last centimetre into a stop, or turning flat on a contact: 0.01 m/s."""
        return Waypoint(Pose(x, y, theta_deg), 0.01, self.force_n)


def style(rng: np.random.Generator) -> Style:
    return Style(
        float(rng.choice([0.02, 0.025, 0.03])),
        float(rng.choice([0.01, 0.015, 0.02])),
        int(rng.integers(2, 7)),
        float(rng.choice([0.002, 0.003, 0.004])),
    )


def mm(rng: np.random.Generator, low: float, high: float) -> float:
    """A length drawn between ``low`` and ``high`` millimetres, to 0.1 mm, in metres."""
    return round(float(rng.uniform(low, high)), 1) / 1000


def degrees(rng: np.random.Generator, low: int, high: int) -> int:
    """A whole number of degrees from ``low`` to ``high``."""
    return int(rng.integers(low, high + 1))


def pick(
    rng: np.random.Generator, always: list[Any], optional: list[Any], total: tuple[int, int]
) -> list[Any]:
    """``always`` and enough of ``optional`` (at random) for ``total[0]``–``total[1]`` in all."""
    count = int(rng.integers(total[0], total[1] + 1)) - len(always)
    chosen = sorted(rng.choice(len(optional), size=min(count, len(optional)), replace=False))
    return always + [optional[k] for k in chosen]


def _fmt(metres: float) -> str:
    return f"{metres * 1000:.1f} mm"


# --- the families


def peg_hole(rng: np.random.Generator, name: str) -> Draft:
    """A rectangular peg into a blind hole with (or without) chamfers at its mouth."""
    s = style(rng)
    w, h = mm(rng, 10, 30), mm(rng, 30, 70)
    clearance, depth = mm(rng, 0.3, 2.0), mm(rng, 10, min(35, 1000 * h - 10))
    chamfer = 0.0 if rng.random() < 0.25 else mm(rng, 0.5, 4.0)
    half = (w + clearance) / 2
    side, base = half + chamfer + mm(rng, 20, 50), depth + mm(rng, 8, 20)
    right = [(half + chamfer, 0.0), (half, -chamfer)] if chamfer else [(half, 0.0)]
    plate = [
        (-side, -base),
        (side, -base),
        (side, 0.0),
        *right,
        (half, -depth),
        (-half, -depth),
        *[(-x, y) for x, y in reversed(right)],
        (-side, 0.0),
    ]
    ys = mm(rng, 20, 40)
    floor = -depth - s.press_m
    demos = []
    for sign in (1, -1):
        if chamfer:  # land on the middle of a chamfer, slide off it and down the wall
            e = sign * (clearance / 2 + chamfer / 2)
            waypoints = [
                s.first(e, ys),
                s.onto(e, -chamfer / 2 - s.press_m),
                s.along(sign * (clearance / 2 + s.press_m), floor),
            ]
            demos.append((f"chamfer-{'right' if sign > 0 else 'left'}", waypoints))
        else:  # land beside the hole, slide across it (it drops in), down its far wall
            e, far = sign * (clearance / 2 + mm(rng, 1.5, 3.0)), -sign * (clearance / 2 + s.press_m)
            waypoints = [
                s.first(e, ys),
                s.onto(e, -s.press_m),
                s.along(far, -s.press_m),
                s.along(far, floor),
            ]
            demos.append((f"beside-{'right' if sign > 0 else 'left'}-slide-in", waypoints))
    mouth = f"{_fmt(chamfer)} chamfers" if chamfer else "no chamfer"
    return Draft(
        name,
        f"A {_fmt(w)} peg into a {_fmt(depth)} deep blind hole: {_fmt(clearance)} clearance "
        f"in all, {mouth}.",
        [("plate", plate)],
        "peg",
        rect(-w / 2, 0.0, w / 2, h),
        Pose(0.0, ys),
        pick(rng, [("straight-down", [s.first(0.0, ys), s.onto(0.0, floor)])], demos, (2, 3)),
        goal_contacts=[Touch((-w / 2, 0.0), (0.0, -depth)), Touch((w / 2, 0.0), (0.0, -depth))],
    )


def corner(rng: np.random.Generator, name: str) -> Draft:
    """A block into the corner of a floor and a wall: one L-shaped part, or two parts."""
    s = style(rng)
    w, h = mm(rng, 20, 60), mm(rng, 15, 45)
    xs, ys = -w / 2 - mm(rng, 25, 60), h / 2 + mm(rng, 15, 35)
    wall, floor_t, height = mm(rng, 10, 25), mm(rng, 10, 25), ys + h / 2 + mm(rng, 5, 20)
    reach = xs - w / 2 - mm(rng, 20, 60)
    two_parts = rng.random() < 0.5
    if two_parts:
        fixed = [
            ("floor", rect(reach, -floor_t, 0.0, 0.0)),
            ("wall", rect(0.0, -floor_t, wall, height)),
        ]
    else:
        outline = [(reach, -floor_t), (wall, -floor_t), (wall, height), (0.0, height)]
        fixed = [("fixture", [*outline, (0.0, 0.0), (reach, 0.0)])]
    gx, gy = -w / 2, h / 2
    tilt = degrees(rng, 8, 15)
    low = (w / 2) * math.sin(math.radians(tilt)) + (h / 2) * math.cos(math.radians(tilt))
    demos = [
        (
            "down-then-slide",
            [s.first(xs, ys), s.onto(xs, gy - s.press_m), s.along(gx + s.press_m, gy - s.press_m)],
        ),
        (
            "wall-first",
            [s.first(xs, ys), s.onto(gx + s.press_m, ys), s.along(gx + s.press_m, gy - s.press_m)],
        ),
        (
            "tilted-touch",
            [
                s.first(xs, ys, tilt),
                s.onto(xs, low - s.press_m, tilt),
                s.gently(xs, gy - 0.002),
                s.along(gx + s.press_m, gy - s.press_m),
            ],
        ),
    ]
    pose_goal = rng.random() < 0.5
    return Draft(
        name,
        f"A {_fmt(w)} × {_fmt(h)} block pushed into the corner of a floor and a wall "
        f"({'two parts' if two_parts else 'one L-shaped part'}).",
        fixed,
        "block",
        rect(-w / 2, -h / 2, w / 2, h / 2),
        Pose(xs, ys),
        pick(rng, [], demos, (2, 3)),
        goal_pose=Pose(gx, gy) if pose_goal else None,
        goal_contacts=[]
        if pose_goal
        else [
            Touch((-w / 2, -h / 2), (gx / 2, 0.0)),  # the far bottom corner on the floor
            Touch((w / 2, h / 2), (0.0, h / 2)),  # the top corner on the wall
        ],
    ).mirrored_if(rng.random() < 0.5)


def two_block_slot(rng: np.random.Generator, name: str) -> Draft:
    """A peg lowered into a slot between two independently placed blocks: onto a floor part
    under them, or a T-peg whose head seats on both blocks."""
    s = style(rng)
    w, clearance, depth = mm(rng, 10, 25), mm(rng, 2.3, 3.0), mm(rng, 12, 35)
    half = (w + clearance) / 2
    left, right = mm(rng, 15, 40), mm(rng, 15, 40)
    fixed = [
        ("left", rect(-half - left, 0.0, -half, depth)),
        ("right", rect(half, 0.0, half + right, depth)),
    ]
    floor = rng.random() < 0.5
    if floor:
        margin = mm(rng, 5, 15)
        fixed.append(
            ("floor", rect(-half - left - margin, -mm(rng, 8, 20), half + right + margin, 0.0))
        )
        moving, tip, seat = rect(-w / 2, 0.0, w / 2, depth + mm(rng, 15, 40)), 0.0, 0.0
        what = "onto a floor part under them"
    else:
        shaft, head = mm(rng, 500 * depth, 1000 * depth - 2), half + mm(rng, 3, 12)
        thick = mm(rng, 6, 15)
        moving = [(-w / 2, -shaft), (w / 2, -shaft), (w / 2, 0.0), (head, 0.0)]
        moving += [(head, thick), (-head, thick), (-head, 0.0), (-w / 2, 0.0)]
        tip, seat = -shaft, depth
        what = "its head seating on both"
    ys = depth - tip + mm(rng, 15, 35)
    demos = [
        (
            f"down-the-{'right' if sign > 0 else 'left'}-wall",
            [
                s.first(0.0, ys),
                s.free(0.0, depth - tip - 0.003),
                s.along(sign * (clearance / 2 + s.press_m), seat - s.press_m),
            ],
        )
        for sign in (1, -1)
    ]
    return Draft(
        name,
        f"A {_fmt(w)} peg lowered into a slot between two independently placed blocks "
        f"({_fmt(clearance)} clearance in all), {what}.",
        fixed,
        "peg",
        moving,
        Pose(0.0, ys),
        pick(
            rng,
            [("straight-down", [s.first(0.0, ys), s.onto(0.0, seat - s.press_m)])],
            demos,
            (2, 3),
        ),
        goal_pose=None if floor else Pose(0.0, depth),
        goal_contacts=[Touch((-w / 2, 0.0), (0.0, 0.0)), Touch((w / 2, 0.0), (0.0, 0.0))]
        if floor
        else [],
    )


def dovetail(rng: np.random.Generator, name: str) -> Draft:
    """A trapezoid key slid along the floor of a groove, under its lip, into the undercut end
    stop whose face matches the key's slanted flank."""
    s = style(rng)
    wb, hk, angle = mm(rng, 20, 45), mm(rng, 6, 15), degrees(rng, 10, 25)
    slant = hk * math.tan(math.radians(angle))
    gap = hk + mm(rng, 0.5, 2.0)
    lip, top = -wb - mm(rng, 3, 15), gap + mm(rng, 6, 15)
    xs, ys = lip - wb / 2 - mm(rng, 8, 20), mm(rng, 10, 25)
    reach, base = xs - wb / 2 - mm(rng, 20, 50), mm(rng, 8, 20)
    groove = [(reach, -base), (mm(rng, 10, 25), -base)]
    groove += [(groove[1][0], top), (lip, top), (lip, gap)]
    groove += [(-gap * math.tan(math.radians(angle)), gap), (0.0, 0.0), (reach, 0.0)]
    gx, floor = -wb / 2, -s.press_m
    tilt = degrees(rng, 6, 12)
    low = wb / 2 * math.sin(math.radians(tilt))
    demos = [
        ("down-and-slide", [s.first(xs, ys), s.onto(xs, floor), s.along(gx + s.press_m, floor)]),
        (
            "fast-then-slow",
            [
                s.first(xs, ys),
                s.onto(xs, floor),
                s.onto(gx - mm(rng, 3, 6), floor),
                s.gently(gx + s.press_m, floor),
            ],
        ),
        (
            "tilted-touch",
            [
                s.first(xs, ys, tilt),
                s.onto(xs, low - s.press_m, tilt),
                s.gently(xs, -0.002),
                s.along(gx + s.press_m, floor),
            ],
        ),
    ]
    return Draft(
        name,
        f"A dovetail key ({_fmt(wb)} wide, {_fmt(hk)} high, flanks at {angle}°) slid along a "
        f"groove under its lip ({_fmt(gap - hk)} above the key) into the undercut end stop.",
        [("groove", groove)],
        "key",
        [(-wb / 2, 0.0), (wb / 2, 0.0), (wb / 2 - slant, hk), (-wb / 2 + slant, hk)],
        Pose(xs, ys),
        pick(rng, [], demos, (2, 3)),
        goal_contacts=[
            Touch((-wb / 2, 0.0), (-wb, 0.0)),  # the far bottom corner on the floor
            Touch((wb / 2 - slant, hk), (-slant, hk)),  # the flank's top corner on the stop
        ],
    ).mirrored_if(rng.random() < 0.5)


def pivot_bar(rng: np.random.Generator, name: str) -> Draft:
    """A bar held tilted, one end put down into a shallow slot, then pivoted down flat."""
    s = style(rng)
    length, thick, clearance = mm(rng, 40, 80), mm(rng, 6, 12), mm(rng, 1.5, 3.0)
    # the low end lands on the slot's floor clear of the slot's edge (which needs a slot no
    # deeper than (clearance - 0.6 mm) / tan(tilt)) and pivots down with the far end clear
    steepest = min(30, math.floor(math.degrees(math.atan((clearance - 0.0006) / 0.002))))
    tilt = degrees(rng, 15, steepest)
    t = math.radians(tilt)
    depth = mm(rng, 2.0, 1000 * min(0.75 * thick, (clearance - 0.0006) / math.tan(t)))
    half = (length + clearance) / 2
    side, base = half + mm(rng, 15, 40), depth + mm(rng, 10, 25)
    plate = [(-side, -base), (side, -base), (side, 0.0), (half, 0.0), (half, -depth)]
    plate += [(-half, -depth), (-half, 0.0), (-side, 0.0)]
    gap = (depth * math.tan(t) + clearance) / 2  # of the low end from the slot's end wall
    ax, ay = rotated((-length / 2, -thick / 2), tilt)
    cx, cy = -half + gap - ax, -depth - ay  # the centre with the low corner on the floor
    ys = cy + mm(rng, 25, 40)
    flat_x, flat_y = -half + gap + length / 2, thick / 2 - depth - s.press_m
    end_in = [s.first(cx, ys, tilt), s.onto(cx, cy - s.press_m, tilt)]
    demos = [
        ("end-in-then-pivot", [*end_in, s.gently(flat_x, flat_y)]),
        (
            "lower-then-pivot",
            [
                s.first(cx, ys, tilt),
                s.free(cx, cy + mm(rng, 4, 8), tilt),
                s.gently(cx, cy - s.press_m, tilt),
                s.gently(flat_x, flat_y),
            ],
        ),
        (
            "pivot-then-slide",
            [
                *end_in,
                s.gently(flat_x, flat_y),
                s.along(flat_x + clearance - gap + s.press_m, flat_y),
            ],
        ),
    ]
    return Draft(
        name,
        f"A {_fmt(length)} × {_fmt(thick)} bar tilted {tilt}°, one end put into a "
        f"{_fmt(depth)} deep slot ({_fmt(clearance)} longer than the bar), pivoted down flat.",
        [("plate", plate)],
        "bar",
        rect(-length / 2, -thick / 2, length / 2, thick / 2),
        Pose(cx, ys, tilt),
        pick(rng, [], demos, (2, 3)),
        goal_contacts=[
            Touch((-length / 2, -thick / 2), (0.0, -depth)),
            Touch((length / 2, -thick / 2), (0.0, -depth)),
        ],
    ).mirrored_if(rng.random() < 0.5)


def _polygon(rng: np.random.Generator) -> tuple[str, list[Point]]:
    """A convex polygon about its centroid (vertices to 0.1 mm), and what it is."""
    kind = str(rng.choice(["pentagon", "hexagon", "heptagon", "octagon", "trapezoid", "random"]))
    while True:
        if kind == "trapezoid":
            wide, h = mm(rng, 20, 50), mm(rng, 10, 30)
            narrow = mm(rng, 10, 1000 * wide - 5)
            bottom, top = (wide, narrow) if rng.random() < 0.5 else (narrow, wide)
            points = [(-bottom / 2, 0.0), (bottom / 2, 0.0), (top / 2, h), (-top / 2, h)]
        else:
            n = {"pentagon": 5, "hexagon": 6, "heptagon": 7, "octagon": 8}.get(kind)
            r = mm(rng, 10, 25)
            if n is None:
                angles = np.sort(rng.uniform(0.0, math.tau, int(rng.integers(5, 9))))
                radii = r * rng.uniform(0.7, 1.0, len(angles))
            else:
                angles = rng.uniform(0.0, math.tau / n) + math.tau * np.arange(n) / n
                radii = np.full(n, r)
            points = convex_hull(
                [(a * math.cos(b), a * math.sin(b)) for a, b in zip(radii, angles, strict=True)]
            )
        cx = sum(p[0] for p in points) / len(points)
        cy = sum(p[1] for p in points) / len(points)
        outline = [(round(x - cx, 4), round(y - cy, 4)) for x, y in points]
        edges = _edges(outline)
        if min(math.dist(*e) for e in edges) >= 0.004 and _turns_at_least(outline, 10.0):
            return kind, outline


def polygon_v(rng: np.random.Generator, name: str) -> Draft:
    """A convex polygon seated in a V of two inclined stops (two parts), its faces either
    matching two of the polygon's edges or at angles of their own."""
    s = style(rng)
    kind, polygon = _polygon(rng)
    normals = []
    for p, q in _edges(polygon):
        length = math.dist(p, q)
        normals.append(((q[1] - p[1]) / length, (p[0] - q[0]) / length))  # outward
    matched: dict[int, list[float]] = {
        sign: [
            a
            for nx, ny in normals
            if ny < 0
            and sign * nx > 0
            and 15 <= (a := math.degrees(math.atan2(abs(nx), -ny))) <= 60
        ]
        for sign in (-1, 1)
    }
    while True:
        faces = rng.random() < 0.5 and matched[-1] and matched[1]
        angles = (
            [float(rng.choice(matched[sign])) for sign in (-1, 1)]
            if faces
            else [float(degrees(rng, 20, 50)) for _ in range(2)]
        )
        stops = []
        for sign, angle in zip((-1, 1), angles, strict=True):
            a = math.radians(angle)
            normal = (-sign * math.sin(a), math.cos(a))  # into the V
            along = (sign * math.cos(a), math.sin(a))  # up the face, outwards
            support = min(normal[0] * x + normal[1] * y for x, y in polygon)
            touching = [
                along[0] * x + along[1] * y
                for x, y in polygon
                if normal[0] * x + normal[1] * y < support + 1e-7
            ]
            foot = (support * normal[0], support * normal[1])

            def at(t: float, foot: Point = foot, along: Point = along) -> Point:
                return (foot[0] + t * along[0], foot[1] + t * along[1])

            low, high = min(touching), max(touching)
            # past a corner that touches; along the upper 70 % of a face that touches
            inner = low - mm(rng, 2, 4) if high - low < 1e-6 else low + 0.3 * (high - low)
            stops.append((at(inner), at(high + mm(rng, 10, 25))))
        (left_in, left_out), (right_in, right_out) = stops
        if right_in[0] - left_in[0] >= 0.003:
            break
    bottom = min(left_in[1], right_in[1]) - mm(rng, 10, 20)
    fixed = [
        ("left", [(left_out[0], bottom), (left_in[0], bottom), left_in, left_out]),
        ("right", [(right_in[0], bottom), (right_out[0], bottom), right_out, right_in]),
    ]
    ys = max(left_out[1], right_out[1]) - min(y for _, y in polygon) + mm(rng, 8, 20)
    demos = []
    for sign in (-1, 1):
        e = sign * mm(rng, 2, 4.5)
        touch = landing_height(polygon, e, 0.0, [vertices for _, vertices in fixed])
        waypoints = [s.first(e, ys), s.onto(e, touch - s.press_m), s.along(0.0, -s.press_m)]
        demos.append((f"{'left' if sign < 0 else 'right'}-face-first", waypoints))
    return Draft(
        name,
        f"A {kind} ({len(polygon)} vertices) seated against two inclined stops at "
        f"{angles[0]:.0f}° and {angles[1]:.0f}°{' matching its faces' if faces else ''}.",
        fixed,
        kind,
        polygon,
        Pose(0.0, ys),
        pick(rng, [("straight-down", [s.first(0.0, ys), s.onto(0.0, -s.press_m)])], demos, (2, 3)),
        goal_pose=Pose(0.0, 0.0),
    )


def overhang(rng: np.random.Generator, name: str) -> Draft:
    """A plate slid along the floor under an overhang to the back wall: one part, or a floor
    part and an independently placed overhang (with more clearance)."""
    s = style(rng)
    length, thick = mm(rng, 30, 60), mm(rng, 3, 8)
    two_parts = rng.random() < 0.4
    clearance = mm(rng, 2.3, 3.0) if two_parts else mm(rng, 0.5, 3.0)
    gap, lip = thick + clearance, -mm(rng, 10, 40)
    top, back, base = gap + mm(rng, 5, 20), mm(rng, 10, 25), mm(rng, 8, 20)
    tilt = degrees(rng, 5, 10)
    t = math.radians(tilt)
    low = length / 2 * math.sin(t) + thick / 2 * math.cos(t)
    xs, ys = lip - length / 2 - mm(rng, 10, 30), low + mm(rng, 8, 20)
    reach = xs - length / 2 - mm(rng, 20, 50)
    cover = [(back, -base), (back, top), (lip, top), (lip, gap), (0.0, gap)]
    if two_parts:
        fixed = [("floor", rect(reach, -base, 0.0, 0.0)), ("overhang", [(0.0, -base), *cover])]
    else:
        fixed = [("base", [(reach, -base), *cover, (0.0, 0.0), (reach, 0.0)])]
    gx, gy = -length / 2, thick / 2
    floor = gy - s.press_m
    demos = [
        ("down-and-slide", [s.first(xs, ys), s.onto(xs, floor), s.along(gx + s.press_m, floor)]),
        (
            "tilted-touch",
            [
                s.first(xs, ys, tilt),
                s.onto(xs, low - s.press_m, tilt),
                s.gently(xs, gy - 0.002),
                s.along(gx + s.press_m, floor),
            ],
        ),
        (
            "fast-then-slow",
            [
                s.first(xs, ys),
                s.onto(xs, floor),
                s.onto(gx - mm(rng, 3, 6), floor),
                s.gently(gx + s.press_m, floor),
            ],
        ),
    ]
    return Draft(
        name,
        f"A {_fmt(length)} × {_fmt(thick)} plate slid along the floor under a "
        f"{_fmt(-lip)} overhang ({_fmt(clearance)} above the plate) to the back wall"
        f"{', the overhang a separate part' if two_parts else ''}.",
        fixed,
        "plate",
        rect(-length / 2, -thick / 2, length / 2, thick / 2),
        Pose(xs, ys),
        pick(rng, [], demos, (2, 3)),
        goal_contacts=[
            Touch((-length / 2, -thick / 2), (-length, 0.0)),
            Touch((length / 2, thick / 2), (0.0, thick)),
        ],
    ).mirrored_if(rng.random() < 0.5)


def inclined_slot(rng: np.random.Generator, name: str) -> Draft:
    """A tab carried down the axis of a slot inclined at 20–40° to its bottom."""
    s = style(rng)
    angle = degrees(rng, 20, 40)
    b = math.radians(angle)
    w, clearance = mm(rng, 8, 20), mm(rng, 0.5, 2.5)
    half = (w + clearance) / 2
    depth = half * math.tan(b) + mm(rng, 10, 30)  # along the axis from the mouth's centre
    length = depth + half * math.tan(b) + mm(rng, 10, 25)

    def on(axial: float, across: float) -> Point:
        """The point ``axial`` down the slot's axis from the mouth's centre, ``across`` it."""
        return (
            axial * math.sin(b) + across * math.cos(b),
            -axial * math.cos(b) + across * math.sin(b),
        )

    right, left = on(depth, half), on(depth, -half)
    side, base = right[0] + mm(rng, 15, 30), -left[1] + mm(rng, 8, 20)
    plate = [(-side, -base), (side, -base), (side, 0.0), (half / math.cos(b), 0.0), right, left]
    plate += [(-half / math.cos(b), 0.0), (-side, 0.0)]
    above = (mm(rng, 8, 15) + w / 2 * math.sin(b)) / math.cos(b)
    start = Pose(*on(-above, 0.0), angle)
    first = s.first(start.x, start.y, angle)
    mouth = on(2 * half * math.tan(b) + mm(rng, 2, 4), 0.0)
    demos = [
        (
            f"along-the-{'upper' if sign > 0 else 'lower'}-wall",
            [
                first,
                s.free(*mouth, angle),
                s.along(*on(depth + s.press_m, sign * (clearance / 2 + s.press_m)), angle),
            ],
        )
        for sign in (1, -1)
    ]
    return Draft(
        name,
        f"A {_fmt(w)} tab carried down the axis of a slot inclined at {angle}° "
        f"({_fmt(clearance)} clearance in all) to its bottom.",
        [("block", plate)],
        "tab",
        rect(-w / 2, 0.0, w / 2, length),
        start,
        pick(
            rng,
            [("down-the-axis", [first, s.onto(*on(depth + s.press_m, 0.0), angle)])],
            demos,
            (2, 3),
        ),
        goal_contacts=[Touch((-w / 2, 0.0), on(depth, 0.0)), Touch((w / 2, 0.0), on(depth, 0.0))],
    ).mirrored_if(rng.random() < 0.5)


def keyway(rng: np.random.Generator, name: str) -> Draft:
    """A key put down at one end of a keyway and slid along its floor to the far end."""
    s = style(rng)
    length, height = mm(rng, 20, 50), mm(rng, 6, 15)
    depth = mm(rng, 2, min(6, 1000 * height - 3))
    travel, end_gap = mm(rng, 10, 35), mm(rng, 1, 3)
    way = length + travel + end_gap  # from x = -way to the stop at x = 0
    base = depth + mm(rng, 8, 20)
    plate = [(-way - mm(rng, 15, 40), -base), (mm(rng, 15, 40), -base)]
    plate += [(plate[1][0], 0.0), (0.0, 0.0), (0.0, -depth), (-way, -depth), (-way, 0.0)]
    plate.append((plate[0][0], 0.0))
    tilt = degrees(rng, 4, 8)
    t = math.radians(tilt)
    low = length / 2 * math.sin(t) + height / 2 * math.cos(t)
    xs, ys = -way + end_gap + length / 2, height / 2 + mm(rng, 10, 25)
    gx, gy = -length / 2, height / 2 - depth
    floor = gy - s.press_m  # held below the keyway's floor all along it
    demos = [
        ("down-then-slide", [s.first(xs, ys), s.onto(xs, floor), s.along(gx + s.press_m, floor)]),
        (
            "fast-then-slow",
            [
                s.first(xs, ys),
                s.onto(xs, floor),
                s.onto(gx - mm(rng, 3, 6), floor),
                s.gently(gx + s.press_m, floor),
            ],
        ),
        (
            "tilted-touch",
            [
                s.first(xs, ys, tilt),
                s.onto(xs, low - depth - s.press_m, tilt),
                s.gently(xs, gy - 0.002),
                s.along(gx + s.press_m, floor),
            ],
        ),
    ]
    return Draft(
        name,
        f"A {_fmt(length)} × {_fmt(height)} key put down in a {_fmt(depth)} deep keyway and "
        f"slid {_fmt(travel)} along its floor to the stop.",
        [("shaft", plate)],
        "key",
        rect(-length / 2, -height / 2, length / 2, height / 2),
        Pose(xs, ys),
        pick(rng, [], demos, (2, 3)),
        goal_contacts=[
            Touch((-length / 2, -height / 2), (-length, -depth)),  # on the keyway's floor
            Touch((length / 2, 0.0), (0.0, 0.0), fixed_vertex=True),  # the stop's edge on its end
        ],
    ).mirrored_if(rng.random() < 0.5)


def stepped_pin(rng: np.random.Generator, name: str) -> Draft:
    """A stepped pin (a tip flush with one side of its body) landed on a tread, slid along it
    until the tip drops into the pocket at the foot of a riser, pressed home; or run down the
    riser."""
    s = style(rng)
    tip_w, tip_l = mm(rng, 5, 12), mm(rng, 4, 10)
    body_w, body_h = tip_w + mm(rng, 6, 20), mm(rng, 15, 30)
    clearance = mm(rng, 0.5, 2.5)
    pocket = tip_w + clearance
    shoulder = rng.random() < 0.5  # seats on its shoulder; else on the tip, in a shallow pocket
    depth = tip_l + mm(rng, 1, 4) if shoulder else tip_l - mm(rng, 1, min(3, 1000 * tip_l - 2))
    seat = 0.0 if shoulder else tip_l - depth
    xs, ys = -pocket - mm(rng, 3, 10), tip_l + mm(rng, 10, 20)
    riser = ys - tip_l + mm(rng, 5, 15)
    tread, base, back = xs - body_w - mm(rng, 20, 50), depth + mm(rng, 8, 20), mm(rng, 10, 25)
    step = [(tread, -base), (back, -base), (back, riser), (0.0, riser), (0.0, -depth)]
    step += [(-pocket, -depth), (-pocket, 0.0), (tread, 0.0)]
    pin = [(-tip_w, -tip_l), (0.0, -tip_l), (0.0, body_h), (-body_w, body_h), (-body_w, 0.0)]
    pin.append((-tip_w, 0.0))
    p = s.press_m
    demos = [
        (
            "land-slide-drop",
            [
                s.first(xs, ys),
                s.onto(xs, tip_l - p),
                s.along(p, tip_l - p),
                s.gently(p, seat - p),
            ],
        ),
        ("down-the-riser", [s.first(xs, ys), s.onto(p, ys), s.along(p, seat - p)]),
    ]
    goal = (
        [
            Touch((-body_w, 0.0), ((tread - pocket) / 2, 0.0)),  # the shoulder on the tread
            Touch(((-body_w - tip_w) / 2, 0.0), (-pocket, 0.0), fixed_vertex=True),
        ]
        if shoulder
        else [
            Touch((-tip_w, -tip_l), (-pocket / 2, -depth)),
            Touch((0.0, -tip_l), (-pocket / 2, -depth)),
        ]
    )
    return Draft(
        name,
        f"A stepped pin ({_fmt(tip_w)} tip, {_fmt(body_w)} body) slid along a tread into a "
        f"{_fmt(depth)} deep pocket at the foot of a riser ({_fmt(clearance)} clearance), "
        f"seated on its {'shoulder' if shoulder else 'tip'}.",
        [("step", step)],
        "pin",
        pin,
        Pose(xs, ys),
        demos,
        goal_contacts=goal,
    ).mirrored_if(rng.random() < 0.5)


def wall_to_floor(rng: np.random.Generator, name: str) -> Draft:
    """A block pressed against a wall and slid down it onto a separate, independently placed
    floor part that ends short of the wall."""
    s = style(rng)
    w, h = mm(rng, 20, 50), mm(rng, 15, 40)
    gap = mm(rng, 3, 8)
    xs, ys = -w / 2 - mm(rng, 20, 50), h / 2 + mm(rng, 25, 50)
    height, reach = ys + h / 2 + mm(rng, 5, 20), xs - w / 2 - mm(rng, 20, 60)
    fixed = [
        ("floor", rect(reach, -mm(rng, 8, 20), -gap, 0.0)),
        ("wall", rect(0.0, -mm(rng, 5, 25), mm(rng, 10, 25), height)),
    ]
    gx, gy = -w / 2, h / 2
    p = s.press_m
    tilt = degrees(rng, 6, 12)
    t = math.radians(tilt)
    reach_x = -(w / 2 * math.cos(t) + h / 2 * math.sin(t))  # its corner touching the wall
    wall_down = [s.first(xs, ys), s.onto(gx + p, ys), s.along(gx + p, gy - p)]
    demos = [
        (
            "tilted-to-wall",
            [
                s.first(xs, ys, -tilt),
                s.onto(reach_x + p, ys, -tilt),
                s.gently(gx + 0.002, ys),
                s.along(gx + p, gy - p),
            ],
        ),
        ("down-then-slide", [s.first(xs, ys), s.onto(xs, gy - p), s.along(gx + p, gy - p)]),
    ]
    return Draft(
        name,
        f"A {_fmt(w)} × {_fmt(h)} block slid down a wall onto a separate floor part that ends "
        f"{_fmt(gap)} short of the wall.",
        fixed,
        "block",
        rect(-w / 2, -h / 2, w / 2, h / 2),
        Pose(xs, ys),
        pick(rng, [("wall-then-down", wall_down)], demos, (2, 3)),
        goal_contacts=[
            Touch((-w / 2, -h / 2), ((reach - gap) / 2, 0.0)),
            Touch((w / 2, h / 2), (0.0, h / 2)),
        ],
    ).mirrored_if(rng.random() < 0.5)


def triangle_groove(rng: np.random.Generator, name: str) -> Draft:
    """A triangle, blunter than the V-groove it goes into and wider than its mouth, seated on
    the groove's rim with its apex clear of the groove's bottom."""
    s = style(rng)
    groove = degrees(rng, 30, 55)  # half-angles
    blunt = groove + degrees(rng, 5, 10)
    mouth = mm(rng, 15, 40)
    width = mouth + 2 * mm(rng, 3, 10)
    g, t = math.radians(groove), math.radians(blunt)
    deep, high = mouth / 2 / math.tan(g), width / 2 / math.tan(t)
    seat = -deep + mouth / 2 * (1 / math.tan(g) - 1 / math.tan(t))
    side, base = width / 2 + mm(rng, 15, 35), deep + mm(rng, 8, 20)
    block = [(-side, -base), (side, -base), (side, 0.0), (mouth / 2, 0.0), (0.0, -deep)]
    block += [(-mouth / 2, 0.0), (-side, 0.0)]
    triangle = [(0.0, 0.0), (width / 2, high), (-width / 2, high)]
    ys = mm(rng, 10, 25)
    demos = []
    for sign in (-1, 1):
        e = sign * mm(rng, 2, 4)
        touch = landing_height(triangle, e, 0.0, [block])
        waypoints = [s.first(e, ys), s.onto(e, touch - s.press_m), s.along(0.0, seat - s.press_m)]
        demos.append((f"off-centre-{'left' if sign < 0 else 'right'}", waypoints))
    return Draft(
        name,
        f"A triangle ({2 * blunt}° apex, {_fmt(width)} wide) seated on the rim of a "
        f"{2 * groove}° V-groove {_fmt(mouth)} wide.",
        [("block", block)],
        "triangle",
        triangle,
        Pose(0.0, ys),
        pick(
            rng,
            [("straight-down", [s.first(0.0, ys), s.onto(0.0, seat - s.press_m)])],
            demos,
            (2, 3),
        ),
        goal_contacts=[
            Touch((width / 4, high / 2), (mouth / 2, 0.0), fixed_vertex=True),
            Touch((-width / 4, high / 2), (-mouth / 2, 0.0), fixed_vertex=True),
        ],
    )


def cap_post(rng: np.random.Generator, name: str) -> Draft:
    """A cap (a U-shaped part) lowered over a post, with or without chamfers on the post, until
    its ceiling rests on the post's top."""
    s = style(rng)
    post_w, post_h = mm(rng, 8, 25), mm(rng, 12, 30)
    chamfer = 0.0 if rng.random() < 0.4 else mm(rng, 0.5, 2.0)
    clearance, wall, roof = mm(rng, 0.5, 3.0), mm(rng, 3, 8), mm(rng, 4, 10)
    legs = mm(rng, 5, 1000 * post_h - 3)
    p, q = post_w / 2, (post_w + clearance) / 2
    head = [(p, post_h - chamfer), (p - chamfer, post_h)] if chamfer else [(p, post_h)]
    side, base = q + wall + mm(rng, 15, 35), mm(rng, 8, 20)
    fixture = [(-side, -base), (side, -base), (side, 0.0), (p, 0.0), *head]
    fixture += [*[(-x, y) for x, y in reversed(head)], (-p, 0.0), (-side, 0.0)]
    cap = [(-q - wall, -legs), (-q, -legs), (-q, 0.0), (q, 0.0), (q, -legs), (q + wall, -legs)]
    cap += [(q + wall, roof), (-q - wall, roof)]
    ys = post_h + legs + mm(rng, 10, 25)
    seat = post_h - s.press_m
    demos = []
    for sign in (1, -1):
        which = "left" if sign > 0 else "right"  # the side of the post its leg slides down
        if chamfer:
            e = sign * (clearance / 2 + chamfer / 2)
            waypoints = [
                s.first(e, ys),
                s.onto(e, post_h - chamfer / 2 + legs - s.press_m),
                s.along(sign * (clearance / 2 + s.press_m), seat),
            ]
            demos.append((f"{which}-chamfer", waypoints))
        else:
            waypoints = [
                s.first(0.0, ys),
                s.free(0.0, post_h + legs - 0.003),
                s.along(sign * (clearance / 2 + s.press_m), seat),
            ]
            demos.append((f"down-the-{which}-side", waypoints))
    return Draft(
        name,
        f"A cap lowered over a {_fmt(post_w)} post ({_fmt(clearance)} clearance in all, "
        f"{f'{_fmt(chamfer)} chamfers' if chamfer else 'no chamfer'}) until it rests on its top.",
        [("post", fixture)],
        "cap",
        cap,
        Pose(0.0, ys),
        pick(rng, [("straight-down", [s.first(0.0, ys), s.onto(0.0, seat)])], demos, (2, 3)),
        goal_contacts=[
            Touch((0.0, 0.0), (-p + chamfer, post_h), fixed_vertex=True),
            Touch((0.0, 0.0), (p - chamfer, post_h), fixed_vertex=True),
        ],
    )


FAMILIES: dict[str, Callable[[np.random.Generator, str], Draft]] = {
    "peg-hole": peg_hole,
    "corner": corner,
    "two-block-slot": two_block_slot,
    "dovetail": dovetail,
    "pivot-bar": pivot_bar,
    "polygon-v": polygon_v,
    "overhang": overhang,
    "inclined-slot": inclined_slot,
    "keyway": keyway,
    "stepped-pin": stepped_pin,
    "wall-to-floor": wall_to_floor,
    "triangle-groove": triangle_groove,
    "cap-post": cap_post,
}
PER_FAMILY = 5
"""Tasks per family and seed by default (65 a seed)."""


@dataclass(frozen=True)
class GeneratedTask:
    """One generated task: its family, name and task-file document."""

    family: str
    name: str
    document: Document

    def text(self) -> str:
        """The task file."""
        return yaml.safe_dump(
            self.document, sort_keys=False, default_flow_style=None, width=100, allow_unicode=True
        )


def written(paths: Sequence[Path]) -> list[GeneratedTask]:
    """Task files a person wrote, as tasks: each file's folder is its family."""
    return [
        GeneratedTask(path.resolve().parent.name, path.stem, yaml.safe_load(path.read_text()))
        for path in paths
    ]


def generate(seed: int, per_family: int = PER_FAMILY) -> list[GeneratedTask]:
    """``per_family`` tasks of every family, deterministic for ``seed`` (task ``k`` of family
    ``i`` draws from ``numpy.random.default_rng([seed, i, k])``)."""
    tasks = []
    for index, (family, build) in enumerate(FAMILIES.items()):
        for k in range(per_family):
            name = f"{family}-{seed}-{k}"
            draft = build(np.random.default_rng([seed, index, k]), name)
            tasks.append(GeneratedTask(family, name, draft.document()))
    return tasks


# --- the pipeline


def execute(
    task: GeneratedTask, seed: int, decs: Sequence[str], trials: int, budget_s: float
) -> dict[str, Any]:
    """Discover, demonstrate and run one task in a temporary folder: the reliable plan
    ``trials`` times on the cells of ``seed`` with each DEC of ``decs``, replanning off. A step
    that fails is recorded with its message (for a DEC's run, that DEC's only)."""
    from hds_tasks.planar.discovery import discovered_spec, explore
    from hds_tasks.planar.run import run_plan
    from hds_tasks.planar.spec import planar_spec
    from hds_tasks.planar.waypoints import record

    from hds.experiments import Runner, RunnerOptions
    from hds.plugins import RunRequest
    from hds.spec.loader import read_task
    from hds.spec.writer import write_task

    started = time.perf_counter()
    result: dict[str, Any] = {"family": task.family, "name": task.name, "seed": seed}
    runs: dict[str, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory(prefix="hds-family-") as folder:
        source, discovered = Path(folder) / f"{task.name}.yaml", Path(folder) / "discovered.yaml"
        source.write_text(task.text())
        step = "discover"
        try:
            spec = planar_spec(read_task(source), source)
            write_task(discovered_spec(spec, explore(spec, budget_s, 0), budget_s), discovered)
            step = "demonstrate"
            found = read_task(discovered)
            for demo in found.demonstrations:
                log = (discovered.parent / str(demo.recording(found.name))).with_suffix("")
                record(found, demo).save(log)
        except Exception as error:  # a failure of this task, not of the benchmark
            result["error"] = f"{step}: {type(error).__name__}: {error}"
        else:
            for dec in decs:
                request = RunRequest(discovered, "reliable", dec, trials, seed, False)
                try:
                    run = run_plan(request, Runner(RunnerOptions(workers=1, progress=False)))
                except Exception as error:
                    runs[dec] = {"error": f"run: {type(error).__name__}: {error}"}
                    continue
                keys = ("successes", "trials", "path", "mean_time_s", "failures", "failed_trials")
                runs[dec] = {key: run[key] for key in keys} | {"wall_time_s": run["wall_time_s"]}
    result["runs"] = runs
    result["wall_time_s"] = round(time.perf_counter() - started, 1)
    return result


def succeeded(run: dict[str, Any]) -> bool:
    """At least 5 of 6 trials (``SUCCESS`` of them) succeeded."""
    return "successes" in run and run["successes"] >= SUCCESS * run["trials"] - 1e-9


def task_lines(result: dict[str, Any], decs: Sequence[str]) -> list[str]:
    """A finished task: successes per DEC, then where each failure was."""
    head = f"{result['family']}/{result['name']}"
    if "error" in result:
        return [f"{head}: FAILED in {result['error']} [{result['wall_time_s']:.0f} s]"]
    runs = result["runs"]
    counts = ", ".join(
        f"{display_name(dec)} {runs[dec]['successes']}/{runs[dec]['trials']}"
        if "successes" in runs[dec]
        else f"{display_name(dec)} FAILED"
        for dec in decs
    )
    lines = [f"{head}: {counts} [{result['wall_time_s']:.0f} s]"]
    for dec in decs:
        if "error" in runs[dec]:
            lines.append(f"    {display_name(dec)}: {runs[dec]['error']}")
        for failed in runs[dec].get("failed_trials", []):
            lines.append(
                f"    {display_name(dec)} trial {failed['trial']}: {failed['reason']} in state "
                f"{failed['state']}, desired {failed['desired']}, at t = {failed['time_s']} s, "
                f"pose {failed['pose']}, formation {failed['formation']}"
            )
    return lines


def table(results: Sequence[dict[str, Any]], decs: Sequence[str], wall_s: float) -> list[str]:
    """Per family: tasks, those that failed before running (discovery or demonstration), and
    those with ≥ 5/6 per DEC; overall percentages; wall time."""
    lines = [f"{'family':<16} {'tasks':>5} {'not run':>7}"]
    lines[0] += "".join(f" {display_name(dec) + ' ≥5/6':>14}" for dec in decs)
    for family in [*FAMILIES, "all"]:
        chosen = [r for r in results if family in ("all", r["family"])]
        if not chosen:
            continue
        row = f"{family:<16} {len(chosen):>5} {sum('error' in r for r in chosen):>7}"
        for dec in decs:
            good = sum(succeeded(r.get("runs", {}).get(dec, {})) for r in chosen)
            cell = f"{good} ({100 * good / len(chosen):.0f} %)" if family == "all" else str(good)
            row += f" {cell:>14}"
        lines.append(row)
    lines.append(f"wall time {wall_s:.0f} s for {len(results)} tasks")
    return lines


def finished(jobs: list[tuple[Any, ...]], workers: int) -> Iterator[dict[str, Any]]:
    """Each job's result as it finishes (in this process with one worker)."""
    if workers == 1:
        yield from (execute(*job) for job in jobs)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        yield from (f.result() for f in as_completed(pool.submit(execute, *job) for job in jobs))


def write_json(path: Path, report: dict[str, Any]) -> None:
    """Write ``report`` to ``path`` atomically (a temporary file beside it, then renamed)."""
    temporary = path.with_name(f".{path.name}.tmp")
    temporary.write_text(json.dumps(report, indent=1) + "\n")
    os.replace(temporary, path)


def main() -> None:
    from hds_tasks.planar.decs import DECS, dec_choice

    from hds.errors import UsageError

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[0])
    parser.add_argument("--per-family", type=int, default=PER_FAMILY)
    parser.add_argument("--families", default=",".join(FAMILIES), help="comma-separated")
    default_decs = [dec for dec in ("contact", "feature") if dec in DECS]
    parser.add_argument(
        "--decs",
        default=",".join(default_decs),
        help=f"of {', '.join(DECS)}, or a class of one's own (path/to/file.py:Class)",
    )
    parser.add_argument("--trials", type=int, default=6)
    parser.add_argument("--budget-s", type=float, default=120.0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--write", type=Path, help="only write the tasks as DIR/FAMILY/NAME.yaml")
    parser.add_argument("--json", type=Path, help="write every result to this JSON file")
    parser.add_argument(
        "--files", type=Path, nargs="+", help="task files to take instead of generated tasks"
    )
    args = parser.parse_args()
    families, decs = args.families.split(","), args.decs.split(",")
    if unknown := [f for f in families if f not in FAMILIES]:
        parser.error(f"unknown families {unknown}: use {', '.join(FAMILIES)}")
    try:
        decs = [dec_choice(dec) for dec in decs]  # a class of one's own: its file made absolute
    except UsageError as error:
        parser.error(str(error))
    print(machine_line())
    tasks = [
        (task, seed)
        for seed in args.seeds
        for task in (generate(seed, args.per_family) if args.files is None else written(args.files))
        if args.files is not None or task.family in families
    ]
    if args.write is not None:
        for task, _ in tasks:
            path = args.write / task.family / f"{task.name}.yaml"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(task.text())
        print(f"wrote {len(tasks)} tasks to {args.write}")
        return
    chosen: dict[str, Any] = (
        {"per_family": args.per_family, "families": families}
        if args.files is None
        else {"files": [str(path) for path in args.files]}
    )
    settings = {
        "seeds": args.seeds,
        **chosen,
        "decs": decs,
        "trials": args.trials,
        "budget_s": args.budget_s,
        "workers": args.workers,
        "disposition": "reliable",
        "replanning": False,
        "success": "at least 5/6 of the trials",
    }
    print(f"{len(tasks)} tasks; settings {json.dumps(settings)}", flush=True)
    started = time.perf_counter()
    results: list[dict[str, Any]] = []
    jobs = [(task, seed, decs, args.trials, args.budget_s) for task, seed in tasks]
    for result in finished(jobs, args.workers):
        results.append(result)
        print("\n".join(task_lines(result, decs)), flush=True)
        if args.json is not None:
            report = {"machine": machine_line(), "settings": settings, "results": results}
            wall_s = round(time.perf_counter() - started, 1)
            write_json(args.json, report | {"wall_time_s": wall_s})
    print("\n".join(table(results, decs, time.perf_counter() - started)))


if __name__ == "__main__":
    main()
