"""Fault injection: composable, seeded, time-windowed faults applied through the loop hooks.

``parse_fault_spec("KIND:PARAMS@T0-T1")`` gives a :class:`Fault`; :class:`FaultSet` applies
several as :class:`sim.hooks.LoopHooks`; :data:`FAULT_KINDS` lists every kind with its
parameters, help and a ready example (``forceguard faults``). :data:`CONFIGURATION_KINDS` are
the faults that act on the guard's configuration before the first cycle
(:mod:`sim.faults.tamper`).
"""

from sim.faults.fault_set import FaultSet
from sim.faults.registry import FAULT_KINDS, FaultKind, FaultParam, parse_fault_spec
from sim.faults.spec import Fault, FaultSpecError
from sim.faults.tamper import KIND as _TAMPER

#: Fault kinds acting on the monitor set before the first control cycle.
CONFIGURATION_KINDS: tuple[str, ...] = (_TAMPER,)

__all__ = [
    "CONFIGURATION_KINDS",
    "FAULT_KINDS",
    "Fault",
    "FaultKind",
    "FaultParam",
    "FaultSet",
    "FaultSpecError",
    "parse_fault_spec",
]
