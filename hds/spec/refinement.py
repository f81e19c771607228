"""The ``refine:`` section of the task language: discrete states finer than contact formations.

A contact formation can hide what decides a transition's outcome (paper 1's state 27, entered
with or without the push the next transition needs; the spindle's plunger compressed or not).
Each entry splits every formation it applies to by the band a continuous channel is in:

- ``compression``: the compliant joint's compression, boundaries ``bands_m`` (m), bands
  ``c0, c1, …`` from the least compressed;
- ``theta``: the moving part's heading, boundaries ``bands_deg`` (°, in (−180, 180]), bands
  ``t0, t1, …``;
- ``region``: named boxes of the moving part's position (``regions``), bands named after the
  regions and ``elsewhere`` outside them; by default only free motion is split (the fix for the
  free-motion aliasing of a task that passes through free space mid-way).

Bands have hysteresis (``hysteresis_m``, ``hysteresis_deg``, ``margin_m``): a channel leaves its
band only once it is that far past the boundary, so a state does not chatter at a boundary. The
goal formation is never split.
"""

from __future__ import annotations

import difflib
import itertools
import re
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, Strict, field_validator, model_validator
from pydantic_core import PydanticCustomError

from hds.contacts import ContactFormation

Finite = Annotated[float, Field(allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0, allow_inf_nan=False)]
CHANNELS = ("compression", "theta", "region")
BAND_PREFIX = {"compression": "c", "theta": "t"}
OUTSIDE = "elsewhere"
"""The band of a position in none of the declared regions."""
RegionName = Annotated[str, Strict(), Field(pattern=r"^[A-Za-z][A-Za-z0-9_-]*$")]


def _error(message: str) -> PydanticCustomError:
    return PydanticCustomError("task_spec", "{message}", {"message": message})


class BoxSpec(BaseModel):
    """A named region of the plane: ranges of the moving part's position [low, high] (m)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    x_m: tuple[Finite, Finite] = Field(description="Range of x (m).")
    y_m: tuple[Finite, Finite] = Field(description="Range of y (m).")

    @model_validator(mode="after")
    def _ordered(self) -> BoxSpec:
        for name in ("x_m", "y_m"):
            low, high = getattr(self, name)
            if low >= high:
                raise _error(f"{name} is [{low}, {high}]; give [low, high] with low < high")
        return self


class RefinementSpec(BaseModel):
    """One channel whose bands split the discrete states."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    channel: Annotated[str, Strict()] = Field(
        description="compression (of the compliant joint), theta (the heading) or region "
        "(named boxes of the position)."
    )
    bands_m: list[Finite] | None = Field(
        None, description="compression: the band boundaries (m), increasing."
    )
    hysteresis_m: NonNegative = Field(
        0.002, description="compression: how far past a boundary the band changes (m)."
    )
    bands_deg: list[Finite] | None = Field(
        None, description="theta: the band boundaries (°), increasing, within (−180, 180)."
    )
    hysteresis_deg: NonNegative = Field(
        2.0, description="theta: how far past a boundary the band changes (°)."
    )
    regions: dict[RegionName, BoxSpec] | None = Field(
        None,
        description="region: named boxes of the moving part's position. Boxes may overlap: "
        "the part stays in the box it is in until margin_m outside it, and from outside every "
        "box it enters the first listed that holds it.",
    )
    margin_m: NonNegative = Field(
        0.002, description="region: a position stays in its region until this far outside it (m)."
    )
    states: Literal["all", "contact", "free"] | None = Field(
        None,
        description="Which formations the channel splits (default: all for compression and "
        "theta, free for region).",
    )

    @field_validator("channel")
    @classmethod
    def _known(cls, channel: str) -> str:
        if channel not in CHANNELS:
            close = difflib.get_close_matches(channel, CHANNELS, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise _error(f"unknown channel {channel!r} (known: {', '.join(CHANNELS)}){hint}")
        return channel

    @field_validator("regions")
    @classmethod
    def _names(cls, regions: dict[str, BoxSpec] | None) -> dict[str, BoxSpec] | None:
        for name in regions or {}:
            if name == OUTSIDE or re.fullmatch(r"[ct]\d+", name):
                raise _error(
                    f"region name {name!r} is reserved (it names a band: {OUTSIDE!r}, "
                    "c0, c1, …, t0, t1, …); choose another"
                )
        return regions

    @model_validator(mode="after")
    def _fields_of_channel(self) -> RefinementSpec:
        wanted = {"compression": "bands_m", "theta": "bands_deg", "region": "regions"}
        own = wanted[self.channel]
        for channel, field in wanted.items():
            if channel != self.channel and getattr(self, field) is not None:
                raise _error(
                    f"'{field}' belongs to channel {channel!r}; channel {self.channel!r} takes "
                    f"'{own}'"
                )
        if getattr(self, own) is None:
            raise _error(f"channel {self.channel!r} needs '{own}'")
        if self.channel == "region":
            if not self.regions:
                raise _error("give at least one region")
            return self
        bands = getattr(self, own)
        unit = "m" if self.channel == "compression" else "°"
        if not bands:
            raise _error(f"give at least one band boundary in '{own}'")
        if any(b <= a for a, b in itertools.pairwise(bands)):
            raise _error(
                f"'{own}' must increase strictly, got {bands}; sort them (for example "
                f"{sorted(set(bands))})"
            )
        if self.channel == "theta" and any(abs(b) >= 180 for b in bands):
            raise _error(f"'{own}' must lie within (−180, 180) degrees, got {bands}")
        hysteresis = self.hysteresis_m if self.channel == "compression" else self.hysteresis_deg
        gaps = [b - a for a, b in itertools.pairwise(bands)]
        if gaps and 2 * hysteresis >= min(gaps):
            raise _error(
                f"the hysteresis ({hysteresis:g} {unit}) must be less than half the narrowest "
                f"band ({min(gaps):g} {unit})"
            )
        return self

    @property
    def splits(self) -> Literal["all", "contact", "free"]:
        """Which formations this channel splits."""
        return self.states or ("free" if self.channel == "region" else "all")

    def band_labels(self) -> list[str]:
        """Every band this channel can put a state in."""
        if self.channel == "region":
            return [*(self.regions or {}), OUTSIDE]
        bands = self.bands_m if self.channel == "compression" else self.bands_deg
        return [f"{BAND_PREFIX[self.channel]}{i}" for i in range(len(bands or []) + 1)]


def refine_applies(spec: RefinementSpec, formation: ContactFormation) -> bool:
    """Whether refinement ``spec`` splits ``formation`` (by its ``states`` setting)."""
    return spec.splits == "all" or (spec.splits == "free") == formation.is_free
