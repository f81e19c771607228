"""A conformance checker for task plugins, for a plugin author's own CI.

``check_task("my_task").raise_for_failures()`` loads the plugin through its entry point and
exercises every hook it offers, each on a small budget: the shipped task file validates (its
logs segmented), a demonstration is recorded and its log segmented into a path of the automaton,
the scene renders to a PNG, every experiment's settings model has defaults and a JSON Schema.
Experiments and plan executions are not run (they are long); test those in the plugin's suite.
"""

from __future__ import annotations

import tempfile
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Literal

from hds.errors import HdsError
from hds.plugins import Demonstrate, Experiment, Render, TaskPlugin, load_task, resolve_logs
from hds.spec import read_task

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


class ConformanceError(HdsError, AssertionError):
    """A task plugin failed one or more conformance checks."""


@dataclass(frozen=True)
class Check:
    """One check: its name, whether it passed, and what went wrong."""

    name: str
    passed: bool
    message: str = ""


@dataclass
class ConformanceReport:
    """Every check run on one plugin."""

    task: str
    checks: list[Check] = field(default_factory=list)

    @property
    def failures(self) -> list[Check]:
        return [check for check in self.checks if not check.passed]

    @property
    def ok(self) -> bool:
        return not self.failures

    def raise_for_failures(self) -> None:
        """Raise :class:`ConformanceError` listing every failed check."""
        if self.failures:
            lines = [f"- {check.name}: {check.message}" for check in self.failures]
            raise ConformanceError(
                f"task plugin {self.task!r} failed {len(lines)} check(s):\n" + "\n".join(lines)
            )

    def run(self, name: str, check: Callable[[], str | None]) -> bool:
        """Run one check; it fails by raising or by returning a message."""
        try:
            message = check()
        except Exception as error:  # a conformance check reports every failure, of any kind
            where = traceback.extract_tb(error.__traceback__)[-1]
            message = (
                f"{type(error).__name__}: {error} ({Path(where.filename).name}:{where.lineno})"
            )
        self.checks.append(Check(name, message is None, message or ""))
        return message is None


def check_task(
    name: str, *, demonstrations: Literal["none", "one", "all"] = "one", seed: int = 0
) -> ConformanceReport:
    """Check the installed task plugin ``name``; see the module docstring."""
    report = ConformanceReport(name)
    plugins: list[TaskPlugin] = []
    if not report.run("loads", lambda: _load(name, plugins)):
        return report
    plugin = plugins[0]
    report.run("describes itself", lambda: None if plugin.summary.strip() else "empty summary")
    task_file = plugin.task_file
    if task_file is not None:
        report.run("task file validates", lambda: _task_file(plugin, task_file))
    strategies = {"none": [], "one": list(plugin.strategies[:1]), "all": list(plugin.strategies)}
    demonstrate = plugin.demonstrate
    if demonstrate is not None:
        if not plugin.strategies:
            report.checks.append(Check("demonstrates", False, "demonstrate without strategies"))
        with tempfile.TemporaryDirectory() as folder:
            for strategy in strategies[demonstrations]:
                report.run(
                    f"demonstrates {strategy!r}",
                    partial(_demonstration, plugin, demonstrate, strategy, Path(folder), seed),
                )
    render = plugin.render
    if render is not None:
        report.run("renders the scene", lambda: _render(render))
    for experiment in plugin.experiments:
        report.run(
            f"experiment {experiment.name!r} has default settings", partial(_schema, experiment)
        )
    names = [experiment.name for experiment in plugin.experiments]
    if len(set(names)) != len(names):
        report.checks.append(Check("experiment names", False, f"duplicates in {names}"))
    return report


def _schema(experiment: Experiment) -> str | None:
    """The experiment's settings build from their defaults alone."""
    return None if experiment.settings().model_json_schema() else "no schema"


def _load(name: str, found: list[TaskPlugin]) -> str | None:
    plugin = load_task(name)
    if plugin.name != name:
        return f"the plugin calls itself {plugin.name!r}, its entry point {name!r}"
    found.append(plugin)
    return None


def _task_file(plugin: TaskPlugin, file: Path) -> str | None:
    spec = resolve_logs(read_task(file), file.parent)
    if spec.task not in (None, plugin.name):
        return f"{file} names the task {spec.task!r}, not {plugin.name!r}"
    return None


def _demonstration(
    plugin: TaskPlugin, demonstrate: Demonstrate, strategy: str, folder: Path, seed: int
) -> str | None:
    log = demonstrate(strategy, folder, seed)
    if not Path(log).is_file():
        return f"demonstrate returned {log}, which is not a file"
    if plugin.segment is None or plugin.task_file is None:
        return None
    spec = read_task(plugin.task_file)
    path, durations, _ = plugin.segment(Path(log), spec)
    declared = {state.id for state in spec.states}
    if len(path) != len(durations) + 1 or not set(path) <= declared:
        return f"segmenting {Path(log).name} gave {path} with {len(durations)} durations"
    return None


def _render(render: Render) -> str | None:
    with tempfile.TemporaryDirectory() as folder:
        image = render(Path(folder) / "scene.png")
        if Path(image).read_bytes()[:8] != PNG_SIGNATURE:
            return f"render wrote {image}, which is not a PNG"
    return None
