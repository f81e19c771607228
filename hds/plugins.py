"""Task plugins, found through the ``hds.tasks`` entry-point group and loaded only on demand.

First-party tasks register exactly as third-party ones do, in their distribution's metadata::

    [project.entry-points."hds.tasks"]
    spindle = "hds_tasks.spindle:plugin"

Nothing here runs at ``import hds``; a plugin that fails to import raises :class:`PluginError`
naming its distribution and the import error.
"""

from __future__ import annotations

import difflib
import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from importlib.metadata import EntryPoint, entry_points
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

from pydantic import BaseModel, BeforeValidator

from hds.errors import PluginError, UnknownNameError

if TYPE_CHECKING:
    from hds.automaton import StateId
    from hds.errors import Diagnostic
    from hds.experiments import Runner
    from hds.planning.diagnose import Entry
    from hds.spec.models import DemonstrationSpec, TaskSpec
    from hds.spec.yaml_source import YamlDocument

GROUP = "hds.tasks"


def _split_commas(value: object) -> object:
    if isinstance(value, str):
        return tuple(part.strip() for part in value.split(",") if part.strip())
    return value


CommaSeparated = BeforeValidator(_split_commas)
"""For a tuple-valued experiment setting: ``--NAME a,b,c`` on the command line is the tuple
``(a, b, c)`` (``Annotated[tuple[float, ...], CommaSeparated]``)."""


@dataclass(frozen=True)
class Experiment:
    """An experiment a plugin offers: its settings model, how to run it and how to plot it.

    ``run(settings, runner)`` takes validated settings and the :class:`~hds.experiments.Runner`
    to run its sweep of trials with (workers, executor, result file, recordings are the
    runner's); it returns one JSON-serialisable object with at least ``experiment``, ``seed``
    and ``settings``; ``plot`` draws that object to a PNG file.
    """

    name: str
    summary: str
    settings: type[BaseModel]
    run: Callable[[Any, Runner], dict[str, Any]]
    plot: Callable[[Mapping[str, Any], Path], None] | None = None
    report: Callable[[Mapping[str, Any]], str] | None = None
    """A short human-readable summary of a result, for the terminal."""


class Demonstrate(Protocol):
    """``demonstrate(strategy, out_dir, seed)``: record one demonstration log, return its path."""

    def __call__(self, strategy: str, out_dir: Path | None, seed: int, /) -> Path: ...


class Render(Protocol):
    """``render(out_png)``: draw the simulated scene, return the picture's path."""

    def __call__(self, out_png: Path, /) -> Path: ...


class Animate(Protocol):
    """``animate(trace, out_gif)``: draw a trial recorded with ``--record`` as an animated GIF
    (the parts moving, the formation and the planned next event, the contact loads), return
    its path."""

    def __call__(self, trace: Path, out_gif: Path, /) -> Path: ...


class Discover(Protocol):
    """``discover(budget_s, seed, logs, progress)``: explore the task (after reading recorded
    logs, telling ``progress`` the budget spent as it goes), return its task file and a
    report."""

    def __call__(
        self,
        budget_s: float,
        seed: int,
        logs: Sequence[Path],
        progress: Callable[[float], None],
        /,
    ) -> tuple[TaskSpec, str]: ...


class Segment(Protocol):
    """``segment(log, spec)``: ψ and α on a recorded log, return ``(path, durations, report)``;
    a log that is a ROS bag comes with its ``demonstration`` (whose ``topics`` map its
    channels; several demonstrations may share one bag)."""

    def __call__(
        self, log: Path, spec: TaskSpec, /, *, demonstration: DemonstrationSpec | None = None
    ) -> tuple[list[StateId], list[float], dict[str, Any]]: ...


@dataclass(frozen=True)
class RunRequest:
    """What ``hds run`` asks a plugin to execute: the plan of ``disposition`` on ``task_file``,
    ``trials`` times with the DEC ``dec`` on the cells of ``seed``."""

    task_file: Path
    disposition: str | None = None
    dec: str | None = None
    """The DEC by the plugin's name for it, or a class of one's own (``module:Class``,
    ``path/to/file.py:Class``; None: the plugin's default)."""
    trials: int = 1
    seed: int = 0
    replan: bool = False
    gui: bool = False
    """Show the one trial in the simulator's window (the caller has checked for a display)."""
    weights: Mapping[str, float] = field(default_factory=dict)
    """Weights over the disposition's (``-w executed=30``)."""
    executions: Path | None = None
    """An execution record (:class:`hds.executions.ExecutionRecord`) the planner learns from
    (the ``executed`` cost term), read as it is when the request is made."""
    demonstrations: tuple[Path, ...] = ()
    """Demonstration logs beyond the task file's (recorded on demand during refinement), learned
    with them: segmented into the database and replayed by the DEC."""
    monitor: str | None = None
    """ψ (or ψ and α) of one's own, ``module:Class`` or ``path/to/file.py:Class`` (None: the
    plugin's process monitor); a plugin that reads no such class refuses it."""


class Run(Protocol):
    """``run(request, runner)``: execute the planned path in simulation through ``runner``,
    return successes, mean time, failures (each located) and the executed state paths."""

    def __call__(self, request: RunRequest, runner: Runner, /) -> Mapping[str, Any]: ...


class Entries(Protocol):
    """``entries(task_file)``: every demonstrated entry into a state, with its channel values and
    the exit taken."""

    def __call__(self, task_file: Path, /) -> Sequence[Entry]: ...


class Bind(Protocol):
    """``bind(task_file)``: the plugin specialised to one task file."""

    def __call__(self, task_file: Path, /) -> TaskPlugin: ...


class Stale(Protocol):
    def __call__(
        self, spec: Any, task_file: Path, /
    ) -> Sequence[tuple[tuple[str | int, ...], str]]: ...


class ExportBag(Protocol):
    def __call__(self, trials: Path | None, out: Path, /) -> str: ...


class CheckLog(Protocol):
    def __call__(self, log: Path, /) -> Sequence[str]: ...


@dataclass(frozen=True)
class TaskPlugin:
    """What an ``hds.tasks`` entry point refers to."""

    name: str
    summary: str
    experiments: Sequence[Experiment] = ()
    strategies: Sequence[str] = ()
    demonstrate: Demonstrate | None = field(default=None)
    """``demonstrate(strategy, out_dir, seed)`` records one demonstration log; returns its path
    (a plugin bound to a task file writes it where the file reads it when ``out_dir`` is
    None)."""
    render: Render | None = field(default=None)
    """``render(out_png)`` draws a picture of the simulated scene."""
    animate: Animate | None = field(default=None)
    """``animate(trace, out_gif)`` draws a recorded trial as an animated GIF."""
    discover: Discover | None = field(default=None)
    """``discover(budget_s, seed, logs, progress)`` explores the task after reading recorded
    logs; returns its TaskSpec and a report."""
    segment: Segment | None = field(default=None)
    """``segment(log, spec)`` → ``(path, durations, report)``: ψ and α on a recorded log."""
    task_file: Path | None = None
    """The task file the plugin ships (its automaton, dispositions, demonstrations)."""
    run: Run | None = field(default=None)
    """``run(request, runner)`` executes the planned path in simulation; returns successes,
    mean time, failures (each located) and the executed state paths."""
    entries: Entries | None = field(default=None)
    """``entries(task_file)`` → every demonstrated entry into a state with its channel values
    and the exit taken (:class:`hds.planning.diagnose.Entry`): what ``hds db --diagnose``
    reads to suggest a ``refine:`` band."""
    stale: Stale | None = field(default=None)
    """``stale(spec, task_file)`` → ``(location, message)`` of every recording beside the file
    that was made from another version of it (``hds validate`` reports them, located)."""
    check_log: CheckLog | None = field(default=None)
    """``check_log(log)`` → warnings about a freshly recorded log (``hds demonstrate`` prints
    them): a load the task's ψ does not explain, for example."""
    refine_skill: Experiment | None = field(default=None)
    """The plugin's refinement of a learned skill from the robot's own executions (PbD's
    fourth step for a skill rather than a plan): ``hds refine NAME`` runs it, with ``--rounds``,
    ``--seed`` (and ``--trials``) and its settings as ``--NAME VALUE``."""
    export: ExportBag | None = field(default=None)
    """``export(trials, out)`` writes the task's recorded demonstrations (``trials`` None) or
    the trial recordings in folder ``trials`` as a ROS 2 bag with MCAP storage at ``out``;
    returns what to print (for demonstrations, the task-file entries that import the bag)."""
    bind: Bind | None = field(default=None)
    """``bind(task_file)`` → the plugin specialised to one task file (a task declared in the
    file, for example by a ``scene:`` section); its hooks then act on that file's task."""


def attach_logs(spec: Any, task: str, logs: Sequence[Path], folder: Path) -> Any:
    """The task with ``logs`` as its demonstrations (paths relative to ``folder``, where the
    task file goes), segmented by plugin ``task`` when read; the paper's dispositions are added
    when the task has none."""
    import os

    from hds.planning.weights import PAPER_DISPOSITIONS
    from hds.spec.models import TaskSpec

    data = spec.model_dump(mode="json", exclude_unset=True)
    data["task"] = task
    data["demonstrations"] = [
        {"name": log.stem, "log": os.path.relpath(log, folder)} for log in logs
    ]
    data["dispositions"] = data.get("dispositions") or PAPER_DISPOSITIONS
    return TaskSpec.model_validate(data)


def with_demonstration_logs(spec: Any, logs: Sequence[Path]) -> Any:
    """The task with ``logs`` added to its demonstrations (each named after its file, read from
    its absolute path), the task file's own kept first."""
    if not logs:
        return spec
    from hds.spec.models import TaskSpec

    data = spec.model_dump(mode="json", exclude_unset=True)
    taken = {demo.name for demo in spec.demonstrations}
    added = []
    for log in logs:
        name = f"added-{log.parent.name}-{log.stem}"
        if name in taken:
            from hds.errors import UsageError

            raise UsageError(f"{log}: a demonstration named {name!r} is already in the task")
        taken.add(name)
        added.append({"name": name, "log": str(Path(log).resolve())})
    data["demonstrations"] = [*data.get("demonstrations", []), *added]
    return TaskSpec.model_validate(data)


def resolve_logs(spec: Any, base: Path, source: YamlDocument | None = None) -> Any:
    """The task with every ``log:`` demonstration segmented into a path with durations by the
    plugin named in ``task:`` (read back from :mod:`hds.segment_cache` when the same log, task
    and code were segmented before); log paths are relative to ``base`` (the task file's
    folder). A
    log that cannot be read is a :class:`~hds.errors.TaskSpecError` located at the
    demonstration that names it (in ``source``, the task file's YAML, when given)."""
    from hds.errors import HdsError, TaskSpecError, UsageError
    from hds.segment_cache import cached_segmentation
    from hds.spec.models import TaskSpec

    if not any(demo.recording(spec.name) for demo in spec.demonstrations):
        return spec
    if not spec.discovered:
        raise UsageError(
            f"{source.file if source is not None else base}: the task has no states yet; run "
            "'hds discover FILE -o FILE' to explore its scene and write them"
        )
    plugin = load_task(spec.plugin)
    if plugin.segment is None:
        raise PluginError(f"task plugin {spec.plugin!r} cannot segment demonstration logs")
    demonstrations = []
    for index, demo in enumerate(spec.demonstrations):
        recording = demo.recording(spec.name)
        if recording is None:
            demonstrations.append(demo.model_dump(mode="json", exclude_unset=True))
            continue
        if demo.waypoints is not None and not (base / recording).exists():
            raise UsageError(
                f"demonstration {demo.name!r} has not been recorded ({base / recording} is "
                "missing); run 'hds demonstrate FILE --all'"
            )
        try:
            package = plugin.segment.__module__.partition(".")[0]
            path, durations = cached_segmentation(
                plugin.segment, base / recording, spec, package, demo if demo.topics else None
            )
        except TaskSpecError:
            raise
        except HdsError as problem:
            from hds.bags import BagError

            field: tuple[str, ...] = ("log",) if demo.log is not None else ("waypoints",)
            if isinstance(problem, BagError) and problem.where:
                field = ("topics", *problem.where)
            raise TaskSpecError(
                [_demonstration_problem(source, base, (index, *field), str(problem))]
            ) from None
        arcs = set(spec.transitions)
        missing = [f"{a} -> {b}" for a, b in itertools.pairwise(path) if (a, b) not in arcs]
        if missing:
            raise UsageError(
                f"{base / recording}: demonstration {demo.name!r} makes transitions the "
                f"automaton lacks ({', '.join(missing)}); run 'hds discover' again (it explores "
                "the file's waypoint demonstrations) or add them to 'transitions'"
            )
        demonstrations.append({"name": demo.name, "path": path, "durations": durations})
    data = spec.model_dump(mode="json", exclude_unset=True)
    data["demonstrations"] = demonstrations
    try:
        return TaskSpec.model_validate(data)
    except ValueError as error:
        from hds.errors import Diagnostic

        raise TaskSpecError(
            [
                Diagnostic(
                    str(base),
                    0,
                    0,
                    "demonstrations",
                    f"a segmented log does not fit the automaton: {error}",
                )
            ]
        ) from None


def _demonstration_problem(
    source: YamlDocument | None, base: Path, where: tuple[int | str, ...], message: str
) -> Diagnostic:
    """A problem of demonstration ``where = (index, field, …)``, at its line when ``source``
    is the task file's YAML (the nearest line the YAML has for it)."""
    from hds.errors import Diagnostic
    from hds.spec.yaml_source import format_loc

    loc = ("demonstrations", *where)
    if source is None:
        return Diagnostic(str(base), 0, 0, format_loc(loc), message)
    mark = source.mark_for(loc)
    return Diagnostic(source.file, mark.line, mark.column, format_loc(loc), message)


@dataclass(frozen=True)
class TaskEntry:
    """An installed task plugin, not yet imported."""

    name: str
    target: str
    distribution: str


def _entry_points() -> dict[str, EntryPoint]:
    return {point.name: point for point in entry_points(group=GROUP)}


def installed_tasks() -> list[TaskEntry]:
    """Every task plugin installed, sorted by name, without importing any of them."""
    found = []
    for name, point in sorted(_entry_points().items()):
        distribution = point.dist.name if point.dist is not None else "unknown distribution"
        found.append(TaskEntry(name, point.value, distribution))
    return found


def load_task(name: str) -> TaskPlugin:
    """Import and return the plugin registered as ``name``."""
    points = _entry_points()
    point = points.get(name)
    if point is None:
        known = ", ".join(sorted(points)) or "none installed"
        close = difflib.get_close_matches(name, list(points), n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise UnknownNameError(f"unknown task {name!r} (installed: {known}){hint}")
    distribution = point.dist.name if point.dist is not None else "unknown distribution"
    try:
        plugin = point.load()
    except Exception as error:
        raise PluginError(
            f"task plugin {name!r} ({point.value}, from distribution {distribution!r}) failed "
            f"to load: {type(error).__name__}: {error}"
        ) from error
    if not isinstance(plugin, TaskPlugin):
        raise PluginError(
            f"task plugin {name!r} ({point.value}, from distribution {distribution!r}) is a "
            f"{type(plugin).__name__}, not an hds.plugins.TaskPlugin"
        )
    return plugin


def find_experiment(name: str) -> Experiment:
    """The experiment called ``name`` in any installed plugin (each plugin is loaded)."""
    found: dict[str, Experiment] = {}
    for entry in installed_tasks():
        for experiment in load_task(entry.name).experiments:
            found[experiment.name] = experiment
    if name in found:
        return found[name]
    known = ", ".join(sorted(found)) or "none installed"
    close = difflib.get_close_matches(name, list(found), n=1)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    raise UnknownNameError(f"unknown experiment {name!r} (installed: {known}){hint}")
