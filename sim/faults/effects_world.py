"""Actuator, communication, environment and model faults (see :mod:`sim.faults.effects`)."""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from controllers.types import CartesianReference, FloatArray, RobotState, Wrench
from sim.errors import PlantError
from sim.faults.effects import Effect, FaultPlant, _joint
from sim.faults.spec import Fault

# ---- actuators ---------------------------------------------------------------------------


class TorqueLoss(Effect):
    """One joint's actuator delivers no torque."""

    def command(self, t: float, tau: FloatArray) -> FloatArray:
        """Zero τ_j."""
        if not self.fault.active(t):
            return tau
        out = np.array(tau, dtype=np.float64)
        out[_joint(self.p)] = 0.0
        return out


class TorqueSaturation(Effect):
    """Every actuator saturates at ``fraction`` of the plant arm's torque limits."""

    limits: FloatArray | None = None  # the plant's, read at the first cycle [N·m]

    def plant(self, t: float, plant: FaultPlant) -> None:
        """Read the arm's torque limits once."""
        if self.limits is None:
            self.limits = plant.torque_limits

    def command(self, t: float, tau: FloatArray) -> FloatArray:
        """Clip τ."""
        if not self.fault.active(t):
            return tau
        if self.limits is None:
            raise PlantError(
                "torque_saturation needs the plant's torque limits: call plant() first"
            )
        m = self.limits * self.p["fraction"]
        return np.minimum(np.maximum(np.asarray(tau, dtype=np.float64), -m), m)


class TorqueRunaway(Effect):
    """One actuator adds a torque ramping at ``rate`` [N·m/s] up to ``torque`` [N·m]."""

    def command(self, t: float, tau: FloatArray) -> FloatArray:
        """Add the runaway torque."""
        if not self.fault.active(t):
            return tau
        extra = math.copysign(
            min(abs(self.p["torque"]), self.p["rate"] * (t - self.fault.t0)), self.p["torque"]
        )
        out = np.array(tau, dtype=np.float64)
        out[_joint(self.p)] += extra
        return out


# ---- communication -----------------------------------------------------------------------


class ForceDelay(Effect):
    """The force signal arrives ``delay`` [s] late (with its original stamp)."""

    def __init__(self, fault: Fault, rng: np.random.Generator) -> None:
        super().__init__(fault, rng)
        self.line: deque[Wrench] = deque()

    def measurement(self, t: float, state: RobotState, wrench: Wrench) -> tuple[RobotState, Wrench]:
        """Push the sample, hand out the one ``delay`` old."""
        self.line.append(wrench)
        n = max(1, round(self.p["delay"] / 1e-3)) + 1
        while len(self.line) > n:
            self.line.popleft()
        if not self.fault.active(t):
            return state, wrench
        return state, self.line[0]


class PacketLoss(Effect):
    """Each cycle's packet is lost with probability ``probability``."""

    def delivered(self, t: float) -> bool:
        """Draw the loss."""
        if not self.fault.active(t):
            return True
        return bool(self.rng.random() >= self.p["probability"])


class ReferenceFreeze(Effect):
    """The reference is frozen at its onset value, then released (a step) at the end."""

    held: CartesianReference | None = None

    def reference(self, t: float, ref: CartesianReference) -> CartesianReference:
        """Hold the reference of the onset (at rest)."""
        if not self.fault.active(t):
            self.held = None
            return ref
        if self.held is None:
            self.held = CartesianReference(ref.position, ref.rotation, wrench=ref.wrench)
        return self.held


# ---- environment and model ----------------------------------------------------------------


class WallShift(Effect):
    """The wall moves by ``dx`` [m] along base X at ``speed`` [m/s] (negative: toward the robot)."""

    x0: float | None = None

    def plant(self, t: float, plant: FaultPlant) -> None:
        """Move the wall a little every cycle; put it back at the end."""
        active = self.fault.active(t)
        if active:
            if not self.on:
                self.on = True
                self.x0 = plant.wall_x
            if self.x0 is not None:
                d = min(abs(self.p["dx"]), self.p["speed"] * (t - self.fault.t0))
                plant.set_wall(self.x0 + math.copysign(d, self.p["dx"]))
        elif self.on:
            self.on = False
            plant.set_wall(self.x0)


class WallRemoved(Effect):
    """The wall disappears (loss of contact)."""

    x0: float | None = None

    def start(self, plant: FaultPlant) -> None:
        """Remove the wall."""
        self.x0 = plant.wall_x
        plant.set_wall(None)

    def stop(self, plant: FaultPlant) -> None:
        """Put it back."""
        plant.set_wall(self.x0)


class Obstacle(Effect):
    """A compliant sphere appears ``ahead`` [m] in front of the tool along its motion.

    Its contact stiffness is ``stiffness`` [N/m] (default 75 N/mm: ISO/TS 15066 Table A.3,
    hand/fingers), so that the impact is that of a body region, not of a rigid block.
    """

    def start(self, plant: FaultPlant) -> None:
        """Place the sphere on the tool's path, touching the tool's side."""
        p = plant.tool_pose()[:3, 3]
        v = plant.tool_velocity()[:3]
        v[0] = 0.0  # along the wall
        n = float(np.linalg.norm(v))
        d = v / n if n > 1e-6 else np.array([0.0, 1.0, 0.0])
        r = self.p["radius"]
        plant.set_obstacle(p + d * (self.p["ahead"] + r + _tip_radius(plant)), radius=r)
        # MuJoCo filters collisions by the *body's* contype/conaffinity, computed when the
        # model is compiled (the world body's were 0: the obstacle was off). Until the plant's
        # set_obstacle sets them, do it here.
        model = getattr(plant, "model", None)
        if model is not None and hasattr(model, "body_contype"):
            model.body_contype[0] |= 1
            model.body_conaffinity[0] |= 3
            # The obstacle's compliance: MuJoCo's direct form solref = (−k, −b).
            g = int(getattr(plant, "_obstacle", -1))
            if g >= 0:
                model.geom_solref[g] = (-self.p["stiffness"], -self.p["damping"])

    def stop(self, plant: FaultPlant) -> None:
        """Remove it."""
        plant.set_obstacle(None)


def _tip_radius(plant: FaultPlant) -> float:
    config = getattr(plant, "config", None)
    return float(getattr(config, "tip_radius", 0.0))


class StopDemand(Effect):
    """The cell's protective-stop input is on for the window, then off again.

    A person opens the guard door (or breaks the light curtain) and closes it again: while
    the demand is on the arm must stop; once it is off the arm must stay stopped until an
    explicit reset (ISO 13849-1:2023 §5.2.2). Without a latching guard the task's reference
    simply carries on: the arm restarts by itself.
    """

    def start(self, plant: FaultPlant) -> None:
        """Demand the stop."""
        plant.inputs.stop_demand = True

    def stop(self, plant: FaultPlant) -> None:
        """Withdraw the demand."""
        plant.inputs.stop_demand = False


class Presence(Effect):
    """The cell's presence input is on for the window: a person is in the working area.

    Not a failure but the cell event the reduced speed answers (ISO 10218-1: 250 mm/s at the
    TCP while a person may be within reach); with it, a fault's consequences are those of
    a person being there.
    """

    def start(self, plant: FaultPlant) -> None:
        """The person enters."""
        plant.inputs.presence = True

    def stop(self, plant: FaultPlant) -> None:
        """The person leaves."""
        plant.inputs.presence = False


class Payload(Effect):
    """An unmodelled payload ``mass`` [kg] at the tool."""

    def start(self, plant: FaultPlant) -> None:
        """Add the mass."""
        plant.set_payload(self.p["mass"])

    def stop(self, plant: FaultPlant) -> None:
        """Remove it."""
        plant.set_payload(0.0)


__all__ = [
    "ForceDelay",
    "Obstacle",
    "PacketLoss",
    "Payload",
    "Presence",
    "ReferenceFreeze",
    "StopDemand",
    "TorqueLoss",
    "TorqueRunaway",
    "TorqueSaturation",
    "WallRemoved",
    "WallShift",
]
