"""The force DEC on the spindle cell: the paper's replay, with the demonstrator's push.

In every state the stage still replays the demonstrator's relative motion (:mod:`replay`), but
through the :class:`~hds.control.force.ForceController`: while the demonstration shows the
plunger compressed (by ``PUSH_COMPRESSION_M`` or more: pushing into its recess) and the left
support's force sensor reads less than that load, the direction along the spindle's axis
towards the plunger is force-controlled to the demonstrator's load at that moment of the
segment — the robot never pushes less than the demonstrator did; the other directions track
the replayed motion. Elsewhere the replay runs as is, within the velocity and
acceleration limits. This is the force the paper's robot lacked (its 27 → 33 became 27-8-33):
here it makes the push that compresses the plunger independent of where the entry happened.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from hds.control.force import ForceController, ForceLimits, ForceReference
from hds.runtime import RunContext
from hds_tasks.spindle.insertion import MAX_VELOCITY
from hds_tasks.spindle.replay import Array, ReplayController, ReplaySegment
from hds_tasks.spindle.scene import PHYSICS_DT_S, SpindleSample

PUSH_COMPRESSION_M = 0.02
"""The push is force-controlled where the demonstrator held the plunger compressed this far."""
MAX_ACCELERATION = np.array([20.0, 20.0, 200.0])
"""Stage limits: m/s², m/s², rad/s²."""
FORCE_LIMIT_N = 60.0
ADMITTANCE_M_S_N = 0.005
CONTACT_STIFFNESS_N_M = 2e4
"""A conservative estimate: the compressed plunger against the support's recess bottom
(the spring itself is 200 N/m); k·dt·K_a = 0.2 at 480 Hz."""


def spindle_force_controller(solver: str = "daqp") -> ForceController:
    limits = ForceLimits(MAX_VELOCITY, MAX_ACCELERATION, FORCE_LIMIT_N)
    return ForceController(
        3,
        PHYSICS_DT_S,
        limits,
        solver=solver,
        admittance_m_s_n=ADMITTANCE_M_S_N,
        stiffness_n_m=CONTACT_STIFFNESS_N_M,
    )


class ForceReplayController(ReplayController):
    """φ: the replay with the push along the spindle axis force-controlled."""

    def __init__(
        self,
        segments: Sequence[ReplaySegment],
        schedule: Sequence[ReplaySegment] = (),
        *,
        controller: ForceController | None = None,
    ) -> None:
        super().__init__(segments, schedule)
        self.controller = controller or spindle_force_controller()

    def reference(self, context: RunContext, observation: SpindleSample) -> ForceReference:
        nominal = self.nominal(context, observation)
        segment = self.segment(context)
        if segment is None:
            return ForceReference(nominal)
        elapsed = context.time_s - context.state_entry_time_s
        push = segment.forces_at(elapsed)[0]
        compressed = segment.compression_at(elapsed) >= PUSH_COMPRESSION_M
        if not compressed or observation.support_forces_n["left"] >= push:
            return ForceReference(nominal)  # pushing at least as hard as the demonstrator
        return ForceReference(
            nominal,
            _plunger_axis(observation)[None],
            np.array([push]),
            np.array([float(np.linalg.norm(MAX_VELOCITY[:2]))]),
            np.array([1.5 * push + 5.0]),
        )

    def command(self, context: RunContext, observation: SpindleSample) -> Array:
        reference = self.reference(context, observation)
        applied = _plunger_axis(observation) * observation.support_forces_n["left"]
        return self.controller(reference, applied, context.time_s)


def _plunger_axis(observation: SpindleSample) -> Array:
    """The spindle's axis towards its plunger end, in the stage's (x, y, θ) command frame."""
    theta = observation.pose.theta_rad
    return np.array([-np.cos(theta), -np.sin(theta), 0.0])
