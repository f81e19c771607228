"""The experiment runner: a sweep of independent trials, run locally or on a Dask cluster.

An experiment is a :class:`Sweep`: pure data shared by every trial (the *job*: task file, its
digest, settings), a list of trial specs (pure data: row, seed, cell, DEC …) and a trial
function ``function(job, trial, record) -> TrialOutput``. Plugins declare those and never touch
processes; :class:`Runner` sends the trials to an executor (joblib's loky processes by default,
Dask distributed with ``executor="dask"``), streams every finished trial to a JSON-lines
:class:`ResultStore` (rerunning with the same file resumes), shows a progress bar on stderr and
writes the trials' recordings. Same job and trial ⇒ same result, whatever the scheduling.
"""

from hds.experiments.recording import TrialRecording, read_recording
from hds.experiments.runner import Runner, RunnerOptions
from hds.experiments.store import ResultStore
from hds.experiments.sweep import Sweep, TrialFunction, TrialOutput, canonical_json, digest

__all__ = [
    "ResultStore",
    "Runner",
    "RunnerOptions",
    "Sweep",
    "TrialFunction",
    "TrialOutput",
    "TrialRecording",
    "canonical_json",
    "digest",
    "read_recording",
]
