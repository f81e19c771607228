"""ψ online for a planar cell: the contact formation from the channels a real cell records,
sampled at the log rate and debounced with the rule the segmentation of logs uses, so that a
state is entered at the same moment online as in a recorded demonstration.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from hds.automaton import Automaton
from hds.contacts import ContactFormation
from hds.debounce import Debouncer
from hds.monitor import EventDetector
from hds.planar.contacts import formation_of
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.segmentation import free_dwell

if TYPE_CHECKING:
    from hds.runtime import RunContext

OFF_PLAN_DWELL_S = 0.25
"""Online, a formation off the current plan counts only once it has lasted this long."""


class PlanarDetector(EventDetector[PlanarSample]):
    """ψ: the debounced formation, read from every ``sample_every``-th observation.

    Formations that are not states of ``automaton`` are transients (skipped, as on logs); a
    return to free motion counts once it has lasted the segmentation's free dwell. During a run
    the monitor knows the plan σ: a formation of a state on the plan counts after the debounce,
    one off the plan only after ``OFF_PLAN_DWELL_S`` (a brief touch the plan did not ask for is
    no event, as for the paper's human monitor, who entered the states he was watching for).
    """

    def __init__(self, automaton: Automaton, cell: PlanarCell, sample_every: int = 1) -> None:
        self.automaton = automaton
        self.cell = cell
        self.sample_every = sample_every
        self.debouncer = Debouncer(free_dwell(lambda formation: formation.is_free))
        self.observations = 0

    def watch(self, context: RunContext) -> None:
        """Use the dwell rule of a run (on-plan formations after the debounce, free ones after
        the free dwell, off-plan ones after ``OFF_PLAN_DWELL_S``)."""
        on_plan = free_dwell(lambda formation: formation.is_free)

        def dwell_s(formation: ContactFormation) -> float:
            planned = () if context.plan is None else context.plan.states
            state = self.automaton.by_formation(formation)
            if state is not None and state.id in planned:
                return on_plan(formation)
            return max(OFF_PLAN_DWELL_S, on_plan(formation))

        self.debouncer.dwell_s = dwell_s

    def detect(self, observation: PlanarSample, context: RunContext) -> ContactFormation | None:
        index = self.observations
        self.observations += 1
        if index % self.sample_every:
            return None
        if self.debouncer.current is None:  # the run starts in the context's state
            self.debouncer.current = context.formation
            self.watch(context)
        visit = self.debouncer.update(self.known_formation(observation), observation.time_s, index)
        return None if visit is None else visit.item

    def known_formation(self, observation: PlanarSample) -> ContactFormation | None:
        """The formation in one observation, or None when it is no state of the automaton."""
        formation = formation_of(self.cell.contacts(observation))
        return formation if self.automaton.by_formation(formation) is not None else None
