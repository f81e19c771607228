"""The process monitor (ψ, then α) of a planar trial: the plugin's, or a user's own class
(``--monitor module:Class`` / ``--monitor path/to/file.py:Class``), built from one
:class:`MonitorInputs`.

A user's class is either ψ alone, an :class:`hds.EventDetector` ``[PlanarSample]`` (α is then
the automaton's lookup of the formation ψ reads), or both, an :class:`hds.ProcessMonitor`
``[PlanarSample]`` subclass; it is constructed as ``Class(inputs)``.
"""

from __future__ import annotations

from dataclasses import dataclass

from hds.automaton import Automaton
from hds.errors import UsageError
from hds.monitor import EventDetector, ProcessMonitor
from hds.refinement import Refiner
from hds.spec.models import TaskSpec
from hds.user_mappings import (
    REFERENCE_FORM,
    checked_reference,
    construct,
    is_reference,
    load_class,
)
from hds_tasks.planar.calibration import CellModel
from hds_tasks.planar.cell import PlanarSample
from hds_tasks.planar.monitor import PlanarDetector

OPTION = "--monitor"
KINDS = (EventDetector, ProcessMonitor)


@dataclass(frozen=True)
class MonitorInputs:
    """What a planar trial's monitor is built from (a user's: ``MyMonitor(inputs)``)."""

    spec: TaskSpec
    automaton: Automaton
    model: CellModel
    """The robot's belief of the cell (the calibration; the plugin's ψ refines it by contacts)."""
    refiner: Refiner
    """The task's refined states: a formation split by bands of a channel."""
    sample_every: int
    """ψ reads every this many control steps (the demonstration logs' rate)."""

    def detector(self) -> PlanarDetector:
        """The plugin's ψ for this trial."""
        return PlanarDetector(self.automaton, self.model, self.refiner, self.sample_every)


def monitor_choice(text: str | None) -> str | None:
    """A monitor named on the command line: None (the plugin's), or a user's class reference
    (checked now, its file's path made absolute for workers)."""
    if text is None:
        return None
    if not is_reference(text):
        raise UsageError(
            f"{OPTION} {text!r}: name a class, {REFERENCE_FORM} (without {OPTION}: the "
            "plugin's monitor)"
        )
    return checked_reference(text, KINDS, OPTION)


def build_monitor(choice: str | None, inputs: MonitorInputs) -> ProcessMonitor[PlanarSample]:
    """ψ then α for one trial: the plugin's, or the user's class ``choice`` names."""
    if choice is None:
        return ProcessMonitor(inputs.detector())
    users = construct(load_class(choice, KINDS, OPTION), inputs, OPTION)
    return users if isinstance(users, ProcessMonitor) else ProcessMonitor(users)
