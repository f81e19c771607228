"""Which states hide what decides their exit: how a user finds what to ``refine:``.

The event path planner ξ combines demonstrated transitions as if a transition's outcome did not
depend on how its state was entered (paper 1, section 3). That fails where a state is entered
in different continuous configurations and the exit a demonstrator took depends on the
configuration: the spindle's ``{2-S}`` entered with the plunger barely compressed leads on to
other formations than when it is fully compressed. :func:`suggest_bands` reads the channel
values at every demonstrated entry (:class:`Entry`, supplied by a task plugin from its logs) and
reports, per state and channel, a boundary that separates the exits: every exit taken below it
is never taken above it. Boundaries are in the units of the ``refine:`` section (compression in
metres, headings in degrees), so a suggestion can be pasted into the task file.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from hds.automaton import StateId

MIN_GAP = {"compression": 0.004, "theta": 4.0}
"""The narrowest gap between entries a boundary may sit in, per channel (twice the default
hysteresis: a narrower band would chatter)."""


@dataclass(frozen=True)
class Entry:
    """One demonstrated entry into ``state``: the channel values there and the exit taken."""

    state: StateId
    exit: StateId
    channels: Mapping[str, float]
    demonstration: str = ""


@dataclass(frozen=True)
class BandSuggestion:
    """A boundary in ``channel`` that separates the exits of ``state``."""

    state: StateId
    channel: str
    boundary: float
    gap: float
    """The width of the empty interval the boundary sits in."""
    spread: tuple[float, float]
    """The least and greatest entry value."""
    below: dict[StateId, int]
    """The exits taken from entries below the boundary, with their counts."""
    above: dict[StateId, int]


def suggest_bands(
    entries: Iterable[Entry], min_gap: Mapping[str, float] = MIN_GAP
) -> list[BandSuggestion]:
    """For every state with two or more different exits and every channel: the widest gap
    between consecutive entry values that no exit spans (the exits below it are never taken
    above it), if it is at least ``min_gap[channel]`` wide; widest gaps first."""
    by_state: dict[StateId, list[Entry]] = {}
    for entry in entries:
        by_state.setdefault(entry.state, []).append(entry)
    found = []
    for state, own in by_state.items():
        if len({entry.exit for entry in own}) < 2:
            continue
        channels = sorted({name for entry in own for name in entry.channels})
        for channel in channels:
            suggestion = _separating_gap(state, channel, own, min_gap.get(channel, 0.0))
            if suggestion is not None:
                found.append(suggestion)
    return sorted(found, key=lambda s: -s.gap / max(min_gap.get(s.channel, 1.0), 1e-12))


def _separating_gap(
    state: StateId, channel: str, entries: list[Entry], min_gap: float
) -> BandSuggestion | None:
    values = sorted(
        (float(entry.channels[channel]), entry.exit)
        for entry in entries
        if channel in entry.channels
    )
    best: BandSuggestion | None = None
    for split in range(1, len(values)):
        low, high = values[split - 1][0], values[split][0]
        below = _counts(exit for _, exit in values[:split])
        above = _counts(exit for _, exit in values[split:])
        if high - low < min_gap or set(below) & set(above):
            continue
        if best is None or high - low > best.gap:
            best = BandSuggestion(
                state,
                channel,
                round((low + high) / 2, 6),
                high - low,
                (values[0][0], values[-1][0]),
                below,
                above,
            )
    return best


def _counts(exits: Iterable[StateId]) -> dict[StateId, int]:
    counts: dict[StateId, int] = {}
    for exit in exits:
        counts[exit] = counts.get(exit, 0) + 1
    return counts


def merged_boundaries(
    suggestions: Iterable[BandSuggestion], min_gap: Mapping[str, float] = MIN_GAP
) -> dict[str, list[float]]:
    """The suggested boundaries per channel, those closer than the channel's ``min_gap``
    merged into their mean (one band boundary serves them all)."""
    by_channel: dict[str, list[float]] = {}
    for suggestion in suggestions:
        by_channel.setdefault(suggestion.channel, []).append(suggestion.boundary)
    merged = {}
    for channel, values in by_channel.items():
        groups: list[list[float]] = []
        for value in sorted(values):
            if groups and value - groups[-1][-1] < min_gap.get(channel, 0.0):
                groups[-1].append(value)
            else:
                groups.append([value])
        merged[channel] = [round(sum(group) / len(group), 6) for group in groups]
    return merged
