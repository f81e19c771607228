"""φ, the discrete event controller: ``u(t) = φ(γ(k), σ(k))`` (paper 1, section 2).

The controller maps the current state and the desired event path to the continuous command that
should trigger the next desired event τ_d(k+1). Subclass :class:`DiscreteEventController` and
override :meth:`~DiscreteEventController.command`, or compose one :class:`TransitionPolicy` per
transition in a :class:`PolicyTable` (replay of a demonstration, a DMP rollout, a force
controller, …).
"""

from __future__ import annotations

import dataclasses
import functools
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, ClassVar, Generic, TypeVar

from hds.automaton import StateId, Transition
from hds.errors import MappingContractError

if TYPE_CHECKING:
    import numpy as np
    from numpy.typing import NDArray

    from hds.context import RunContext

ObservationT = TypeVar("ObservationT")
CommandT = TypeVar("CommandT")


class DiscreteEventController(ABC, Generic[ObservationT, CommandT]):
    """φ: the command that drives the plant towards the next desired event."""

    command_type: ClassVar[type | tuple[type, ...] | None] = None
    """When set, every command the hook returns is checked to be of this type."""

    def __call__(self, context: RunContext, observation: ObservationT) -> CommandT:
        command = self.command(context, observation)
        expected = self.command_type
        if command is None or (expected is not None and not isinstance(command, expected)):
            wanted = "a command" if expected is None else f"a {_type_names(expected)}"
            raise MappingContractError(
                f"{type(self).__name__}.command() must return {wanted}, not "
                f"{type(command).__name__}"
            )
        return command

    @abstractmethod
    def command(self, context: RunContext, observation: ObservationT) -> CommandT:
        """The hook: ``u(t)`` for ``context.state`` and ``context.plan``."""

    def failure(self, context: RunContext) -> str | None:
        """Why the controller gives up on the desired event now (for example ``"timeout"``
        when a replayed motion has run out without the event), else None. Checked by
        :class:`~hds.runtime.HybridSystem` before every command."""
        return None

    def admits(self, state: StateId, observation: ObservationT, context: RunContext) -> bool:
        """Whether an event into ``state``, a later state of the plan than the next one, is
        progress along the plan (skip-ahead; :meth:`~hds.runtime.HybridSystem.run`): the
        controller can tell whether the plant is where the plan's path would bring it (for
        example inside the demonstrated entries of that state). By default always."""
        return True

    def on_the_way(self, state: StateId, observation: ObservationT, context: RunContext) -> bool:
        """Whether an event into ``state``, neither the desired one nor a later state of the
        plan, is a part of the desired event τ_d(k+1): some of the contacts it makes or breaks
        changed before the others (a face landing on two parts placed at slightly different
        heights meets one first). The desired event then stays, its attempt goes on from
        ``state`` (:meth:`~hds.runtime.HybridSystem.run`). By default never."""
        return False


def _type_names(kinds: type | tuple[type, ...]) -> str:
    kinds = kinds if isinstance(kinds, tuple) else (kinds,)
    return " or ".join(kind.__name__ for kind in kinds)


class TransitionPolicy(ABC, Generic[ObservationT, CommandT]):
    """The motion that should trigger one transition i → j."""

    @abstractmethod
    def command(self, context: RunContext, observation: ObservationT) -> CommandT:
        """The command for this control step; ``context`` holds the entry time and observation."""


class PolicyTable(DiscreteEventController[ObservationT, CommandT]):
    """φ as one policy per desired transition, chosen by τ_d(k+1) of the current plan."""

    def __init__(
        self,
        policies: Mapping[Transition, TransitionPolicy[ObservationT, CommandT]],
        *,
        at_goal: TransitionPolicy[ObservationT, CommandT] | None = None,
    ) -> None:
        self.policies = dict(policies)
        self.at_goal = at_goal

    def command(self, context: RunContext, observation: ObservationT) -> CommandT:
        desired = context.desired_event
        policy = self.at_goal if desired is None else self.policies.get(desired)
        if policy is None:
            what = "the goal" if desired is None else f"transition {desired[0]} -> {desired[1]}"
            raise MappingContractError(f"{type(self).__name__} has no policy for {what}")
        return policy.command(context, observation)


class ConvertedCommands(DiscreteEventController[ObservationT, CommandT]):
    """φ that is another φ (``inner``) with each of its commands converted to the plant's type
    by ``convert``: a user's controller returning a typed command (a dataclass of named
    velocities) drives a plant that takes an array. The hooks besides :meth:`command`
    (failure, skip-ahead, parts of the desired event) are ``inner``'s."""

    def __init__(
        self,
        inner: DiscreteEventController[ObservationT, Any],
        convert: Callable[[object], CommandT],
    ) -> None:
        self.inner = inner
        self.convert = convert

    def command(self, context: RunContext, observation: ObservationT) -> CommandT:
        return self.convert(self.inner(context, observation))

    def failure(self, context: RunContext) -> str | None:
        return self.inner.failure(context)

    def admits(self, state: StateId, observation: ObservationT, context: RunContext) -> bool:
        return self.inner.admits(state, observation, context)

    def on_the_way(self, state: StateId, observation: ObservationT, context: RunContext) -> bool:
        return self.inner.on_the_way(state, observation, context)


@functools.cache
def _field_names(kind: type) -> tuple[str, ...]:
    """The fields of a typed command, once per type (the conversion runs every control step)."""
    return tuple(field.name for field in dataclasses.fields(kind))


def command_array(command: object, kind: type) -> NDArray[np.float64]:
    """A typed command (an instance of the dataclass ``kind``, its fields the plant's numbers in
    order) as the plant's array; an array of as many numbers passes as it is. Anything else is
    a :class:`~hds.errors.MappingContractError` naming ``kind`` and its fields."""
    import numpy as np  # the core imports NumPy where numbers are handled

    names = _field_names(kind)
    if isinstance(command, kind):
        return np.array([getattr(command, name) for name in names], dtype=np.float64)
    if isinstance(command, np.ndarray | list | tuple) and np.shape(command) == (len(names),):
        return np.asarray(command, dtype=np.float64)
    raise MappingContractError(
        f"command() must return a {kind.__name__} (or the array ({', '.join(names)})), not "
        f"{type(command).__name__}"
    )
