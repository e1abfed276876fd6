"""The guard's cell inputs: the safe digital inputs a safety controller reads from the cell.

A :class:`CellInputs` is the one mutable value the monitors read: the input register of the
cell, written by whoever owns the signals (the cell's light curtain, door switch or area
scanner; in simulation the plant and its faults) and read once per step by the monitors that
use an input (:class:`~monitors.stop_input.StopInputMonitor`,
:class:`~monitors.reduced_speed.ReducedSpeedMonitor`).

Both inputs are *active high*: True asks for the protective measure. A real installation wires
them *active low* (a broken wire demands the stop, ISO 13849-1 closed-circuit principle); the
register holds the demand after that decoding.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class CellInputs:
    """The cell's safety inputs, as the guard reads them each step.

    Attributes:
        stop_demand: A protective stop is demanded (guard door open, light curtain broken):
            the arm stops and stays stopped until an explicit reset once the demand is gone
            (ISO 13849-1:2023 §5.2.2, manual reset).
        presence: A person may be in the working area (area scanner, mat): the TCP speed is
            limited to the ISO 10218-1 reduced speed, 250 mm/s.
    """

    stop_demand: bool = False
    presence: bool = False

    def clear(self) -> None:
        """Both inputs off (no demand)."""
        self.stop_demand = False
        self.presence = False


__all__ = ["CellInputs"]
