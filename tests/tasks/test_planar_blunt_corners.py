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


def test_a_shallow_ramps_foot_is_named_with_its_angle_and_what_it_loses() -> None:
    warnings = blunted_corners(parse_task(RAMP).spec.scene)  # type: ignore[arg-type]
    assert len(warnings) == 2
    foot = next(text for text in warnings if "(-0.018, 0) m" in text)
    assert foot.startswith("part 'base': ") and "14° corner" in foot and "7.2 mm" in foot
    assert "60° or more" in foot
    assert any("51° corner at (0.006, 0) m loses 1.3 mm" in text for text in warnings)


def test_a_ramp_of_its_own_sunk_into_the_floor_loses_nothing_a_part_meets() -> None:
    """The remedy the warning names: the ramp as a fixed part of its own whose sharp tip lies
    inside the floor part as far as its faces begin again (a block slid along that floor
    climbs it, where on the one-polygon ramp it stalls 7 mm up the slope)."""
    one_polygon = RAMP.split("      vertices: ", 1)[1].split("\n  moving:")[0]
    sunk = RAMP.replace(
        one_polygon,
        "[[-0.15, -0.02], [0.08, -0.02], [0.08, 0.0], [-0.15, 0.0]]\n"
        "    - name: ramp\n"
        "      vertices: [[-0.03, -0.003], [0.006, -0.003], [0.006, 0.0], [0.002, 0.005]]",
    )
    assert "name: ramp" in sunk
    assert blunted_corners(parse_task(sunk).spec.scene) == []  # type: ignore[arg-type]
    ends = {}
    for name, text in (("one polygon", RAMP), ("sunk", sunk)):
        spec = parse_task(text + SLIDE_TO_THE_RAMP).spec
        log = record(spec, spec.demonstrations[0])
        ends[name] = float(log.pose[-1, 0])
    assert ends["one polygon"] < -0.028  # its front face 7 mm up the slope from the foot
    assert ends["sunk"] > -0.01  # over the crest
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
    task.write_text(RAMP)
    output = tmp_path / "found.yaml"
    words = ["discover", str(task), "-o", str(output), "--budget-s", "2"]
    short = CliRunner().invoke(app, words)  # two seconds do not reach the goal
    assert short.exit_code == 1 and "did not reach the goal pose" in short.output
    assert "part 'base': " in short.output and "14° corner" in short.output
    on_the_floor = RAMP.replace("{x_m: 0.04, y_m: 0.01}", "{x_m: -0.06, y_m: 0.01}")
    task.write_text(on_the_floor)
    ran = CliRunner().invoke(app, [*words[:-1], "20"])
    assert ran.exit_code == 0, ran.output
    assert "warning: part 'base': " in ran.output and "14° corner" in ran.output
    assert "# warning: part 'base'" in output.read_text()  # kept with the file it explains
