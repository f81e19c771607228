"""What a planar task's goal means (issue 15, items 1, 3 and 5): a goal given as contacts is
every formation that holds them, a pose goal every formation in contact within its tolerance;
the simulator's contacts of a non-convex part are named by its own features; and the force DEC
carries a 100 mm slide into a notch (an L-shaped part, a task written for these tests)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hds.cli import app
from hds.contacts import ContactFormation
from hds.errors import NoPathError
from hds.planar import Part, Polygon, Pose2
from hds.spec import read_task

DATA = Path(__file__).resolve().parents[1] / "data" / "shapes"
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SEAT = ContactFormation.of([("A", "7"), ("B", "7"), ("B", "6"), ("C", "6")])


def _cell(path: Path):
    from hds_tasks.planar.cell import PlanarCell
    from hds_tasks.planar.spec import planar_spec

    return PlanarCell(planar_spec(read_task(path), path).scene)


def _sample(x: float, y: float, loaded: str = "base", theta: float = 0.0):
    from hds_tasks.planar.cell import PlanarSample

    return PlanarSample(0.0, Pose2(x, y, theta), 0.0, {loaded: (1.0, 0.0)})


def test_a_contacts_goal_is_every_formation_holding_the_declared_contacts() -> None:
    cell = _cell(DATA / "l_in_notch.yaml")
    seated = _sample(0.04, 0.0)
    seen = cell.contact_formation(seated)
    assert seen.pairs > SEAT.pairs  # the notch's corner g touches the foot's faces too
    assert cell.formation(seated) == SEAT  # ψ: the goal state
    on_floor = _sample(0.0, 0.0)
    assert cell.formation(on_floor) == cell.contact_formation(on_floor) != SEAT


def test_a_pose_goal_is_every_formation_in_contact_within_its_tolerance() -> None:
    cell = _cell(EXAMPLES / "block_in_corner.yaml")
    goal = cell.goal_formation()
    assert goal.pairs >= {frozenset({"4", "B"}), frozenset({"5", "A"})}
    off_centre = _sample(0.0193, 0.015, "corner")  # on the floor, 0.7 mm short of the wall
    assert cell.contact_formation(off_centre) != goal
    assert cell.formation(off_centre) == goal
    on_the_floor_away = _sample(0.0, 0.015, "corner")  # 20 mm off
    assert cell.formation(on_the_floor_away) != goal
    unloaded = _sample(0.0193, 0.015, "none")  # within tolerance, no sensor loaded: free
    assert cell.formation(unloaded).is_free
    placed = type(cell)(cell.scene, {"corner": (0.0007, -0.0004)})
    assert placed.goal_formation() == goal  # the same whatever the cell's placements


def test_a_pose_goal_moves_with_the_part_it_rests_against() -> None:
    """The block's goal in the corner part's seat: with the part shifted (and turned), the goal
    pose is where the seat went, and a block resting there is at the goal."""
    cell = _cell(EXAMPLES / "block_in_corner.yaml")
    declared = cell.goal_pose()
    assert (declared.x_m, declared.y_m) == (0.02, 0.015)
    shifted = type(cell)(cell.scene, {"corner": (0.0007, -0.0009)})
    goal = shifted.goal_pose()
    assert (goal.x_m, goal.y_m, goal.theta_rad) == pytest.approx((0.0207, 0.0141, 0.0))
    assert shifted.at_goal_pose(Pose2(0.0207 + 0.0015, 0.0141 - 0.0013, 0.0))
    assert not cell.at_goal_pose(Pose2(0.0207 + 0.0015, 0.0141 - 0.0013, 0.0))
    turned = type(cell)(cell.scene, {"corner": (0.0, 0.0, 0.02)})
    moved = turned.placement("corner").apply(np.array([[0.02, 0.015]]))[0]
    goal = turned.goal_pose()
    assert (goal.x_m, goal.y_m, goal.theta_rad) == pytest.approx(
        (*moved, 0.02), abs=1e-5
    )  # linearised


def test_a_pose_goal_in_a_corner_of_two_parts_follows_each_across_its_face() -> None:
    """A block down a column onto a floor plate, the two placed independently: the goal moves
    in x with the column its side rests on and in y with the plate it stands on."""
    path = Path(__file__).resolve().parents[2] / "benchmarks/data/newcomer_files/developed-on"
    cell = _cell(path / "block_down_wall.yaml")
    assert [part.name for part in cell.fixed] == ["column", "floor-plate"]
    placed = type(cell)(cell.scene, {"column": (0.0005, -0.0009), "floor-plate": (-0.0007, 0.0003)})
    goal = placed.goal_pose()
    assert (goal.x_m, goal.y_m, goal.theta_rad) == pytest.approx((-0.0145, 0.0103, 0.0))


def test_discover_names_the_formations_closest_to_a_missed_contacts_goal() -> None:
    from hds_tasks.planar.discovery import Discovery, discovered_spec
    from hds_tasks.planar.spec import planar_spec

    path = DATA / "l_in_notch.yaml"
    spec = planar_spec(read_task(path), path)
    found = Discovery()
    for formation in (ContactFormation.free(), ContactFormation.of([("A", "7"), ("B", "7")])):
        found.formations.append(formation)
        found.dof[formation] = 3
    with pytest.raises(NoPathError) as raised:
        discovered_spec(spec, found, 30.0)
    assert (
        "did not reach the goal formation {6-B, 6-C, 7-A, 7-B} (closest reached, holding 2 "
        "of its 4 contacts: {7-A, 7-B}) within 30 simulated seconds" in str(raised.value)
    )


def test_ground_truth_names_a_convex_piece_s_corner_by_the_part_s_own_vertex() -> None:
    from hds_tasks.planar.world import nearest_pair

    ell = Polygon(
        np.array(
            [[-0.03, 0.0], [0.03, 0.0], [0.03, 0.008], [-0.02, 0.008], [-0.02, 0.04], [-0.03, 0.04]]
        ),
        ("A", "B", "C", "D", "E", "F"),
        ("s1", "s2", "s3", "s4", "s5", "s6"),
    )
    floor = Polygon(
        np.array([[-0.2, -0.02], [0.1, -0.02], [0.1, 0.0], [-0.2, 0.0]]),
        ("a", "b", "c", "d"),
        ("1", "2", "3", "4"),
    )
    moving, fixed = Part("ell", ell, Pose2(0.0, 0.0)), Part("floor", floor, Pose2(0.0, 0.0))
    # where the L is cut into a foot and an upright, the foot's corner touches the floor:
    # the inner corner D is nearer it than A, but 8 mm above the floor
    assert nearest_pair(np.array([-0.02, 0.0]), moving, fixed) == ("A", "3")
    assert nearest_pair(np.array([0.0299, 0.0]), moving, fixed) == ("B", "3")


@pytest.fixture(scope="module")
def l_task(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("l-in-notch")
    source = folder / "l.yaml"
    source.write_text((DATA / "l_in_notch.yaml").read_text())
    runner = CliRunner()
    out = folder / "l-discovered.yaml"
    explored = runner.invoke(app, ["discover", str(source), "-o", str(out), "--budget-s", "120"])
    assert explored.exit_code == 0, explored.output
    recorded = runner.invoke(app, ["demonstrate", str(out), "--all"])
    assert recorded.exit_code == 0, recorded.output
    return out


def test_discover_reaches_a_goal_named_by_the_seat_alone(l_task: Path) -> None:
    spec = read_task(l_task)
    assert spec.state(spec.goal).formation == SEAT
    logs = sorted((l_task.parent / "demos" / "l-in-notch").glob("*.npz"))
    assert logs
    for log in logs:
        result = CliRunner().invoke(app, ["segment", str(l_task), str(log), "--json"])
        assert result.exit_code == 0, result.output
        data = json.loads(result.stdout)
        assert data["path"][-1] == spec.goal
        assert data["samples agreeing with ground truth (exact)"] >= 0.7  # 0.0 before


def test_the_force_dec_carries_a_long_slide_into_the_notch(l_task: Path) -> None:
    result = CliRunner().invoke(
        app, ["run", str(l_task), "-d", "reliable", "--dec", "force", "--trials", "3", "--json"]
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["successes"] == 3, data  # timed out ~2 mm short of the wall before


def test_gaps_and_press_directions_of_expected_contacts() -> None:
    cell = _cell(DATA / "l_in_notch.yaml")
    back = frozenset({"C", "6"})  # the foot's top corner on the notch's back wall
    floor = frozenset({"A", "7"})
    (gap, towards, part), (touching, press, _) = cell.gaps(_sample(0.0, 0.0), [back, floor])
    assert gap == pytest.approx(0.04) and towards == pytest.approx([1.0, 0.0]) and part == "base"
    assert touching == 0.0 and press == pytest.approx([0.0, -1.0])
    ((past, into, _),) = cell.gaps(_sample(0.05, 0.0), [back])  # C 10 mm beyond the wall
    assert past == 0.0 and into == pytest.approx([1.0, 0.0])
    above = frozenset({"B", "6"})  # B below the wall's lower end is not past it
    ((below_end, _, _),) = cell.gaps(_sample(0.05, -0.002), [above])
    assert below_end == pytest.approx(np.hypot(0.01, 0.002))


def test_flush_turn_lays_a_tilted_face_flat() -> None:
    cell = _cell(DATA / "l_in_notch.yaml")
    face = [frozenset({"A", "7"}), frozenset({"B", "7"})]
    assert cell.flush_turn(_sample(0.0, 0.001, theta=0.01), face) == pytest.approx(-0.01)
    assert cell.flush_turn(_sample(0.0, 0.001, theta=-0.02), face) == pytest.approx(0.02)
    assert cell.flush_turn(_sample(0.0, 0.001, theta=0.01), face[:1]) is None  # no face


def test_hds_segment_prints_the_recording_warnings(
    l_task: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from hds_tasks.planar import segmentation

    monkeypatch.setattr(
        segmentation, "unseen_loads", lambda samples, cell, seen, source: ["part 'base' …"]
    )
    log = sorted((l_task.parent / "demos" / "l-in-notch").glob("*.npz"))[0]
    result = CliRunner().invoke(app, ["segment", str(l_task), str(log)])
    assert result.exit_code == 0, result.output
    assert "warning: part 'base' …" in result.output
    as_json = CliRunner().invoke(app, ["segment", str(l_task), str(log), "--json"])
    assert json.loads(as_json.stdout)["warnings"] == ["part 'base' …"]
