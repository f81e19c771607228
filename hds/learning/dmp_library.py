"""A library of demonstrations, each labelled with the task parameter it achieves (its *query*,
for example the goal position), learned per query by a locally weighted DMP fit.

Ude, Gams, Asfour and Morimoto (2010), "Task-specific generalization of discrete and periodic
dynamic movement primitives" (IEEE T-RO 26(5)): a new query ``q`` gets a movement whose
parameters are a locally weighted mean of the demonstrations' around ``q``. Here every mean of
:func:`hds.learning.dmp.fit` (the aligned ``f_target``, ``y0``, ``g``, ``τ``) is taken with the
weights ``k_d(q) = exp(−|q − q_d|² / 2h²)`` (bandwidth ``h``, in the query's units), so

- demonstrations that all share one query give exactly the plain :func:`fit` of them at any
  query (paper 2's model, one DMP averaged over every demonstration);
- a demonstration made at a query dominates the model there, and a query between demonstrated
  ones blends them.

This is how executions refine a skill (PbD's fourth step): a trajectory the robot completed at a
new goal, with help (a force controller), joins the library with its goal as query.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hds.learning.dmp import Demonstration, Dmp, DmpFitError, fit

Array = NDArray[np.float64]


@dataclass
class DmpLibrary:
    """Demonstrations with one query each (N × Q), fitted around a query on request.

    ``options`` are :func:`fit`'s keyword arguments (kernels, alignment, scaling …). Models are
    cached per weight vector: queries that weigh the demonstrations alike share one fit.
    """

    demonstrations: Sequence[Demonstration]
    queries: Array
    bandwidth: float
    options: dict[str, Any] = field(default_factory=dict)
    _models: dict[bytes, Dmp] = field(default_factory=dict, init=False, repr=False)

    def __post_init__(self) -> None:
        self.queries = np.atleast_2d(np.asarray(self.queries, dtype=np.float64))
        if not self.demonstrations:
            raise DmpFitError("a DMP library needs at least one demonstration")
        if len(self.queries) != len(self.demonstrations):
            raise DmpFitError(
                f"{len(self.queries)} queries for {len(self.demonstrations)} demonstrations: "
                "give one query per demonstration"
            )
        if not np.all(np.isfinite(self.queries)):
            raise DmpFitError("queries hold NaN or infinite values")
        if not (np.isfinite(self.bandwidth) and self.bandwidth > 0):
            raise DmpFitError(f"bandwidth must be positive and finite, not {self.bandwidth!r}")

    def weights(self, query: Sequence[float] | Array) -> Array:
        """``k_d(q)`` normalised to sum 1. Far from every demonstration (all kernels below
        machine precision) the nearest demonstrations share the weight."""
        point = np.asarray(query, dtype=np.float64)
        if point.shape != self.queries.shape[1:]:
            raise DmpFitError(
                f"a query has {self.queries.shape[1]} values, not {point.size} ({point.tolist()})"
            )
        squared = np.sum((self.queries - point) ** 2, axis=1) / self.bandwidth**2
        kernel = np.exp(-0.5 * (squared - squared.min()))  # the nearest at 1: never all zero
        normalised: Array = kernel / kernel.sum()
        return normalised

    def model(self, query: Sequence[float] | Array) -> Dmp:
        """The DMP fitted to the demonstrations weighted around ``query``."""
        share = self.weights(query)
        key = share.tobytes()
        if key not in self._models:
            self._models[key] = fit(self.demonstrations, weights=share, **self.options)
        return self._models[key]
