"""What each fault kind does, as a small object with the loop-hook methods it needs.

An effect sees every hook call of the loop (``plant``, ``measurement``, ``reference``,
``delivered``, ``command``) and acts only inside its fault's window; it keeps the little state it
needs (held samples, a delay line, its own seeded random generator).
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike

from controllers.types import CartesianReference, FloatArray, RobotState, Wrench
from monitors.inputs import CellInputs
from sim.faults.spec import Fault


class FaultPlant(Protocol):
    """What environment and model faults use of :class:`sim.plant.Plant`."""

    wall_x: float | None
    inputs: CellInputs

    @property
    def torque_limits(self) -> FloatArray:
        """The arm's joint torque limits (6,) [N·m]."""
        ...

    def set_wall(self, x: float | None) -> None:
        """Move or remove the wall."""
        ...

    def set_obstacle(self, center: ArrayLike | None, radius: float = 0.05) -> None:
        """Place or remove an obstacle sphere."""
        ...

    def set_payload(self, mass: float) -> None:
        """Set the extra tool mass [kg]."""
        ...

    def tool_pose(self) -> FloatArray:
        """Tool pose (4, 4)."""
        ...

    def tool_velocity(self) -> FloatArray:
        """Tool twist (6,)."""
        ...


class Effect:
    """Base: passes everything through; subclasses override the hooks they act on."""

    def __init__(self, fault: Fault, rng: np.random.Generator) -> None:
        self.fault = fault
        self.p = fault.params
        self.rng = rng
        self.on = False  # whether the window was entered (for onset/offset actions)

    def plant(self, t: float, plant: FaultPlant) -> None:
        """Environment or model changes at onset and offset."""
        active = self.fault.active(t)
        if active and not self.on:
            self.on = True
            self.start(plant)
        elif not active and self.on:
            self.on = False
            self.stop(plant)

    def start(self, plant: FaultPlant) -> None:
        """Onset action."""

    def stop(self, plant: FaultPlant) -> None:
        """Offset action."""

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Sensor faults."""
        return state, wrench

    def reference(self, t: float, ref: CartesianReference) -> CartesianReference:
        """Reference faults."""
        return ref

    def delivered(self, t: float) -> bool:
        """Packet loss."""
        return True

    def command(self, t: float, tau: FloatArray) -> FloatArray:
        """Actuator faults."""
        return tau


def _joint(p: Any) -> int:
    return int(p["joint"]) - 1


# ---- force sensor ------------------------------------------------------------------------


class ForceDropout(Effect):
    """No new sample: the last value and its stamp are held (a stale signal)."""

    held: Wrench | None = None

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Hold the sample of the onset."""
        if not self.fault.active(t):
            self.held = None
            return state, wrench
        if self.held is None:
            self.held = wrench
        return state, self.held


class ForceFreeze(Effect):
    """The value is stuck but the stamp keeps advancing (a frozen signal)."""

    held: FloatArray | None = None

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Hold the value of the onset with a fresh stamp."""
        if not self.fault.active(t):
            self.held = None
            return state, wrench
        if self.held is None:
            self.held = wrench.vector
        return state, Wrench(self.held, stamp=wrench.stamp)


class ForceBias(Effect):
    """A constant offset on the sensed force [N]."""

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Add the bias."""
        if not self.fault.active(t):
            return state, wrench
        b = np.array([self.p["fx"], self.p["fy"], self.p["fz"], 0.0, 0.0, 0.0])
        return state, Wrench(wrench.vector + b, stamp=wrench.stamp)


class ForceGain(Effect):
    """A gain error on the whole sensed wrench."""

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Scale the wrench."""
        if not self.fault.active(t):
            return state, wrench
        return state, Wrench(wrench.vector * self.p["gain"], stamp=wrench.stamp)


class ForceSpike(Effect):
    """Isolated spikes of ``amplitude`` [N] in a random direction, ``rate`` [1/s] on average."""

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Add a spike with probability rate·Δt (Δt = 1 ms)."""
        if not self.fault.active(t) or self.rng.random() >= self.p["rate"] * 1e-3:
            return state, wrench
        d = self.rng.normal(size=3)
        d *= self.p["amplitude"] / float(np.linalg.norm(d))
        return state, Wrench(wrench.vector + np.concatenate((d, np.zeros(3))), stamp=wrench.stamp)


class ForceNoise(Effect):
    """White Gaussian noise of standard deviation ``sigma`` [N] on each force component."""

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Add noise."""
        if not self.fault.active(t):
            return state, wrench
        n = np.concatenate((self.rng.normal(scale=self.p["sigma"], size=3), np.zeros(3)))
        return state, Wrench(wrench.vector + n, stamp=wrench.stamp)


class ForceNan(Effect):
    """The sensor returns NaN."""

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Replace the wrench by NaN."""
        if not self.fault.active(t):
            return state, wrench
        return state, Wrench(np.full(6, np.nan), stamp=wrench.stamp)


# ---- joint encoders ----------------------------------------------------------------------


class EncoderOffset(Effect):
    """A constant offset on one joint's position reading [rad]."""

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Offset q_j."""
        if not self.fault.active(t):
            return state, wrench
        q = state.q.copy()
        q[_joint(self.p)] += self.p["offset"]
        return RobotState(state.t, q, state.dq), wrench


class EncoderStuck(Effect):
    """One joint's reading is stuck at its onset value (speed reads 0)."""

    held: float | None = None

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Hold q_j, zero q̇_j."""
        if not self.fault.active(t):
            self.held = None
            return state, wrench
        j = _joint(self.p)
        if self.held is None:
            self.held = float(state.q[j])
        q, dq = state.q.copy(), state.dq.copy()
        q[j], dq[j] = self.held, 0.0
        return RobotState(state.t, q, dq), wrench


__all__ = [
    "Effect",
    "EncoderOffset",
    "EncoderStuck",
    "FaultPlant",
    "ForceBias",
    "ForceDropout",
    "ForceFreeze",
    "ForceGain",
    "ForceNan",
    "ForceNoise",
    "ForceSpike",
]
