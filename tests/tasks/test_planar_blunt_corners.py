"""The corners the simulator blunts are named before a demonstration stalls on one."""

from __future__ import annotations

from pathlib import Path

import pytest
from hds_tasks.planar.blunt_corners import blunted_corners
from hds_tasks.planar.waypoints import record

from hds.spec import parse_task, read_task

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
NEWCOMER_FILES = Path(__file__).resolve().parents[2] / "benchmarks" / "data" / "newcomer_files"
SLIDE_TO_THE_RAMP = """demonstrations:
  - name: slide
    waypoints:
      - {x_m: -0.08, y_m: 0.04}
      - {x_m: -0.08, y_m: 0.0085, speed_m_s: 0.02, force_n: 4}
      - {x_m: 0.0, y_m: 0.0085, speed_m_s: 0.01, force_n: 8}
"""

RAMP = """
hds: 1
name: block-over-a-ramp
scene:
  fixed:
    - name: base
      # a floor with a 14° ramp up to a 5 mm crest, then a 51° drop
      vertices: [[-0.15, -0.02], [0.08, -0.02], [0.08, 0.0], [0.006, 0.0], [0.002, 0.005],
                 [-0.018, 0.0], [-0.15, 0.0]]
  moving:
    name: block
    vertices: [[-0.02, -0.01], [0.02, -0.01], [0.02, 0.01], [-0.02, 0.01]]
  start:
    pose: {x_m: -0.08, y_m: 0.04}
  goal:
    pose: {x_m: 0.04, y_m: 0.01}
"""


FLOOR = "[[-0.15, -0.02], [0.08, -0.02], [0.08, 0.0], [-0.15, 0.0]]"
ONE_POLYGON = RAMP.split("      vertices: ", 1)[1].split("\n  moving:")[0]
ON_THE_FLOOR = RAMP.replace(  # the same ramp as a part of its own, lying on the floor
    ONE_POLYGON,
    f"{FLOOR}\n    - name: ramp\n      vertices: [[-0.018, 0.0], [0.006, 0.0], [0.002, 0.005]]",
)


def _slide_ends_at(text: str) -> float:
    """Where the block's centre ends up, slid along the floor into the ramp (x, m)."""
    spec = parse_task(text + SLIDE_TO_THE_RAMP).spec
    return float(record(spec, spec.demonstrations[0]).pose[-1, 0])


def test_a_shallow_ramp_drawn_in_one_polygon_is_simulated_as_drawn() -> None:
    """Its foot and the drop's are inside corners of 194° and 231°: cut along an edge, they
    would leave pieces with 14° and 51° corners that the simulator cuts back by 7.2 and 1.3 mm
    (a step 7 mm up the slope); cut along their bisectors, nothing is lost, no warning is
    due, and a block slid along the floor climbs the ramp."""
    assert blunted_corners(parse_task(RAMP).spec.scene) == []  # type: ignore[arg-type]
    assert _slide_ends_at(RAMP) > -0.01  # over the crest


def test_a_sharp_corner_a_file_draws_is_named_with_its_angle_and_what_it_loses() -> None:
    warnings = blunted_corners(parse_task(ON_THE_FLOOR).spec.scene)  # type: ignore[arg-type]
    assert len(warnings) == 2
    tip = next(text for text in warnings if "(-0.018, 0) m" in text)
    assert tip.startswith("part 'ramp': ") and "14° corner" in tip and "7.2 mm" in tip
    assert "60° or more" in tip
    assert any("51° corner at (0.006, 0) m loses 1.3 mm" in text for text in warnings)
    assert _slide_ends_at(ON_THE_FLOOR) < -0.028  # its front face 7 mm up the slope


def test_a_ramp_of_its_own_sunk_into_the_floor_loses_nothing_a_part_meets() -> None:
    """The remedy the warning names: the sharp piece as a fixed part of its own whose tip lies
    inside the floor part as far as its faces begin again (a block slid along that floor
    climbs it, where on the ramp lying on the floor it stalls 7 mm up the slope)."""
    sunk = RAMP.replace(
        ONE_POLYGON,
        f"{FLOOR}\n"
        "    - name: ramp\n"
        "      vertices: [[-0.03, -0.003], [0.006, -0.003], [0.006, 0.0], [0.002, 0.005]]",
    )
    assert "name: ramp" in sunk
    assert blunted_corners(parse_task(sunk).spec.scene) == []  # type: ignore[arg-type]
    assert _slide_ends_at(sunk) > -0.01  # over the crest
    shallow = sunk.replace("[-0.03, -0.003], [0.006, -0.003]", "[-0.03, -0.0005], [0.006, -0.0005]")
    warned = blunted_corners(parse_task(shallow).spec.scene)  # type: ignore[arg-type]
    assert len(warned) == 1 and warned[0].startswith("part 'ramp': ")  # not sunk far enough


@pytest.mark.parametrize(
    "example",
    [
        EXAMPLES / "peg_in_slot.yaml",
        EXAMPLES / "block_in_corner.yaml",
        # a slot inclined at 30°: its 60° corners, drawn to four digits, lose the margin, no more
        NEWCOMER_FILES / "developed-on" / "inclined_slot.yaml",
    ],
    ids=lambda path: path.stem,
)
def test_boxes_and_right_angled_or_chamfered_pieces_draw_no_warning(example: Path) -> None:
    assert blunted_corners(read_task(example).scene) == []  # type: ignore[arg-type]


def test_discover_says_it_before_any_demonstration(tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from hds.cli import app

    task = tmp_path / "ramp.yaml"
    task.write_text(ON_THE_FLOOR)
    output = tmp_path / "found.yaml"
    words = ["discover", str(task), "-o", str(output), "--budget-s", "2"]
    short = CliRunner().invoke(app, words)  # two seconds do not reach the goal
    assert short.exit_code == 1 and "did not reach the goal pose" in short.output
    assert "part 'ramp': " in short.output and "14° corner" in short.output
    before_the_ramp = ON_THE_FLOOR.replace("{x_m: 0.04, y_m: 0.01}", "{x_m: -0.06, y_m: 0.01}")
    task.write_text(before_the_ramp)
    ran = CliRunner().invoke(app, [*words[:-1], "60"])
    assert ran.exit_code == 0, ran.output
    assert "warning: part 'ramp': " in ran.output and "14° corner" in ran.output
    assert "# warning: part 'ramp'" in output.read_text()  # kept with the file it explains
