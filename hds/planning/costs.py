"""Cost terms of the event path planner ξ (paper 1, equation 1).

``C_ij = W_N·Cn_ij + W_T·Ct_ij + W_R·Cr_ij + W_L·Cl_ij``: each term turns how transition τ_ij was
demonstrated into a cost, and a disposition weighs the terms. A term is a subclass of
:class:`CostTerm` that names itself in its class statement; naming it registers it, so a
disposition can weigh it and ``hds plan`` prints it:

>>> from hds.planning.costs import CostTerm, cost_term_names, unregister_cost_term
>>> class Constraint(CostTerm, name="constraint"):
...     '''Prefer transitions that leave well-constrained states: Cc_ij = A_i.'''
...     def cost(self, record, database):
...         return float(record.source_dof)
>>> "constraint" in cost_term_names()
True
>>> unregister_cost_term("constraint")

Terms must return finite costs ≥ 0 (the planner checks).
"""

from __future__ import annotations

import difflib
from abc import ABC, abstractmethod
from typing import TYPE_CHECKING, ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hds.errors import UnknownNameError

if TYPE_CHECKING:
    from hds.planning.database import DemonstrationDatabase, TransitionRecord

_REGISTRY: dict[str, type[CostTerm]] = {}


class CostTerm(ABC):
    """One performance measure turned into a cost for every demonstrated transition."""

    name: ClassVar[str]
    default_weight: ClassVar[float] = 1.0
    """Its weight when no disposition names it (0: the term plays no part unless asked for)."""

    def __init_subclass__(cls, *, name: str | None = None, **kwargs: object) -> None:
        super().__init_subclass__(**kwargs)
        if name is None:  # an abstract intermediate class: not registered
            return
        if not name.isidentifier():
            raise ValueError(f"cost term name {name!r} must be an identifier, like 'force'")
        cls.name = name
        _REGISTRY[name] = cls

    @abstractmethod
    def cost(self, record: TransitionRecord, database: DemonstrationDatabase) -> float:
        """The cost of one demonstrated transition, finite and ≥ 0."""

    def costs(self, database: DemonstrationDatabase) -> NDArray[np.float64]:
        """The cost of every transition, aligned with ``database.transitions``.

        Override with a vectorised version when the database is large; the default calls
        :meth:`cost` once per transition.
        """
        return np.fromiter(
            (self.cost(record, database) for record in database.records()),
            np.float64,
            len(database),
        )


class CountTerm(CostTerm, name="count"):
    """``Cn_ij = N_max − N_ij + 1``: the most demonstrated transition costs 1."""

    def cost(self, record: TransitionRecord, database: DemonstrationDatabase) -> float:
        return float(database.max_count - record.count + 1)

    def costs(self, database: DemonstrationDatabase) -> NDArray[np.float64]:
        return (database.max_count - database.count + 1).astype(np.float64)


class TimeTerm(CostTerm, name="time"):
    """``Ct_ij = Tav_ij``: the mean demonstrated duration in seconds."""

    def cost(self, record: TransitionRecord, database: DemonstrationDatabase) -> float:
        return record.mean_duration_s

    def costs(self, database: DemonstrationDatabase) -> NDArray[np.float64]:
        return database.mean_duration_s.astype(np.float64)


class ReliabilityTerm(CostTerm, name="reliability"):
    """``Cr_ij = A_i·S_i + 1``: dof of the source state times its out-degree, plus one."""

    def cost(self, record: TransitionRecord, database: DemonstrationDatabase) -> float:
        return float(record.reliability + 1)

    def costs(self, database: DemonstrationDatabase) -> NDArray[np.float64]:
        return (database.reliability + 1).astype(np.float64)


class LengthTerm(CostTerm, name="length"):
    """``Cl_ij = L_ij = 1``: promotes short event paths."""

    def cost(self, record: TransitionRecord, database: DemonstrationDatabase) -> float:
        return float(record.length)

    def costs(self, database: DemonstrationDatabase) -> NDArray[np.float64]:
        return np.ones(len(database), dtype=np.float64)


class ColumnTerm(CostTerm):
    """A term computed for the whole database at once (:meth:`costs`); one transition's cost
    is its row."""

    def cost(self, record: TransitionRecord, database: DemonstrationDatabase) -> float:
        row = database.edge_index[record.source, record.target]
        return float(self.costs(database)[row])

    @abstractmethod
    def costs(self, database: DemonstrationDatabase) -> NDArray[np.float64]:
        """The cost of every transition, aligned with ``database.transitions``."""


class ExecutedTerm(ColumnTerm, name="executed"):
    """``Ce_ij = max(0, ln(E₀[p_ij] / E[p_ij]))``: how much less likely the robot is to complete
    τ_ij than its demonstrations promised. The prior is ``Beta(N_ij + 1, 1)`` (the
    demonstrations as successes); the posterior ``Beta(N_ij + 1 + s_ij, 1 + f_ij)`` adds the
    robot's ``s_ij`` completions and ``f_ij`` failures (its execution record). Without
    executions the term is 0 for every transition, so a disposition keeps its plan until the
    robot's record contradicts it; doing at least as well as the prior costs nothing.
    Weight 0 unless a disposition names it: the paper's planner learns from demonstrations only.
    """

    default_weight = 0.0

    def costs(self, database: DemonstrationDatabase) -> NDArray[np.float64]:
        return executed_cost(
            database.count, database.executed_successes, database.executed_failures
        )


class ExecutedTimeTerm(ColumnTerm, name="executed_time"):
    """``Ct'_ij = (N_ij·Tav_ij + Σ t) / (N_ij + s_ij)``: the paper's time term over every
    completion of τ_ij, the demonstrator's ``N_ij`` and the robot's ``s_ij`` (``Σ t`` their
    durations, from its execution record): ``Tav_ij`` until the robot has completed it, then
    moving towards how long the robot takes. Weight 0 unless a disposition names it."""

    default_weight = 0.0

    def costs(self, database: DemonstrationDatabase) -> NDArray[np.float64]:
        demonstrated = database.count * database.mean_duration_s
        completions = database.count + database.executed_successes
        return np.asarray((demonstrated + database.executed_time_s) / completions, dtype=np.float64)


class ExecutedReliabilityTerm(ColumnTerm, name="executed_reliability"):
    """``Cr'_ij = (A_i·S_i + 1) · E₀[p_ij] / E[p_ij]``: the paper's reliability term, which
    judges τ_ij by its source state's dof and exits, scaled by how much less likely the robot is
    to complete it than its demonstrations promised (the Beta prior and posterior of
    :class:`ExecutedTerm`): the paper's ``Cr`` until the robot has tried, larger where it fails,
    slightly smaller where it does better than the prior. Weight 0 unless a disposition names
    it."""

    default_weight = 0.0

    def costs(self, database: DemonstrationDatabase) -> NDArray[np.float64]:
        prior = completion_posterior(database.count, 0, 0)
        posterior = completion_posterior(
            database.count, database.executed_successes, database.executed_failures
        )
        return np.asarray((database.reliability + 1) * prior / posterior, dtype=np.float64)


def completion_posterior(
    demonstrations: ArrayLike, completed: ArrayLike, failed: ArrayLike
) -> NDArray[np.float64]:
    """``E[p]`` of ``Beta(N + 1 + s, 1 + f)``: how likely the robot completes a transition
    demonstrated ``N`` times that it completed ``s`` and failed ``f`` times (``s = f = 0``: the
    prior of the demonstrations alone); element-wise."""
    alpha = np.asarray(demonstrations, dtype=np.float64) + 1 + np.asarray(completed)
    return np.asarray(alpha / (alpha + 1 + np.asarray(failed)), dtype=np.float64)


def executed_cost(
    demonstrations: ArrayLike, completed: ArrayLike, failed: ArrayLike
) -> NDArray[np.float64]:
    """``Ce = max(0, ln(E₀[p] / E[p]))`` (:class:`ExecutedTerm`), element-wise."""
    prior = completion_posterior(demonstrations, 0, 0)
    posterior = completion_posterior(demonstrations, completed, failed)
    return np.asarray(np.maximum(0.0, np.log(prior / posterior)), dtype=np.float64)


BUILT_IN = (
    "count",
    "time",
    "reliability",
    "length",
    "executed",
    "executed_time",
    "executed_reliability",
)
"""The terms hds defines: the paper's four and the three that learn from executions."""


def cost_term_names() -> list[str]:
    """Registered term names, the paper's four first."""
    return list(_REGISTRY)


def default_weights() -> dict[str, float]:
    """Every registered term whose default weight is not 0, at that weight."""
    return {name: term.default_weight for name, term in _REGISTRY.items() if term.default_weight}


def cost_term(name: str) -> CostTerm:
    """An instance of the registered term ``name``; unknown names get a suggestion."""
    try:
        return _REGISTRY[name]()
    except KeyError:
        raise UnknownNameError(unknown_term_message(name)) from None


def unknown_term_message(name: str) -> str:
    """``unknown cost term 'tme' (known: count, time, …); did you mean 'time'?``"""
    known = cost_term_names()
    message = f"unknown cost term {name!r} (known: {', '.join(known)})"
    close = difflib.get_close_matches(name, known, n=1)
    return message + (f"; did you mean {close[0]!r}?" if close else "")


def unregister_cost_term(name: str) -> None:
    """Remove a user term (the paper's four stay); for tests and interactive sessions."""
    if name in BUILT_IN:
        raise ValueError(f"the built-in cost term {name!r} cannot be removed")
    _REGISTRY.pop(name, None)
