"""The UR5 peg-in-hole task of paper 2, learned with dynamic movement primitives."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel

from hds.plugins import Experiment, RunRequest, TaskPlugin

if TYPE_CHECKING:
    from hds.experiments import Runner
    from hds_tasks.peg_in_hole.experiment import PegGeneralizationSettings


def _demonstrate(strategy: str, out_dir: Path | None, seed: int) -> Path:
    from hds.errors import UsageError
    from hds_tasks.peg_in_hole.scene import PegScene
    from hds_tasks.peg_in_hole.teacher import teach

    if out_dir is None:
        raise UsageError("give -o DIR, the folder for the log files")

    scene = PegScene(seed=seed)
    try:
        log = teach(scene, strategy, seed)
    finally:
        scene.close()
    return log.save(Path(out_dir) / f"{strategy}-seed{seed}")


def _run(settings: PegGeneralizationSettings, runner: Runner) -> dict[str, Any]:
    from hds_tasks.peg_in_hole.experiment import run

    return run(settings, runner)


def _settings() -> type[BaseModel]:
    from hds_tasks.peg_in_hole.experiment import PegGeneralizationSettings

    return PegGeneralizationSettings


def _plot(result: Mapping[str, Any], path: Path) -> None:
    from hds_tasks.peg_in_hole.plots import plot

    plot(result, path)


def _report(result: Mapping[str, Any]) -> str:
    from hds_tasks.peg_in_hole.plots import report

    return report(result)


def _refine_settings() -> type[BaseModel]:
    from hds_tasks.peg_in_hole.refine import PegRefineSettings

    return PegRefineSettings


def _refine(settings: Any, runner: Runner) -> dict[str, Any]:
    from hds_tasks.peg_in_hole.refine import refine

    return refine(settings, runner)


def _plot_refinement(result: Mapping[str, Any], path: Path) -> None:
    from hds_tasks.peg_in_hole.plots import plot_refinement

    plot_refinement(result, path)


def _refinement_report(result: Mapping[str, Any]) -> str:
    from hds_tasks.peg_in_hole.plots import refinement_report

    return refinement_report(result)


def _run_plan(request: RunRequest, runner: Runner) -> Mapping[str, Any]:
    from hds_tasks.peg_in_hole.run import run_plan

    return run_plan(request, runner)


def _render(path: Path) -> Path:
    from hds.sim import Camera, render_png
    from hds_tasks.peg_in_hole.scene import ORIGINAL_HOLE_XY_M, PLATE_TOP_Z_M, PegScene

    scene = PegScene()
    try:
        x, y = ORIGINAL_HOLE_XY_M
        scene.start_at(scene.ik([x, y, PLATE_TOP_Z_M + 0.03]))
        camera = Camera(
            target_m=(x / 2, y / 2, 0.25),
            distance_m=1.3,
            yaw_deg=60,
            pitch_deg=-25,
            width_px=800,
            height_px=600,
        )
        return render_png(scene.sim, path, camera)
    finally:
        scene.close()


plugin = TaskPlugin(
    name="peg_in_hole",
    summary="UR5 inserting a 10.2 mm peg into a 12 mm hole, learned with DMPs (paper 2)",
    experiments=(
        Experiment(
            "peg-generalization",
            "DMP trajectories to 32 holes on 4 circles",
            _settings(),
            _run,
            _plot,
            _report,
        ),
    ),
    strategies=("from-left", "from-right", "from-front-high", "hesitant", "overshoot"),
    demonstrate=_demonstrate,
    render=_render,
    run=_run_plan,
    refine_skill=Experiment(
        "peg-refinement",
        "the pure DMP refit from the force DEC's insertions where it failed, round by round",
        _refine_settings(),
        _refine,
        _plot_refinement,
        _refinement_report,
    ),
    task_file=Path(__file__).with_name("peg.yaml"),
)
