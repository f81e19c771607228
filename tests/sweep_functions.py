"""Trial functions for the runner's tests: module-level, so worker processes import them."""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from hds.experiments import TrialOutput, TrialRecording

INHERITED: list[str] = []
"""Set by a test in the parent process; a spawned worker must not see it."""


def noisy_sum(job: Mapping[str, Any], trial: Mapping[str, Any], record: bool) -> TrialOutput:
    """A seeded 'trial': deterministic in job and trial, success for even draws; dies when the
    job's kill file exists and the trial is the one to kill (a killed worker)."""
    kill = job.get("kill_file")
    if kill and trial["k"] == job["kill_at"] and Path(kill).exists():
        os._exit(9)
    if trial["k"] == job.get("interrupt_at"):
        raise KeyboardInterrupt  # Ctrl-C while this trial runs
    if job.get("log_file"):
        with open(job["log_file"], "a", encoding="utf-8") as log:
            log.write(f"{trial['k']}\n")
    rng = np.random.default_rng([job["seed"], trial["k"]])
    draws = rng.integers(0, 100, 5)
    result = {
        "k": trial["k"],
        "value": int(draws.sum()),
        "success": bool(draws[0] % 2 == 0),
        "saw_parent_global": bool(INHERITED),
    }
    recording = (
        TrialRecording(f"trial-{trial['k']:03d}", {"draws": draws}, {"seed": job["seed"]})
        if record
        else None
    )
    return TrialOutput(result, recording)
