"""DECs of a user's own for the planar cells (the tests load them by path)."""

from __future__ import annotations

from typing import Any

import numpy as np
from hds_tasks.planar.cell import PlanarSample
from hds_tasks.planar.decs import DecInputs, StageVelocity, build_dec

from hds import DiscreteEventController, RunContext


class TypedReplay(DiscreteEventController[PlanarSample, StageVelocity]):
    """Paper 1's replay, its commands returned as StageVelocity; counts what it sees."""

    def __init__(self, inputs: DecInputs) -> None:
        self.replay = build_dec("replay", inputs)
        self.seen: set[type] = set()

    def command(self, context: RunContext, observation: PlanarSample) -> StageVelocity:
        self.seen.add(type(observation))
        vx, vy, omega = np.asarray(self.replay(context, observation), dtype=float)
        return StageVelocity(vx, vy, omega)

    def failure(self, context: RunContext) -> str | None:
        return self.replay.failure(context)

    def admits(self, state: Any, observation: PlanarSample, context: RunContext) -> bool:
        return self.replay.admits(state, observation, context)


class Wordy(DiscreteEventController[PlanarSample, Any]):
    """Returns words, not a velocity."""

    def __init__(self, inputs: DecInputs) -> None:
        self.inputs = inputs

    def command(self, context: RunContext, observation: PlanarSample) -> Any:
        return "left, please"


class NoCommand(DiscreteEventController[PlanarSample, StageVelocity]):
    """Forgets the hook."""

    def __init__(self, inputs: DecInputs) -> None:
        self.inputs = inputs


class TwoArguments(DiscreteEventController[PlanarSample, StageVelocity]):
    def __init__(self, inputs: DecInputs, gain: float) -> None:
        self.gain = gain

    def command(self, context: RunContext, observation: PlanarSample) -> StageVelocity:
        return StageVelocity()


class NotADec:
    def __init__(self, inputs: DecInputs) -> None:
        self.inputs = inputs
