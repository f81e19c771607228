"""The ``controllers:`` section of the task language: one force strategy per transition, with
named, unit-suffixed parameters (see :mod:`hds.control.strategies` for what each does).

Vectors are in the task's command frame (for a planar stage ``(x, y, θ)``, for a tool its linear
x, y, z); forces are the force the robot applies, positive along the given vector.
"""

from __future__ import annotations

from typing import Annotated, Literal, get_args

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, Strict, field_validator, model_validator
from pydantic_core import PydanticCustomError

from hds.spec.ids import StateId

Positive = Annotated[float, Strict(), Field(gt=0, allow_inf_nan=False)]
NonNegative = Annotated[float, Strict(), Field(ge=0, allow_inf_nan=False)]
Vector = Annotated[
    list[Annotated[float, Strict(), Field(allow_inf_nan=False)]], Field(min_length=1)
]
Anchor = Literal["entry", "goal"]


def _nonzero(vector: list[float]) -> list[float]:
    if not np.any(np.asarray(vector)):
        raise PydanticCustomError(
            "task_spec", "{message}", {"message": "a direction must not be the zero vector"}
        )
    return vector


class _Controller(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    transition: tuple[StateId, StateId] = Field(
        description="The transition [from, to] this strategy drives."
    )
    timeout_s: Positive | None = Field(
        None, description="Give up (reason 'timeout') after this long in the state."
    )

    def vectors(self) -> dict[str, list[float]]:
        """Every direction of the entry, by field name."""
        found: dict[str, list[float]] = {}
        for name in ("direction", "normal", "axis"):
            if getattr(self, name, None) is not None:
                found[name] = getattr(self, name)
        for name in ("compliant", "plane"):
            for index, vector in enumerate(getattr(self, name, None) or ()):
                found[f"{name}[{index}]"] = vector
        return found

    @model_validator(mode="after")
    def _same_dimension(self) -> _Controller:
        sizes = {name: len(v) for name, v in self.vectors().items()}
        if len(set(sizes.values())) > 1:
            shown = ", ".join(f"{name} has {size}" for name, size in sizes.items())
            raise PydanticCustomError(
                "task_spec",
                "{message}",
                {"message": f"all directions need the same number of components ({shown})"},
            )
        return self


class GuardedMoveSpec(_Controller):
    """Move along a direction until the contact, then hold a contact force."""

    strategy: Literal["guarded-move"]
    direction: Vector = Field(description="Direction of the move (normalised).")
    speed_m_s: Positive = Field(description="Speed along the direction, m/s.")
    contact_force_n: Positive = Field(description="Force to hold along it once in contact, N.")
    anchor: Anchor = Field("entry", description="Track the entry position or the task's goal.")

    _check = field_validator("direction")(_nonzero)


class ForceSlideSpec(_Controller):
    """Slide along a direction while pressing along a normal."""

    strategy: Literal["force-slide"]
    direction: Vector = Field(description="Direction of the slide.")
    normal: Vector = Field(description="Direction to press in.")
    speed_m_s: Positive = Field(description="Slide speed, m/s.")
    normal_force_n: Positive = Field(description="Force along the normal, N.")

    _check = field_validator("direction", "normal")(_nonzero)


class CompliantInsertionSpec(_Controller):
    """Push along an axis, compliant (zero force) in the listed directions."""

    strategy: Literal["compliant-insertion"]
    axis: Vector = Field(description="Insertion direction.")
    force_n: Positive = Field(description="Insertion force along the axis, N.")
    speed_m_s: Positive = Field(description="Speed cap along the axis, m/s.")
    compliant: list[Vector] = Field(
        default_factory=list, description="Directions held at zero force (self-centring)."
    )

    _check = field_validator("axis")(_nonzero)


class SpiralSearchSpec(_Controller):
    """Press along an axis while tracing a spiral around the anchor in the free directions."""

    strategy: Literal["spiral-search"]
    axis: Vector = Field(description="Direction to press in.")
    force_n: Positive = Field(description="Force along the axis, N.")
    pitch_m: Positive = Field(description="Distance between turns, m.")
    speed_m_s: Positive = Field(description="Speed along the spiral, m/s.")
    max_radius_m: Positive = Field(description="Outermost radius, m.")
    plane: tuple[Vector, Vector] | None = Field(
        None,
        description="Two directions spanning the spiral's plane (default: orthogonal "
        "to the axis, from the first two free coordinates).",
    )
    anchor: Anchor = Field("entry", description="Centre: the entry position or the task's goal.")

    _check = field_validator("axis")(_nonzero)


ControllerSpec = Annotated[
    GuardedMoveSpec | ForceSlideSpec | CompliantInsertionSpec | SpiralSearchSpec,
    Field(discriminator="strategy"),
]
CONTROLLER_MODELS = (GuardedMoveSpec, ForceSlideSpec, CompliantInsertionSpec, SpiralSearchSpec)
STRATEGY_MODELS: dict[str, type[_Controller]] = {
    get_args(model.model_fields["strategy"].annotation)[0]: model for model in CONTROLLER_MODELS
}
"""Each strategy's name (the ``strategy:`` tag) and its model."""
