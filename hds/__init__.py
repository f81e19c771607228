"""hds: programming robots by demonstration with hybrid dynamic systems.

A task is a hybrid dynamic system: a continuous plant and a discrete automaton of contact
formations, linked by four mappings: the process monitor's event detector ψ and state transition
α, the event path planner ξ and the discrete event controller φ (Chen & McCarragher). Importing
``hds`` loads no task plugin; :func:`hds.plugins.load_task` does that on demand.
"""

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
