"""The spindle insertion task of paper 1 on a simulated planar stage: the cell and its sensors,
ψ, automaton discovery, scripted demonstrations and their segmentation, execution of event paths
with the paper's replay DEC, and the Table 1 experiment (``spindle-table``)."""

from __future__ import annotations

from pathlib import Path

from hds.plugins import Experiment, TaskPlugin


def _render(path: Path) -> Path:
    from hds.planar import Pose2
    from hds.sim import Camera, render_png
    from hds_tasks.spindle.insertion import reference_insertion
    from hds_tasks.spindle.scene import HEIGHT_M, SpindleScene

    scene = SpindleScene()
    try:
        scene.reset(Pose2(*reference_insertion()[2].pose))
        camera = Camera(
            target_m=(0.0, 0.02, HEIGHT_M),
            distance_m=0.45,
            yaw_deg=0.0,
            pitch_deg=-89.0,
            width_px=800,
            height_px=500,
        )
        return render_png(scene.sim, path, camera)
    finally:
        scene.close()


def _discover(budget_s: float, seed: int, logs):  # type: ignore[no-untyped-def]
    from hds.errors import NoPathError
    from hds_tasks.spindle.demonstrator import SpindleLog
    from hds_tasks.spindle.discovery import SEATED, coverage_table, discover

    found = discover(budget_s, seed, [SpindleLog.load(path) for path in logs])
    if SEATED not in found.dof:
        raise NoPathError(
            f"exploration did not reach the goal formation {SEATED} within "
            f"{budget_s:g} simulated seconds; give a larger --budget-s"
        )
    lines = [
        f"{len(found.formations)} formations, {len(found.transitions)} transitions in "
        f"{found.simulated_s:.0f} s simulated ({found.wall_s:.1f} s wall), in contact "
        f"{100 * found.in_contact_fraction:.0f} % of the time",
        "coverage (simulated s: formations): "
        + ", ".join(f"{t:.0f}: {n}" for t, n in coverage_table(found)),
    ]
    return found.to_spec(), "\n".join(lines)


def _segment(log_path: Path, spec):  # type: ignore[no-untyped-def]
    import difflib

    from hds_tasks.spindle.demonstrator import SpindleLog
    from hds_tasks.spindle.segmentation import segment

    log = SpindleLog.load(log_path)
    result = segment(log, spec)
    similarity = difflib.SequenceMatcher(a=result.path, b=result.truth_path).ratio()
    report = {
        "ground-truth path": result.truth_path,
        "path similarity to ground truth": round(similarity, 3),
        "samples agreeing with ground truth (exact)": round(result.exact_agreement, 3),
        "samples agreeing up to the near-flush rule": round(result.consistent_agreement, 3),
        "transient samples outside the automaton": result.unknown_samples,
    }
    return result.path, [round(d, 4) for d in result.durations], report


def _demonstrate(strategy: str, out_dir: Path, seed: int) -> Path:
    from hds_tasks.spindle.demonstrator import demonstrate

    return demonstrate(strategy, seed).save(Path(out_dir) / f"{strategy}-seed{seed}")


def _run(settings):  # type: ignore[no-untyped-def]
    from hds_tasks.spindle.experiment import run

    return run(settings)


def _settings() -> type:
    from hds_tasks.spindle.experiment import SpindleTableSettings

    return SpindleTableSettings


def _plot(result, path):  # type: ignore[no-untyped-def]
    from hds_tasks.spindle.plots import plot

    plot(result, path)


def _report(result):  # type: ignore[no-untyped-def]
    from hds_tasks.spindle.plots import report

    return report(result)


def _run_plan(task_file, disposition, dec, trials, seed, replan):  # type: ignore[no-untyped-def]
    from hds_tasks.spindle.experiment import run_plan

    return run_plan(task_file, disposition, dec, trials, seed, replan)


plugin = TaskPlugin(
    name="spindle",
    summary="Compressible spindle inserted between two supports on a planar stage (paper 1)",
    experiments=(
        Experiment(
            "spindle-table",
            "Demonstrated and EPP paths executed with the replay DEC (Table 1)",
            _settings(),
            _run,
            _plot,
            _report,
        ),
    ),
    render=_render,
    discover=_discover,
    segment=_segment,
    strategies=("tilt-in", "steep", "wasteful-loop", "slide-in", "shallow"),
    demonstrate=_demonstrate,
    task_file=Path(__file__).with_name("spindle.yaml"),
    run=_run_plan,
)
