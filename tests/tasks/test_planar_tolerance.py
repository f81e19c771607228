"""ψ's contact tolerance, and the corner rounding it allows for where the simulator builds a part
with convex meshes; a recording whose loads ψ does not explain is warned of with the tolerance
that would."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from hds.cli import app
from hds.spec import read_task

DATA = Path(__file__).resolve().parents[1] / "data" / "shapes"
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _cell(path: Path, tolerance_m: float | None = None):
    from hds_tasks.planar.cell import PlanarCell
    from hds_tasks.planar.spec import planar_spec

    scene = planar_spec(read_task(path), path).scene
    if tolerance_m is not None:
        scene = scene.model_copy(update={"contact_tolerance_m": tolerance_m})
    return PlanarCell(scene)


def test_corners_are_rounded_where_a_mesh_takes_part_and_the_tolerance_is_one() -> None:
    from hds_tasks.planar.cell import BOX_TOLERANCE_M, COLLISION_ROUNDING_M

    wedge = _cell(DATA / "wedge_between_posts.yaml")  # a trapezoid between two trapezoids
    assert wedge.contact_tolerance_m("left", "wedge") == BOX_TOLERANCE_M == 3e-4
    assert wedge.corner_rounding_m("left", "wedge") == COLLISION_ROUNDING_M == 1e-3
    slot = _cell(EXAMPLES / "peg_in_slot.yaml")  # a box peg, a plate with mesh chamfers
    assert slot.contact_tolerance_m("plate") == BOX_TOLERANCE_M
    assert slot.corner_rounding_m("plate", "peg") == COLLISION_ROUNDING_M
    corner = _cell(EXAMPLES / "block_in_corner.yaml")  # boxes only: exact
    assert corner.contact_tolerance_m("corner", "block") == BOX_TOLERANCE_M
    assert corner.corner_rounding_m("corner", "block") == 0.0
    set_by_the_scene = _cell(DATA / "wedge_between_posts.yaml", 2e-4)
    assert set_by_the_scene.contact_tolerance_m("right") == 2e-4


def _demonstrate(tmp_path: Path, text: str) -> str:
    path = tmp_path / "task.yaml"
    path.write_text(text)
    result = CliRunner().invoke(app, ["demonstrate", str(path), "--all"])
    assert result.exit_code == 0, result.output
    return result.output


def test_a_load_psi_does_not_explain_is_warned_of_with_the_tolerance_to_give(
    tmp_path: Path,
) -> None:
    text = (EXAMPLES / "block_in_corner.yaml").read_text()
    assert "  start:\n" in text
    tight = text.replace("  start:\n", "  contact_tolerance_m: 0.00001\n  start:\n", 1)
    output = _demonstrate(tmp_path, tight)
    assert (
        "warning: demos/block-in-corner/wall-first.npz: fixed part 'corner' is loaded"
        in output.replace(str(tmp_path) + "/", "")
    )
    assert "where ψ sees no contact with it; the parts rest 0.02 mm apart" in output
    assert "give the scene 'contact_tolerance_m: 0.0002' and record the demonstrations" in output
    assert "warning:" not in _demonstrate(tmp_path, text)  # the default explains them


@pytest.mark.parametrize("example", ["block_in_corner.yaml", "peg_in_slot.yaml"])
def test_the_examples_recordings_are_explained_by_the_default(tmp_path: Path, example: str) -> None:
    assert "warning:" not in _demonstrate(tmp_path, (EXAMPLES / example).read_text())
