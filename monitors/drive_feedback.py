"""The safety outputs' feedback: drive power, the STO contacts and the brake outputs."""

from __future__ import annotations

from dataclasses import dataclass

from controllers.types import RobotState
from monitors.actuators import SafeOutputs
from monitors.base import MonitorBase, stop_reaction
from monitors.observation import Observation
from monitors.second_channel import SafetyReadings
from monitors.verdict import Reaction, Verdict

_CHANNEL = ("A", "B")


@dataclass(frozen=True)
class DriveFeedbackConfig:
    """The reaction to an output that does not do what the guard asked.

    Attributes:
        stop: Reaction (default STOP0: drive power lost while running leaves the arm held
            by nothing but the brakes, and a stuck STO contact or brake output must not be
            relied on again).
    """

    stop: Reaction = Reaction.STOP0

    def __post_init__(self) -> None:
        stop_reaction("DriveFeedbackConfig.stop", self.stop)


class DriveFeedbackMonitor(MonitorBase):
    """SF-DRIVE-FEEDBACK: the drives' feedback against the outputs the guard sent last step.

    * drive power lost while the guard asked for power (a supply loss, the drives' own
      watchdog): stop, which applies the brakes on both channels;
    * an STO channel the guard opened still reads closed (stuck contact);
    * a brake channel the guard applied does not read applied (stuck output).

    Each is a stop (ISO 13849-1 category 3: the output's fault detected at or before the next
    demand). Latency: one step (the outputs of step k are read back at step k + 1).
    """

    monitor_id = "drive_feedback"
    safety_function_id = "SF-DRIVE-FEEDBACK"
    latency_cycles = 2

    def __init__(self, config: DriveFeedbackConfig | None = None) -> None:
        self.config = config or DriveFeedbackConfig()
        self._problem = ""

    def feed(
        self, controller_state: RobotState, readings: SafetyReadings, sent: SafeOutputs
    ) -> None:
        """Compare the feedback with the outputs sent last step."""
        problem = ""
        channels = range(sent.channels)
        if sent.power and not readings.powered:
            problem = "drive power lost while running"
        elif not sent.power:
            stuck = [_CHANNEL[c] for c in channels if not readings.sto_open[c]]
            if stuck:
                problem = f"STO channel {', '.join(stuck)} opened but still closed (stuck)"
        if not problem and sent.brakes:
            stuck = [_CHANNEL[c] for c in channels if not readings.brakes_applied[c]]
            if stuck:
                problem = f"brake channel {', '.join(stuck)} applied but does not read applied"
        self._problem = problem

    def quick(self, obs: Observation) -> Verdict | None:
        """:meth:`check` for the guard's fast path (``None``: a pass)."""
        return None if not self._problem else self.check(obs)

    def check(self, obs: Observation) -> Verdict:
        """Stop when an output's feedback disagrees with what was sent."""
        if not self._problem:
            return self._pass(0.0, 0.0)
        return self._stop(self.config.stop, 1.0, 0.0, self._problem)

    def reset(self) -> None:
        """Forget the last comparison."""
        self._problem = ""


__all__ = ["DriveFeedbackConfig", "DriveFeedbackMonitor"]
