"""The plant's second channel: own encoders, joint torque sensors, STO, two-channel brakes.

:class:`PlantSafety` is a part of :class:`sim.plant.Plant` (its base class), the drives' side
of :class:`monitors.second_channel.SafetyIO`:

* **Second encoders**: :meth:`PlantSafety.safety_readings` gives a second, independent set of
  joint readings (the motor-side encoders of a dual-encoder arm): the true joint state plus
  their own noise (σ :data:`ENCODER2_SIGMA` [rad], :data:`ENCODER2_SPEED_SIGMA` [rad/s]) and
  their own faults (:meth:`PlantSafety.set_encoder2_offset`).
* **Joint torque sensors**: the torque each joint transmits — the drive's torque minus the
  brake's — with noise σ :data:`TORQUE_SENSOR_SIGMA` [N·m] and a bias fault
  (:meth:`PlantSafety.set_torque_sensor_bias`); with the model, J(q)ᵀF = M(q)q̈ + C q̇ + g −
  τ gives a contact-force estimate diverse from the flange force/torque sensor, as
  torque-sensing arms do.
* **Safe torque off**: two STO inputs in series in the drives' power path; power flows only
  while both contacts are closed, so either one opening removes every motor torque whatever
  the torque command (:attr:`PlantSafety.drive_powered`). A contact can be stuck closed
  (:meth:`PlantSafety.set_sto_stuck`); the drive supply itself can fail
  (:meth:`PlantSafety.set_drive_supply`).
* **Two-channel brakes**: each joint's brake coil is switched by two outputs in series;
  either one applies the brake. One joint's output of one channel can be stuck released
  (:meth:`PlantSafety.set_brake_stuck`). The brake coils have their own supply: a drive
  supply loss does not apply them.
* **Watchdog**: once armed by a first :meth:`PlantSafety.heartbeat`, more than
  :data:`WATCHDOG_CYCLES` control cycles without one open both STO channels and apply both
  brake channels (Franka's robot-side rule), latched until :meth:`Plant.reset`.

Every change of the drives' state is kept in :attr:`PlantSafety.safety_events` as
``(t, what)``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from controllers.types import FloatArray
from monitors.actuators import SafeOutputs
from monitors.second_channel import SafetyReadings
from monitors.watchdog import WatchdogConfig
from sim.errors import ConfigError
from sim.plant_model import PlantConfig

#: Noise of the second encoders' positions [rad] (a 17-bit motor encoder behind a 1:100 gear
#: resolves ≈ 5e-7 rad at the joint).
ENCODER2_SIGMA = 1e-6
#: Noise of the second encoders' speeds [rad/s].
ENCODER2_SPEED_SIGMA = 1e-4
#: Noise of the joint torque sensors [N·m].
TORQUE_SENSOR_SIGMA = 0.05
#: Control cycles without a heartbeat the drives' watchdog tolerates (Franka: 20 at 1 kHz).
WATCHDOG_CYCLES = WatchdogConfig().max_missed
_SIGMAS = np.repeat([ENCODER2_SIGMA, ENCODER2_SPEED_SIGMA, TORQUE_SENSOR_SIGMA], 6)


class PlantSafety:
    """The drives' safety side of the plant (a base class of ``Plant``)."""

    config: PlantConfig
    model: Any
    data: Any
    _qpos6: FloatArray
    _qvel6: FloatArray
    _ctrl: FloatArray
    _tau_max: FloatArray

    def _reset_safety(self) -> None:
        """Healthy drives: power on, brakes released, no fault, watchdog not armed."""
        self._sto_request = [False, False]
        self._sto_stuck = [False, False]
        self._brake_request = [False, False]
        self._brake_stuck = np.zeros((2, 6), dtype=bool)  # [channel, joint] stuck released
        self._supply = True
        self._tripped = False
        self._since_beat: int | None = None
        self._encoder2_offset = np.zeros(6)
        self._torque_bias = np.zeros(6)
        self._rng = np.random.default_rng(2026)
        self._applied = np.zeros(6)  # the motor torque of the last step [N·m]
        self.safety_events: list[tuple[float, str]] = []
        self._powered = True
        self._braked: Any = np.zeros(6, dtype=bool)
        self._apply_drives()

    # -- the guard's outputs and heartbeat ----------------------------------------------------
    def actuate(self, outputs: SafeOutputs) -> None:
        """Switch STO and the brakes: channel A only (``channels=1``) or both."""
        off, brake = not outputs.power, outputs.brakes
        both = outputs.channels == 2
        if (
            self._sto_request[0] != off
            or self._brake_request[0] != brake
            or (both and (self._sto_request[1] != off or self._brake_request[1] != brake))
        ):
            self._sto_request[0] = off
            self._brake_request[0] = brake
            if both:
                self._sto_request[1] = off
                self._brake_request[1] = brake
            self._apply_drives()

    def set_brakes(self, on: bool) -> None:
        """Apply (high joint damping, implicit) or release the joint brakes on both channels."""
        self._brake_request[0] = self._brake_request[1] = bool(on)
        self._apply_drives()

    @property
    def brakes_on(self) -> bool:
        """Whether every joint's brake is applied."""
        return bool(self._braked.all())

    @property
    def brakes_applied(self) -> FloatArray:
        """Per joint, whether its brake is applied, (6,) bool (a copy)."""
        out: FloatArray = self._braked.copy()
        return out

    def heartbeat(self) -> None:
        """The monitoring channel is alive: arm the watchdog (first call) and restart its count."""
        self._since_beat = 0

    @property
    def drive_powered(self) -> bool:
        """Whether the drives have power (supply on and both STO contacts closed)."""
        return self._powered

    def _tick_watchdog(self) -> None:
        """One control cycle more without a heartbeat (called by the step)."""
        since = self._since_beat
        if since is None or self._tripped:
            return
        self._since_beat = since + 1
        if since + 1 > WATCHDOG_CYCLES:
            self._tripped = True
            self.safety_events.append((float(self.data.time), "plant_watchdog"))
            self._apply_drives()

    def _apply_drives(self) -> None:
        """Recompute power and brakes from the requests, the faults and the watchdog."""
        trip = self._tripped
        opened = [(self._sto_request[c] or trip) and not self._sto_stuck[c] for c in (0, 1)]
        powered = self._supply and not any(opened)
        applying = np.array([self._brake_request[c] or trip for c in (0, 1)])
        braked = (applying[:, None] & ~self._brake_stuck).any(axis=0)
        if powered != self._powered:
            self.safety_events.append(
                (float(self.data.time), "drive_power_on" if powered else "drive_power_off")
            )
        self._powered = powered
        self._sto_open = (bool(opened[0]), bool(opened[1]))
        out = applying & ~self._brake_stuck.any(axis=1)  # a channel's outputs all switched
        self._brakes_out = (bool(out[0]), bool(out[1]))
        if not np.array_equal(braked, self._braked) or not braked.any():
            self.model.dof_damping[:6] = np.where(braked, self.config.brake_damping, 0.0)
        self._braked = braked
        self._braked_any = bool(braked.any())

    # -- the monitoring channel's readings ---------------------------------------------------
    def safety_readings(self) -> SafetyReadings:
        """The second encoders, the joint torque sensors and the drives' feedback now."""
        noise = self._rng.standard_normal(18)
        noise *= _SIGMAS
        q = self._qpos6 + self._encoder2_offset
        q += noise[:6]
        dq = self._qvel6 + noise[6:12]
        tau = self._torque_bias + noise[12:]
        if self._powered:
            tau += np.clip(self._ctrl, -self._tau_max, self._tau_max)
        if self._braked_any:  # the brakes' (implicit damping) torque, as the joint transmits it
            tau -= np.where(self._braked, self.config.brake_damping, 0.0) * self._qvel6
        q.setflags(write=False)
        dq.setflags(write=False)
        tau.setflags(write=False)
        return SafetyReadings(
            float(self.data.time), q, dq, tau, self._powered, self._sto_open, self._brakes_out
        )

    # -- faults of the second channel and the drives -----------------------------------------
    def set_encoder2_offset(self, joint: int, offset: float) -> None:
        """Offset one second encoder's reading [rad] (``joint`` 0…5; 0 clears it)."""
        self._encoder2_offset[_joint(joint)] = float(offset)

    def set_torque_sensor_bias(self, joint: int, bias: float) -> None:
        """Bias one joint torque sensor [N·m] (``joint`` 0…5; 0 clears it)."""
        self._torque_bias[_joint(joint)] = float(bias)

    def set_sto_stuck(self, channel: int, stuck: bool) -> None:
        """STO contact ``channel`` (0: A, 1: B) stuck closed: opening it removes no power."""
        self._sto_stuck[_channel(channel)] = bool(stuck)
        self._apply_drives()

    def set_brake_stuck(self, joint: int, channel: int, stuck: bool) -> None:
        """One joint's brake output of ``channel`` stuck released (it cannot apply the brake)."""
        self._brake_stuck[_channel(channel), _joint(joint)] = bool(stuck)
        self._apply_drives()

    def set_drive_supply(self, on: bool) -> None:
        """The drives' power supply on or lost (the brake coils keep their own supply)."""
        self._supply = bool(on)
        self._apply_drives()


def _joint(joint: int) -> int:
    if not (isinstance(joint, int | np.integer) and 0 <= int(joint) < 6):
        raise ConfigError("joint", joint, "must be a joint index 0…5")
    return int(joint)


def _channel(channel: int) -> int:
    if channel not in (0, 1):
        raise ConfigError("channel", channel, "must be 0 (A) or 1 (B)")
    return int(channel)


__all__ = [
    "ENCODER2_SIGMA",
    "ENCODER2_SPEED_SIGMA",
    "TORQUE_SENSOR_SIGMA",
    "WATCHDOG_CYCLES",
    "PlantSafety",
]
