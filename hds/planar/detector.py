"""ψ for planar tasks, from the channels a real cell records: the moving part's pose and the
force sensors under the fixed parts, plus the known geometry.

A contact with a fixed part counts only while that part's force sensor reads more than
``force_threshold_n`` (geometry alone invents contacts at near-misses; the force gate removes
them). The simulator's private contact list is never used here; it serves only as ground truth
when measuring this detector's accuracy.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from hds.contacts import ContactFormation
from hds.monitor import EventDetector
from hds.planar.contacts import DEFAULT_TOLERANCE_M, classify, formation_of
from hds.planar.geometry import Part, Pose2

if TYPE_CHECKING:
    from hds.context import RunContext

FORCE_THRESHOLD_N = 0.05


@dataclass(frozen=True)
class PlanarObservation:
    """The pose of the moving part and the force (N) each fixed part's sensor reads."""

    time_s: float
    pose: Pose2
    support_forces_n: Mapping[str, float] = field(default_factory=dict)


class PlanarContactDetector(EventDetector[PlanarObservation]):
    """ψ: the vertex–edge formation of the moving part against the fixed parts."""

    def __init__(
        self,
        moving: Part,
        fixed: Sequence[Part],
        *,
        tolerance_m: float = DEFAULT_TOLERANCE_M,
        force_threshold_n: float = FORCE_THRESHOLD_N,
    ) -> None:
        self.moving, self.fixed = moving, list(fixed)
        self.tolerance_m, self.force_threshold_n = tolerance_m, force_threshold_n

    def formation(self, observation: PlanarObservation) -> ContactFormation:
        """The formation in one observation (also usable outside a run)."""
        loaded = [
            part
            for part in self.fixed
            if observation.support_forces_n.get(part.name, float("inf")) > self.force_threshold_n
        ]
        contacts = classify(self.moving.at(observation.pose), loaded, self.tolerance_m)
        return formation_of(contacts)

    def detect(self, observation: PlanarObservation, context: RunContext) -> ContactFormation:
        return self.formation(observation)
