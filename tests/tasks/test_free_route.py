"""Free motion round the parts: the route from where the robot is to a course that begins far
away, through the free space as the robot believes it (a block above a gap between two blocks,
to a seat beyond the right-hand one)."""

from __future__ import annotations

import itertools
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import shapely
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.contact_driven import _Course
from hds_tasks.planar.free_route import free_route, grown_parts
from planar_dec import contact_dec

from hds.planar import Pose2
from hds.spec import parse_task, read_task

GAP_THEN_SEAT = (
    Path(__file__).resolve().parents[2]
    / "benchmarks/data/newcomer_files/developed-on/gap_then_seat.yaml"
)
MARGIN_M = 0.0011
ABOVE = Pose2(0.0, 0.08, 0.0)
IN_THE_SEAT = Pose2(0.027, 0.003, 0.0)  # the block's underside 2 mm into the 4 mm seat


def _cell(offsets: dict[str, tuple[float, float]] | None = None) -> PlanarCell:
    scene = read_task(GAP_THEN_SEAT).scene
    assert scene is not None
    return PlanarCell(scene, offsets or {})


def _legs(start: Pose2, route: list[np.ndarray]) -> list[shapely.LineString]:
    points = [np.array([start.x_m, start.y_m]), *route]
    return [shapely.LineString([a, b]) for a, b in itertools.pairwise(points)]


def test_the_way_to_a_course_beyond_a_part_goes_round_it_through_the_gap() -> None:
    cell = _cell()
    blocked = grown_parts(cell, [0.0], MARGIN_M)
    straight = shapely.LineString([(ABOVE.x_m, ABOVE.y_m), (IN_THE_SEAT.x_m, IN_THE_SEAT.y_m)])
    assert shapely.intersects(blocked, straight)  # straight at the seat: through the block
    route = free_route(cell, ABOVE, IN_THE_SEAT, MARGIN_M)
    assert route is not None and len(route) >= 3
    assert np.allclose(route[-1], [IN_THE_SEAT.x_m, IN_THE_SEAT.y_m])
    *clear, into_the_seat = _legs(ABOVE, route)
    assert not any(shapely.intersects(blocked, leg) for leg in clear)  # the margin kept
    # the seat is narrower than the block and two margins: the last leg goes straight down it
    start, end = np.array(into_the_seat.coords)
    assert abs(start[0] - end[0]) < 1e-9 and start[1] > end[1]
    below_the_blocks = [point for point in route if point[1] < 0.03 - 0.005]
    assert below_the_blocks  # down through the gap first, then under the right-hand block


CLOSED_BOX = """
hds: 1
name: closed-box
scene:
  fixed:
    - name: cup
      vertices: [[-0.03, -0.03], [0.03, -0.03], [0.03, 0.02], [0.02, 0.02], [0.02, -0.02],
                 [-0.02, -0.02], [-0.02, 0.02], [-0.03, 0.02]]
    - name: lid
      vertices: [[-0.03, 0.02], [0.03, 0.02], [0.03, 0.03], [-0.03, 0.03]]
  moving:
    name: chip
    vertices: [[-0.005, -0.005], [0.005, -0.005], [0.005, 0.005], [-0.005, 0.005]]
  start:
    pose: {x_m: 0.0, y_m: 0.06}
  goal:
    pose: {x_m: 0.0, y_m: -0.015}
"""


def test_a_clear_way_is_straight_and_a_closed_one_is_none() -> None:
    cell = _cell()
    assert np.allclose(free_route(cell, ABOVE, Pose2(0.03, 0.07, 0.0), MARGIN_M), [[0.03, 0.07]])
    # round the right-hand block on its far side when the gap is closed (19 mm for 20 mm)
    narrow = _cell({"left-block": (0.0025, 0.0), "right-block": (-0.0025, 0.0)})
    route = free_route(narrow, ABOVE, IN_THE_SEAT, MARGIN_M)
    assert route is not None and all(point[0] > 0.05 for point in route[:2])
    scene = parse_task(CLOSED_BOX).spec.scene
    assert scene is not None
    inside = PlanarCell(scene, {})
    assert free_route(inside, Pose2(0.0, 0.06, 0.0), Pose2(0.0, -0.015, 0.0), MARGIN_M) is None


def test_a_course_waiting_in_free_motion_is_reached_round_the_parts() -> None:
    """The contact-driven DEC in free motion, its course beginning in the seat: while the
    course waits it aims at the route's points in turn, not straight at the seat, and once the
    course runs again it aims at the course."""
    cell = _cell()
    dec = contact_dec(cell.scene)
    entry = np.array([IN_THE_SEAT.x_m, IN_THE_SEAT.y_m, 0.0])
    segment = SimpleNamespace(
        pose_at=lambda _t: (entry, np.zeros(3)),
        frame=SimpleNamespace(pose=lambda _cell: Pose2(0.0, 0.0, 0.0)),
    )
    course = _Course(segment, 0.0, 0.0, waiting=True)  # type: ignore[arg-type]
    here = PlanarSample(0.0, ABOVE, 0.0)
    aim = dec._way_round(course, 0.0, here)
    assert aim is not None and aim[1] < 0.03  # under the blocks' edge, through the gap
    assert abs(aim[0]) < 0.003
    there = PlanarSample(1.0, Pose2(float(aim[0]), float(aim[1]), 0.0), 0.0)
    onwards = dec._way_round(course, 0.0, there)
    assert onwards is not None and onwards[0] > 0.02  # that point passed: on to the seat
    course.waiting = False
    assert dec._way_round(course, 0.0, there) is None  # the course runs: aim at it
