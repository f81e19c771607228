"""The planar cells from Python: one trial of a task, opened, with every mapping of it at hand
and any of them replaceable by one's own::

    cell = open_cell("examples/block_in_corner.yaml", seed=0)  # trial 0 of `hds run FILE`
    cell.plant, cell.monitor.detector, cell.monitor.transition  # the plant, ψ, α
    cell.planner, cell.skills, cell.inputs  # ξ, the demonstrations, what φ is built from
    done = cell.run(MyDEC(cell.inputs))  # φ of one's own

A cell is one trial's simulated world: :meth:`OpenCell.run` executes it once and closes it.
The trial is the one ``hds run FILE`` (or, with :func:`hds_tasks.spindle.api.open_cell`, the
``spindle-table`` experiment) runs for the same seed and trial number: the same cell, the same
start, the same belief. A mapping sees :attr:`OpenCell.observation_type` and returns
:attr:`OpenCell.command_type`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

from hds.automaton import Automaton, StateId
from hds.control import ConvertedCommands, DiscreteEventController
from hds.errors import UsageError
from hds.monitor import ProcessMonitor
from hds.planning import EventPathPlanner
from hds.plugins import RunRequest
from hds_tasks.planar.cell import PlanarSample
from hds_tasks.planar.decs import DecInputs, StageVelocity, build_dec, stage_command
from hds_tasks.planar.execution import Execution, PlanarPlant, Skills, Trial, TrialCell
from hds_tasks.planar.monitors import MonitorInputs
from hds_tasks.planar.spec import PlanarSpec


@dataclass
class OpenCell:
    """One trial of a planar task, opened: the task's automaton, ξ and prepared
    demonstrations, and the trial's cell (plant, ψ and α, the robot's belief)."""

    spec: PlanarSpec
    automaton: Automaton
    planner: EventPathPlanner
    """ξ: the event path planner of the trial's disposition."""
    skills: Skills
    """The prepared demonstrations: every demonstration's segments."""
    trial: Trial
    cell: TrialCell
    demonstration: str | None = None
    """The demonstration whose own segments the DEC's schedule copies (a demonstrated row)."""

    observation_type: ClassVar[type] = PlanarSample
    """What ψ and φ see every control step."""
    command_type: ClassVar[type] = StageVelocity
    """What φ returns every control step."""

    @property
    def plant(self) -> PlanarPlant:
        """The simulated cell as a plant (stage velocity in, sensor channels out)."""
        return self.cell.plant

    @property
    def monitor(self) -> ProcessMonitor[PlanarSample]:
        """The process monitor: ψ (``.detector``) then α (``.transition``)."""
        return self.cell.monitor

    @property
    def inputs(self) -> DecInputs:
        """What a DEC of this trial is built from (a user's DEC: ``MyDEC(cell.inputs)``)."""
        return self.cell.inputs

    @property
    def monitor_inputs(self) -> MonitorInputs:
        """What a monitor of this trial is built from (a user's ψ:
        ``MyPsi(cell.monitor_inputs)``)."""
        return self.cell.monitor_inputs

    @property
    def start(self) -> StateId:
        return self.trial.start

    @property
    def goal(self) -> StateId:
        return self.trial.goal

    def dec(self, name: str) -> DiscreteEventController[PlanarSample, Any]:
        """A DEC of this trial by name (``contact``, ``feature``, ``replay``, ``force``) or
        class reference (``module:Class``, ``path/to/file.py:Class``), as ``--dec`` builds it."""
        return build_dec(name, self.inputs)

    def run(
        self,
        dec: DiscreteEventController[PlanarSample, Any] | None = None,
        *,
        monitor: ProcessMonitor[PlanarSample] | None = None,
        planner: EventPathPlanner | None = None,
    ) -> Execution:
        """Execute the trial once through :class:`~hds.runtime.HybridSystem` with ``dec``
        (default: the trial's own, ``trial.dec``), ``monitor`` and ``planner`` (default: the
        cell's); the cell is closed afterwards. The DEC may return a :class:`StageVelocity`
        or the stage's array."""
        controller = dec if dec is not None else self.dec(self.trial.dec)
        if monitor is not None:
            self.cell.monitor = monitor
        try:
            return self.cell.run(
                planner or self.planner,
                ConvertedCommands(controller, stage_command),
                self.skills.waypoint_starts_s,
            )
        finally:
            self.cell.close()

    def close(self) -> None:
        """Close the cell without running it."""
        self.cell.close()

    def __enter__(self) -> OpenCell:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()


def open_cell(
    task_file: str | Path,
    seed: int = 0,
    trial: int = 0,
    *,
    disposition: str | None = None,
    dec: str = "contact",
    replan: bool = False,
    record: bool = False,
) -> OpenCell:
    """Trial ``trial`` of ``hds run TASK_FILE --seed SEED`` opened, for a planar task file
    (its demonstrations recorded; the spindle's Table 1 cells:
    :func:`hds_tasks.spindle.api.open_cell`). ``dec`` is the DEC :meth:`OpenCell.run` uses
    when given none; ``record`` keeps every observation."""
    from hds_tasks.planar.run import sweep, trial_of

    path = Path(task_file)
    if not path.is_file():
        raise UsageError(f"{path}: no such task file")
    request = RunRequest(path, disposition, dec, trial + 1, seed, replan)
    trials, _ = sweep(request)
    prepared, opened = trial_of(trials.job, trial)
    return OpenCell(
        prepared.spec,
        prepared.automaton,
        prepared.planner,
        prepared.skills,
        opened,
        TrialCell.open(opened, prepared.spec, prepared.automaton, prepared.skills, record=record),
    )
