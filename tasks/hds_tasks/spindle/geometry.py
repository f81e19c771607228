"""Geometry of the spindle insertion task (paper 1, Figures 1 and 3), seen from above.

World frame: x along the axis through both recesses, y across, z up; the task is planar in x–y.
Two supports face each other across a gap of ``GAP_M``; each has a recess in its inner face, the
recesses on the x axis. The spindle is a rigid bar with a spring-loaded plunger at its left end:
longer than the gap when extended, shorter when compressed. Support vertices are lettered and
edges numbered, as in the paper; the spindle's vertices are ``A``–``D`` (edges ``s1``–``s4``) and
the plunger's ``P``–``S`` (edges ``p1``–``p4``). All lengths are metres.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from hds.planar import Part, Polygon, Pose2

GAP_M = 0.20
SUPPORT_DEPTH_M = 0.06
SUPPORT_WIDTH_M = 0.12
RECESS_DEPTH_M = 0.01
RECESS_HALF_WIDTH_M = 0.012
BODY_LENGTH_M = 0.19
BODY_WIDTH_M = 0.016
PLUNGER_LENGTH_M = 0.04
PLUNGER_WIDTH_M = 0.014
STROKE_M = 0.03
THICKNESS_M = 0.02
"""Extent in z of every part (the motion is planar)."""


def support_outline(side: int) -> np.ndarray:
    """The U-shaped outline (counter-clockwise, world frame) of the left (−1) or right (+1)
    support: a block whose inner face at ``x = side·GAP/2`` has a recess."""
    face = side * GAP_M / 2
    back = side * (GAP_M / 2 + SUPPORT_DEPTH_M)
    bottom = side * (GAP_M / 2 + RECESS_DEPTH_M)
    h, r = SUPPORT_WIDTH_M / 2, RECESS_HALF_WIDTH_M
    points = [
        (face, -h),
        (back, -h),
        (back, h),
        (face, h),
        (face, r),
        (bottom, r),
        (bottom, -r),
        (face, -r),
    ]
    return np.array(points, dtype=np.float64)


def supports(offsets_m: Mapping[str, Sequence[float]] | None = None) -> list[Part]:
    """The two fixed parts: ``left`` (vertices a–h, edges 1–8), ``right`` (i–p, 9–16), each
    displaced by its calibrated placement error ``offsets_m[name] = (dx, dy)`` when given."""

    def ccw(outline: np.ndarray) -> np.ndarray:  # labels run counter-clockwise
        return outline if Polygon.signed_area(outline) > 0 else outline[::-1].copy()

    left = Polygon(ccw(support_outline(-1)), tuple("abcdefgh"), tuple(map(str, range(1, 9))))
    right = Polygon(ccw(support_outline(+1)), tuple("ijklmnop"), tuple(map(str, range(9, 17))))
    offsets_m = offsets_m or {}
    return [
        Part(name, polygon, Pose2(*offsets_m.get(name, (0.0, 0.0))))
        for name, polygon in (("left", left), ("right", right))
    ]


BODY = Polygon.box(
    BODY_LENGTH_M, BODY_WIDTH_M, vertex_labels=tuple("ABCD"), edge_labels=("s1", "s2", "s3", "s4")
)
PLUNGER_OUTLINE = Polygon(
    np.array(
        [
            [-PLUNGER_LENGTH_M, -PLUNGER_WIDTH_M / 2],
            [0.0, -PLUNGER_WIDTH_M / 2],
            [0.0, PLUNGER_WIDTH_M / 2],
            [-PLUNGER_LENGTH_M, PLUNGER_WIDTH_M / 2],
        ]
    ),
    tuple("PQRS"),
    ("p1", "p2", "p3", "p4"),
)
"""The plunger in its own frame, whose origin is the body's left end; compression ``q`` moves it
by +q along the spindle's x axis."""


def moving_parts(pose: Pose2, compression_m: float) -> list[Part]:
    """The spindle body and its plunger at a spindle pose and plunger compression."""
    rotation = pose.rotation()
    offset = rotation @ np.array([-BODY_LENGTH_M / 2 + compression_m, 0.0])
    plunger = Pose2(pose.x_m + offset[0], pose.y_m + offset[1], pose.theta_rad)
    return [Part("spindle", BODY, pose), Part("plunger", PLUNGER_OUTLINE, plunger)]


def plunger_tip_offset_m(compression_m: float) -> float:
    """Distance from the spindle centre to the plunger tip along the spindle axis."""
    return BODY_LENGTH_M / 2 + PLUNGER_LENGTH_M - compression_m
