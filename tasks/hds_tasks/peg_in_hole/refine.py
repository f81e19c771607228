"""``hds refine peg_in_hole``: the DMP learns from the force DEC's insertions (PbD's 4th step).

Round 0 runs paper 2's experiment (the pure DMP to the 32 holes and the original). At every hole
where the pure DMP failed, the same trajectory's approach is handed to the force DEC (guarded
move, spiral search, compliant insertion); each trial in which it inserted the peg is a new
demonstration of the whole motion, its joint states at the servo rate from the start, at the
hole where the tip ended (a :class:`~hds_tasks.peg_in_hole.recording.JointStateLog` written to
``OUT/round-K/``). Round K's DMP is the locally weighted library
(:mod:`hds.learning.dmp_library`) of the teacher's demonstrations and every execution so far,
and the pure-DMP experiment is run again. Every round is also measured on the holes of another
seed (its own teacher demonstrations, the same executions), exact and with hole noise, so that
what is reported is not the holes refined on.
"""

from __future__ import annotations

import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, model_validator

from hds.errors import UsageError
from hds.experiments import Runner, Sweep
from hds.experiments.recording import read_recording
from hds.plugins import CommaSeparated
from hds_tasks.peg_in_hole.experiment import (
    UNREACHABLE,
    PegGeneralizationSettings,
    run,
    sweep,
    trial,
)
from hds_tasks.peg_in_hole.model import JOINT_NAMES
from hds_tasks.peg_in_hole.recording import JointStateLog

ROUND_FOLDER = "round-{}"


class PegRefineSettings(PegGeneralizationSettings):
    """The experiment's settings (the DMP refined, the holes of ``seed`` refined on) and the
    refinement's own."""

    dec: Literal["dmp"] = Field(
        "dmp", description="Measured: the pure DMP (the force DEC is what it learns from)."
    )
    rounds: int = Field(3, ge=1, le=20, description="Rounds of refinement (refits).")
    evaluate_seed: int | None = Field(
        None, description="Seed of the holes measured each round (default: seed + 1)."
    )
    evaluate_noise_mm: Annotated[tuple[float, ...], CommaSeparated] = Field(
        (0.0, 2.0),
        description="Hole noise (mm) of the measurements on the evaluation seed, comma-separated.",
    )
    evaluate_angle_offset_deg: float = Field(
        0.0,
        ge=0,
        lt=360,
        description="Rotate the evaluation seed's holes by this (22.5: holes between the "
        "refined ones).",
    )
    out: str = Field(
        "peg_in_hole-executions",
        description="Folder for the executions learned (OUT/round-K/*.npz joint-state logs).",
    )

    @model_validator(mode="after")
    def _noise_is_finite(self) -> PegRefineSettings:
        if any(n < 0 or not np.isfinite(n) for n in self.evaluate_noise_mm):
            raise ValueError("evaluate_noise_mm: hole noise is finite and non-negative")
        return self


def _experiment(settings: PegRefineSettings, **update: Any) -> PegGeneralizationSettings:
    """The experiment's settings within ``settings``, with ``update`` applied (validated)."""
    fields = PegGeneralizationSettings.model_fields
    data = {k: v for k, v in settings.model_dump().items() if k in fields}
    return PegGeneralizationSettings.model_validate({**data, **update})


def refine(settings: PegRefineSettings, runner: Runner) -> dict[str, Any]:
    """Round 0 … ``rounds``: measure the pure DMP, learn the force DEC's insertions at its
    failures; the JSON object ``hds refine peg_in_hole --json`` prints."""
    started = time.perf_counter()
    out = Path(settings.out).resolve()
    taken = [
        out / ROUND_FOLDER.format(k)
        for k in range(1, settings.rounds + 1)
        if (out / ROUND_FOLDER.format(k)).exists()
    ]
    if taken:
        raise UsageError(
            f"--out {out}: {taken[0]} exists (a refinement already wrote there); give another "
            "--out, or pass its round folders as --executions to build on them"
        )
    evaluate_seed = settings.seed + 1 if settings.evaluate_seed is None else settings.evaluate_seed
    angles = tuple((a + settings.evaluate_angle_offset_deg) % 360 for a in settings.angles_deg)
    folders = list(settings.executions)
    learned = 0
    rounds: list[dict[str, Any]] = []
    for k in range(settings.rounds + 1):
        current = _experiment(settings, executions=tuple(folders))
        result = run(current, runner)
        evaluations = [
            _evaluation(
                run(
                    _experiment(
                        settings,
                        executions=tuple(folders),
                        seed=evaluate_seed,
                        hole_noise_mm=noise,
                        angles_deg=angles,
                    ),
                    runner,
                ),
                settings.evaluate_angle_offset_deg,
            )
            for noise in settings.evaluate_noise_mm
        ]
        failed = [
            index
            for index, row in enumerate([result["original"], *result["holes"]])
            if not row["success"] and row["failure"] != UNREACHABLE
        ]
        report: dict[str, Any] = {
            "round": k,
            **_outcomes(result),
            "executions_learned": learned,
            "demonstrations": result["settings"]["demonstrations"] + learned,
            "demonstrations_added": rounds[-1]["inserted"] if rounds else 0,
            "evaluation": evaluations,
        }
        if k < settings.rounds and failed:
            folder = out / ROUND_FOLDER.format(k + 1)
            inserted = _learn_insertions(current, failed, runner, folder, k)
            if inserted:
                folders.append(str(folder))
                learned += inserted
            report.update(attempted=len(failed), inserted=inserted)
        else:
            report.update(attempted=0, inserted=0)
        rounds.append(report)
    return {
        "task": "peg_in_hole",
        "refinement": "dmp-from-force-dec",
        "seed": settings.seed,
        "evaluate_seed": evaluate_seed,
        "settings": settings.model_dump(),
        "executions": folders,
        "rounds": rounds,
        "executor": runner.executor.description,
        "wall_time_s": round(time.perf_counter() - started, 2),
    }


def _outcomes(result: dict[str, Any]) -> dict[str, Any]:
    """An experiment result's success per radius, original hole and failed holes."""
    return {
        "success_rate": result["success_rate"],
        "original": result["original"]["success"],
        "failed_holes": [
            [row["radius_mm"], row["angle_deg"]]
            for row in [result["original"], *result["holes"]]
            if not row["success"]
        ],
    }


def _evaluation(result: dict[str, Any], angle_offset_deg: float) -> dict[str, Any]:
    return {
        "seed": result["seed"],
        "hole_noise_mm": result["hole_noise_mm"],
        "angle_offset_deg": angle_offset_deg,
        **_outcomes(result),
    }


def _learn_insertions(
    settings: PegGeneralizationSettings,
    indices: list[int],
    runner: Runner,
    folder: Path,
    round_index: int,
) -> int:
    """Run the force DEC at the holes ``indices`` of the experiment's sweep (from the same
    DMP approach); write each insertion to ``folder`` as a joint-state log; how many."""
    forced = settings.model_copy(update={"dec": "force"})
    full = sweep(forced)
    subset = Sweep(full.name, full.job, [full.trials[i] for i in indices], trial)
    with tempfile.TemporaryDirectory(prefix="hds-peg-refine-") as scratch:
        recorder = Runner(replace(runner.options, record=Path(scratch), out=None), runner.executor)
        rows = recorder.run(subset)
        inserted = 0
        for spec, row in zip(subset.trials, rows, strict=True):
            if not row["success"]:
                continue
            name = f"hole-r{spec['radius_mm']:g}-a{spec['angle_deg']:g}-trial-{spec['trial']}"
            _as_log(Path(scratch) / f"{name}.npz", settings, round_index).save(folder / name)
            inserted += 1
    return inserted


def _as_log(
    recording: Path, settings: PegGeneralizationSettings, round_index: int
) -> JointStateLog:
    """A trial recording of an insertion as the demonstration it is: its joint states from the
    start, at the hole where the tip ended."""
    record = read_recording(
        recording,
        ("time_s", "joint_position", "joint_velocity", "joint_effort", "tip_position_m"),
    )
    arrays = record.arrays
    time_s = np.asarray(arrays["time_s"], dtype=np.float64)
    tip = np.asarray(arrays["tip_position_m"], dtype=np.float64)[-1]
    position = np.asarray(arrays["joint_position"], dtype=np.float64)
    return JointStateLog(
        JOINT_NAMES,
        time_s - time_s[0],
        position,
        np.asarray(arrays["joint_velocity"], dtype=np.float64),
        np.asarray(arrays["joint_effort"], dtype=np.float64),
        {
            "task": "peg_in_hole",
            "origin": "execution",
            "dec": "force",
            "round": round_index,
            "seed": settings.seed,
            "trial": record.metadata.get("trial"),
            "hole_xy_m": [float(tip[0]), float(tip[1])],
            "peak_force_n": record.metadata.get("outcome", {}).get("peak_force_n"),
        },
    )
