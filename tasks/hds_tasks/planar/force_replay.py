"""The force DEC on a planar cell: the paper's replay, with the demonstrator's push.

In every state the stage still replays the demonstrator's relative motion (:mod:`replay`), but
through the :class:`~hds.control.force.ForceController`:

- in a contact state where the demonstration shows the moving part pressing on the fixed parts
  (a total horizontal force of ``PUSH_FORCE_N`` or more, at this moment of the segment or the
  nearest one), the directions the state's contacts constrain (their normals, from the geometry
  at the sensed pose) are force-controlled to the demonstrated force's components along them:
  the robot presses as the demonstrator did, wherever its entry happened and wherever the parts
  are in this cell. The replay then contributes its rate only in the plane (no position
  tracking) and tracks the heading; where the demonstrated push also pressed on a contact this
  state lacks (the floor, while the robot still slides down the wall), a guarded move goes
  that way;
- in free motion, once the demonstrator had touched and the robot has not (the parts are
  elsewhere in this cell), a guarded move continues the demonstrator's approach direction at
  ``GUARDED_SPEED_M_S`` until the sensors read the contact, then presses as above;
- elsewhere the replay runs as is, within the velocity and acceleration limits.

This is the force control paper 1's robot lacked.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from hds.context import RunContext
from hds.control.force import ForceController, ForceLimits, ForceReference
from hds_tasks.planar.calibration import CellModel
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
ADMITTANCE_M_S_N = 2.5e-4
"""The force loop's gain: k_e·dt·K_a = 0.21 at 480 Hz with the contact stiffness below."""
DEFAULT_STIFFNESS_N_M = 1e5
"""The contact stiffness assumed when the scene's contacts are rigid."""
CONTACT_POINTS = 4
"""PyBullet applies a link's contact stiffness at every contact point and a face pressed flush
has up to four: the stiffness the force loop meets is up to this many times the scene's
(measured: 10 N pressed a flush face 0.035 mm in at 1e5 N/m)."""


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
        stiffness_n_m=CONTACT_POINTS * (stiffness_n_m or DEFAULT_STIFFNESS_N_M),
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
        cell: CellModel,
    ) -> None:
        """``cell`` is the robot's belief of the cell (its contacts' normals are read there)."""
        super().__init__(segments, schedule, max_velocity=max_velocity, hold_s=FORCE_HOLD_S)
        self.controller = controller
        self.cell = cell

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
        rows, targets = self.constrained(context, observation, push)
        motion = rate + heading_only
        residual = push - rows.T @ (rows @ push)  # pressed on a contact the robot lacks yet
        if float(np.linalg.norm(residual)) >= PUSH_FORCE_N:
            towards = np.array([*residual, 0.0]) / float(np.linalg.norm(residual))
            motion = motion - towards * float(towards @ motion) + towards * GUARDED_SPEED_M_S
        applied = applied_force(observation)[:2]  # over the cap already: room to back off
        speed = float(np.linalg.norm(self.max_velocity[:2]))
        return ForceReference(
            motion,
            np.hstack([rows, np.zeros((len(rows), 1))]),
            targets,
            np.full(len(rows), speed),
            np.maximum(1.5 * targets + 5.0, 1.1 * (rows @ applied) + 1.0),
        )

    def constrained(
        self, context: RunContext, observation: PlanarSample, push: Array
    ) -> tuple[Array, Array]:
        """The force-controlled directions (orthonormal rows in the plane) and their target
        forces: the demonstrated push projected on the directions the current formation's
        contacts constrain (their normals); the push's own direction where no contact of the
        formation is found at the sensed pose."""
        normals = self.cell.cell.push_directions(observation, context.formation)
        if normals:
            _, values, basis = np.linalg.svd(np.array(normals))
            span = basis[: int(np.sum(values > 1e-6 * values[0]))]
            rows, targets = [], []
            for row in span:
                component = float(row @ push)
                if abs(component) >= PUSH_FORCE_N / 2:
                    rows.append(np.sign(component) * row)
                    targets.append(abs(component))
            if rows:
                return np.array(rows), np.array(targets)
        magnitude = float(np.linalg.norm(push))
        return (push / magnitude)[None], np.array([magnitude])

    def command(self, context: RunContext, observation: PlanarSample) -> Array:
        reference = self.reference(context, observation)
        return self.controller(reference, applied_force(observation), context.time_s)
