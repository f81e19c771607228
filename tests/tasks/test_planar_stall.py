"""Why a demonstration's motion stalled, from the friction cones of the contacts it rests in:
a push inside one contact's cone, one wedged between several, one that no cone holds; and
``hds discover`` naming it for each demonstration that falls short of the goal."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.stall import stall_cause
from typer.testing import CliRunner

from hds.cli import app
from hds.planar import Pose2
from hds.spec import read_task

POCKET = Path(__file__).resolve().parents[1] / "data" / "refine" / "wall_then_pocket.yaml"


@pytest.fixture(scope="module")
def in_the_corner() -> tuple[PlanarCell, PlanarSample]:
    """The block resting in the pocket's lower-left corner, on its floor and against its wall."""
    spec = read_task(POCKET)
    assert spec.scene is not None
    sample = PlanarSample(0.0, Pose2(-0.001, -0.001, 0.0), 0.0, {"plate": (1.0, 1.0)})
    return PlanarCell(spec.scene, {}), sample


def test_a_push_inside_a_faces_friction_angle_is_steered_along_the_face(
    in_the_corner: tuple[PlanarCell, PlanarSample],
) -> None:
    cell, sample = in_the_corner
    cause = stall_cause(cell, sample, np.array([-0.3, -1.0]))  # 17° off the floor's normal
    assert "into the contact 5-A 17° off its normal, inside its friction angle (27°" in cause
    assert "farther along the face" in cause and "force_n" not in cause


def test_the_friction_angle_is_the_pressed_parts_own(
    in_the_corner: tuple[PlanarCell, PlanarSample],
) -> None:
    """The plate declared with μ = 0.2 of its own (11°): the same 17° push slides along it."""
    cell, sample = in_the_corner
    plate = cell.scene.fixed[0].model_copy(update={"friction": 0.2})
    slippery = PlanarCell(cell.scene.model_copy(update={"fixed": [plate]}), {})
    assert "inside its friction angle" not in stall_cause(slippery, sample, np.array([-0.3, -1.0]))
    assert "inside its friction angle (11°, μ = 0.2)" in stall_cause(
        slippery, sample, np.array([-0.1, -1.0])
    )


def test_a_push_between_two_faces_is_wedged(
    in_the_corner: tuple[PlanarCell, PlanarSample],
) -> None:
    cell, sample = in_the_corner
    cause = stall_cause(cell, sample, np.array([-1.0, -1.0]))  # 45° off both, into the corner
    assert cause.startswith("the part is wedged") and "5-A" in cause and "6-A" in cause


def test_a_push_no_contact_holds_asks_for_more_force(
    in_the_corner: tuple[PlanarCell, PlanarSample],
) -> None:
    cell, sample = in_the_corner
    cause = stall_cause(cell, sample, np.array([1.0, -0.1]))  # out of the corner, along the floor
    assert "more force_n" in cause
    free = PlanarSample(0.0, Pose2(-0.001, 0.02, 0.0), 0.0, {"plate": (0.0, 0.0)})
    assert stall_cause(cell, free, np.array([0.0, -1.0])) == ""


GAP_THEN_SEAT = (
    Path(__file__).resolve().parents[2]
    / "benchmarks/data/newcomer_files/developed-on/gap_then_seat.yaml"
)


def test_discover_says_why_a_demonstration_falls_short_and_its_advice_works(
    tmp_path: Path,
) -> None:
    """A newcomer's slide along a floor towards a seat, its waypoint held 3 mm below the floor,
    stops 1.5 mm short (μ = 0.5): ``hds discover`` does not reach the goal and says, for each
    demonstration, where it stopped and by how much to move the waypoint; moved by that much,
    the same file is discovered."""
    source = tmp_path / "gap.yaml"
    text = GAP_THEN_SEAT.read_text()
    source.write_text(text)
    runner = CliRunner()
    words = ["discover", str(source), "-o", str(tmp_path / "out.yaml"), "--budget-s", "40"]
    short = runner.invoke(app, words)
    assert short.exit_code == 1, short.output
    for name in ("left-face", "right-face"):
        assert f"demonstration {name!r}, run as written, it stalled " in short.output
    assert "on its way to waypoint 5 of 6" in short.output
    assert "followed along it only to within μ × d (1.5 mm here)" in short.output
    slide = "      - {x_m: 0.027, y_m: 0.002, speed_m_s: 0.02, force_n: 3}\n"
    assert text.count(slide) == 2
    source.write_text(text.replace(slide, slide.replace("0.027", "0.029")))  # 2 mm farther
    moved = runner.invoke(app, words)
    assert moved.exit_code == 0, moved.output
