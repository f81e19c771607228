"""``hds run peg_in_hole``: the planned path of ``peg.yaml`` executed in simulation.

Each trial: the DMP learned from the five scripted demonstrations takes the peg from above the
original hole towards where the robot believes the hole is, ``HOLE_ERROR_MM`` off in a direction
drawn from the seed (a calibration error), then (``--dec force``, the default) the force DEC
runs the path free → on-surface → in-hole → inserted with the strategies declared per
transition in ``peg.yaml`` (or a user's class, ``--dec path/to/file.py:Class``, runs it);
``--dec dmp`` runs the DMP trajectory alone. The trials are the
``peg-generalization`` experiment's, at radius 0, through the caller's runner.
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import replace
from typing import Any

import numpy as np

from hds.errors import UsageError
from hds.experiments import Runner
from hds.plugins import RunRequest
from hds_tasks.peg_in_hole.experiment import PegGeneralizationSettings, sweep
from hds_tasks.peg_in_hole.force import PATH, dec_choice

HOLE_ERROR_MM = 2.0
"""How far off the robot believes the hole is in every trial."""


def run_plan(request: RunRequest, runner: Runner) -> dict[str, Any]:
    """``trials`` insertions into the original hole; successes, times, located failures."""
    dec = dec_choice(request.dec or "force")
    if request.monitor is not None:
        raise UsageError(
            "peg_in_hole takes no --monitor: its ψ reads the wrist force and the tip's height "
            "(hds_tasks.peg_in_hole.api.open_cell(...).run(monitor=...) replaces it from Python)"
        )
    started = time.perf_counter()
    settings = PegGeneralizationSettings(
        seed=request.seed,
        dec=dec,
        hole_noise_mm=HOLE_ERROR_MM,
        radii_mm=(0.0,),
        angles_deg=(0.0,),
        trials=request.trials,
    )
    everything = sweep(settings)  # the control hole first: this runs the repetitions alone
    trials = replace(everything, trials=everything.trials[1:], label="run")
    outcomes = runner.run(trials)
    times = [o["time_s"] for o in outcomes if o["success"]]
    return {
        "task": "peg_in_hole",
        "file": str(request.task_file),
        "dec": dec,
        "seed": request.seed,
        "settings": {"hole_error_mm": HOLE_ERROR_MM, **settings.model_dump(mode="json")},
        "path": [] if dec == "dmp" else list(PATH),
        "successes": len(times),
        "trials": request.trials,
        "mean_time_s": round(float(np.mean(times)), 3) if times else None,
        "failures": dict(Counter(o["failure"] for o in outcomes if not o["success"])),
        "failed_trials": [
            {"trial": k, **o["failure_location"]}
            for k, o in enumerate(outcomes)
            if o["failure_location"] is not None
        ],
        "peak_force_n": max(o["peak_force_n"] for o in outcomes),
        "executed_paths": [o.get("force_phase", {}).get("states", []) for o in outcomes],
        "trial_attempts": [
            {"trial": k, "cell_seed": request.seed, "attempts": o["attempts"]}
            for k, o in enumerate(outcomes)
        ],
        "executor": runner.executor.description,
        "resumed_trials": runner.resumed,
        "wall_time_s": round(time.perf_counter() - started, 2),
    }
