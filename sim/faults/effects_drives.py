"""Faults of the second channel and the drives' safety side (see :mod:`sim.plant_safety`).

Second encoder and joint torque sensor faults, an STO contact stuck closed, a brake output
stuck released, the drives' supply lost, and a controller hang (the loop stops calling the
controller: no command, no heartbeat). Each acts on the plant at its window's onset and is
undone at its end.
"""

from __future__ import annotations

from typing import Protocol, cast

from sim.faults.effects import Effect, FaultPlant, _joint


class DrivesPlant(FaultPlant, Protocol):
    """What the drives' faults use of :class:`sim.plant.Plant`."""

    def set_encoder2_offset(self, joint: int, offset: float) -> None:
        """Offset one second encoder [rad]."""
        ...

    def set_torque_sensor_bias(self, joint: int, bias: float) -> None:
        """Bias one joint torque sensor [N·m]."""
        ...

    def set_sto_stuck(self, channel: int, stuck: bool) -> None:
        """An STO contact stuck closed."""
        ...

    def set_brake_stuck(self, joint: int, channel: int, stuck: bool) -> None:
        """One joint's brake output of one channel stuck released."""
        ...

    def set_drive_supply(self, on: bool) -> None:
        """The drives' supply on or lost."""
        ...


def _drives(plant: FaultPlant) -> DrivesPlant:
    return cast(DrivesPlant, plant)  # (sim.plant.Plant has every setter)


class Encoder2Offset(Effect):
    """An offset on one joint's second encoder [rad] (the monitoring channel's own reading)."""

    def start(self, plant: FaultPlant) -> None:
        """Offset the reading."""
        _drives(plant).set_encoder2_offset(_joint(self.p), self.p["offset"])

    def stop(self, plant: FaultPlant) -> None:
        """Clear it."""
        _drives(plant).set_encoder2_offset(_joint(self.p), 0.0)


class TorqueSensorBias(Effect):
    """A bias on one joint torque sensor [N·m]."""

    def start(self, plant: FaultPlant) -> None:
        """Bias the reading."""
        _drives(plant).set_torque_sensor_bias(_joint(self.p), self.p["bias"])

    def stop(self, plant: FaultPlant) -> None:
        """Clear it."""
        _drives(plant).set_torque_sensor_bias(_joint(self.p), 0.0)


class StoStuck(Effect):
    """One STO contact stuck closed: opening it removes no power."""

    def start(self, plant: FaultPlant) -> None:
        """Weld the contact."""
        _drives(plant).set_sto_stuck(int(self.p["channel"]) - 1, True)

    def stop(self, plant: FaultPlant) -> None:
        """Free it."""
        _drives(plant).set_sto_stuck(int(self.p["channel"]) - 1, False)


class BrakeStuck(Effect):
    """One joint's brake output of one channel stuck released: that output cannot apply it."""

    def start(self, plant: FaultPlant) -> None:
        """Stick the output."""
        _drives(plant).set_brake_stuck(_joint(self.p), int(self.p["channel"]) - 1, True)

    def stop(self, plant: FaultPlant) -> None:
        """Free it."""
        _drives(plant).set_brake_stuck(_joint(self.p), int(self.p["channel"]) - 1, False)


class PowerLoss(Effect):
    """The drives' supply is lost: no motor torque; the brakes stay as commanded."""

    def start(self, plant: FaultPlant) -> None:
        """Cut the supply."""
        _drives(plant).set_drive_supply(False)

    def stop(self, plant: FaultPlant) -> None:
        """Restore it."""
        _drives(plant).set_drive_supply(True)


class ControllerHang(Effect):
    """The loop stops calling the controller: no fresh command, no heartbeat, last torque held."""

    def delivered(self, t: float) -> bool:
        """Never delivered inside the window."""
        return not self.fault.active(t)


__all__ = [
    "BrakeStuck",
    "ControllerHang",
    "DrivesPlant",
    "Encoder2Offset",
    "PowerLoss",
    "StoStuck",
    "TorqueSensorBias",
]
