"""ξ: the demonstration database, cost terms, dispositions and the least-cost event path planner."""

from hds.planning.costs import CostTerm, cost_term, cost_term_names
from hds.planning.database import DemonstrationDatabase, TransitionRecord
from hds.planning.fixed_path import FixedPathPlanner
from hds.planning.least_cost import LeastCostPlanner, NextEventTable
from hds.planning.planner import EventPath, EventPathPlanner, PlannedTransition
from hds.planning.weights import Weights, parse_weight_options, resolve_weights

__all__ = [
    "CostTerm",
    "DemonstrationDatabase",
    "EventPath",
    "EventPathPlanner",
    "FixedPathPlanner",
    "LeastCostPlanner",
    "NextEventTable",
    "PlannedTransition",
    "TransitionRecord",
    "Weights",
    "cost_term",
    "cost_term_names",
    "parse_weight_options",
    "resolve_weights",
]
