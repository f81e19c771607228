"""The paper's Figures 5–7 as one PNG: generated trajectories and holes, success map, success
rate against distance."""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from hds.figures import DPI, column_width_in, write_png
from hds.user_mappings import display_name


def _save(figure: Any, path: Path) -> None:
    """Lay out, write ``figure`` as a PNG atomically, and close it."""
    figure.tight_layout()
    write_png(figure, path, DPI)


def plot(result: Mapping[str, Any], path: Path) -> None:
    """Draw the three panels for a ``peg-generalization`` result."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle

    origin = result["settings"]["original_hole_xy_m"]
    figure = plt.figure(figsize=(column_width_in(DPI), 7.6))
    grid = figure.add_gridspec(2, 2, height_ratios=(1.15, 1))
    paths, holes = figure.add_subplot(grid[0, 0]), figure.add_subplot(grid[0, 1])
    rate = figure.add_subplot(grid[1, :])
    for trajectory in result["trajectories_tip_xy_m"]:
        xs = [(p[0] - origin[0]) * 1000 for p in trajectory]
        ys = [(p[1] - origin[1]) * 1000 for p in trajectory]
        paths.plot(xs, ys, "r--", lw=0.7)
    for axes in (paths, holes):
        for hole in [result["original"], *result["holes"]]:
            angle = math.radians(hole["angle_deg"])
            x, y = hole["radius_mm"] * math.cos(angle), hole["radius_mm"] * math.sin(angle)
            colour = "k" if axes is paths else ("tab:green" if hole["success"] else "tab:red")
            axes.add_patch(Circle((x, y), 6.0, fill=axes is holes, color=colour, alpha=0.8))
        axes.set_aspect("equal")
        axes.set_xlim(-140, 140)
        axes.set_ylim(-140, 140)
        axes.set_xlabel("x from the original hole (mm)")
        axes.set_ylabel("y (mm)")
    paths.set_title("Generated trajectories\n(tip, top view) and holes")
    holes.set_title("Success (green)\nand failure (red)")
    radii = sorted(int(r) for r in result["success_rate"])
    rate.plot(radii, [100 * result["success_rate"][str(r)] for r in radii], "o-")
    rate.set_ylim(-5, 105)
    rate.set_xticks(radii)
    rate.set_xlabel("distance from the original hole (mm)")
    rate.set_ylabel("success rate (%)")
    noise = result["hole_noise_mm"]
    rate.set_title(f"Success vs distance ({result['variant']}, hole noise {noise} mm)")
    rate.grid(alpha=0.3)
    figure.suptitle(f"peg-generalization, seed {result['seed']}")
    _save(figure, path)


def report(result: Mapping[str, Any]) -> str:
    """Success per radius and the failures, as text."""
    lines = [
        f"peg-generalization · variant {result['variant']} · dec {display_name(result['dec'])} · "
        f"hole noise {result['hole_noise_mm']} mm · seed {result['seed']}",
        f"original hole: {'inserted' if result['original']['success'] else 'failed'}",
    ]
    for radius, rate in result["success_rate"].items():
        rows = [h for h in result["holes"] if int(h["radius_mm"]) == int(radius)]
        failures = [
            f"{int(h['angle_deg'])}°: {h['failure']} ({h['peak_force_n']:.0f} N)"
            for h in rows
            if not h["success"]
        ]
        lines.append(f"{radius:>4} mm: {100 * rate:5.1f} %  " + "; ".join(failures))
    return "\n".join(lines)


def plot_demonstrations(logs: list[Any], tips: list[Any], path: Path) -> None:
    """Paper 2's Figures 3 and 4 analogs: demonstrations in joint space and in task space.

    ``logs`` are :class:`~hds_tasks.peg_in_hole.recording.JointStateLog`; ``tips`` the matching
    peg-tip positions (T × 3, m) from forward kinematics.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure = plt.figure(figsize=(column_width_in(DPI), 10.5))
    joints = figure.add_subplot(2, 1, 1)
    space = figure.add_subplot(2, 1, 2, projection="3d")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for index, (log, tip) in enumerate(zip(logs, tips, strict=True)):
        colour = colours[index % len(colours)]
        for joint in range(log.position.shape[1]):
            joints.plot(
                log.time_s,
                log.position[:, joint],
                color=colour,
                lw=0.8,
                label=log.metadata.get("strategy") if joint == 0 else None,
            )
        space.plot(tip[:, 0], tip[:, 1], tip[:, 2], color=colour, lw=0.9)
    hole = logs[0].metadata.get("hole_xy_m", tips[0][-1, :2])
    space.scatter([hole[0]], [hole[1]], [0.02], color="red", s=40)
    joints.set_xlabel("time (s)")
    joints.set_ylabel("joint angle (rad)")
    joints.set_title("Demonstrations in joint space (6 joints each)")
    joints.legend(fontsize=8)
    space.set_title("Peg tip in task space (red: the hole)")
    space.set_xlabel("x (m)")
    space.set_ylabel("y (m)")
    space.set_zlabel("z (m)")
    _save(figure, path)


RADII = ("30", "60", "90", "120")


def _outcome_cells(result: Mapping[str, Any]) -> tuple[str, str, str]:
    """A result's original-hole outcome, success per radius (table cells) and mean insertion
    time of the successful holes."""
    original = "inserted" if result["original"]["success"] else "failed"
    cells = " | ".join(f"{100 * result['success_rate'][k]:.1f} %" for k in RADII)
    times = [hole["time_s"] for hole in result["holes"] if hole["success"]]
    mean_time = f"{sum(times) / len(times):.1f}" if times else "—"
    return original, cells, mean_time


def results_table(results: list[Mapping[str, Any]]) -> str:
    """A Markdown table of ``peg-generalization`` results: success per radius, failures, peak
    force and mean insertion time of the successful trials."""
    lines = [
        "| variant | dec | seed | hole noise (mm) | original hole | 30 mm | 60 mm | 90 mm | 120 mm "
        "| failures | peak force (N) | mean insertion time (s) | wall time (s) |",
        "| --- | --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: |",
    ]
    for result in results:
        failures: dict[str, int] = {}
        for hole in result["holes"]:
            if hole["failure"]:
                failures[hole["failure"]] = failures.get(hole["failure"], 0) + 1
        failed = ", ".join(f"{k}: {n}" for k, n in failures.items()) or "none"
        original, cells, mean_time = _outcome_cells(result)
        peak = max(hole["peak_force_n"] for hole in result["holes"])
        lines.append(
            f"| `{result['variant']}` | {display_name(result['dec'])} | {result['seed']} | "
            f"{result['hole_noise_mm']:g} | {original} | {cells} | {failed} | {peak:.0f} | "
            f"{mean_time} | {result['wall_time_s']:g} |"
        )
    return "\n".join(lines) + "\n"


def robustness_table(results: list[Mapping[str, Any]], *, stiffness: bool = False) -> str:
    """A Markdown table of ``peg-generalization`` runs across seeds, believed-hole errors, fits
    and hole tilts (and, with ``stiffness``, the contacts' stiffness): success per radius,
    protective stops, the largest peak force (8 ms average) against the DEC's cap, and the QP
    fallbacks of all trials."""
    material = " contact stiffness (N/mm) |" if stiffness else ""
    lines = [
        f"| dec | seed | hole error (mm) | clearance (mm) | tilt (°) |{material} original hole "
        "| 30 mm | 60 mm | 90 mm | 120 mm | protective stops | largest peak (N) | QP fallbacks "
        "| mean insertion time (s) |",
        "| --- | ---: | ---: | ---: | ---: |" + (" ---: |" if stiffness else "") + " --- | ---: "
        "| ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for result in results:
        settings = result["settings"]
        trials = [result["original"], *result["holes"]]
        stops = sum(t["failure"] == "protective-stop" for t in trials)
        peak = max(t["peak_force_n"] for t in trials)
        fallbacks = sum(t.get("force_phase", {}).get("fallbacks", 0) for t in trials)
        original, cells, mean_time = _outcome_cells(result)
        contacts = f" {settings['contact_stiffness_n_mm']:g} |" if stiffness else ""
        lines.append(
            f"| {display_name(result['dec'])} | {result['seed']} | {result['hole_noise_mm']:g} | "
            f"{settings['clearance_mm']:g} | {settings['hole_tilt_deg']:g} |{contacts} "
            f"{original} | {cells} | {stops} | {peak:.1f} | {fallbacks} | {mean_time} |"
        )
    return "\n".join(lines) + "\n"


def _refinement_series(result: Mapping[str, Any]) -> list[tuple[str, list[Mapping[str, Any]]]]:
    """(label, per-round success rates) of the seed refined on and of each evaluation."""
    rounds = result["rounds"]
    series = [(f"seed {result['seed']}, refined on", [r["success_rate"] for r in rounds])]
    for index, evaluation in enumerate(rounds[0]["evaluation"]):
        rotated = evaluation["angle_offset_deg"]
        label = f"seed {evaluation['seed']}, noise {evaluation['hole_noise_mm']:g} mm" + (
            f", holes +{rotated:g}°" if rotated else ""
        )
        series.append((label, [r["evaluation"][index]["success_rate"] for r in rounds]))
    return series


def plot_refinement(result: Mapping[str, Any], path: Path) -> None:
    """Pure-DMP success per radius against the round, on the seed refined on and on the
    evaluation seed(s)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rounds = [r["round"] for r in result["rounds"]]
    radii = list(result["rounds"][0]["success_rate"])
    colours = plt.get_cmap("viridis")([i / max(len(radii) - 1, 1) for i in range(len(radii))])
    series = _refinement_series(result)
    columns = min(len(series), 2)
    lines = -(-len(series) // columns)
    figure, panels = plt.subplots(
        lines, columns, figsize=(column_width_in(DPI), 3.4 * lines), squeeze=False
    )
    for axes in panels.flat[len(series) :]:
        axes.set_visible(False)
    for axes, (label, rates) in zip(panels.flat, series, strict=False):
        for radius, colour in zip(radii, colours, strict=True):
            axes.plot(
                rounds,
                [100 * rate[radius] for rate in rates],
                marker="o",
                color=colour,
                label=f"{radius} mm",
            )
        axes.set_xticks(rounds)
        axes.set_ylim(-5, 105)
        axes.set_xlabel("round (refits from the\nforce DEC's insertions)", fontsize=8)
        axes.set_title(label, fontsize=9)
        axes.grid(alpha=0.3)
    panels[0][0].set_ylabel("pure-DMP success (%)")
    panels[0][0].legend(fontsize=7, loc="lower right")
    figure.suptitle("peg-in-hole: the DMP refined from its executions", fontsize=10)
    _save(figure, path)


def refinement_report(result: Mapping[str, Any]) -> str:
    """Per round: success per radius (refined seed and evaluations), what was learned."""
    lines = [
        f"peg_in_hole · DMP refined from force-DEC insertions · seed {result['seed']}, "
        f"measured also on seed {result['evaluate_seed']}"
    ]
    for report in result["rounds"]:
        rates = ", ".join(f"{r} mm {100 * v:.1f} %" for r, v in report["success_rate"].items())
        lines.append(
            f"round {report['round']}: {rates} · {report['executions_learned']} executions learned"
        )
        for evaluation in report["evaluation"]:
            rates = ", ".join(
                f"{r} mm {100 * v:.1f} %" for r, v in evaluation["success_rate"].items()
            )
            offset = evaluation["angle_offset_deg"]
            lines.append(
                f"  seed {evaluation['seed']}, noise {evaluation['hole_noise_mm']:g} mm"
                + (f", holes rotated {offset:g}°" if offset else "")
                + f": {rates}"
            )
        if report["attempted"]:
            lines.append(
                f"  force DEC at the {report['attempted']} failures: {report['inserted']} "
                "inserted, learned for the next round"
            )
    folders = [os.path.relpath(folder) for folder in result["executions"]]
    lines.append(f"executions: {', '.join(folders) or 'none'}")
    return "\n".join(lines)


def refinement_table(results: list[Mapping[str, Any]]) -> str:
    """A Markdown table of ``hds refine peg_in_hole`` runs: per round, the pure DMP's success per
    radius on the seed refined on and on each evaluation."""
    lines = [
        "| refined on seed | round | executions learned | measured on seed | hole noise (mm) "
        "| holes rotated (°) | original hole | 30 mm | 60 mm | 90 mm | 120 mm |",
        "| ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: |",
    ]
    for result in results:
        for report in result["rounds"]:
            measured = [
                {
                    "seed": result["seed"],
                    "hole_noise_mm": result["settings"]["hole_noise_mm"],
                    "angle_offset_deg": 0.0,
                    "success_rate": report["success_rate"],
                    "original": report["original"],
                },
                *report["evaluation"],
            ]
            for row in measured:
                cells = " | ".join(f"{100 * row['success_rate'][k]:.1f} %" for k in RADII)
                lines.append(
                    f"| {result['seed']} | {report['round']} | {report['executions_learned']} | "
                    f"{row['seed']} | {row['hole_noise_mm']:g} | {row['angle_offset_deg']:g} | "
                    f"{'inserted' if row['original'] else 'failed'} | {cells} |"
                )
    return "\n".join(lines) + "\n"
