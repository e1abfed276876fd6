"""The monitors' built-in set: one monitor per safety function, each with its config's defaults.

The limits of a guarded run come from the safety-function records, not from here:
``sim.monitor_set.monitor_set(robot, hazards)`` reads a records folder's functions and makes
each monitor's config from them (``forceguard simulate --guard``, the fault campaign and the
hazard-trace checks use forceguard's own records that way), and adds the parameter-integrity
monitor that makes the guard refuse a set differing from them.

:func:`default_monitors` is what this package offers without any records (``monitors``
imports no records): the config classes' own defaults, with the robot's joint, speed and
torque limits and singularity geometry. It suits unit tests and a set built by hand; it
carries no parameter-integrity monitor (there is nothing to audit against), and nothing keeps
its values equal to any record.
"""

from __future__ import annotations

from controllers.robot.interface import Robot
from monitors.base import Monitor
from monitors.error_bounds import CartesianErrorMonitor, JointErrorMonitor
from monitors.finite import FiniteValuesMonitor
from monitors.force import ContactForceConfig, ContactForceMonitor, ForceRateMonitor
from monitors.limits import (
    JointLimitsConfig,
    JointLimitsMonitor,
    TorqueLimitConfig,
    TorqueLimitMonitor,
)
from monitors.sensor import SensorSanityMonitor
from monitors.singularity import IkJumpMonitor, SingularityConfig, SingularityMonitor
from monitors.speed import (
    ElbowSpeedMonitor,
    JointSpeedConfig,
    JointSpeedMonitor,
    PointSpeedConfig,
    TcpSpeedMonitor,
)
from monitors.watchdog import WatchdogMonitor
from monitors.workspace import WorkspaceConfig, WorkspaceMonitor


def default_monitors(
    robot: Robot,
    *,
    contact_force: ContactForceConfig | None = None,
    tcp_speed: PointSpeedConfig | None = None,
    workspace: WorkspaceConfig | None = None,
) -> list[Monitor]:
    """The built-in set, one monitor per runtime safety function, configs at their defaults.

    Args:
        robot: The robot model; its joint position, speed and torque limits and its geometry
            (the singularity factors) are used; nothing of another arm is assumed.
        contact_force: Override the contact-force limits (e.g.
            ``ContactForceConfig.for_body_region("hand_fingers")``).
        tcp_speed: Override the TCP speed limit (e.g. ``PointSpeedConfig.reduced()``).
        workspace: Override the keep-in region.

    Returns:
        The monitors, finite-value check first.
    """
    lim = robot.limits
    lower = tuple(float(v) for v in lim.lower)
    upper = tuple(float(v) for v in lim.upper)
    return [
        FiniteValuesMonitor(),
        ContactForceMonitor(contact_force),
        ForceRateMonitor(),
        CartesianErrorMonitor(),
        JointErrorMonitor(),
        JointSpeedMonitor(JointSpeedConfig(max_speed=tuple(float(v) for v in lim.velocity))),
        TcpSpeedMonitor(tcp_speed),
        ElbowSpeedMonitor(),
        JointLimitsMonitor(JointLimitsConfig(lower=lower, upper=upper)),
        TorqueLimitMonitor(TorqueLimitConfig(max_torque=tuple(float(v) for v in lim.torque))),
        SensorSanityMonitor(),
        SingularityMonitor(SingularityConfig.for_robot(robot)),
        IkJumpMonitor(),
        WatchdogMonitor(),
        WorkspaceMonitor(workspace),
    ]


__all__ = ["default_monitors"]
