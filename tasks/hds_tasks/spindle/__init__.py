"""The spindle insertion task of paper 1, an instance of the generic planar plugin: its cell is
the ``scene:`` section of ``spindle.yaml``, and ψ, segmentation, the replay and force DECs and
execution are the planar plugin's. What is genuinely the spindle's: the scripted demonstrator's
five human-like strategies (and the exploration sweeps built from them), and the Table 1
experiment (``spindle-table``)."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel

from hds.plugins import Experiment, RunRequest, TaskPlugin
from hds_tasks.planar import demonstrated_entries, export_bag, segment_log

if TYPE_CHECKING:
    from hds.experiments import Runner
    from hds.spec.models import TaskSpec
    from hds_tasks.spindle.experiment import SpindleTableSettings


def _render(path: Path) -> Path:
    from hds_tasks.planar.render import render_scene
    from hds_tasks.spindle.cell import scene

    return render_scene(scene(), path, title="spindle insertion (paper 1)")


def _animate(trace: Path, out_gif: Path) -> Path:
    from hds_tasks.planar.animation import animate_trial
    from hds_tasks.planar.trial_record import read_trial
    from hds_tasks.spindle.cell import scene

    return animate_trial(scene(), read_trial(trace), out_gif)


def _discover(
    budget_s: float, seed: int, logs: Sequence[Path], progress: Callable[[float], None]
) -> tuple[TaskSpec, str]:
    from hds_tasks.planar.logs import PlanarLog
    from hds_tasks.spindle.discovery import discover

    spec, found = discover(budget_s, seed, [PlanarLog.load(path) for path in logs], progress)
    return spec, found.report()


def _demonstrate(strategy: str, out_dir: Path | None, seed: int) -> Path:
    from hds.errors import UsageError
    from hds_tasks.spindle.demonstrator import demonstrate, save

    if out_dir is None:
        raise UsageError("give -o DIR, the folder for the log files")
    return save(demonstrate(strategy, seed), out_dir)


def _run(settings: SpindleTableSettings, runner: Runner) -> dict[str, Any]:
    from hds_tasks.spindle.experiment import run

    return run(settings, runner)


def _settings() -> type[BaseModel]:
    from hds_tasks.spindle.experiment import SpindleTableSettings

    return SpindleTableSettings


def _plot(result: Mapping[str, Any], path: Path) -> None:
    from hds_tasks.spindle.plots import plot

    plot(result, path)


def _report(result: Mapping[str, Any]) -> str:
    from hds_tasks.spindle.plots import report

    return report(result)


def _run_plan(request: RunRequest, runner: Runner) -> Mapping[str, Any]:
    from hds_tasks.spindle.experiment import run_plan

    return run_plan(request, runner)


plugin = TaskPlugin(
    name="spindle",
    summary="Compressible spindle inserted between two supports on a planar stage (paper 1)",
    experiments=(
        Experiment(
            "spindle-table",
            "Demonstrated and EPP paths executed by the robot (Table 1): the contact-driven DEC, "
            "the feature-frame DEC, the paper's replay and the force DEC as baselines",
            _settings(),
            _run,
            _plot,
            _report,
        ),
    ),
    render=_render,
    animate=_animate,
    discover=_discover,
    segment=segment_log,
    strategies=("tilt-in", "steep", "wasteful-loop", "slide-in", "shallow"),
    demonstrate=_demonstrate,
    task_file=Path(__file__).with_name("spindle.yaml"),
    run=_run_plan,
    entries=demonstrated_entries,
    export=lambda trials, out: export_bag(Path(__file__).with_name("spindle.yaml"), trials, out),
)
