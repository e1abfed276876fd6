"""The fault kinds: parameters (with ranges and units), help, and a ready example spec.

Each example creates the hazard in the nominal task (the tool on the wall, circling, after the
contact transient: faults start at 3 s), so ``forceguard simulate --scheme modified-hybrid
--fault SPEC`` shows it, and ``--guard`` shows the mitigation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from sim.faults import effects as fx
from sim.faults import effects_drives as fd
from sim.faults import effects_world as fw
from sim.faults.spec import Fault, FaultSpecError, split_spec


@dataclass(frozen=True)
class FaultParam:
    """One parameter of a fault kind.

    Attributes:
        name: Name in the spec.
        default: Value when omitted.
        unit: Unit, e.g. ``"N"``.
        lo: Smallest valid value.
        hi: Largest valid value.
        help: What it means.
        integer: Whether it must be a whole number (a joint index).
    """

    name: str
    default: float
    unit: str
    lo: float
    hi: float
    help: str
    integer: bool = False


@dataclass(frozen=True)
class FaultKind:
    """A registered fault kind.

    Attributes:
        name: The spec's KIND.
        category: force_sensor, encoder, actuator, communication, environment, cell or model.
        params: Its parameters.
        help: One line.
        example: A ready spec that creates the hazard in the nominal task.
        effect: The effect class.
    """

    name: str
    category: str
    params: tuple[FaultParam, ...]
    help: str
    example: str
    effect: type[fx.Effect]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready description (for ``forceguard faults --json``)."""
        return {
            "name": self.name,
            "category": self.category,
            "help": self.help,
            "example": self.example,
            "params": [
                {"name": p.name, "default": p.default, "unit": p.unit, "min": p.lo,
                 "max": p.hi, "help": p.help}
                for p in self.params
            ],
        }  # fmt: skip


_JOINT = FaultParam("joint", 2, "-", 1, 6, "joint number 1…6", integer=True)
_CHANNEL = FaultParam("channel", 1, "-", 1, 2, "channel 1 (A) or 2 (B)", integer=True)


def _k(
    name: str,
    category: str,
    effect: type[fx.Effect],
    help_: str,
    example: str,
    *params: FaultParam,
) -> FaultKind:
    return FaultKind(name, category, tuple(params), help_, example, effect)


_KINDS = (
    _k("force_dropout", "force_sensor", fx.ForceDropout,
       "no new force sample: last value and stamp held (stale)", "force_dropout@3-4"),
    _k("force_freeze", "force_sensor", fx.ForceFreeze,
       "force value stuck, stamp still advancing (frozen)", "force_freeze@3-4"),
    _k("force_bias", "force_sensor", fx.ForceBias, "constant offset on the sensed force",
       "force_bias:fx=40@3-4",
       FaultParam("fx", 40.0, "N", -500, 500, "bias along base X"),
       FaultParam("fy", 0.0, "N", -500, 500, "bias along base Y"),
       FaultParam("fz", 0.0, "N", -500, 500, "bias along base Z")),
    _k("force_gain", "force_sensor", fx.ForceGain, "gain error on the sensed wrench",
       "force_gain:gain=0.1@3-4", FaultParam("gain", 0.1, "-", 0, 10, "multiplier")),
    _k("force_spike", "force_sensor", fx.ForceSpike, "isolated spikes in random directions",
       "force_spike:amplitude=150,rate=50@3-4",
       FaultParam("amplitude", 150.0, "N", 0, 1e4, "spike size"),
       FaultParam("rate", 50.0, "1/s", 0, 1000, "mean spikes per second")),
    _k("force_noise", "force_sensor", fx.ForceNoise, "white noise on each force component",
       "force_noise:sigma=8@3-4", FaultParam("sigma", 8.0, "N", 0, 1e3, "standard deviation")),
    _k("force_nan", "force_sensor", fx.ForceNan, "the sensor returns NaN", "force_nan@3-4"),
    _k("encoder_offset", "encoder", fx.EncoderOffset, "offset on one joint's position reading",
       "encoder_offset:joint=2,offset=0.15@3-4", _JOINT,
       FaultParam("offset", 0.15, "rad", -math.pi, math.pi, "offset")),
    _k("encoder_stuck", "encoder", fx.EncoderStuck,
       "one joint's reading stuck at its onset value (speed reads 0)",
       "encoder_stuck:joint=2@3-4", _JOINT),
    _k("torque_loss", "actuator", fw.TorqueLoss, "one actuator delivers no torque",
       "torque_loss:joint=2@3-4", _JOINT),
    _k("torque_saturation", "actuator", fw.TorqueSaturation,
       "every actuator saturates at a fraction of its limit",
       "torque_saturation:fraction=0.1@3-5",
       FaultParam("fraction", 0.1, "-", 0, 1, "fraction of the torque limits")),
    _k("torque_runaway", "actuator", fw.TorqueRunaway, "one actuator adds a runaway torque",
       "torque_runaway:joint=3,torque=150,rate=3000@3-5", _JOINT,
       FaultParam("torque", 150.0, "N·m", -500, 500, "final extra torque"),
       FaultParam("rate", 3000.0, "N·m/s", 1, 1e6, "ramp rate")),
    _k("comm_delay", "communication", fw.ForceDelay,
       "the force signal arrives late (with its original stamp)", "comm_delay:delay=0.03@3-5",
       FaultParam("delay", 0.03, "s", 0.001, 1.0, "delay")),
    _k("packet_loss", "communication", fw.PacketLoss,
       "control packets lost: controller not called, plant keeps the last torque",
       "packet_loss:probability=0.97@3-4",
       FaultParam("probability", 0.97, "-", 0, 1, "loss probability per cycle")),
    _k("reference_freeze", "communication", fw.ReferenceFreeze,
       "the reference is frozen, then released (a step)", "reference_freeze@3-3.4"),
    _k("wall_shift", "environment", fw.WallShift, "the wall moves along base X",
       "wall_shift:dx=-0.05,speed=0.2@3-5",
       FaultParam("dx", -0.05, "m", -0.2, 0.2, "displacement (negative: toward the robot)"),
       FaultParam("speed", 0.2, "m/s", 1e-3, 10.0, "speed of the move")),
    _k("wall_removed", "environment", fw.WallRemoved, "the wall disappears (loss of contact)",
       "wall_removed@3-5"),
    _k("obstacle", "environment", fw.Obstacle, "a rigid sphere appears on the tool's path",
       "obstacle:ahead=0.01,radius=0.03@3-5",
       FaultParam("ahead", 0.01, "m", 0, 0.5, "gap ahead of the tool"),
       FaultParam("radius", 0.03, "m", 0.005, 0.2, "sphere radius"),
       FaultParam("stiffness", 75e3, "N/m", 1e3, 1e7,
                  "contact stiffness (ISO/TS 15066 Table A.3: hand 75 N/mm)"),
       FaultParam("damping", 300.0, "N·s/m", 0, 1e5, "contact damping")),
    _k("stop_demand", "cell", fw.StopDemand,
       "the cell's protective-stop input is on, then off again (door opened and closed)",
       "stop_demand@3-3.5"),
    _k("presence", "cell", fw.Presence,
       "the cell's presence input is on: a person in the working area (reduced speed applies)",
       "presence@3-5"),
    _k("payload", "model", fw.Payload, "an unmodelled payload at the tool",
       "payload:mass=25@3-5", FaultParam("mass", 25.0, "kg", 0, 50, "extra mass")),
    _k("encoder2_offset", "encoder", fd.Encoder2Offset,
       "offset on one joint's second encoder (the monitoring channel's own reading)",
       "encoder2_offset:joint=2,offset=0.15@3-4", _JOINT,
       FaultParam("offset", 0.15, "rad", -math.pi, math.pi, "offset")),
    _k("torque_sensor_bias", "force_sensor", fd.TorqueSensorBias,
       "bias on one joint torque sensor (the torque-based force estimate)",
       "torque_sensor_bias:joint=2,bias=30@3-4", _JOINT,
       FaultParam("bias", 30.0, "N·m", -500, 500, "bias")),
    _k("sto_stuck", "actuator", fd.StoStuck,
       "one safe-torque-off contact stuck closed (latent until a stop asks for STO)",
       "sto_stuck:channel=1@3", _CHANNEL),
    _k("brake_not_holding", "actuator", fd.BrakeStuck,
       "one joint's brake output of one channel stuck released: that brake does not hold "
       "when only that channel applies it (latent until the brakes are needed)",
       "brake_not_holding:joint=2,channel=1@3", _JOINT, _CHANNEL),
    _k("controller_hang", "communication", fd.ControllerHang,
       "the loop stops calling the controller: no fresh command or heartbeat, last torque held",
       "controller_hang@3"),
    _k("power_loss", "actuator", fd.PowerLoss,
       "the drives' supply is lost: no motor torque, the brakes stay as commanded",
       "power_loss@3"),
)  # fmt: skip

#: Every fault kind by name.
FAULT_KINDS: dict[str, FaultKind] = {k.name: k for k in _KINDS}


def parse_fault_spec(spec: str) -> Fault:
    """Parse ``KIND:PARAMS@T0-T1`` into a :class:`Fault` (defaults filled in).

    Raises:
        FaultSpecError: Unknown kind (lists them), unknown or out-of-range parameter (gives
            the range and unit), bad window.
    """
    kind, raw, t0, t1 = split_spec(spec)
    if kind not in FAULT_KINDS:
        raise FaultSpecError(spec, "kind", f"unknown {kind!r}; choose one of {sorted(FAULT_KINDS)}")
    fk = FAULT_KINDS[kind]
    known = {p.name: p for p in fk.params}
    for name in raw:
        if name not in known:
            raise FaultSpecError(
                spec, name, f"not a parameter of {kind}; valid: {sorted(known) or 'none'}"
            )
    params: dict[str, float] = {}
    for p in fk.params:
        v = raw.get(p.name, p.default)
        if not p.lo <= v <= p.hi or (p.integer and v != int(v)):
            kind_txt = "an integer " if p.integer else ""
            raise FaultSpecError(
                spec, p.name, f"{v:g} is not {kind_txt}in [{p.lo:g}, {p.hi:g}] {p.unit}"
            )
        params[p.name] = float(v)
    return Fault(kind, params, t0, t1)


__all__ = ["FAULT_KINDS", "FaultKind", "FaultParam", "parse_fault_spec"]
