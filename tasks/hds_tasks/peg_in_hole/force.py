"""The force DEC on the peg-in-hole cell: the DMP approach hands over to the force strategies
of ``peg.yaml`` (guarded move to the plate, spiral search for the hole, compliant insertion),
run through :class:`~hds.runtime.HybridSystem`.

- Plant: the command is the peg tip's linear velocity (world, m/s; a user's DEC returns it as
  a :class:`TipVelocity`); each control step is one
  servo period (125 Hz), turned into joint velocities by resolved-rate control that also holds
  the tool's orientation; the UR5's protective stop is the plant's fault.
- ψ: from the wrist force and the tip height (forward kinematics of the joint states) above the
  plate's top face, debounced over ``DEBOUNCE_SAMPLES`` servo samples: free; on the surface
  (pressing, or within ``SURFACE_GAP_M`` of its height: a tip sliding over the rim's edge
  feels little force); in the hole (below the surface: only possible inside it); inserted (at
  the success depth).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hds.automaton import Automaton
from hds.contacts import ContactFormation
from hds.context import RunContext
from hds.control import ConvertedCommands, DiscreteEventController, command_array
from hds.control.force import Array, ForceController, ForceLimits
from hds.control.strategies import ContactState, ForceDEC, strategy_from_spec
from hds.debounce import Debouncer
from hds.errors import UsageError
from hds.monitor import EventDetector, ProcessMonitor
from hds.planning import FixedPathPlanner
from hds.runtime import HybridSystem, Plant, RunResult
from hds.spec import TaskSpec, read_task
from hds.user_mappings import (
    REFERENCE_FORM,
    checked_reference,
    construct,
    is_reference,
    load_class,
)
from hds_tasks.peg_in_hole.scene import CONTACT_DAMPING_N_S_M as POINT_DAMPING_N_S_M
from hds_tasks.peg_in_hole.scene import (
    INSERTION_DEPTH_M,
    PLATE_TOP_Z_M,
    SERVO_RATE_HZ,
    PegScene,
    Sample,
)

TASK_FILE = Path(__file__).with_name("peg.yaml")
SURFACE_FORCE_N = 2.0
"""Applied downward force above which the tip counts as pressing on the plate."""
SURFACE_BAND_M = 0.0004
"""The tip counts as below the surface (in the hole) this far under the top face: deeper than
the contact's compliance lets it sink at the forces the DEC holds on the plate (≤ 0.1 mm at
12 N), shallow enough that a tip whose edge has dropped over the rim is in the hole. At 1.5 mm
the spiral went on dragging such a tip sideways against the rim (lateral loads to 150 N)."""
SURFACE_GAP_M = 0.0003
"""Closer than this above the top face, the tip is on the surface (or its edge over the rim)."""
DEBOUNCE_SAMPLES = 3
MAX_VELOCITY_M_S = 0.02
MAX_ACCELERATION_M_S2 = 0.5
FORCE_LIMIT_N = 60.0
"""The force DEC keeps the applied force under this, far below the 150 N protective stop."""
CONTACT_STIFFNESS_N_M = 2.5e5
"""Measured at the tip pressing on the plate: 100 N at 0.4 mm (the cell's contact compliance)."""
FLAT_CONTACT_POINTS = 4
"""Contact points of the tip's face on the flat plate (up to 10 on the hole's ring)."""
CONTACT_DAMPING_N_S_M = FLAT_CONTACT_POINTS * POINT_DAMPING_N_S_M
"""The cell's damping per contact point, at the points of the tip's face on the flat."""
ADMITTANCE_M_S_N = 1e-4
"""Force-loop gain k·dt·K_a = 0.2 on the measured stiffness; 2e-4 oscillated (5–26 N for 10 N)
in the arm, whose position servo adds lag the stiffness estimate does not model."""
PROTECTIVE_STOP = "protective-stop"
PATH = ("free", "on-surface", "in-hole", "inserted")


@dataclass(frozen=True)
class PegObservation:
    """A servo sample with what the force DEC needs: the tip position and the applied force."""

    sample: Sample

    @property
    def contact(self) -> ContactState:
        return ContactState(
            self.sample.time_s, self.sample.tip_position_m, -np.asarray(self.sample.force_n)
        )


class PegPlant(Plant[PegObservation, Array]):
    """The UR5 cell driven by a tip velocity, one servo period per step."""

    def __init__(self, scene: PegScene, quaternion: Array) -> None:
        self.scene = scene
        self.quaternion = np.asarray(quaternion, dtype=np.float64)
        self.velocity = np.zeros(3)
        self.started_s = scene.sim.time_s
        self.target = scene.arm.positions()

    def sense(self) -> PegObservation:
        return PegObservation(self.scene.sense())

    def command(self, command: Array) -> None:
        self.velocity = np.asarray(command, dtype=np.float64)

    def step(self) -> float:
        arm = self.scene.arm
        rates = arm.resolved_rate(self.scene.tip, self.velocity, self.quaternion)
        self.target = self.target + rates / SERVO_RATE_HZ  # integrated: admittance control
        self.scene.servo(self.target, rates)
        return self.scene.sim.time_s - self.started_s

    def fault(self) -> str | None:
        return PROTECTIVE_STOP if self.scene.stopped else None


class PegDetector(EventDetector[PegObservation]):
    """ψ from the applied force and the tip height; see the module docstring."""

    def __init__(self) -> None:
        self.debouncer = Debouncer(samples=DEBOUNCE_SAMPLES)
        self.samples = 0

    @staticmethod
    def formation(observation: PegObservation) -> ContactFormation:
        sample = observation.sample
        below = PLATE_TOP_Z_M - float(sample.tip_position_m[2])
        if below >= INSERTION_DEPTH_M:
            return ContactFormation.of([("peg", "bore")])
        if below >= SURFACE_BAND_M:
            return ContactFormation.of([("tip", "bore")])
        pressing = float(sample.force_n[2]) > SURFACE_FORCE_N  # the plate pushes the peg up
        if pressing or below > -SURFACE_GAP_M:  # or at the surface's height, over the rim
            return ContactFormation.of([("tip", "top")])
        return ContactFormation.free()

    def detect(self, observation: PegObservation, context: RunContext) -> ContactFormation | None:
        if self.debouncer.current is None:  # the run starts in the context's state
            self.debouncer.current = context.formation
        self.samples += 1
        visit = self.debouncer.update(
            self.formation(observation), observation.sample.time_s, self.samples
        )
        return None if visit is None else visit.item


@dataclass(frozen=True)
class TipVelocity:
    """A peg DEC's command: the tip's linear velocity (world frame, m/s) until the next servo
    period; the tool's orientation is held."""

    vx_m_s: float = 0.0
    vy_m_s: float = 0.0
    vz_m_s: float = 0.0


def tip_command(command: object) -> Array:
    """A DEC's command as the plant's array: a :class:`TipVelocity`, or ``(vx, vy, vz)``."""
    return command_array(command, TipVelocity)


@dataclass(frozen=True)
class PegDecInputs:
    """What a peg DEC is built from (a user's: ``MyDEC(inputs)``): the task (its
    ``controllers:`` strategies), where the robot believes the hole's mouth is, the QP solver."""

    spec: TaskSpec
    goal_position_m: Array
    """The believed centre of the hole's mouth (world, m)."""
    solver: str = "daqp"

    def force_controller(self) -> ForceController:
        """The cell's force/impedance controller (CasADi QP): the speed, acceleration and
        force caps (``FORCE_LIMIT_N``) and the contact's measured stiffness."""
        limits = ForceLimits(
            np.full(3, MAX_VELOCITY_M_S),
            np.full(3, MAX_ACCELERATION_M_S2),
            FORCE_LIMIT_N,
            magnitude_n=FORCE_LIMIT_N,
        )
        return ForceController(
            3,
            1.0 / SERVO_RATE_HZ,
            limits,
            solver=self.solver,
            admittance_m_s_n=ADMITTANCE_M_S_N,
            stiffness_n_m=CONTACT_STIFFNESS_N_M,
            damping_n_s_m=CONTACT_DAMPING_N_S_M,
        )


def force_dec(
    spec: TaskSpec, goal_position: Array, *, solver: str = "daqp"
) -> ForceDEC[PegObservation]:
    """φ: the strategies of ``spec``'s controllers through one force controller."""
    strategies = {c.transition: strategy_from_spec(c) for c in spec.controllers}
    return ForceDEC(
        strategies,
        PegDecInputs(spec, goal_position, solver).force_controller(),
        lambda o: o.contact,
        goal_position=np.asarray(goal_position),
    )


DECS = ("force", "dmp")
"""The plugin's DECs: the force DEC after the DMP approach, the DMP trajectory alone."""


def dec_choice(text: str) -> str:
    """A DEC named on the command line: one of :data:`DECS`, or a user's class for the force
    phase (checked now, its file's path made absolute for workers); a usage error otherwise."""
    if text in DECS:
        return text
    if is_reference(text):
        return checked_reference(text, DiscreteEventController)
    raise UsageError(
        f"unknown DEC {text!r} for peg_in_hole: use {', '.join(DECS)}, or a class, {REFERENCE_FORM}"
    )


def peg_dec(choice: str, inputs: PegDecInputs) -> DiscreteEventController[PegObservation, Array]:
    """φ of the force phase: the force DEC (``force``), or the user's class ``choice`` names
    (:func:`dec_choice`), built as ``Class(inputs)``."""
    if choice == "force":
        return force_dec(inputs.spec, inputs.goal_position_m, solver=inputs.solver)
    users: DiscreteEventController[PegObservation, object] = construct(
        load_class(choice, DiscreteEventController), inputs
    )
    return ConvertedCommands(users, tip_command)


def insert(
    scene: PegScene,
    believed_hole_xy_m: Array,
    quaternion: Array,
    *,
    max_time_s: float,
    spec: TaskSpec | None = None,
    solver: str = "daqp",
    dec: str | DiscreteEventController[PegObservation, Array] = "force",
) -> tuple[RunResult, DiscreteEventController[PegObservation, Array]]:
    """From wherever the arm is (above the plate, free), insert with ``dec``: the force DEC
    (the strategies of ``spec``, the shipped ``peg.yaml`` unless given), a user's class by
    reference, or a DEC built already."""
    spec = spec or read_task(TASK_FILE)
    automaton = Automaton.from_spec(spec)
    goal = np.array([*believed_hole_xy_m, PLATE_TOP_Z_M])
    if isinstance(dec, str):
        dec = peg_dec(dec, PegDecInputs(spec, goal, solver))
    system = HybridSystem(
        automaton, ProcessMonitor(PegDetector()), FixedPathPlanner(automaton, PATH), dec
    )
    result = system.run(
        PegPlant(scene, quaternion),
        PATH[0],
        PATH[-1],
        max_time_s=max_time_s,
        replan=False,
        skip_ahead=True,
    )
    return result, dec
