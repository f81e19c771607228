"""ξ's sensitivity to its weights (paper 1, Figure 6): one weight ``W_t`` of ``C_ij = Σ W·C``
varied over a range with the others fixed, and the least-cost path chosen at each value,
as bands of the weight axis labelled by path.

The range is sampled at ``steps`` values (geometrically when it starts above 0, else evenly);
where two neighbouring samples choose different paths, the boundaries between them are found
by bisection to ``BOUNDARY_RTOL`` of the weight, with every band a midpoint lands in (a band
between two samples that choose the same path is not seen).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from hds.automaton import Automaton, StateId
from hds.errors import NoPathError, UsageError
from hds.planning.database import DemonstrationDatabase
from hds.planning.least_cost import LeastCostPlanner
from hds.planning.weights import MAX_WEIGHT, Weights

BOUNDARY_RTOL = 1e-3
"""A boundary between two bands is found to this fraction of the weight there."""

Path = tuple[StateId, ...]


@dataclass(frozen=True)
class Band:
    """Weights from ``low`` to ``high`` where ξ chooses ``path`` (empty: no path)."""

    low: float
    high: float
    path: Path


@dataclass(frozen=True)
class WeightSweep:
    """One term's weight swept, the others at ``weights``: the bands of the chosen paths."""

    term: str
    weights: Mapping[str, float]
    bands: tuple[Band, ...]


def parse_range(text: str) -> tuple[float, float]:
    """``"0.1:100"`` → ``(0.1, 100.0)``: ``0 ≤ low < high ≤`` :data:`MAX_WEIGHT`."""
    low_text, sep, high_text = text.partition(":")
    try:
        low, high = float(low_text), float(high_text)
    except ValueError:
        low = high = float("nan")
    if not sep or not (0 <= low < high <= MAX_WEIGHT):
        raise UsageError(
            f"--range {text!r}: give LOW:HIGH, two weights with 0 <= LOW < HIGH <= "
            f"{MAX_WEIGHT:g} (e.g. 0.1:100)"
        )
    return low, high


def sample_weights(low: float, high: float, steps: int) -> list[float]:
    """``steps`` weights from ``low`` to ``high``: geometric from a positive ``low``."""
    if low > 0:
        return [float(v) for v in np.geomspace(low, high, steps)]
    return [float(v) for v in np.linspace(low, high, steps)]


def sweep_weight(
    automaton: Automaton,
    database: DemonstrationDatabase,
    weights: Weights,
    term: str,
    start: StateId,
    goal: StateId,
    value_range: tuple[float, float],
    steps: int,
) -> WeightSweep:
    """The paths ξ chooses from ``start`` to ``goal`` as ``term``'s weight runs over
    ``value_range``, every other weight as in ``weights``."""
    if term not in weights:
        raise UsageError(f"--sweep {term}: not a term of these weights ({', '.join(weights)})")

    def chosen(value: float) -> Path:
        planner = LeastCostPlanner(automaton, database, {**weights, term: value})
        try:
            return tuple(planner.plan(start, goal).states)
        except NoPathError:
            return ()

    values = sample_weights(*value_range, max(2, steps))
    paths = [chosen(v) for v in values]
    changes: list[tuple[float, Path]] = []
    for k in range(1, len(values)):
        changes += _changes(values[k - 1], values[k], paths[k - 1], paths[k], chosen)
    bands: list[Band] = []
    low, path = values[0], paths[0]
    for boundary, after in changes:
        bands.append(Band(low, boundary, path))
        low, path = boundary, after
    bands.append(Band(low, values[-1], path))
    return WeightSweep(term, {**weights}, tuple(bands))


def _changes(
    low: float, high: float, below: Path, above: Path, chosen: Callable[[float], Path]
) -> list[tuple[float, Path]]:
    """Where between ``low`` (choosing ``below``) and ``high`` (choosing ``above``) the choice
    changes, and to what: bisected, so that a band between them is found when a midpoint
    lands in it."""
    if below == above:
        return []
    if high - low <= BOUNDARY_RTOL * max(high, 1e-12):
        return [(0.5 * (low + high), above)]
    middle = 0.5 * (low + high)
    between = chosen(middle)
    return [
        *_changes(low, middle, below, between, chosen),
        *_changes(middle, high, between, above, chosen),
    ]


def path_letters(sweeps: Sequence[WeightSweep]) -> dict[Path, str]:
    """One letter per distinct path of ``sweeps``, in order of first appearance."""
    letters: dict[Path, str] = {}
    for sweep in sweeps:
        for band in sweep.bands:
            letters.setdefault(band.path, chr(ord("A") + len(letters)))
    return letters
