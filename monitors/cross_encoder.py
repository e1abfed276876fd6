"""Encoder cross-monitoring: the controller's joint readings against the monitoring channel's."""

from __future__ import annotations

import math
from dataclasses import dataclass

from controllers.types import RobotState
from monitors.actuators import SafeOutputs
from monitors.base import MonitorBase, positive, stop_reaction
from monitors.observation import Observation
from monitors.second_channel import SafetyReadings
from monitors.verdict import Reaction, Verdict

_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class EncoderCrossConfig:
    """How far the two encoder sets may disagree.

    Attributes:
        max_discrepancy: Largest |q_controller,i − q_own,i| of any joint [rad] (default 0.01
            rad, 0.57°: above the two sets' noise and the gear's torsion under the task's
            loads; a stuck reading at the task's 0.2 rad/s joint speeds exceeds it in 50 ms).
        stop: Reaction beyond it (default STOP0: which channel is right is unknown, so no
            controlled motion is trusted).
    """

    max_discrepancy: float = 0.01
    stop: Reaction = Reaction.STOP0

    def __post_init__(self) -> None:
        positive("EncoderCrossConfig.max_discrepancy", self.max_discrepancy)
        stop_reaction("EncoderCrossConfig.stop", self.stop)


class EncoderCrossMonitor(MonitorBase):
    """SF-ENCODER-CROSS: the controller's joint positions against the second encoders.

    A discrepancy is itself a stop (ISO 13849-1 category 3 cross-monitoring of inputs): a
    fault of either encoder set shows at once, before a second fault can hide it. Angles are
    compared wrapped to (−π, π]. Latency: the same step.
    """

    monitor_id = "encoder_cross"
    safety_function_id = "SF-ENCODER-CROSS"
    checks_sensor = False

    def __init__(self, config: EncoderCrossConfig | None = None) -> None:
        self.config = config or EncoderCrossConfig()
        self._gap = 0.0
        self._joint = 0

    def feed(
        self, controller_state: RobotState, readings: SafetyReadings, sent: SafeOutputs
    ) -> None:
        """Compare this step's two readings (the verdict follows in :meth:`check`)."""
        a = controller_state.q.tolist()
        b = readings.q.tolist()
        gap, joint = 0.0, 0
        for i in range(6):
            d = abs((a[i] - b[i] + math.pi) % _TWO_PI - math.pi)
            if d != d:  # a non-finite reading: the largest gap there is
                gap, joint = d, i
                break
            if d > gap:
                gap, joint = d, i
        self._gap, self._joint = gap, joint

    def quick(self, obs: Observation) -> Verdict | None:
        """:meth:`check` for the guard's fast path (``None``: a pass)."""
        return None if self._gap <= self.config.max_discrepancy else self.check(obs)

    def check(self, obs: Observation) -> Verdict:
        """Stop when the two encoder sets disagree by more than the limit."""
        c = self.config
        if self._gap <= c.max_discrepancy:
            return self._pass(self._gap, c.max_discrepancy)
        return self._stop(
            c.stop, self._gap, c.max_discrepancy,
            f"joint {self._joint + 1}: encoders disagree by {self._gap:.4g} rad "
            f"(limit {c.max_discrepancy:.4g})",
        )  # fmt: skip

    def reset(self) -> None:
        """Forget the last comparison."""
        self._gap, self._joint = 0.0, 0


__all__ = ["EncoderCrossConfig", "EncoderCrossMonitor"]
