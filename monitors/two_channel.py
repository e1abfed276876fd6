"""The monitoring channel's monitor set: the default set and the cross-monitoring checks."""

from __future__ import annotations

from typing import Any

from controllers.robot.interface import Robot
from monitors.base import Monitor
from monitors.cross_encoder import EncoderCrossMonitor
from monitors.cross_force import ForceCrossMonitor
from monitors.defaults import default_monitors
from monitors.drive_feedback import DriveFeedbackMonitor

#: The cross-monitoring checks' monitor id → safety-function uid.
CHANNEL_SAFETY_FUNCTIONS: dict[str, str] = {
    m.monitor_id: m.safety_function_id
    for m in (EncoderCrossMonitor, ForceCrossMonitor, DriveFeedbackMonitor)
}


def channel_monitors(robot: Robot) -> list[Monitor]:
    """The cross-monitoring checks alone: encoders, force channels, the outputs' feedback."""
    return [EncoderCrossMonitor(), ForceCrossMonitor(robot), DriveFeedbackMonitor()]


def two_channel_monitors(robot: Robot, **overrides: Any) -> list[Monitor]:
    """:func:`monitors.default_monitors` (``overrides`` passed on) and the channel checks."""
    return [*default_monitors(robot, **overrides), *channel_monitors(robot)]


__all__ = ["CHANNEL_SAFETY_FUNCTIONS", "channel_monitors", "two_channel_monitors"]
