"""Dispositions: the weights ``W`` of the cost terms in ``C_ij = Σ W·C`` (paper 1, equation 1).

Every registered term weighs its default (1; 0 for ``executed``, left out) unless a disposition
or an ad-hoc override says otherwise.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable, Mapping

from hds.errors import UnknownNameError, UsageError
from hds.planning.costs import cost_term_names, default_weights, unknown_term_message

Weights = dict[str, float]
MAX_WEIGHT = 1e6
"""The largest weight a disposition or an override may give a term (beyond it one term drowns
the others and the summed costs can overflow)."""

PAPER_DISPOSITIONS: dict[str, dict[str, float]] = {
    "balanced": {},
    "fast": {"time": 10.0},
    "reliable": {"reliability": 10.0},
    "short": {"length": 10.0},
    "familiar": {"count": 10.0},
}
"""One disposition per performance measure stressed tenfold, as in paper 1's Figure 6."""


def resolve_weights(
    dispositions: Mapping[str, Mapping[str, float]],
    disposition: str | None = None,
    overrides: Mapping[str, float] | None = None,
) -> Weights:
    """All terms at their default weight (1; a term of default 0 is left out), then the named
    disposition, then the overrides."""
    weights: Weights = default_weights()
    if disposition is not None:
        if disposition not in dispositions:
            known = ", ".join(dispositions) or "none declared"
            close = difflib.get_close_matches(disposition, list(dispositions), n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise UnknownNameError(f"unknown disposition {disposition!r} (declared: {known}){hint}")
        weights.update(dispositions[disposition])
    for term, weight in (overrides or {}).items():
        if term not in cost_term_names():
            raise UnknownNameError(unknown_term_message(term))
        if not (math.isfinite(weight) and 0 <= weight <= MAX_WEIGHT):
            raise UsageError(
                f"weight of {term!r} must be a number from 0 to {MAX_WEIGHT:g}, not {weight}"
            )
        weights[term] = float(weight)
    return weights


def parse_weight_options(options: Iterable[str]) -> dict[str, float]:
    """``["time=10", "count=0.5"]`` → ``{"time": 10.0, "count": 0.5}``."""
    parsed: dict[str, float] = {}
    for option in options:
        term, sep, value = option.partition("=")
        if not sep or not term.strip():
            raise UsageError(f"--weight {option!r}: write TERM=VALUE, for example time=10")
        try:
            parsed[term.strip()] = float(value)
        except ValueError:
            raise UsageError(f"--weight {option!r}: {value!r} is not a number") from None
    return parsed
