"""hds: programming robots by demonstration with hybrid dynamic systems.

A task is a hybrid dynamic system: a continuous plant and a discrete automaton of contact
formations, linked by four mappings: the process monitor's event detector ψ and state transition
α, the event path planner ξ and the discrete event controller φ (Chen & McCarragher). Importing
``hds`` loads no task plugin; :func:`hds.plugins.load_task` does that on demand.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # for type checkers; at run time each name is imported on first use
    from hds.automaton import Automaton, State
    from hds.contacts import ContactFormation
    from hds.context import Event, RunContext, TraceRecord
    from hds.control import DiscreteEventController, PolicyTable, TransitionPolicy
    from hds.errors import (
        HdsError,
        MappingContractError,
        NoPathError,
        PluginError,
        TaskSpecError,
        UnknownNameError,
    )
    from hds.monitor import (
        EventDetector,
        FormationLookup,
        MonitorReport,
        ProcessMonitor,
        StateTransition,
    )
    from hds.planning import (
        CostTerm,
        DemonstrationDatabase,
        EventPath,
        EventPathPlanner,
        FixedPathPlanner,
        LeastCostPlanner,
        resolve_weights,
    )
    from hds.runtime import HybridSystem, Plant, RunResult
    from hds.spec import TaskSpec, json_schema, parse_task, read_task, read_task_document

__version__ = "0.1.0"

_LAZY = {
    "Automaton": "hds.automaton",
    "ContactFormation": "hds.contacts",
    "CostTerm": "hds.planning",
    "DemonstrationDatabase": "hds.planning",
    "DiscreteEventController": "hds.control",
    "Event": "hds.context",
    "EventDetector": "hds.monitor",
    "EventPath": "hds.planning",
    "EventPathPlanner": "hds.planning",
    "FixedPathPlanner": "hds.planning",
    "FormationLookup": "hds.monitor",
    "HdsError": "hds.errors",
    "HybridSystem": "hds.runtime",
    "LeastCostPlanner": "hds.planning",
    "MappingContractError": "hds.errors",
    "MonitorReport": "hds.monitor",
    "NoPathError": "hds.errors",
    "Plant": "hds.runtime",
    "PluginError": "hds.errors",
    "PolicyTable": "hds.control",
    "ProcessMonitor": "hds.monitor",
    "RunContext": "hds.context",
    "RunResult": "hds.runtime",
    "State": "hds.automaton",
    "StateTransition": "hds.monitor",
    "TaskSpec": "hds.spec",
    "TaskSpecError": "hds.errors",
    "TraceRecord": "hds.context",
    "TransitionPolicy": "hds.control",
    "UnknownNameError": "hds.errors",
    "json_schema": "hds.spec",
    "parse_task": "hds.spec",
    "read_task": "hds.spec",
    "read_task_document": "hds.spec",
    "resolve_weights": "hds.planning",
}
"""Where each public name lives: ``import hds`` loads none of them (``hds --help`` needs no
NumPy, SciPy or networkx); ``hds.Automaton`` imports its module on first use."""


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'hds' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_LAZY])


__all__ = [
    "Automaton",
    "ContactFormation",
    "CostTerm",
    "DemonstrationDatabase",
    "DiscreteEventController",
    "Event",
    "EventDetector",
    "EventPath",
    "EventPathPlanner",
    "FixedPathPlanner",
    "FormationLookup",
    "HdsError",
    "HybridSystem",
    "LeastCostPlanner",
    "MappingContractError",
    "MonitorReport",
    "NoPathError",
    "Plant",
    "PluginError",
    "PolicyTable",
    "ProcessMonitor",
    "RunContext",
    "RunResult",
    "State",
    "StateTransition",
    "TaskSpec",
    "TaskSpecError",
    "TraceRecord",
    "TransitionPolicy",
    "UnknownNameError",
    "json_schema",
    "parse_task",
    "read_task",
    "read_task_document",
    "resolve_weights",
]
