"""The force DEC on a planar cell: the paper's replay, with the demonstrator's push.

In every state the stage still replays the demonstrator's relative motion (:mod:`replay`), but
through the :class:`~hds.control.force.ForceController`: where the demonstration shows the
moving part pressing on the fixed parts (a total horizontal force of ``PUSH_FORCE_N`` or more;
in a contact state, at the nearest moment of the segment it did), the direction of that force
is force-controlled to the demonstrator's force at that moment of
the segment — the robot pushes as the demonstrator did, wherever its entry happened and
wherever the parts are in this cell; in the
plane the replay then contributes its rate only (no position tracking), the heading is tracked.
When the demonstrator had touched by this moment and the robot has not (the parts are
elsewhere in this cell), a guarded move continues the demonstrator's approach direction at
``GUARDED_SPEED_M_S`` until the sensors read the contact. Elsewhere the replay runs as is,
within the velocity and acceleration limits. This is the force
control paper 1's robot lacked.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from hds.control.force import ForceController, ForceLimits, ForceReference
from hds.runtime import RunContext
from hds_tasks.planar.cell import Array, PlanarSample
from hds_tasks.planar.replay import ReplayController, ReplaySegment

PUSH_FORCE_N = 0.3
"""The push is force-controlled where the demonstrator pressed at least this hard."""
GUARDED_SPEED_M_S = 0.01
"""Speed of the guarded approach towards a contact the demonstrator made and the robot has not
yet."""
FORCE_HOLD_S = 2.0
"""How long past a segment's end the force DEC keeps pushing for the event (the replay: its
``HOLD_S``)."""
ACCELERATION_PER_S = 250.0
"""Acceleration limits: the velocity limits times this (1/s)."""
ADMITTANCE_M_S_N = 0.001
DEFAULT_STIFFNESS_N_M = 1e5
"""The contact stiffness assumed for the one-step force cap when the scene's are rigid."""


def planar_force_controller(
    max_velocity: Array,
    dt_s: float,
    force_limit_n: float,
    stiffness_n_m: float | None,
    solver: str = "daqp",
) -> ForceController:
    limits = ForceLimits(max_velocity, max_velocity * ACCELERATION_PER_S, force_limit_n)
    return ForceController(
        3,
        dt_s,
        limits,
        solver=solver,
        admittance_m_s_n=ADMITTANCE_M_S_N,
        stiffness_n_m=stiffness_n_m or DEFAULT_STIFFNESS_N_M,
    )


def applied_force(observation: PlanarSample) -> Array:
    """The force the stage applies to the fixed parts, in its (x, y, θ) command frame."""
    total = np.sum([force for force in observation.forces_n.values()], axis=0)
    return np.array([total[0], total[1], 0.0])


class ForceReplayController(ReplayController):
    """φ: the replay with the demonstrated push force-controlled."""

    def __init__(
        self,
        segments: Sequence[ReplaySegment],
        schedule: Sequence[ReplaySegment] = (),
        *,
        max_velocity: Array,
        controller: ForceController,
    ) -> None:
        super().__init__(segments, schedule, max_velocity=max_velocity, hold_s=FORCE_HOLD_S)
        self.controller = controller

    def reference(self, context: RunContext, observation: PlanarSample) -> ForceReference:
        """While pushing, the replay's rate without its position tracking in the plane (the
        admittance to the demonstrated force replaces it: the parts need not be where they were
        in the demonstrator's cell); otherwise the whole replay."""
        rate, tracking = self.feedforward_and_tracking(context, observation)
        nominal = rate + tracking
        segment = self.segment(context)
        if segment is None:
            return ForceReference(nominal)
        elapsed = context.time_s - context.state_entry_time_s
        heading_only = tracking * np.array([0.0, 0.0, 1.0])
        measured = float(np.linalg.norm(applied_force(observation)[:2]))
        if context.formation.is_free:  # push once the demonstrator did
            contact_s = segment.contact_s(PUSH_FORCE_N)
            if contact_s is None or elapsed < contact_s:
                return ForceReference(nominal)
            if measured < PUSH_FORCE_N:  # not touching yet: approach as the demonstrator did
                approach = segment.approach_direction(contact_s)
                if approach is None:
                    return ForceReference(nominal)
                return ForceReference(np.array([*approach * GUARDED_SPEED_M_S, 0.0]) + heading_only)
        push = segment.push_at(elapsed, PUSH_FORCE_N)  # in contact: press as demonstrated
        if push is None:
            return ForceReference(nominal)
        magnitude = float(np.linalg.norm(push))
        direction = np.array([push[0], push[1], 0.0]) / magnitude
        applied = applied_force(observation)  # over the cap already: room to back off from it
        return ForceReference(
            rate + heading_only,
            direction[None],
            np.array([magnitude]),
            np.array([float(np.linalg.norm(self.max_velocity[:2]))]),
            np.array([max(1.5 * magnitude + 5.0, 1.1 * float(applied @ direction) + 1.0)]),
        )

    def command(self, context: RunContext, observation: PlanarSample) -> Array:
        reference = self.reference(context, observation)
        return self.controller(reference, applied_force(observation), context.time_s)
