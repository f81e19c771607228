"""ψ online for a planar cell: the (refined) contact formation from the channels a real cell
records, sampled at the log rate and debounced with the rule the segmentation of logs uses, so
that a state is entered at the same moment online as in a recorded demonstration.

The cell ψ reads is the robot's model of the cell (:class:`~hds_tasks.planar.calibration.
CellModel`: its calibrated placements, refined online from contacts before each sample is
classified); offline, on a log, it is the recording cell, known exactly.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from hds.automaton import Automaton
from hds.contacts import ContactFormation
from hds.debounce import Debouncer, Visit
from hds.monitor import EventDetector
from hds.refinement import Refiner
from hds.spec.scene import SceneSpec
from hds_tasks.planar.calibration import CellModel
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.segmentation import passing_dwell

if TYPE_CHECKING:
    from hds.context import RunContext

OFF_PLAN_DWELL_S = 0.25
"""Online, a formation off the current plan counts only once it has lasted this long."""


class PlanarDetector(EventDetector[PlanarSample]):
    """ψ: the debounced (refined) formation, read from every ``sample_every``-th observation.

    Formations that are not states of ``automaton`` are transients (skipped, as on logs); one
    the part only passes through (free motion, a corner on a corner:
    :meth:`~hds_tasks.planar.cell.PlanarCell.passing`) counts once it has lasted the
    segmentation's passing dwell. During a run
    the monitor knows the plan σ: a formation of a state on the plan counts after the debounce;
    one off the plan only after ``OFF_PLAN_DWELL_S`` (a brief touch the plan did not ask for is
    no event, as for the paper's human monitor, who entered the states he was watching for),
    and while the controller reports the robot within the scene's ``graze_tube_m`` of the
    demonstrated course (``context.course_error_m``), only after ``graze_dwell_s``: a graze of
    a neighbouring formation that the demonstrated motion itself passes by.
    """

    def __init__(
        self,
        automaton: Automaton,
        cell: PlanarCell | CellModel,
        refiner: Refiner,
        sample_every: int = 1,
    ) -> None:
        self.automaton = automaton
        self.model = cell if isinstance(cell, CellModel) else CellModel.known(cell)
        self.refiner = refiner
        self.sample_every = sample_every
        self.debouncer = Debouncer(passing_dwell(self.model.cell.passing))
        self.observations = 0

    @property
    def scene(self) -> SceneSpec:
        return self.model.scene

    def watch(self, context: RunContext) -> None:
        """Use the dwell rule of a run (on-plan formations after the debounce, free ones after
        the free dwell, off-plan ones after ``OFF_PLAN_DWELL_S``, grazes after the scene's
        ``graze_dwell_s``)."""
        on_plan = passing_dwell(self.model.cell.passing)
        scene = self.scene

        def dwell_s(formation: ContactFormation) -> float:
            planned = () if context.plan is None else context.plan.states
            state = self.automaton.by_formation(formation)
            if state is not None and state.id in planned:
                return on_plan(formation)
            error = context.course_error_m
            grazing = error is not None and error <= scene.graze_tube_m
            return max(OFF_PLAN_DWELL_S, scene.graze_dwell_s * grazing, on_plan(formation))

        self.debouncer.dwell_s = dwell_s

    def detect(self, observation: PlanarSample, context: RunContext) -> ContactFormation | None:
        index = self.observations
        self.observations += 1
        if index % self.sample_every:
            return None
        if self.debouncer.current is None:  # the run starts in the context's state
            self.debouncer.current = context.formation
            self.watch(context)
        current = context.formation.unrefined
        desired = context.desired_event
        names: tuple[ContactFormation, ...] = (current,)
        if desired is not None:
            names = (current, self.automaton.state(desired[1]).formation.unrefined)
        visit = self.debouncer.update(
            self.known_formation(observation, current.pairs, names), observation.time_s, index
        )
        return None if visit is None else visit.item

    def known_formation(
        self,
        observation: PlanarSample,
        held: frozenset[frozenset[str]] = frozenset(),
        names: tuple[ContactFormation, ...] = (),
    ) -> ContactFormation | None:
        """The (refined) formation in one observation, or None when it is no state of the
        automaton; the belief refined first, ``held`` the contacts of the state the run is in
        (:meth:`~hds_tasks.planar.calibration.CellModel.observe`). Online, ``names`` are the
        state the run is in and the desired event's target: the contacts either holds, named by
        other pairs (a face slid along a face, a corner on a corner:
        :meth:`~hds_tasks.planar.cell.PlanarCell.named_alike`), are read as that state's
        (while they stay the current state's, no event)."""
        self.model.observe(observation, held)
        cell = self.model.cell
        seen = cell.named_alike(cell.contact_formation(observation), names)
        formation = cell.as_state(seen, observation, self.refiner)
        return formation if self.automaton.by_formation(formation) is not None else None

    def update(self, observation: PlanarSample, index: int) -> Visit | None:
        """Offline, on sample ``index`` of a log: the visit it confirms, if any."""
        return self.debouncer.update(self.known_formation(observation), observation.time_s, index)
