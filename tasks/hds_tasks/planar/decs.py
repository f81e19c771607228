"""φ on a planar cell: the plugin's DECs by name, or a user's own class (``--dec
module:Class`` / ``--dec path/to/file.py:Class``), each built from one :class:`DecInputs`.

A user's DEC subclasses :class:`hds.DiscreteEventController` ``[PlanarSample,
StageVelocity]``: it sees each control step's :class:`~hds_tasks.planar.cell.PlanarSample`
and returns a :class:`StageVelocity` (or the stage's ``(vx, vy, ω)`` array, as the plugin's own
DECs do). Its class is constructed as ``MyDEC(inputs)`` with the :class:`DecInputs` of the trial:
the demonstrations' segments, the robot's belief of the cell, the stage's limits.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal, get_args

from hds.automaton import Automaton
from hds.control import (
    ConvertedCommands,
    DiscreteEventController,
    ForceController,
    command_array,
)
from hds.errors import UsageError
from hds.spec.models import TaskSpec
from hds.user_mappings import (
    REFERENCE_FORM,
    checked_reference,
    construct,
    is_reference,
    load_class,
)
from hds_tasks.planar.calibration import CellModel
from hds_tasks.planar.cell import Array, PlanarSample
from hds_tasks.planar.contact_driven import ContactDrivenController
from hds_tasks.planar.feature_frame import FeatureFrameController, FeatureSegment
from hds_tasks.planar.force_replay import ForceReplayController, planar_force_controller
from hds_tasks.planar.replay import ReplayController, ReplaySegment

DecName = Literal["contact", "feature", "replay", "force"]
"""The plugin's DECs: the contact-driven DEC (default), the feature-frame DEC it grew from,
paper 1's entry-relative replay, and the replay with the push force-controlled."""
DECS: tuple[DecName, ...] = get_args(DecName)


@dataclass(frozen=True)
class StageVelocity:
    """A planar DEC's command: the stage's velocity until the next control step (world frame;
    clipped to the stage's limits by the plant)."""

    vx_m_s: float = 0.0
    vy_m_s: float = 0.0
    omega_rad_s: float = 0.0


def stage_command(command: object) -> Array:
    """A DEC's command as the plant's array: a :class:`StageVelocity`, or ``(vx, vy, ω)``."""
    return command_array(command, StageVelocity)


@dataclass(frozen=True)
class DecInputs:
    """What every planar DEC of a trial is built from (a user's: ``MyDEC(inputs)``)."""

    spec: TaskSpec
    automaton: Automaton
    feature_segments: Sequence[FeatureSegment]
    """Every demonstration's segments in the features' frames (the contact and feature DECs)."""
    feature_schedule: Sequence[FeatureSegment]
    """One demonstration's own segments in order, when a trial copies it (else empty)."""
    replay_segments: Sequence[ReplaySegment]
    """Every demonstration's entry-relative segments (paper 1's replay)."""
    replay_schedule: Sequence[ReplaySegment]
    model: CellModel
    """The robot's belief of the cell: the calibration, refined by contacts as ψ reads them."""
    max_velocity: Array
    """The stage's speed limits ``(vx m/s, vy m/s, ω rad/s)``."""
    dt_s: float
    """The control period (one physics step)."""
    force_limit_n: float
    """A fixed part's load that ends the trial (``force-limit``)."""

    def force_controller(self) -> ForceController:
        """A force/impedance controller for this stage (CasADi QP), as the plugin's force-based
        DECs get one."""
        scene = self.spec.scene
        stiffness = None if scene is None else scene.contact_stiffness_n_m
        return planar_force_controller(self.max_velocity, self.dt_s, self.force_limit_n, stiffness)


def dec_choice(text: str) -> str:
    """A DEC named on the command line: one of :data:`DECS`, or a user's class reference
    (checked now, its file's path made absolute for workers); a usage error otherwise."""
    if text in DECS:
        return text
    if is_reference(text):
        return checked_reference(text, DiscreteEventController)
    raise UsageError(f"unknown DEC {text!r}: use {', '.join(DECS)}, or a class, {REFERENCE_FORM}")


def build_dec(choice: str, inputs: DecInputs) -> DiscreteEventController[PlanarSample, Array]:
    """φ for one trial: the plugin's DEC ``choice``, or the user's class it names."""
    if choice == "contact":
        return ContactDrivenController(
            inputs.feature_segments,
            inputs.feature_schedule,
            model=inputs.model,
            controller=inputs.force_controller(),
            max_velocity=inputs.max_velocity,
            refinements=inputs.spec.refine,
        )
    if choice == "feature":
        return FeatureFrameController(
            inputs.feature_segments,
            inputs.feature_schedule,
            model=inputs.model,
            controller=inputs.force_controller(),
            max_velocity=inputs.max_velocity,
        )
    if choice == "force":
        return ForceReplayController(
            inputs.replay_segments,
            inputs.replay_schedule,
            max_velocity=inputs.max_velocity,
            controller=inputs.force_controller(),
            cell=inputs.model,
        )
    if choice == "replay":
        return ReplayController(
            inputs.replay_segments, inputs.replay_schedule, max_velocity=inputs.max_velocity
        )
    users: DiscreteEventController[PlanarSample, object] = construct(
        load_class(dec_choice(choice), DiscreteEventController), inputs
    )
    return ConvertedCommands(users, stage_command)
