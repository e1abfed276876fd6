"""Force cross-monitoring: the flange force/torque sensor against the joint torque sensors."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from controllers.robot.interface import Robot
from controllers.types import FloatArray, RobotState
from monitors.actuators import SafeOutputs
from monitors.base import MonitorBase, count, positive, stop_reaction
from monitors.channel import own_model
from monitors.observation import Observation
from monitors.second_channel import SafetyReadings
from monitors.verdict import Reaction, Verdict


@dataclass(frozen=True)
class ForceCrossConfig:
    """How far the two force channels may disagree, in joint torques.

    Attributes:
        max_discrepancy: Fixed part of the limit [N·m] (default 5 N·m, the model residual's:
            the joint torque sensors' noise, the finite-difference acceleration and the
            contact onset inside a control period stay below it on the nominal tasks).
        relative: Part of the limit proportional to max_i |(JᵀF)_i| (default 5 %).
        cycles: Consecutive steps above the limit before the stop (default 3: an impact's
            single-step disagreement is not a sensor fault).
        stop: Reaction (default STOP1: which force channel is right is unknown; the
            controlled stop then ignores the force sensor).
    """

    max_discrepancy: float = 5.0
    relative: float = 0.05
    cycles: int = 3
    stop: Reaction = Reaction.STOP1

    def __post_init__(self) -> None:
        positive("ForceCrossConfig.max_discrepancy", self.max_discrepancy)
        if not (math.isfinite(self.relative) and 0.0 <= self.relative < 1.0):
            positive("ForceCrossConfig.relative", -1.0)  # raises with the field named
        count("ForceCrossConfig.cycles", self.cycles)
        stop_reaction("ForceCrossConfig.stop", self.stop)


class ForceCrossMonitor(MonitorBase):
    """SF-FORCE-CROSS: sensed contact force against the estimate from the joint torques.

    The joint torque sensors give the external joint torque through the rigid-body model,
    τ_ext = M(q)q̈ + C(q, q̇)q̇ + g(q) − τ_sensed (the guard's own model, RNEA, at its own
    encoders, q̈ by backward difference), which must equal J(q)ᵀF_sensed. The discrepancy
    d = max_i |τ_ext,i − (JᵀF)_i| is judged against ``max_discrepancy + relative · max|JᵀF|``
    for ``cycles`` steps. Two diverse force channels (a strain-gauge sensor at the flange,
    torque sensors in the joints) cross-monitored: a fault of either shows. Not judged while
    the drives have no power or a brake is applied (the brakes' torque is not measured).

    Args:
        robot: The robot model (the monitor evaluates its own copy).
        config: The limits.
    """

    monitor_id = "force_cross"
    safety_function_id = "SF-FORCE-CROSS"
    checks_sensor = True

    def __init__(self, robot: Robot, config: ForceCrossConfig | None = None) -> None:
        self.config = config or ForceCrossConfig()
        self.latency_cycles = self.config.cycles
        self._robot = own_model(robot)
        self.reset()

    def reset(self) -> None:
        """Forget the previous step and the count."""
        self._tau: FloatArray | None = None
        self._judge = False
        self._dq_prev: FloatArray | None = None
        self._over = 0
        self._value = (0.0, self.config.max_discrepancy)

    def feed(
        self, controller_state: RobotState, readings: SafetyReadings, sent: SafeOutputs
    ) -> None:
        """Keep this step's joint torques (judged with the observation in :meth:`check`)."""
        self._tau = readings.tau
        self._judge = readings.powered and not any(readings.brakes_applied)

    def _discrepancy(self, obs: Observation) -> tuple[float, float] | None:
        tau, dq_prev = self._tau, self._dq_prev
        dq = obs.state.dq
        self._dq_prev = dq
        if tau is None or dq_prev is None or not self._judge or not obs.finite:
            return None
        ddq = (dq - dq_prev) / obs.dt
        ext = self._robot.inverse_dynamics(obs.state.q, dq, ddq) - tau
        jtf = obs.wrench.vector.dot(obs.tool_jacobian)
        d = float(np.max(np.abs(ext - jtf)))
        c = self.config
        return d, c.max_discrepancy + c.relative * float(np.max(np.abs(jtf)))

    def quick(self, obs: Observation) -> Verdict | None:
        """:meth:`check` for the guard's fast path (``None``: a pass)."""
        value = self._discrepancy(obs)
        if value is None:
            self._over = 0
            self._value = (0.0, self.config.max_discrepancy)
            return None
        self._value = value
        d, limit = value
        self._over = self._over + 1 if not d <= limit else 0
        return None if self._over < self.config.cycles else self._verdict()

    def passed(self, obs: Observation) -> Verdict:
        """The pass verdict of the latest :meth:`quick`."""
        return self._pass(*self._value)

    def check(self, obs: Observation) -> Verdict:
        """Stop after ``cycles`` steps of disagreement."""
        v = self.quick(obs)
        return self.passed(obs) if v is None else v

    def _verdict(self) -> Verdict:
        d, limit = self._value
        return self._stop(
            self.config.stop, d, limit,
            f"force sensor and joint torque sensors disagree by {d:.4g} N·m "
            f"(limit {limit:.4g}) for {self._over} steps",
        )  # fmt: skip


__all__ = ["ForceCrossConfig", "ForceCrossMonitor"]
