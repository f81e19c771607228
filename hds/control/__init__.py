"""φ, the discrete event controller (paper 1, section 2), and the force/impedance controller that
supplies the force control the papers lacked.

- :mod:`hds.control.policies`: :class:`DiscreteEventController`, :class:`TransitionPolicy`,
  :class:`PolicyTable` — φ as one policy per desired transition; :class:`ConvertedCommands`,
  a φ whose typed commands are converted to the plant's;
- :mod:`hds.control.force`: :class:`ForceController`, a small CasADi QP per control step;
- :mod:`hds.control.strategies`: guarded move, force-controlled slide, compliant insertion,
  spiral search — per-transition references for the force controller, declared in the task
  file's ``controllers:`` section — and :class:`ForceDEC`, which switches them on events.
"""

from hds.control.force import ForceController, ForceLimits, ForceReference
from hds.control.policies import (
    ConvertedCommands,
    DiscreteEventController,
    PolicyTable,
    TransitionPolicy,
    command_array,
)
from hds.control.strategies import (
    CompliantInsertion,
    ContactState,
    ForceDEC,
    ForceSlide,
    ForceStrategy,
    GuardedMove,
    SpiralSearch,
)

__all__ = [
    "CompliantInsertion",
    "ContactState",
    "ConvertedCommands",
    "DiscreteEventController",
    "ForceController",
    "ForceDEC",
    "ForceLimits",
    "ForceReference",
    "ForceSlide",
    "ForceStrategy",
    "GuardedMove",
    "PolicyTable",
    "SpiralSearch",
    "TransitionPolicy",
    "command_array",
]
