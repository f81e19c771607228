"""A non-convex part as convex pieces for the simulator: the pieces cover the polygon exactly,
a rectilinear outline falls into rectangles, and a shallow inside corner is cut along its
bisector so that no piece has a corner sharper than a cut along an edge may leave."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from hds.planar.decompose import as_rectangle, convex_pieces

RECESS = [[0, 0], [0.1, 0], [0.1, 0.02], [0.06, 0.02], [0.06, 0.01], [0.04, 0.01], [0.04, 0.02],
          [0, 0.02]]  # fmt: skip
RAMP = [[-0.15, -0.02], [0.08, -0.02], [0.08, 0.0], [0.006, 0.0], [0.002, 0.005],
        [-0.018, 0.0], [-0.15, 0.0]]  # fmt: skip  # 194° at the foot, 231° at the drop
ARC = [[-0.1, -0.02], [0.08, -0.02], [0.08, 0.11], [0.03, 0.11], [0.03, 0.1], [0.06, 0.1],
       [0.06, 0.06], [0.05543, 0.03704], [0.04243, 0.01757], [0.02296, 0.00457], [0.0, 0.0],
       [-0.1, 0.0]]  # fmt: skip  # a quarter circle in four chords


def _corners_rad(piece: np.ndarray) -> list[float]:
    found = []
    for i in range(len(piece)):
        a, b = piece[i - 1] - piece[i], piece[(i + 1) % len(piece)] - piece[i]
        found.append(math.acos(float(a @ b) / (np.linalg.norm(a) * np.linalg.norm(b))))
    return found


@pytest.mark.parametrize("outline", [RECESS, RAMP, ARC], ids=["recess", "ramp", "arc"])
def test_the_convex_pieces_cover_the_polygon_exactly(outline: list[list[float]]) -> None:
    pieces = convex_pieces(np.array(outline, dtype=float))
    shapes = [shapely.Polygon(piece) for piece in pieces]
    assert all(shape.convex_hull.area == pytest.approx(shape.area) for shape in shapes)
    assert sum(shape.area for shape in shapes) == pytest.approx(shapely.Polygon(outline).area)
    assert shapely.union_all(shapes).symmetric_difference(shapely.Polygon(outline)).area < 1e-12


def test_a_rectilinear_outline_falls_into_rectangles() -> None:
    pieces = convex_pieces(np.array(RECESS, dtype=float))
    assert len(pieces) == 3 and all(as_rectangle(piece) is not None for piece in pieces)


@pytest.mark.parametrize("outline", [RAMP, ARC], ids=["ramp", "arc"])
def test_a_shallow_inside_corner_leaves_no_piece_corner_sharper_than_60_degrees_there(
    outline: list[list[float]],
) -> None:
    """A cut along an edge at an inside corner of 194° would leave a 14° corner there."""
    reflex = {tuple(point) for point in outline[3:-1]}  # the ramp's or the arc's vertices
    for piece in convex_pieces(np.array(outline, dtype=float)):
        for point, angle in zip(piece, _corners_rad(piece), strict=True):
            if tuple(point) in reflex:
                assert angle >= math.radians(60) - 1e-9, (point, math.degrees(angle))
