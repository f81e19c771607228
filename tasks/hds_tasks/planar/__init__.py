"""The generic planar plugin: any planar assembly task declared in a task file's ``scene:``
section — the cell in PyBullet, ψ/α from the pose and force channels, automaton discovery,
scripted demonstrations from the file's waypoint lists, their segmentation, the replay and
force DECs, and a picture of the scene. Bound to one task file by :func:`bind`."""

from __future__ import annotations

import functools
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hds.planning.diagnose import Entry
from hds.plugins import RunRequest, TaskPlugin

if TYPE_CHECKING:
    from hds.automaton import StateId
    from hds.experiments import Runner
    from hds.spec.models import DemonstrationSpec, TaskSpec
    from hds_tasks.planar.spec import PlanarSpec


def segment_log(
    log_path: Path, task: TaskSpec, *, demonstration: DemonstrationSpec | None = None
) -> tuple[list[StateId], list[float], dict[str, Any]]:
    """ψ and α on a recorded log: its state path, durations and agreement with the truth (a
    ROS bag's channels read by ``demonstration``'s topic map)."""
    import difflib

    from hds_tasks.planar.logs import PlanarLog, PlanarLogError
    from hds_tasks.planar.segmentation import segment
    from hds_tasks.planar.spec import planar_spec
    from hds_tasks.planar.waypoints import stale_message

    spec = planar_spec(task, log_path)
    if demonstration is not None and demonstration.topics is not None:
        from hds_tasks.planar.bag_log import planar_log

        log = planar_log(log_path, demonstration.topics, spec.scene, demonstration.name)
    else:
        log = PlanarLog.load(log_path)
    demo = next(
        (d for d in spec.demonstrations if d.name == log.metadata.get("demonstration")), None
    )
    if demo is not None and demo.waypoints is not None:
        stale = stale_message(demo, spec.scene, log.metadata)
        if stale is not None:
            raise PlanarLogError(f"{log_path}: {stale}")
    result = segment(log, spec)
    similarity = difflib.SequenceMatcher(a=result.path, b=result.truth_path).ratio()
    report = {
        "ground-truth path": result.truth_path,
        "path similarity to ground truth": round(similarity, 3),
        "samples agreeing with ground truth (exact)": round(result.exact_agreement, 3),
        "samples agreeing up to the near-flush rule": round(result.consistent_agreement, 3),
        "transient samples outside the automaton": result.unknown_samples,
        "warnings": result.warnings,
    }
    return result.path, [round(d, 4) for d in result.durations], report


def stale_recordings(task: TaskSpec, task_file: Path) -> list[tuple[tuple[str | int, ...], str]]:
    """Recorded waypoint demonstrations whose scene or waypoints have changed since (read from
    each recording's metadata, not segmented)."""
    import json

    from hds_tasks.planar.waypoints import stale_message

    if task.scene is None:
        return []
    found: list[tuple[tuple[str | int, ...], str]] = []
    for index, demo in enumerate(task.demonstrations):
        recording = demo.recording(task.name)
        if demo.waypoints is None or recording is None:
            continue
        metadata = (task_file.parent / recording).with_suffix(".json")
        try:
            recorded = json.loads(metadata.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue  # not recorded yet, or unreadable: reported when it is read
        stale = stale_message(demo, task.scene, recorded, task_file)
        if stale is not None:
            found.append((("demonstrations", index, "waypoints"), f"{recording}: {stale}"))
    return found


def demonstrated_entries(task_file: Path) -> list[Entry]:
    """Every demonstrated entry into a state: the compliant joint's compression (m) and the
    heading (°) at the moment ψ confirmed the state, and the state the demonstrator left it
    for (``hds db --diagnose``)."""
    import itertools
    import math

    from hds.automaton import Automaton
    from hds_tasks.planar.replay import log_visits, visited_state
    from hds_tasks.planar.run import load

    spec, logs = load(Path(task_file))
    automaton = Automaton.from_spec(spec)
    found = []
    for name, log in logs.items():
        visits = log_visits(log, automaton, spec)
        for visit, following in itertools.pairwise(visits):
            index = visit.confirmed_index
            channels = {"theta": math.degrees(math.remainder(log.pose[index, 2], math.tau))}
            if spec.scene.moving.compliant is not None:
                channels["compression"] = float(log.compression_m[index])
            found.append(
                Entry(
                    visited_state(automaton, visit),
                    visited_state(automaton, following),
                    channels,
                    name,
                )
            )
    return found


def export_bag(task_file: Path, trials: Path | None, out: Path) -> str:
    """Write the recorded demonstrations of ``task_file`` (``trials`` None) or the trial
    recordings in folder ``trials`` to the MCAP bag ``out``; what to print."""
    import os

    from hds.errors import UsageError
    from hds.spec.loader import read_task
    from hds_tasks.planar.bag_export import export_logs, export_trials
    from hds_tasks.planar.logs import PlanarLog
    from hds_tasks.planar.spec import planar_spec

    spec = planar_spec(read_task(task_file), task_file)
    if trials is not None:
        found = sorted(Path(trials).glob("*.npz"))
        if not found:
            raise UsageError(
                f"{trials}: no trial recordings (.npz); record some with --record {trials}"
            )
        visited = export_trials(spec.scene, found, out)
        lines = [
            f"{path.stem}: {' -> '.join(states)}"
            for path, states in zip(found, visited, strict=True)
        ]
        return "\n".join([f"wrote {out}: {len(found)} trial(s) on /hds", *lines])
    folder = Path(task_file).parent
    logs = []
    for demo in spec.demonstrations:
        recording = demo.recording(spec.name)
        if recording is None:
            continue
        path = folder / recording
        if demo.topics is not None:
            from hds_tasks.planar.bag_log import planar_log

            logs.append((demo.name, planar_log(path, demo.topics, spec.scene, demo.name)))
        elif not path.exists():
            raise UsageError(
                f"{task_file}: demonstration {demo.name!r} has no recording ({path} is "
                f"missing); run 'hds demonstrate {task_file} --all'"
            )
        else:
            logs.append((demo.name, PlanarLog.load(path)))
    if not logs:
        raise UsageError(f"{task_file}: no recorded demonstrations to export")
    beside = os.path.relpath(Path(out).resolve(), folder.resolve())
    named = str(out) if beside.startswith("..") else beside  # as given: for a file beside it
    entries = export_logs(spec.scene, logs, out, named)
    return f"wrote {out}: {len(logs)} demonstration(s); to read them back:\n{entries}"


def bind(task_file: Path) -> TaskPlugin:
    """The plugin for one task file: its scene, its waypoint demonstrations (its automaton is
    not read here: discovery replaces it, and the hooks that plan read the file again)."""
    from hds.errors import UsageError
    from hds.spec.loader import read_task
    from hds.spec.models import leaves_folder
    from hds_tasks.planar.spec import planar_spec

    spec = planar_spec(read_task(task_file, without_automaton=True), task_file)
    folder = Path(task_file).parent

    def demonstrate(name: str, out_dir: Path | None, seed: int) -> Path:
        from hds_tasks.planar.waypoints import record

        demo = next(d for d in spec.demonstrations if d.name == name)
        recording = demo.recording(spec.name)
        if out_dir is not None:
            target = Path(out_dir) / name
        elif recording is None:
            raise ValueError(f"demonstration {name!r} is a path with durations: nothing to record")
        elif leaves_folder(recording):
            raise UsageError(
                f"{task_file}: demonstration {name!r} would be recorded at {recording!r}, "
                "outside the task file's folder; give it a log: path inside the folder, or none "
                "(recordings then go to demos/TASK/NAME.npz)"
            )
        else:
            target = folder / recording
        return record(spec, demo, seed).save(target.with_suffix(""))

    def render(path: Path) -> Path:
        from hds_tasks.planar.render import render_scene

        return render_scene(spec.scene, path, title=spec.name)

    def animate(trace: Path, out_gif: Path) -> Path:
        from hds_tasks.planar.animation import animate_trial
        from hds_tasks.planar.trial_record import read_trial

        return animate_trial(spec.scene, read_trial(trace), out_gif)

    def discover(
        budget_s: float, seed: int, logs: Sequence[Path], progress: Callable[[float], None]
    ) -> tuple[TaskSpec, str]:
        from hds.errors import NoPathError
        from hds_tasks.planar.blunt_corners import blunted_corners
        from hds_tasks.planar.discovery import discovered_spec, explore

        blunted = blunted_corners(spec.scene)
        found = explore(spec, budget_s, seed, progress=progress)
        try:
            discovered = discovered_spec(spec, found, budget_s)
        except NoPathError as error:  # a blunted corner may be why: say it with the error
            raise NoPathError("; ".join([str(error), *blunted])) from None
        warnings = [f"warning: {text}" for text in blunted]
        return discovered, "\n".join([found.report(), *warnings])

    def run(request: RunRequest, runner: Runner) -> Mapping[str, Any]:
        from hds_tasks.planar.run import run_plan

        return run_plan(request, runner)

    def check_log(path: Path) -> list[str]:
        from hds_tasks.planar.cell import PlanarCell
        from hds_tasks.planar.logs import PlanarLog
        from hds_tasks.planar.segmentation import short_of_goal, unseen_loads
        from hds_tasks.planar.waypoints import REACHED_M

        log = PlanarLog.load(path)
        cell = PlanarCell(spec.scene, log.offsets_m)
        samples = log.samples()
        seen = [cell.contact_formation(sample) for sample in samples]
        source = str(log.metadata.get("source", path.name))
        found = unseen_loads(samples, cell, seen, source)
        return [*found, *short_of_goal(log, with_automaton(), REACHED_M)]

    @functools.cache
    def with_automaton() -> PlanarSpec:
        """The task file read with its automaton (if it has one), once per binding."""
        return planar_spec(read_task(task_file), task_file)

    return TaskPlugin(
        name=spec.name,
        summary=spec.description or f"planar task {spec.name}",
        strategies=tuple(d.name for d in spec.demonstrations if d.waypoints is not None),
        demonstrate=demonstrate,
        render=render,
        animate=animate,
        discover=discover,
        segment=segment_log,
        task_file=Path(task_file),
        run=run,
        entries=demonstrated_entries,
        stale=stale_recordings,
        check_log=check_log,
        export=lambda trials, out: export_bag(Path(task_file), trials, out),
    )


plugin = TaskPlugin(
    name="planar",
    summary="Any planar task declared in a task file's scene: section (give the file)",
    segment=segment_log,
    entries=demonstrated_entries,
    stale=stale_recordings,
    bind=bind,
)
