"""Monitors of a user's own for the planar cells (the tests load them by path)."""

from __future__ import annotations

from hds_tasks.planar.cell import PlanarSample
from hds_tasks.planar.monitors import MonitorInputs

from hds import ContactFormation, EventDetector, ProcessMonitor, RunContext


class CountingDetector(EventDetector[PlanarSample]):
    """ψ: the plugin's, counting what it reads."""

    def __init__(self, inputs: MonitorInputs) -> None:
        self.psi = inputs.detector()
        self.read = 0

    def detect(self, observation: PlanarSample, context: RunContext) -> ContactFormation | None:
        self.read += 1
        return self.psi.detect(observation, context)


class PluginMonitor(ProcessMonitor[PlanarSample]):
    """ψ and α: the plugin's ψ, the automaton's lookup."""

    def __init__(self, inputs: MonitorInputs) -> None:
        super().__init__(inputs.detector())


class Blind(EventDetector[PlanarSample]):
    """Forgets the hook."""

    def __init__(self, inputs: MonitorInputs) -> None:
        self.inputs = inputs


class Deaf(EventDetector[PlanarSample]):
    """ψ that never reads a change: no event ever happens."""

    def __init__(self, inputs: MonitorInputs) -> None:
        self.inputs = inputs

    def detect(self, observation: PlanarSample, context: RunContext) -> ContactFormation | None:
        return None
