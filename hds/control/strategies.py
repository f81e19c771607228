"""Per-transition force strategies and the force DEC φ that switches them on events.

A strategy turns what the robot senses — its position in the command frame and the force it
applies, at this step and at entry into the current state — into a :class:`ForceReference` for
the :class:`~hds.control.force.ForceController`. The four strategies of the task language's
``controllers:`` section:

- :class:`GuardedMove`: move along ``direction`` at ``speed_m_s``, slowing as the contact force
  builds, and hold ``contact_force_n`` along it (never more than 1.5 times that); the event
  from the process monitor ends it. In the other directions track the anchor (the entry
  position, or the task's goal);
- :class:`ForceSlide`: slide along ``direction`` at ``speed_m_s`` while pressing with
  ``normal_force_n`` along ``normal``;
- :class:`CompliantInsertion`: push with ``force_n`` along ``axis``, compliant (zero force)
  in the ``compliant`` directions, at most ``speed_m_s``;
- :class:`SpiralSearch`: press with ``force_n`` along ``axis`` while the free directions trace an
  Archimedean spiral around the anchor (``pitch_m`` between turns, ``speed_m_s`` along it, out to
  ``max_radius_m``).

All of them move along their pressing direction at their speed while unloaded and slow down as
the force builds, so that losing the contact (the peg over the hole) carries the motion on.

:class:`ForceDEC` holds one strategy per transition and, every control step, the strategy of the
desired event τ_d(k+1) of the current plan: when the process monitor reports an event the plan
moves on and so does the strategy.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal, TypeVar, cast

import numpy as np

from hds.automaton import Transition
from hds.control.force import Array, ForceController, ForceReference
from hds.control.policies import DiscreteEventController
from hds.errors import MappingContractError

if TYPE_CHECKING:
    from hds.context import RunContext
    from hds.spec.controllers import ControllerSpec

ObservationT = TypeVar("ObservationT")

TRACKING_GAIN_PER_S = 2.0
"""Gain of position tracking in the free directions (anchor, spiral point)."""
Anchor = Literal["entry", "goal"]


@dataclass(frozen=True)
class ContactState:
    """What a strategy sees: time, position in the command frame, force the robot applies."""

    time_s: float
    position: Array
    force_n: Array


def _unit(vector: object) -> Array:
    array = np.asarray(vector, dtype=np.float64)
    norm = float(np.linalg.norm(array))
    if norm == 0.0 or not np.isfinite(norm):
        raise ValueError(f"a direction must be a non-zero finite vector, not {array.tolist()}")
    return array / norm


def _orthonormal(rows: list[Array]) -> Array:
    """The rows made orthonormal (Gram–Schmidt, in the given order)."""
    basis: list[Array] = []
    for row in rows:
        for b in basis:
            row = row - (row @ b) * b
        if np.linalg.norm(row) > 1e-9:
            basis.append(row / np.linalg.norm(row))
    return np.array(basis)


class ForceStrategy(ABC):
    """One transition's force behaviour: a reference for each control step."""

    timeout_s: float | None = None

    @abstractmethod
    def reference(
        self, state: ContactState, entry: ContactState, goal: Array | None
    ) -> ForceReference:
        """The reference now, given the state at entry into the current discrete state."""

    @staticmethod
    def _anchor(anchor: Anchor, entry: ContactState, goal: Array | None) -> Array:
        if anchor == "goal":
            if goal is None:
                raise MappingContractError("anchor 'goal' needs the task's goal position")
            return np.asarray(goal, dtype=np.float64)
        return entry.position

    @staticmethod
    def _approach(direction: Array, force_n: Array, target_n: float, speed_m_s: float) -> Array:
        """Motion along ``direction`` at ``speed_m_s`` while unloaded, fading out as the applied
        force along it reaches ``target_n`` (the force loop then holds it)."""
        pressing = float(direction @ force_n)
        return speed_m_s * float(np.clip(1 - pressing / target_n, 0, 1)) * direction

    @staticmethod
    def _track(normals: Array, target: Array, position: Array) -> Array:
        """Velocity towards ``target`` in the directions orthogonal to ``normals``."""
        free = np.eye(len(position)) - normals.T @ normals
        return TRACKING_GAIN_PER_S * free @ (target - position)


@dataclass(frozen=True)
class GuardedMove(ForceStrategy):
    direction: Array
    speed_m_s: float
    contact_force_n: float
    anchor: Anchor = "entry"
    timeout_s: float | None = None

    def reference(
        self, state: ContactState, entry: ContactState, goal: Array | None
    ) -> ForceReference:
        direction = _unit(self.direction)
        normals = direction[None]
        track = self._track(normals, self._anchor(self.anchor, entry, goal), state.position)
        approach = self._approach(direction, state.force_n, self.contact_force_n, self.speed_m_s)
        return ForceReference(
            track + approach,
            normals,
            np.array([self.contact_force_n]),
            np.array([self.speed_m_s]),
            np.array([1.5 * self.contact_force_n]),
        )


@dataclass(frozen=True)
class ForceSlide(ForceStrategy):
    direction: Array
    normal: Array
    speed_m_s: float
    normal_force_n: float
    timeout_s: float | None = None

    def reference(
        self, state: ContactState, entry: ContactState, goal: Array | None
    ) -> ForceReference:
        normals = _unit(self.normal)[None]
        slide = _unit(self.direction)
        slide = _unit(slide - (slide @ normals[0]) * normals[0])  # tangential, unit length
        return ForceReference(
            self.speed_m_s * slide,
            normals,
            np.array([self.normal_force_n]),
            np.array([self.speed_m_s]),
        )


@dataclass(frozen=True)
class CompliantInsertion(ForceStrategy):
    axis: Array
    force_n: float
    speed_m_s: float
    compliant: tuple[Array, ...] = ()
    timeout_s: float | None = None

    def reference(
        self, state: ContactState, entry: ContactState, goal: Array | None
    ) -> ForceReference:
        axis = _unit(self.axis)
        normals = _orthonormal([axis, *(_unit(c) for c in self.compliant)])
        target = np.zeros(len(normals))
        target[0] = self.force_n
        speeds = np.full(len(normals), self.speed_m_s)
        approach = self._approach(axis, state.force_n, self.force_n, self.speed_m_s)
        return ForceReference(approach, normals, target, speeds)


@dataclass(frozen=True)
class SpiralSearch(ForceStrategy):
    axis: Array
    force_n: float
    pitch_m: float
    speed_m_s: float
    max_radius_m: float
    plane: tuple[Array, Array] | None = None
    anchor: Anchor = "entry"
    timeout_s: float | None = None

    def point(self, elapsed_s: float) -> tuple[float, float]:
        """The spiral's offset in its plane ``elapsed_s`` after entry: an Archimedean spiral
        ``r = pitch·φ/2π`` traced at about ``speed_m_s`` (swept area ``π r² = pitch·v·t``)."""
        radius = min(
            math.sqrt(self.pitch_m * self.speed_m_s * max(elapsed_s, 0.0) / math.pi),
            self.max_radius_m,
        )
        phi = 2 * math.pi * radius / self.pitch_m
        if radius >= self.max_radius_m:  # stay on the outer circle
            phi += (
                (elapsed_s - math.pi * self.max_radius_m**2 / (self.pitch_m * self.speed_m_s))
                * self.speed_m_s
                / self.max_radius_m
            )
        return radius * math.cos(phi), radius * math.sin(phi)

    def reference(
        self, state: ContactState, entry: ContactState, goal: Array | None
    ) -> ForceReference:
        axis = _unit(self.axis)
        n = len(axis)
        if self.plane is not None:
            u, w = _orthonormal([axis, _unit(self.plane[0]), _unit(self.plane[1])])[1:3]
        else:
            u, w = _orthonormal([axis, *np.eye(n)])[1:3]
        elapsed = state.time_s - entry.time_s
        dt = 1e-3
        (a0, b0), (a1, b1) = self.point(elapsed), self.point(elapsed + dt)
        centre = self._anchor(self.anchor, entry, goal)
        target = centre + a0 * u + b0 * w
        feed = ((a1 - a0) * u + (b1 - b0) * w) / dt
        normals = axis[None]
        velocity = feed + self._track(normals, target, state.position)
        velocity = velocity + self._approach(axis, state.force_n, self.force_n, self.speed_m_s)
        return ForceReference(
            velocity, normals, np.array([self.force_n]), np.array([self.speed_m_s])
        )


def strategy_from_spec(spec: ControllerSpec) -> ForceStrategy:
    """The strategy a ``controllers:`` entry of a task file declares."""
    fields = spec.model_dump(exclude={"transition", "strategy"})
    kinds: dict[str, type[ForceStrategy]] = {
        "guarded-move": GuardedMove,
        "force-slide": ForceSlide,
        "compliant-insertion": CompliantInsertion,
        "spiral-search": SpiralSearch,
    }
    kind = kinds[spec.strategy]
    for name in ("direction", "normal", "axis"):
        if name in fields:
            fields[name] = np.asarray(fields[name], dtype=np.float64)
    for name in ("compliant", "plane"):
        if fields.get(name) is not None:
            fields[name] = tuple(np.asarray(v, dtype=np.float64) for v in fields[name])
    return kind(**fields)


class ForceDEC(DiscreteEventController[ObservationT, Array]):
    """φ: the strategy of the desired event, through the force controller, every step."""

    command_type = np.ndarray

    def __init__(
        self,
        strategies: Mapping[Transition, ForceStrategy],
        controller: ForceController,
        to_state: Callable[[ObservationT], ContactState],
        *,
        goal_position: Array | None = None,
    ) -> None:
        self.strategies = dict(strategies)
        self.controller = controller
        self.to_state = to_state
        self.goal_position = goal_position

    def strategy(self, context: RunContext) -> ForceStrategy:
        desired = context.desired_event
        strategy = None if desired is None else self.strategies.get(desired)
        if strategy is None:
            what = "the goal" if desired is None else f"transition {desired[0]} -> {desired[1]}"
            raise MappingContractError(f"{type(self).__name__} has no strategy for {what}")
        return strategy

    def command(self, context: RunContext, observation: ObservationT) -> Array:
        state = self.to_state(observation)
        entered = context.state_entry_observation  # an observation of this plant (the loop's)
        entry = state if entered is None else self.to_state(cast("ObservationT", entered))
        reference = self.strategy(context).reference(state, entry, self.goal_position)
        return self.controller(reference, state.force_n, context.time_s)

    def failure(self, context: RunContext) -> str | None:
        if context.desired_event is None:
            return None
        timeout = self.strategy(context).timeout_s
        elapsed = context.time_s - context.state_entry_time_s
        return "timeout" if timeout is not None and elapsed > timeout else None
