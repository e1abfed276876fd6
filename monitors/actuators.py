"""The guard's outputs: safe torque off (STO) and the brakes, driven directly, not by the loop.

A stop that removes torque must reach the drives whatever the loop around the guard does with
the returned torque. So the guard drives the safety outputs itself, through an
:class:`Actuators` object given at construction (``guard(..., actuators=plant)``): every step
it sends a :class:`SafeOutputs` — drive power on or off (STO) and the brakes applied or
released — and the torque it returns is only the functional command. The simulator's plant
implements :class:`Actuators`; so does a user's interface to a real arm.

Architectures:

* one channel (``channels=1``): the outputs go out on channel A only (the drives' STO input A
  and brake output A), as the controller's own process switches them;
* two channels (``channels=2``): both STO inputs and both brake outputs are switched, so one
  stuck contact (an STO input welded closed, a brake output stuck released) leaves the other
  to remove power or apply the brake (ISO 13849-1 category 3 output).
"""

from __future__ import annotations

from typing import NamedTuple, Protocol, runtime_checkable


class SafeOutputs(NamedTuple):
    """What the guard asks of the drives' safety outputs at one step.

    Attributes:
        power: Drive power on; False requests safe torque off (no motor torque whatever the
            torque command).
        brakes: The holding brakes applied.
        channels: 1: channel A only; 2: both channels.
    """

    power: bool
    brakes: bool
    channels: int


#: The outputs while running: power on, brakes released (channel count filled in by the guard).
RUNNING_1 = SafeOutputs(True, False, 1)
RUNNING_2 = SafeOutputs(True, False, 2)
STOPPED_1 = SafeOutputs(False, True, 1)
STOPPED_2 = SafeOutputs(False, True, 2)


def safe_outputs(torque_on: bool, channels: int) -> SafeOutputs:
    """The outputs for a guard whose torque is on (running) or removed (stopped)."""
    if channels == 2:
        return RUNNING_2 if torque_on else STOPPED_2
    return RUNNING_1 if torque_on else STOPPED_1


@runtime_checkable
class Actuators(Protocol):
    """Where the guard's safety outputs go (the plant, or a user's interface to the drives)."""

    def actuate(self, outputs: SafeOutputs) -> None:
        """Switch STO and the brakes as ``outputs`` asks (called by the guard every step)."""
        ...


__all__ = ["RUNNING_1", "RUNNING_2", "STOPPED_1", "STOPPED_2", "Actuators", "SafeOutputs",
           "safe_outputs"]  # fmt: skip
