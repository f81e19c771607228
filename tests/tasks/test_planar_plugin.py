"""The generic planar plugin on the two example tasks declared in YAML alone: discover →
demonstrate → plan → run → render from the command line, and its parts from Python."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.planar.waypoints import push_limits, record
from hds_tasks.planar.world import PlanarWorld
from typer.testing import CliRunner

from hds.cli import app
from hds.planar import Pose2
from hds.spec import TaskSpec, parse_task, read_task
from hds.spec.models import WaypointSpec
from hds.spec.writer import write_task

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
BUDGETS_S = {"block_in_corner.yaml": 40, "peg_in_slot.yaml": 60}


def _hds(*words: str) -> tuple[int, str]:
    result = CliRunner().invoke(app, [str(w) for w in words])
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise result.exception
    return result.exit_code, result.output


@pytest.fixture(scope="module", params=sorted(BUDGETS_S))
def discovered(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """An example copied to a fresh folder, explored and its demonstrations recorded."""
    folder = tmp_path_factory.mktemp("planar")
    source = folder / request.param
    shutil.copy(EXAMPLES / request.param, source)
    target = folder / "discovered.yaml"
    code, output = _hds("discover", source, "-o", target, "--budget-s", BUDGETS_S[request.param])
    assert code == 0, output
    assert "formations" in output and f"wrote {target}" in output
    budget = BUDGETS_S[request.param]
    assert f"discover: {budget}/{budget} simulated s" in output  # progress, on stderr
    dead_ends = read_task(target).dead_ends()
    assert ("dead-end states: " in output) == bool(dead_ends)  # said once, here, with what it means
    code, output = _hds("demonstrate", target, "--all")
    assert code == 0, output
    assert "dead end" not in output
    return target


def test_discover_fills_the_automaton_and_keeps_the_scene(discovered: Path) -> None:
    spec = read_task(discovered)
    assert spec.discovered and spec.scene is not None
    assert spec.state(spec.start).formation.is_free
    goal = spec.state(spec.goal)
    assert goal.label == "goal" and not goal.formation.is_free
    assert all(demo.waypoints for demo in spec.demonstrations)
    assert set(spec.dispositions) >= {"balanced", "fast", "reliable"}


def test_recorded_demonstrations_segment_into_paths_to_the_goal(discovered: Path) -> None:
    spec = read_task(discovered)
    for demo in spec.demonstrations:
        log = discovered.parent / str(demo.recording(spec.name))
        code, output = _hds("segment", discovered, log, "--json")
        assert code == 0, output
        result = json.loads(output[output.index("{") :])
        assert result["path"][0] == spec.start and result["path"][-1] == spec.goal
        assert len(result["durations"]) == len(result["path"]) - 1
        assert all(d > 0 for d in result["durations"])


def test_plan_and_run_with_every_controller(discovered: Path) -> None:
    code, output = _hds("plan", discovered, "--disposition", "reliable", "--json")
    assert code == 0, output
    plan = json.loads(output[output.index("{") :])
    for dec in ("contact", "feature", "replay", "force"):
        code, output = _hds(
            "run", discovered, "--disposition", "reliable", "--dec", dec, "--trials", "2", "--json"
        )
        assert code == 0, output
        result = json.loads(output[output.index("{") :])
        assert result["path"] == plan["path"] and result["dec"] == dec
        assert result["trials"] == 2 and 0 <= result["successes"] <= 2
        assert sum(result["failures"].values()) == 2 - result["successes"]
        assert len(result["settings"]["cell_seeds"]) == 2
        assert all(path[0] == plan["start"] for path in result["executed_paths"])


def test_the_default_dec_completes_both_examples(discovered: Path) -> None:
    code, output = _hds("run", discovered, "-d", "reliable", "--trials", "6", "--json")
    assert code == 0, output
    result = json.loads(output[output.index("{") :])
    assert result["dec"] == "contact" and result["successes"] >= 5, result["failures"]


def test_the_force_dec_with_replanning_passes_the_chamfer(discovered: Path) -> None:
    """The chamfered slot's 2 → 3 leaves the chamfer for the wall: with the force capped at the
    demonstrated push there, the peg slides off the chamfer in every trial instead of jamming on
    it (0 of 6 with replanning before the cap). The force baseline does not lay the peg's face
    flush on the slot's bottom (4 → 5, the rotation is not pressed), so there only the passage of
    the chamfer is pinned."""
    code, output = _hds(
        *("run", discovered, "-d", "reliable", "--dec", "force", "--trials", "6", "--replan"),
        "--json",
    )
    assert code == 0, output
    result = json.loads(output[output.index("{") :])
    if "chamfered" in result["task"]:
        paths = result["executed_paths"]
        assert all(any(p[k : k + 2] == [2, 3] for k in range(len(p))) for p in paths), paths
    else:
        assert result["successes"] >= 5, result["failures"]


def test_the_force_is_capped_only_where_every_contact_is_being_left() -> None:
    from types import SimpleNamespace

    from hds_tasks.planar.force_replay import FORCE_MARGIN, FORCE_MARGIN_N, ForceReplayController

    from hds.contacts import ContactFormation

    chamfer, wall = ("4", "B"), ("5", "B")
    segment = SimpleNamespace(peak_load_n=2.0)  # the demonstrator's strongest push there

    def cap(now: ContactFormation, then: ContactFormation) -> float | None:
        context = SimpleNamespace(formation=now)
        return ForceReplayController._leaving_cap(context, segment, then)  # type: ignore[arg-type]

    leaving = cap(ContactFormation.of([chamfer]), ContactFormation.of([wall]))
    assert leaving == pytest.approx(FORCE_MARGIN * 2.0 + FORCE_MARGIN_N)
    kept = ContactFormation.of([chamfer, wall])
    assert cap(ContactFormation.of([chamfer]), kept) is None  # the chamfer is kept: held
    assert cap(ContactFormation.free(), kept) is None  # in free space: nothing to press on


def test_render_draws_the_labelled_scene(discovered: Path, tmp_path: Path) -> None:
    code, output = _hds("render", discovered, "-o", tmp_path / "scene.png")
    assert code == 0, output
    assert (tmp_path / "scene.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_waypoint_demonstration_ends_at_the_goal() -> None:
    spec = read_task(EXAMPLES / "block_in_corner.yaml")
    log = record(spec, spec.demonstrations[0])
    cell = PlanarCell(spec.scene)
    last = log.samples()[-1]
    assert cell.formation(last) == cell.goal_formation()
    assert cell.at_goal_pose(last.pose)


def test_commands_on_an_undiscovered_file_say_what_to_run_first(tmp_path: Path) -> None:
    source = tmp_path / "corner.yaml"
    shutil.copy(EXAMPLES / "block_in_corner.yaml", source)
    code, output = _hds("validate", source)
    assert code == 0
    assert "no states yet" in output and "hds demonstrate" in output
    code, output = _hds("plan", source)
    assert code == 2 and "run 'hds discover" in output and "Traceback" not in output
    code, output = _hds("demonstrate", source, "--strategy", "wall-frist")
    assert code == 2 and "did you mean 'wall-first'?" in output
    code, output = _hds("demonstrate", source, "--all", "-o", tmp_path)
    assert code == 2 and "drop -o" in output


def test_unrecorded_and_stale_demonstrations_are_reported(discovered: Path) -> None:
    folder = discovered.parent
    spec = read_task(discovered)
    text = discovered.read_text()
    stale = folder / "stale.yaml"
    first = spec.demonstrations[0].waypoints[-1]  # type: ignore[index]
    stale.write_text(text.replace(f"x_m: {first.x_m}", f"x_m: {first.x_m + 0.001}", 1))
    for command in ("plan", "validate"):  # located, and the fix names the file, either way
        code, output = _hds(command, stale)
        compact = "".join(output.split())  # however the console wrapped it
        assert code == 2 and f"recorditagainwith'hdsdemonstrate{stale}--all'" in compact
        assert f"{stale}:" in compact
    renamed = folder / "renamed.yaml"
    renamed.write_text(text.replace(f"name: {spec.name}", f"name: {spec.name}-copy", 1))
    code, output = _hds("run", renamed)
    assert code == 2 and "has not been recorded" in output and "hds demonstrate" in output


def test_an_unreachable_goal_is_a_clear_message_and_exit_1(tmp_path: Path) -> None:
    """A peg 24 mm wide cannot enter the 20 mm slot: the exploration meets the chamfers only."""
    text = (EXAMPLES / "peg_in_slot.yaml").read_text()
    wide = text.replace(
        "[[-0.009, -0.03], [0.009, -0.03], [0.009, 0.03], [-0.009, 0.03]]",
        "[[-0.012, -0.03], [0.012, -0.03], [0.012, 0.03], [-0.012, 0.03]]",
    )
    assert wide != text
    source = tmp_path / "slot.yaml"
    source.write_text(wide[: wide.index("demonstrations:")])
    code, output = _hds("discover", source, "-o", tmp_path / "out.yaml", "--budget-s", "3")
    assert code == 1, output
    assert "exploration did not reach the goal formation {6-A, 6-B} within 3 simulated" in output
    assert "within 3 simulated seconds; give a larger --budget-s" in output
    assert not (tmp_path / "out.yaml").exists()


def test_a_key_under_a_lip_closer_than_the_collision_margin_is_discovered(tmp_path: Path) -> None:
    """A dovetail key 0.6 mm under a lip, both parts built of convex mesh pieces: their faces
    collide where the polygons have them (the pieces inset by the 1 mm margin), so the key
    passes under the lip (with the faces 0.2 mm out, 0.8 mm of the gap was lost and it jammed
    at the lip's mouth)."""
    source = Path(__file__).resolve().parents[1] / "data" / "discover" / "dovetail_tight_lip.yaml"
    code, output = _hds("discover", source, "-o", tmp_path / "out.yaml", "--budget-s", "20")
    assert code == 0, output
    spec = read_task(tmp_path / "out.yaml")
    assert spec.goal is not None and not spec.state(spec.goal).formation.is_free


def test_an_unreached_goal_pose_names_the_nearest_pose_reached(tmp_path: Path) -> None:
    text = (EXAMPLES / "block_in_corner.yaml").read_text()
    source = tmp_path / "corner.yaml"  # a goal pose under the fixture: the way is around it
    source.write_text(
        text[: text.index("demonstrations:")].replace(
            "pose: {x_m: 0.02, y_m: 0.015,", "pose: {x_m: 0.0, y_m: -0.035,"
        )
    )
    code, output = _hds("discover", source, "-o", tmp_path / "out.yaml", "--budget-s", "5")
    assert code == 1, output
    assert "did not reach the goal pose (tolerance 2 mm, 3°; closest reached in contact:" in output
    assert "formation {5-A, 5-B})" in output  # stuck on the floor above it


def test_generated_labels_continue_across_parts_in_the_papers_style() -> None:
    document = parse_task(
        """
hds: 1
name: two-walls
scene:
  fixed:
    - {name: left, vertices: [[-0.2, 0], [-0.1, 0], [-0.1, 0.1], [-0.2, 0.1]]}
    - {name: right, vertices: [[0.1, 0], [0.2, 0], [0.2, 0.1], [0.1, 0.1]]}
  moving:
    vertices: [[-0.01, -0.01], [0.01, -0.01], [0.01, 0.01], [-0.01, 0.01]]
    compliant: {vertices: [[-0.02, -0.005], [-0.01, -0.005], [-0.01, 0.005], [-0.02, 0.005]],
                axis: [2, 0], stroke_m: 0.005, stiffness_n_m: 100}
  start: {region: {x_m: [-0.01, 0.01], y_m: [0.05, 0.06], theta_deg: [-5, 5]}}
  goal: {contacts: [[E, '4']]}
"""
    )
    scene = document.spec.scene
    assert scene is not None
    labels = scene.part_labels()
    assert labels["left"] == (list("abcd"), ["1", "2", "3", "4"])
    assert labels["right"] == (list("efgh"), ["5", "6", "7", "8"])
    assert labels["moving"] == (list("ABCD"), ["s1", "s2", "s3", "s4"])
    assert labels["plunger"] == (list("EFGH"), ["c1", "c2", "c3", "c4"])
    assert scene.moving.compliant is not None and scene.moving.compliant.axis == (1.0, 0.0)
    assert document.spec.plugin == "planar" and not document.spec.discovered


def test_a_goal_contact_pairs_a_moving_and_a_fixed_feature() -> None:
    text = (EXAMPLES / "peg_in_slot.yaml").read_text()
    with pytest.raises(ValueError, match=r"must pair a vertex with an edge, one of the moving"):
        parse_task(text.replace("[[A, '6'], [B, '6']]", "[[A, B], [B, '6']]"))


def test_the_cell_measures_contacts_where_the_polygons_are() -> None:
    """A rectangle (a box) and a chamfer (an inset mesh) are both touched within ψ's tolerance."""
    spec = read_task(EXAMPLES / "peg_in_slot.yaml")
    world = PlanarWorld(spec.scene)  # type: ignore[arg-type]
    try:
        world.reset(Pose2(0.0035, 0.03, 0.0))
        for _ in range(480):  # press the peg's corner B onto the chamfer (edge 4)
            sample = world.sense()
            world.command(np.array([5 * (0.0035 - sample.pose.x_m), -0.01, 0.0]), 3.0)
            world.step()
        sample = world.sense()
        assert frozenset({"4", "B"}) in world.cell.formation(sample).pairs
        assert world.ground_truth_formation(sample) == world.cell.formation(sample)
    finally:
        world.close()


def test_a_diagonal_waypoint_segment_is_a_straight_line_at_its_speed() -> None:
    spec = read_task(EXAMPLES / "block_in_corner.yaml")
    demo = spec.demonstrations[0].model_copy(
        update={
            "waypoints": [
                WaypointSpec(x_m=-0.1, y_m=0.08),
                WaypointSpec(x_m=-0.04, y_m=0.045, speed_m_s=0.02),  # 30° below horizontal
            ]
        }
    )
    log = record(spec, demo)
    start, end = np.array([-0.1, 0.08]), np.array([-0.04, 0.045])
    along = (end - start) / np.linalg.norm(end - start)
    offsets = log.pose[:, :2] - start
    across = np.abs(offsets @ np.array([-along[1], along[0]]))
    assert across.max() < 2e-4  # on the line, not 45° first and then straight on
    moving = np.flatnonzero((offsets @ along > 0.005) & (offsets @ along < 0.055))
    speed = np.linalg.norm(np.diff(log.pose[moving, :2], axis=0), axis=1) / np.diff(
        log.time_s[moving]
    )
    assert np.median(speed) == pytest.approx(0.02, rel=0.02)


def test_a_slide_presses_on_the_surface_with_the_declared_force() -> None:
    spec = read_task(EXAMPLES / "block_in_corner.yaml")  # down-then-slide: y held 3 mm below
    log = record(spec, spec.demonstrations[0])
    sliding = (log.pose[:, 0] > -0.05) & (log.pose[:, 0] < 0.0)
    normal = -log.forces_n[sliding, 0, 1]  # the floor's load, pressed down
    friction = spec.scene.friction
    assert np.median(normal) == pytest.approx(4.0 / np.hypot(1.0, friction), rel=0.05)
    limits = push_limits(4.0, np.array([0.0, -0.015]))  # held back across the travel only
    assert limits == pytest.approx([0.0, 4.0])
    assert push_limits(4.0, np.array([3e-4, -4e-4])) == pytest.approx([1.2, 1.6])


def test_logs_round_trip_and_samples_carry_every_force_channel(tmp_path: Path) -> None:
    spec = read_task(EXAMPLES / "block_in_corner.yaml")
    log = record(spec, spec.demonstrations[1])
    path = log.save(tmp_path / "wall-first")
    loaded = PlanarLog.load(path)
    assert loaded.part_names == ["corner"]
    assert np.array_equal(loaded.forces_n, log.forces_n)
    sample = loaded.samples()[-1]
    assert isinstance(sample, PlanarSample)
    assert sample.support_forces_n["corner"] > 1.0


def test_a_goal_pose_just_off_the_contact_means_the_contact(tmp_path: Path) -> None:
    text = (EXAMPLES / "block_in_corner.yaml").read_text()
    source = tmp_path / "near.yaml"  # 1 mm above the floor: geometry alone says free motion
    source.write_text(
        text.replace("pose: {x_m: 0.02, y_m: 0.015,", "pose: {x_m: 0.02, y_m: 0.016,")
    )
    code, output = _hds("discover", source, "-o", tmp_path / "out.yaml", "--budget-s", "20")
    assert code == 0, output
    spec = read_task(tmp_path / "out.yaml")
    assert not spec.state(spec.goal).formation.is_free and spec.goal != spec.start


def test_a_demonstration_the_automaton_cannot_hold_names_the_missing_transitions(
    discovered: Path,
) -> None:
    spec = read_task(discovered)
    demo = spec.demonstrations[0]
    log = discovered.parent / str(demo.recording(spec.name))
    code, output = _hds("segment", discovered, log, "--json")
    first = tuple(json.loads(output[output.index("{") :])["path"][:2])
    data = spec.model_dump(mode="json", exclude_unset=True)
    data["transitions"] = [arc for arc in data["transitions"] if tuple(arc) != first]
    if [first[0], spec.goal] not in data["transitions"]:
        data["transitions"].append([first[0], spec.goal])  # the goal stays reachable
    pruned = discovered.parent / "pruned.yaml"
    write_task(TaskSpec.model_validate(data), pruned)
    code, output = _hds("plan", pruned)
    assert code == 2 and "Traceback" not in output
    assert f"demonstration {demo.name!r} makes transitions the automaton lacks" in output
    assert f"{first[0]} -> {first[1]}" in output and "run 'hds discover' again" in output


def test_start_regions_and_timed_waypoints() -> None:
    from hds_tasks.planar.waypoints import segments
    from hds_tasks.planar.world import start_poses

    text = (EXAMPLES / "block_in_corner.yaml").read_text()
    region = "region: {x_m: [-0.07, -0.05], y_m: [0.04, 0.06], theta_deg: [-5, 5]}"
    spec = parse_task(text.replace("pose: {x_m: -0.06, y_m: 0.05, theta_deg: 0}", region)).spec
    assert spec.scene is not None and spec.scene.start.region is not None
    poses = start_poses(spec.scene, np.random.default_rng(0), 20)
    assert len({p.x_m for p in poses}) == 20
    assert all(-0.07 <= p.x_m <= -0.05 and 0.04 <= p.y_m <= 0.06 for p in poses)
    assert all(abs(np.degrees(p.theta_rad)) <= 5 for p in poses)
    timed = text.replace(
        "- {x_m: -0.06, y_m: 0.012, speed_m_s: 0.03, force_n: 4}",
        "- {x_m: -0.06, y_m: 0.012, speed_m_s: 0.03, force_n: 4, duration_s: 0.5}",
    )
    spec = parse_task(timed).spec
    demo = spec.demonstrations[0]
    plan = segments(spec.scene, demo.waypoints)  # type: ignore[arg-type]
    assert plan[0].duration_s == 0.5 and plan[1].duration_s is None
    log = record(spec, demo)
    lowered = np.flatnonzero(log.time_s <= 0.5)[-1]
    assert log.pose[lowered, 1] > 0.05 - 0.5 * 0.03 - 1e-3  # half a second at 0.03 m/s at most
    assert log.time_s[-1] > 0.5  # then the slide: the timed segment did not end the program


def test_a_task_file_of_a_plugin_that_does_not_bind_keeps_its_options(tmp_path: Path) -> None:
    shipped = Path(__file__).resolve().parents[2] / "tasks" / "hds_tasks" / "spindle"
    code, output = _hds("demonstrate", shipped / "spindle.yaml", "-s", "shallow")
    assert code == 2 and "give -o DIR" in output
    code, output = _hds("demonstrate", shipped / "spindle.yaml", "-s", "shallow", "-o", tmp_path)
    assert code == 0, output
    assert (tmp_path / "shallow-seed0.npz").is_file()


def test_regions_of_free_space_refine_discovery_and_rediscovery_replaces_the_automaton(
    tmp_path: Path,
) -> None:
    source = tmp_path / "slot.yaml"
    text = (EXAMPLES / "peg_in_slot.yaml").read_text()
    refine = (
        "refine:\n  - {channel: region, regions: {above: {x_m: [-0.02, 0.02], "
        "y_m: [0.0, 0.035]}}}\n"
    )
    source.write_text(text + refine)
    code, output = _hds("discover", source, "--in-place", "--budget-s", 30)
    assert code == 0, output
    spec = read_task(source)
    free = [s for s in spec.states if s.formation.is_free]
    assert {tuple(s.bands) for s in free} == {("above",), ("elsewhere",)}
    assert {s.id for s in free} == {"1·elsewhere", "1·above"}  # one formation, two regions
    assert all(not s.bands for s in spec.states if not s.formation.is_free)  # free space only
    assert spec.state(spec.start).bands == ["elsewhere"]  # the peg starts high above the slot
    # a changed refine: makes the discovered states stale; validate says so, discover replaces
    source.write_text(source.read_text().replace("y_m: [0.0, 0.035]", "y_m: [0.0, 0.03]"))
    assert _hds("validate", source)[0] == 0  # band names unchanged: still a valid automaton
    stale = source.read_text().replace(
        "refine:\n  - {channel: region",
        "refine:\n  - {channel: theta, bands_deg: [5]}\n  - {channel: region",
        1,
    )
    source.write_text(stale)
    code, output = _hds("validate", source)
    assert code == 2 and "run 'hds discover FILE --in-place' again" in output
    code, output = _hds("discover", source, "--in-place", "--budget-s", 10)
    assert code == 0, output
    assert any(s.bands[:1] == ["t0"] for s in read_task(source).states)


def test_diagnose_suggests_the_band_that_separates_exits() -> None:
    spindle = Path(__file__).resolve().parents[2] / "tasks" / "hds_tasks" / "spindle"
    code, output = _hds("db", spindle / "spindle.yaml", "--diagnose")
    assert code == 0, output
    assert "diagnosis: states whose exits depend on a channel at entry" in output
    assert "refine:\n  - {channel:" in output
    code, output = _hds("db", spindle / "spindle.yaml", "--diagnose", "--json")
    assert code == 0, output
    data = json.loads(output[output.index("{") :])
    assert data["diagnosis"] and {"state", "channel", "boundary", "exits_below"} <= set(
        data["diagnosis"][0]
    )
    for item in data["diagnosis"]:  # every suggestion separates the exits it names
        assert not set(item["exits_below"]) & set(item["exits_above"])
    code, output = _hds("db", EXAMPLES / "spindle_like.yaml", "--diagnose")
    assert code == 2 and "name the task plugin in 'task:'" in output


def test_a_log_path_outside_the_folder_is_read_with_a_warning_never_written(
    tmp_path: Path,
) -> None:
    """A shared task file cannot make ``hds demonstrate`` write outside its folder; reading a
    log from outside is allowed and reported by validate."""
    task = tmp_path / "inner" / "corner.yaml"
    task.parent.mkdir()
    text = (EXAMPLES / "block_in_corner.yaml").read_text()
    task.write_text(
        text.replace(
            "  - name: down-then-slide\n", "  - name: down-then-slide\n    log: ../x.npz\n"
        )
    )
    code, output = _hds("validate", str(task))
    assert code == 0 and "demonstrations[0].log: reads '../x.npz', outside" in output
    code, output = _hds("demonstrate", str(task), "--strategy", "down-then-slide")
    assert code == 2 and "outside the task file's folder" in output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["inner"]


def test_run_streams_resumes_records_and_a_recording_renders(
    discovered: Path, tmp_path: Path
) -> None:
    results, recordings = tmp_path / "results.jsonl", tmp_path / "recordings"
    words = ["run", str(discovered), "--trials", "2", "--out", str(results)]
    first = CliRunner().invoke(app, [*words, "--record", str(recordings), "--workers", "2"])
    assert first.exit_code == 0, first.output
    assert "run: 2/2 trials" in first.stderr  # progress on stderr, not on stdout
    assert "run: " not in first.stdout and "recordings:" in first.stdout
    again = CliRunner().invoke(app, [*words, "--json"])
    assert again.exit_code == 0, again.output
    result = json.loads(again.stdout)  # stdout is the JSON document alone
    assert result["resumed_trials"] == 2 and "run: " not in again.stderr  # silent: piped
    assert len(results.read_text().splitlines()) == 2
    traces = sorted(recordings.glob("*.npz"))
    assert len(traces) == 2 and all(t.with_suffix(".json").exists() for t in traces)
    code, output = _hds("render", discovered, "--trace", traces[0], "-o", tmp_path / "trial.gif")
    assert code == 0, output
    from PIL import Image

    with Image.open(tmp_path / "trial.gif") as gif:
        assert gif.n_frames > 3
    code, output = _hds("render", discovered, "--trace", traces[0], "-o", tmp_path / "t.png")
    assert code == 2 and "ending in .gif" in output
    code, output = _hds("render", discovered, "--trace", results, "-o", tmp_path / "t.gif")
    assert code == 2 and "not a readable .npz" in output


def test_run_learn_plans_with_and_adds_to_the_execution_record(discovered: Path) -> None:
    record = discovered.with_name("discovered.executions.jsonl")
    recorded = 0
    try:
        for _ in range(2):  # the second run plans with the first run's attempts
            result = CliRunner().invoke(
                app, ["run", str(discovered), "--learn", "--json", "--workers", "1"]
            )
            assert result.exit_code == 0, result.output
            data = json.loads(result.stdout)
            attempts = sum(len(t["attempts"]) for t in data["trial_attempts"])
            assert attempts >= 1
            assert data["attempts_recorded"] == {"file": str(record), "added": attempts}
            assert data["weights"] == {"executed": 30.0}  # the record weighs in the plan
            recorded += attempts
            assert len(record.read_text().splitlines()) == recorded  # appended, never rewritten
    finally:
        record.unlink(missing_ok=True)


def test_a_failed_trial_says_where_it_failed(discovered: Path) -> None:
    from hds_tasks.planar.run import sweep, trial

    from hds.plugins import RunRequest

    plan, _ = sweep(RunRequest(discovered, trials=1))
    output = trial({**plan.job, "max_time_s": 0.2}, plan.trials[0], True)
    failure = output.result["failure"]
    assert output.result["success"] is False and failure["reason"] == "timeout"
    assert set(failure) == {
        *("reason", "state", "desired", "time_s", "pose", "formation", "explanation")
    }
    assert failure["explanation"]["kind"] == "time-limit"  # the trial's, not the DEC's
    assert set(failure["explanation"]) == {"kind", "what", "change"}
    assert failure["desired"].count("->") == 1 and len(failure["pose"]) == 3
    assert 0.2 <= failure["time_s"] < 0.3
    assert output.recording is not None
    assert output.recording.metadata["outcome"]["failure"] == failure
    assert (
        output.recording.arrays["trace_state"].shape
        == output.recording.arrays["trace_time_s"].shape
    )


def test_discover_in_place_keeps_the_files_comments_and_order(tmp_path: Path) -> None:
    source = tmp_path / "corner.yaml"
    original = "# My corner task: keep this note.\n" + (
        (EXAMPLES / "block_in_corner.yaml").read_text().replace("scene:\n", "scene:  # as built\n")
    )
    source.write_text(original)
    code, output = _hds("discover", source, "-o", source, "--budget-s", "40")
    assert code == 2 and "give --in-place to write the automaton into it" in output
    assert source.read_text() == original  # nothing written
    code, output = _hds("discover", source, "--in-place", "--budget-s", "40")
    assert code == 0, output
    written = source.read_text().splitlines()
    kept = iter(written)
    assert all(line in kept for line in original.splitlines())  # every line, in order
    spec = read_task(source)
    assert spec.discovered and spec.start is not None and len(spec.states) > 2
    code, output = _hds("discover", "spindle", "--in-place")
    assert code == 2 and "--in-place writes into a task file" in output
    code, output = _hds("discover", source)
    assert code == 2 and "give -o FILE" in output


def test_validate_flags_recordings_made_from_other_waypoints(tmp_path: Path) -> None:
    source = tmp_path / "corner.yaml"
    shutil.copy(EXAMPLES / "block_in_corner.yaml", source)
    code, output = _hds("demonstrate", source, "--all")
    assert code == 0, output
    code, output = _hds("validate", source)
    assert code == 0 and "recorded from another version" not in output
    text = source.read_text()
    edited = text.replace(
        "{x_m: 0.025, y_m: 0.05, speed_m_s: 0.03", "{x_m: 0.024, y_m: 0.05, speed_m_s: 0.03", 1
    )
    assert edited != text
    source.write_text(edited)
    line = next(n for n, row in enumerate(edited.splitlines(), 1) if "wall-first" in row) + 2
    code, output = _hds("validate", source)
    assert code == 2
    assert (
        f"{source}:{line}:7: demonstrations[1].waypoints: demos/block-in-corner/"
        "wall-first.npz: recorded from another version of the scene or of the waypoints of "
        "'wall-first'" in output
    )
    assert "down-then-slide" not in output  # its waypoints did not change


def test_a_recording_does_not_depend_on_the_scenes_execution_settings() -> None:
    from hds_tasks.planar.waypoints import digest

    from hds.spec.scene import SceneSpec

    spec = read_task(EXAMPLES / "block_in_corner.yaml")
    scene, demonstration = spec.scene, spec.demonstrations[0]
    recorded = digest(scene, demonstration)
    tuned = scene.model_copy(
        update={"graze_tube_m": 0.005, "free_clearance_m": None, "localise_from_contacts": False}
    )
    assert digest(tuned, demonstration) == recorded  # re-tuning execution keeps recordings
    assert {"graze_tube_m", "free_clearance_m", "variation"} <= SceneSpec.EXECUTION_SETTINGS
    assert SceneSpec.EXECUTION_SETTINGS.issubset(SceneSpec.model_fields)  # no misspelt name
    assert digest(scene.model_copy(update={"friction": 0.4}), demonstration) != recorded


def test_a_recording_that_ends_short_of_the_goal_is_named_when_it_is_made(
    tmp_path: Path,
) -> None:
    """A demonstration whose slide stalls before the pocket ends elsewhere than the goal:
    ``hds demonstrate`` says where, how far from its last waypoint and what to change; a
    demonstration that ends in the goal draws no such warning, and the planner's no-path error
    names where the demonstrations end."""
    source = Path(__file__).resolve().parents[1] / "data" / "refine" / "wall_then_pocket.yaml"
    text = source.read_text().replace(
        "  - name: one-long-push\n",
        "  - name: pushed-into-the-face\n"
        "    waypoints:\n"
        "      - {x_m: -0.045, y_m: 0.025}\n"
        "      - {x_m: -0.045, y_m: -0.004, speed_m_s: 0.03, force_n: 3.0}\n"
        "  - name: pushed-then-held\n"
        "    waypoints:\n"
        "      - {x_m: -0.045, y_m: 0.025}\n"
        "      - {x_m: -0.045, y_m: -0.004, speed_m_s: 0.03, force_n: 3.0}\n"
        "      - {x_m: -0.045, y_m: -0.004, duration_s: 0.5, force_n: 3.0}\n"
        "  - name: one-long-push\n",
    )
    task = tmp_path / "pocket.yaml"
    task.write_text(text)
    runner = CliRunner()
    short = runner.invoke(app, ["demonstrate", str(task), "-s", "pushed-into-the-face"])
    assert short.exit_code == 0, short.output
    assert "pushed-into-the-face.npz: the recording ends in state " in short.output
    assert "not in the goal 5; it stalled " in short.output
    assert "into the contact 7-A 0° off its normal, inside its friction angle" in short.output
    assert "; the motion stopped for good at t = " in short.output
    assert "on its way to waypoint 2 of 2" in short.output  # where, not only how far
    held = runner.invoke(app, ["demonstrate", str(task), "-s", "pushed-then-held"])
    assert "on its way to waypoint 2 of 3" in held.output, held.output  # not the last one
    whole = runner.invoke(app, ["demonstrate", str(task), "-s", "slide-then-drop"])
    assert whole.exit_code == 0 and "warning" not in whole.output, whole.output
    document = yaml.safe_load(text)
    document["demonstrations"] = [
        d for d in document["demonstrations"] if d["name"] == "pushed-into-the-face"
    ]
    lone = tmp_path / "lone.yaml"
    lone.write_text(yaml.safe_dump(document, allow_unicode=True, sort_keys=False))
    planned = runner.invoke(app, ["plan", str(lone)])
    assert planned.exit_code != 0
    assert "the demonstrations end pushed-into-the-face in " in planned.output
    assert "none in 5: record one that ends there" in planned.output


def test_a_task_files_recording_is_the_same_for_every_demonstrator_seed() -> None:
    """``hds demonstrate --seed`` varies a plugin's scripted demonstrator; a task file's
    waypoints are recorded on the nominal cell, as its help says."""
    spec = read_task(EXAMPLES / "block_in_corner.yaml")
    first, other = (record(spec, spec.demonstrations[0], seed) for seed in (0, 7))
    assert np.array_equal(first.pose, other.pose)
    assert np.array_equal(first.forces_n, other.forces_n)
