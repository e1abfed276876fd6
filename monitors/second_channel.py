"""The guard as the monitoring channel: its own readings, fed to the cross-monitoring checks.

In two-channel mode (``guard(..., actuators=io, channels=2)``) the guard does not judge the
arm from the readings the controller is given. Each step it reads its own channel from
``io`` (:class:`SafetyInputs`: the second encoder set, the joint torque sensors, the drives'
power and STO feedback) and builds every monitor's observation from those encoders, with its
own model. The channel monitors (:class:`ChannelMonitor`: encoder against encoder, sensed force
against the torque-based estimate, the outputs' feedback) are handed both channels before the
monitors run. Each step it also sends a heartbeat: the drives' own watchdog removes power and
applies the brakes when no heartbeat comes for N cycles (Franka's robot-side rule).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple, Protocol, runtime_checkable

from controllers.types import FloatArray, RobotState
from monitors.actuators import Actuators, SafeOutputs
from monitors.errors import GuardInputError

_new = object.__new__


class SafetyReadings(NamedTuple):
    """The monitoring channel's own readings at one step.

    Attributes:
        t: Time of the readings [s].
        q: Second encoders' joint positions, (6,) [rad].
        dq: Their joint speeds, (6,) [rad/s].
        tau: Joint torque sensors: the torque each joint transmits, (6,) [N·m].
        powered: Drive power present (False after STO, a watchdog trip or a supply loss).
        sto_open: Per STO channel (A, B), whether its contact is open (torque off).
        brakes_applied: Per brake channel (A, B), whether its output applies the brakes (all
            joints).
    """

    t: float
    q: FloatArray
    dq: FloatArray
    tau: FloatArray
    powered: bool
    sto_open: tuple[bool, bool]
    brakes_applied: tuple[bool, bool]


@runtime_checkable
class SafetyInputs(Protocol):
    """The monitoring channel's inputs and heartbeat (the plant, or a safety controller's I/O)."""

    def safety_readings(self) -> SafetyReadings:
        """The monitoring channel's readings now."""
        ...

    def heartbeat(self) -> None:
        """Tell the drives' watchdog the monitoring channel is alive (every step)."""
        ...


@runtime_checkable
class SafetyIO(Actuators, SafetyInputs, Protocol):
    """Both: the safety outputs and the monitoring channel's inputs."""


@runtime_checkable
class ChannelMonitor(Protocol):
    """A monitor that compares the two channels; the guard hands it both before it runs."""

    def feed(
        self, controller_state: RobotState, readings: SafetyReadings, sent: SafeOutputs
    ) -> None:
        """This step's controller-side state, own readings and the outputs sent last step."""
        ...


class SecondChannel:
    """The guard's side of two-channel mode: read, feed the channel monitors, heartbeat.

    Args:
        io: The monitoring channel's inputs and outputs.
        monitors: The guard's monitors (those that are :class:`ChannelMonitor` are fed).
    """

    def __init__(self, io: SafetyIO, monitors: Sequence[object]) -> None:
        self.io = io
        self._feeds = [m.feed for m in monitors if isinstance(m, ChannelMonitor)]
        self.readings: SafetyReadings | None = None

    def observe(self, state: RobotState, sent: SafeOutputs) -> RobotState:
        """The state the guard judges: its own encoders at the controller state's time.

        Args:
            state: What the controller is given this step.
            sent: The outputs the guard sent last step.
        """
        r = self.io.safety_readings()
        self.readings = r
        for feed in self._feeds:
            feed(state, r, sent)
        own: RobotState = _new(RobotState)  # the readings' arrays are the plant's copies
        od = own.__dict__
        od["t"] = state.t
        od["q"] = r.q
        od["dq"] = r.dq
        return own

    def heartbeat(self) -> None:
        """The step's heartbeat to the drives' watchdog."""
        self.io.heartbeat()


def checked_io(actuators: object, channels: int) -> Actuators | None:
    """The guard's ``actuators`` checked against its architecture.

    Raises:
        GuardInputError: ``actuators`` is not an :class:`Actuators`, or ``channels=2`` without
            :class:`SafetyIO` actuators (the monitoring channel's own readings).
    """
    if actuators is not None and not isinstance(actuators, Actuators):
        raise GuardInputError("actuators", "has no actuate(outputs)")
    if channels == 2 and not isinstance(actuators, SafetyIO):
        raise GuardInputError(
            "actuators",
            "channels=2 needs actuators with actuate(), safety_readings() and heartbeat() "
            "(e.g. the plant)",
        )
    return actuators


__all__ = ["ChannelMonitor", "SafetyIO", "SafetyInputs", "SafetyReadings", "SecondChannel",
           "checked_io"]  # fmt: skip
