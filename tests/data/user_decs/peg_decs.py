"""A DEC of a user's own for the peg's force phase (the tests load it by path)."""

from __future__ import annotations

from typing import Any

import numpy as np
from hds_tasks.peg_in_hole.force import PegDecInputs, PegObservation, TipVelocity, force_dec

from hds import DiscreteEventController, RunContext


class TypedForce(DiscreteEventController[PegObservation, TipVelocity]):
    """The shipped force DEC, its commands returned as TipVelocity."""

    def __init__(self, inputs: PegDecInputs) -> None:
        self.force = force_dec(inputs.spec, inputs.goal_position_m, solver=inputs.solver)

    def command(self, context: RunContext, observation: PegObservation) -> TipVelocity:
        return TipVelocity(*np.asarray(self.force(context, observation), dtype=float))

    def failure(self, context: RunContext) -> str | None:
        return self.force.failure(context)

    def admits(self, state: Any, observation: PegObservation, context: RunContext) -> bool:
        return self.force.admits(state, observation, context)
