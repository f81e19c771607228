"""The peg-in-hole cell from Python: one trial of ``hds run peg_in_hole`` (or of a hole of
``hds experiment peg-generalization``), opened where its force phase starts, with every mapping
of that phase at hand and any of them replaceable by one's own::

    cell = open_cell(seed=0)  # the DMP has brought the tip 10 mm above the plate
    cell.plant, cell.monitor.detector, cell.planner, cell.inputs  # plant, ψ, ξ, φ's inputs
    result = cell.run(MyDEC(cell.inputs))  # φ of one's own, from free to inserted

A mapping sees :attr:`PegCell.observation_type` (a servo sample: the tip's position, the wrist
force) and returns :attr:`PegCell.command_type` (the tip's linear velocity).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from hds.automaton import Automaton
from hds.control import ConvertedCommands, DiscreteEventController
from hds.experiments import canonical_json
from hds.monitor import ProcessMonitor
from hds.planning import EventPathPlanner, FixedPathPlanner
from hds.runtime import HybridSystem, RunResult
from hds.spec import read_task
from hds_tasks.peg_in_hole.experiment import (
    PegGeneralizationSettings,
    Trial,
    approach,
    hole_diameter_m,
    prepare,
    sweep,
)
from hds_tasks.peg_in_hole.force import (
    PATH,
    TASK_FILE,
    PegDecInputs,
    PegDetector,
    PegObservation,
    PegPlant,
    TipVelocity,
    peg_dec,
    tip_command,
)
from hds_tasks.peg_in_hole.run import HOLE_ERROR_MM
from hds_tasks.peg_in_hole.scene import PLATE_TOP_Z_M, PegScene


@dataclass
class PegCell:
    """One peg trial at its hand-over from the DMP approach to the force phase: the cell, the
    plant over it, ψ and α, ξ (the declared path), and what the phase's DEC is built from."""

    settings: PegGeneralizationSettings
    trial: Trial
    scene: PegScene
    automaton: Automaton
    plant: PegPlant
    monitor: ProcessMonitor[PegObservation]
    planner: EventPathPlanner
    inputs: PegDecInputs

    observation_type: ClassVar[type] = PegObservation
    command_type: ClassVar[type] = TipVelocity

    def dec(self, name: str) -> DiscreteEventController[PegObservation, Any]:
        """The force phase's DEC by name (``force``) or class reference, as ``--dec`` builds
        it."""
        return peg_dec(name, self.inputs)

    def run(
        self,
        dec: DiscreteEventController[PegObservation, Any] | None = None,
        *,
        monitor: ProcessMonitor[PegObservation] | None = None,
        planner: EventPathPlanner | None = None,
    ) -> RunResult:
        """The force phase from free to inserted through :class:`~hds.runtime.HybridSystem`
        with ``dec`` (default: the settings' DEC), ``monitor`` and ``planner`` (default: the
        cell's), within ``force_time_s``; the cell is closed afterwards."""
        controller = dec if dec is not None else self.dec(self.settings.dec)
        system = HybridSystem(
            self.automaton,
            monitor or self.monitor,
            planner or self.planner,
            ConvertedCommands(controller, tip_command),
        )
        try:
            return system.run(
                self.plant,
                PATH[0],
                PATH[-1],
                max_time_s=self.settings.force_time_s,
                replan=False,
                skip_ahead=True,
            )
        finally:
            self.close()

    def close(self) -> None:
        self.scene.close()

    def __enter__(self) -> PegCell:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()


def open_cell(
    seed: int = 0,
    trial: int = 0,
    *,
    dec: str = "force",
    hole_error_mm: float = HOLE_ERROR_MM,
    **settings: Any,
) -> PegCell:
    """Trial ``trial`` of ``hds run peg_in_hole --seed SEED`` (its hole believed
    ``hole_error_mm`` off), its DMP approach run to the hand-over; ``settings`` are further
    knobs of the experiment (``clearance_mm``, ``hole_tilt_deg``, ``contact_stiffness_n_mm``,
    …; :class:`~hds_tasks.peg_in_hole.experiment.PegGeneralizationSettings`)."""
    chosen = PegGeneralizationSettings(
        seed=seed,
        dec=dec if dec != "dmp" else "force",
        hole_noise_mm=hole_error_mm,
        radii_mm=(0.0,),
        angles_deg=(0.0,),
        trials=trial + 1,
        **settings,
    )
    planned, _ = prepare(canonical_json(sweep(chosen).job))
    opened = planned[1 + trial]  # the control hole first, as ``hds run`` runs them
    spec = read_task(TASK_FILE)
    automaton = Automaton.from_spec(spec)
    scene = PegScene(
        hole_diameter_m=hole_diameter_m(chosen),
        contact_stiffness_n_m=chosen.contact_stiffness_n_mm * 1000,
    )
    try:
        if opened.unreachable is not None:
            raise ValueError(f"trial {trial}: {opened.unreachable}")
        approach(opened, chosen, scene)
        believed = np.array(opened.believed_xy_m or opened.hole_xy_m)
        goal = np.array([*believed, PLATE_TOP_Z_M])
    except BaseException:
        scene.close()
        raise
    return PegCell(
        chosen,
        opened,
        scene,
        automaton,
        PegPlant(scene, np.array(opened.quaternion)),
        ProcessMonitor(PegDetector()),
        FixedPathPlanner(automaton, PATH),
        PegDecInputs(spec, goal, chosen.solver),
    )
