"""Refined states: a contact formation plus the bands of declared continuous channels.

The contact formation of paper 1's automaton can hide what decides a transition: the spindle's
formation ``{2-S}`` is entered with the plunger barely or fully compressed, and only the second
lets the far end swing in. A task file's ``refine:`` section (:mod:`hds.spec.refinement`)
declares channels whose bands split the formations; :class:`Refiner` turns a formation and the
channel values of one observation into the refined formation (``{2-S}·c1``), with hysteresis so
that a value at a boundary does not make the state chatter. ψ online, the segmentation of logs
and discovery all pass their formations through one, so every part of hds sees the same
refined states.

Channel values are given by name: ``compression`` (m), ``theta`` (rad) and ``position``
(``(x, y)`` in m); a task plugin supplies them from its observations.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass

from hds.contacts import ContactFormation
from hds.spec.refinement import BAND_PREFIX, OUTSIDE, RefinementSpec, refine_applies

ChannelValue = float | tuple[float, float]


@dataclass(frozen=True)
class ScalarBands:
    """Bands of a scalar channel between increasing boundaries, with hysteresis."""

    channel: str
    prefix: str
    boundaries: tuple[float, ...]
    hysteresis: float

    def band(self, value: float, current: int | None) -> int:
        """The band of ``value``; ``current`` is kept while the value is within the hysteresis
        of its boundaries."""
        if current is not None:
            low = self.boundaries[current - 1] - self.hysteresis if current > 0 else -math.inf
            high = (
                self.boundaries[current] + self.hysteresis
                if current < len(self.boundaries)
                else math.inf
            )
            if low <= value < high:
                return current
        return sum(value >= boundary for boundary in self.boundaries)

    def band_in(self, channels: Mapping[str, ChannelValue], current: int | None) -> int:
        value = channels[self.channel]
        if not isinstance(value, float | int):
            raise TypeError(f"channel {self.channel!r} must be a number, not {value!r}")
        return self.band(float(value), current)

    def label(self, band: int) -> str:
        return f"{self.prefix}{band}"


@dataclass(frozen=True)
class RegionBands:
    """Named boxes of the position; a position stays in its box until ``margin`` outside it."""

    regions: tuple[tuple[str, tuple[float, float], tuple[float, float]], ...]
    margin: float
    channel: str = "position"

    def _inside(self, index: int, point: tuple[float, float], margin: float) -> bool:
        _, (x0, x1), (y0, y1) = self.regions[index]
        x, y = point
        return x0 - margin <= x <= x1 + margin and y0 - margin <= y <= y1 + margin

    def band(self, point: tuple[float, float], current: int | None) -> int:
        """The index of the region holding ``point`` (``len(regions)``: none of them)."""
        if (
            current is not None
            and current < len(self.regions)
            and self._inside(current, point, self.margin)
        ):
            return current
        for index in range(len(self.regions)):
            if self._inside(index, point, 0.0):
                return index
        return len(self.regions)

    def band_in(self, channels: Mapping[str, ChannelValue], current: int | None) -> int:
        value = channels[self.channel]
        if isinstance(value, float | int):
            raise TypeError(f"channel {self.channel!r} must be a point (x, y), not {value!r}")
        return self.band((float(value[0]), float(value[1])), current)

    def label(self, band: int) -> str:
        return self.regions[band][0] if band < len(self.regions) else OUTSIDE


Bands = ScalarBands | RegionBands


def bands_of(spec: RefinementSpec) -> Bands:
    """The evaluator of one declared refinement."""
    if spec.channel == "region":
        regions = tuple((name, box.x_m, box.y_m) for name, box in (spec.regions or {}).items())
        return RegionBands(regions, spec.margin_m)
    if spec.channel == "compression":
        boundaries, hysteresis = tuple(spec.bands_m or ()), spec.hysteresis_m
    else:
        boundaries = tuple(math.radians(b) for b in spec.bands_deg or ())
        hysteresis = math.radians(spec.hysteresis_deg)
    return ScalarBands(spec.channel, BAND_PREFIX[spec.channel], boundaries, hysteresis)


class Refiner:
    """Refines formations by the bands of declared channels, remembering the current band of
    each channel for the hysteresis (one instance per run, log or exploration episode).

    ``unrefined`` formations (the goal) are never split."""

    def __init__(
        self,
        refinements: Sequence[RefinementSpec],
        unrefined: Collection[ContactFormation] = (),
    ) -> None:
        self.specs = list(refinements)
        self.bands = [bands_of(spec) for spec in refinements]
        self.unrefined = {formation.unrefined for formation in unrefined}
        self.current: list[int | None] = [None] * len(self.bands)

    def __bool__(self) -> bool:
        return bool(self.bands)

    def reset(self) -> None:
        """Forget the current bands (after a teleport)."""
        self.current = [None] * len(self.bands)

    def refine(
        self, formation: ContactFormation, channels: Mapping[str, ChannelValue]
    ) -> ContactFormation:
        """``formation`` with the band of every refinement that applies to it; every channel's
        band is tracked whether or not it applies, so the hysteresis holds across states."""
        if not self.bands:
            return formation
        labels = []
        for index, (spec, bands) in enumerate(zip(self.specs, self.bands, strict=True)):
            band = bands.band_in(channels, self.current[index])
            self.current[index] = band
            if refine_applies(spec, formation):
                labels.append(bands.label(band))
        if formation.unrefined in self.unrefined:
            return formation.unrefined
        return formation.refined(labels)


def bands_by_channel(
    refinements: Sequence[RefinementSpec], formation: ContactFormation
) -> dict[int, str]:
    """The bands of ``formation`` by the index of the refinement (``refine:`` entry) each is a
    band of: those entries split it, in their order (:meth:`Refiner.refine`)."""
    splitting = [index for index, spec in enumerate(refinements) if refine_applies(spec, formation)]
    return dict(zip(splitting, formation.bands, strict=False))


def state_id(number: int, formation: ContactFormation) -> int | str:
    """The id of a discovered state: its number, with its bands for a refined formation
    (``9·c1``)."""
    return "·".join((str(number), *formation.bands)) if formation.bands else number
